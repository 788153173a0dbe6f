// SPDX-License-Identifier: MIT

#include <gtest/gtest.h>

#include <cmath>

#include "bake_support.h"
#include "brdfbake/physics/microfacet.h"

namespace brdfbake {
namespace {

TEST(G1Table, NumericLambdaMatchesTheClosedForms) {
  for (Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    const Table t = bake(test::node_spec("g1", {21, 21}, Masking::height_correlated, d));
    for (int j = 1; j < 21; ++j) {
      for (int i = 1; i < 21; ++i) {
        const double mu = i / 20.0, alpha = j / 20.0;
        const double exact = Lambda(d, mu, alpha);
        EXPECT_NEAR(t.at(i, j, 0), exact, 1e-11 * (1 + exact)) << name(d) << " " << mu << " " << alpha;
        EXPECT_NEAR(t.at(i, j, 1), G1(d, mu, alpha), 1e-11);
      }
    }
    EXPECT_LT(std::stod(t.attribute("closed_form_max_deviation")), 1e-11);
  }
}

TEST(G1Table, EdgesAreFinite) {
  const Table t = bake(test::node_spec("g1", {5, 5}));
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(t.at(4, j, 0), 0.0);  // mu = 1: nothing is back-facing
    EXPECT_EQ(t.at(4, j, 1), 1.0);
  }
  for (int i = 0; i < 5; ++i) EXPECT_EQ(t.at(i, 0, 1), 1.0);  // alpha = 0: a flat surface
  EXPECT_TRUE(std::isfinite(t.at(0, 2, 0)));  // mu = 0: Lambda = inf, stored as the float max
  EXPECT_EQ(t.at(0, 2, 1), 0.0);
  EXPECT_FALSE(t.warnings.empty());
}

}  // namespace
}  // namespace brdfbake
