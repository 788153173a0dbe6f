// SPDX-License-Identifier: MIT

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bake_support.h"
#include "brdfbake/integrate/level.h"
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

/// The default recipe's g1 table (64 x 64, texel centres, perceptual roughness) at `level`.
Table default_g1(Distribution d, Level level) {
  Job s = test::node_spec("g1", {64, 64}, Masking::height_correlated, d);
  s.grid = Grid::texel_center;
  s.roughness = Mapping::squared;
  s.quadrature_level = level;
  return bake(s);
}

TEST(G1Table, EstimateBoundsTheTrueErrorAtEveryLevel) {
  // Against the closed forms (Heitz 2014 eq. 72 and 80), Lambda and G1 at every texel: the
  // stated estimate bounds the true error, beyond the closed form's own rounding (Beckmann's
  // 1 - sqrt(pi) c e^(c^2) erfc(c) cancels to ~1e-14 of Lambda), and the table's max estimate is
  // within 10x of its max true error (measured 1.7 to 4.8 with the embedded estimate).
  for (Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    for (Level level : all_levels) {
      const Table t = default_g1(d, level);
      double max_true = 0, max_estimate = 0;
      for (int j = 0; j < t.height(); ++j) {
        for (int i = 0; i < t.width(); ++i) {
          const double mu = t.axes[0].parameter_at(i), alpha = t.axes[1].parameter_at(j), exact = Lambda(d, mu, alpha);
          const double truth = std::abs(t.at(i, j, 0) - exact), estimate = t.error[t.index(i, j, 0, 0)];
          ASSERT_LE(truth, estimate + 1e-13 * exact) << name(d) << " " << name(level) << " mu " << mu << " alpha " << alpha;
          EXPECT_LE(std::abs(t.at(i, j, 1) - G1(d, mu, alpha)), t.error[t.index(i, j, 0, 1)] + 1e-13 * G1(d, mu, alpha)) << name(d) << " " << name(level) << " mu " << mu << " alpha " << alpha << " lambda " << t.at(i, j, 0) << " " << exact;
          max_true = std::max(max_true, truth), max_estimate = std::max(max_estimate, estimate);
        }
      }
      EXPECT_LE(max_estimate, 10 * max_true) << name(d) << " " << name(level);
      // The ladder (g1_kind.expected_error) states the GGX table's max estimate to 2x, so that
      // method = "auto" starts where it should.
      if (d == Distribution::ggx) {
        const double expected = kind_named("g1").expected_error[level];
        EXPECT_LE(max_estimate, expected) << name(level);
        EXPECT_GE(2 * max_estimate, expected) << name(level);
      }
    }
  }
}

}  // namespace
}  // namespace brdfbake
