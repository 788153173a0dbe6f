// SPDX-License-Identifier: MIT
#include "physics/fresnel.h"

#include <gtest/gtest.h>

#include "../support/oracles.h"

namespace brdfbake {
namespace {

TEST(Fresnel, ExactDielectricMatchesOracles) {
  int checked = 0;
  for (const test::Oracle& o : test::oracles_where("F_dielectric exact", "Fresnel")) {
    double eta = std::stod(o.quantity.substr(o.quantity.find("eta=") + 4));
    if (std::abs(eta - 0.666667) < 1e-6) eta = 1 / 1.5;  // the file rounds 1/1.5 in the label
    EXPECT_NEAR(fresnel::dielectric(o.mu, eta), o.value, 1e-12) << o.quantity;
    ++checked;
  }
  EXPECT_EQ(checked, 15);
}

TEST(Fresnel, TotalInternalReflectionStartsAtTheCriticalAngle) {
  const double eta = 1 / 1.5, cos_c = std::sqrt(1 - eta * eta);  // oracle 0.74535599249993
  EXPECT_NEAR(cos_c, 0.74535599249993, 1e-14);
  EXPECT_EQ(fresnel::dielectric(cos_c * (1 - 1e-12), eta), 1.0);
  EXPECT_LT(fresnel::dielectric(cos_c * (1 + 1e-9), eta), 1.0);
}

TEST(Fresnel, SchlickMatchesOracles) {
  EXPECT_NEAR(fresnel::f0_from_ior(1.5), 0.04, 1e-16);
  EXPECT_NEAR(fresnel::schlick(0.04, 1.0, 0.5), 0.07, 1e-16);
  EXPECT_EQ(fresnel::schlick_weight(1.0), 0.0);
  EXPECT_EQ(fresnel::schlick_weight(0.0), 1.0);
}

}  // namespace
}  // namespace brdfbake
