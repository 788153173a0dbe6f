// SPDX-License-Identifier: MIT
// E_avg against its closed forms and oracles.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/oracles.h"
#include "bake_support.h"

namespace brdfbake {
namespace {

TEST(Eavg, MatchesClosedFormsAndOracles) {
  // alpha = 0, 0.1, ..., 1 on the node grid.
  const Table hc = bake(test::node_spec("eavg", {11}));
  const double ln2 = std::log(2.0);
  EXPECT_NEAR(hc.at(10, 0, 0), 4.0 / 3.0 * (1 - ln2), 1e-10);  // 0.409137092586740
  EXPECT_NEAR(hc.at(1, 0, 0), test::oracles_where("E_avg = 2 Int", "GGX")[0].value, 1e-10);
  EXPECT_EQ(hc.at(0, 0, 0), 1.0);  // a mirror: E = 1 at every mu
  EXPECT_LT(hc.max_error(), 1e-9);
  const Table sep = bake(test::node_spec("eavg", {11}, Masking::separable));
  EXPECT_NEAR(sep.at(10, 0, 0), 4 * (1 - ln2) * (1 - ln2), 1e-10);  // 0.376634611193243
  for (int j = 0; j < 11; ++j) EXPECT_LE(hc.at(j, 0, 0) - hc.error[j], 1.0);
}

TEST(Eavg, ErrorEstimateBoundsTheTrueError) {
  const Table t = bake(test::node_spec("eavg", {2}));  // alpha = 0 and 1
  EXPECT_LE(std::abs(t.at(1, 0, 0) - 4.0 / 3.0 * (1 - std::log(2.0))), t.error[1]);
}

}  // namespace
}  // namespace brdfbake
