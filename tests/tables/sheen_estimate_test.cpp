// SPDX-License-Identifier: MIT
// Kind sheen (glTF's fitted visibility, the default, and Ashikhmin's over the half vector): the
// stored error estimate bounds the true error, texel by texel, at every level of the ladder. The
// truth is the tanh-sinh integration over (mu_l, phi_l) written from the vectors
// (tests/support/sheen_reference.h), which shares with the baker only charlie.h's D and fit.
// Issue 15.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../support/sheen_reference.h"
#include "bake_support.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

/// The max true error and the max estimate of a 6 x 6 table (glTF's axes: texel centres,
/// perceptual r) at each level, every texel's estimate checked against its true error.
struct LevelAccuracy {
  double max_true = 0, max_estimate = 0;
};

std::vector<LevelAccuracy> check_every_texel_and_level(SheenVisibility vis) {
  Job s = test::node_spec("sheen", {6, 6});
  s.distribution = Distribution::charlie;
  s.visibility = vis;
  s.grid = Grid::texel_center;
  s.roughness = Mapping::squared;
  s.quadrature_level = Level::draft;
  const Table axes = bake(s);  // for its axes
  std::vector<double> truth;
  for (int j = 0; j < axes.height(); ++j) {
    for (int i = 0; i < axes.width(); ++i) {
      truth.push_back(test::reference_E(s.visibility, axes.axes[0].parameter_at(i), axes.axes[1].parameter_at(j)));
    }
  }
  std::vector<LevelAccuracy> out;
  for (const Level level : all_levels) {
    s.quadrature_level = level;
    const Table t = bake(s);
    LevelAccuracy a;
    for (int j = 0; j < t.height(); ++j) {
      for (int i = 0; i < t.width(); ++i) {
        const double err = std::abs(t.at(i, j, 0) - truth[j * t.width() + i]), estimate = t.error[t.index(i, j, 0, 0)];
        EXPECT_LE(err, estimate) << name(level) << " texel " << i << ", " << j;
        a.max_true = std::max(a.max_true, err), a.max_estimate = std::max(a.max_estimate, estimate);
      }
    }
    out.push_back(a);
  }
  return out;
}

TEST(SheenEstimate, BoundsTheTrueErrorAtEveryTexelAndLevel) {
  for (size_t l = 0; l < all_levels.size(); ++l) {
    const LevelAccuracy a = check_every_texel_and_level(SheenVisibility::gltf_fit)[l];
    // Measured (6 x 6): the max estimate is 16-210 times the max true error (the three orders'
    // extrapolation; the difference to one lower order it replaced was 10^2-10^4 times), not yet
    // the 10x; this catches an estimate that falls back to the lower order's error.
    EXPECT_LT(a.max_estimate, 1e3 * std::max(a.max_true, 1e-16)) << name(all_levels[l]);
  }
}

// Ashikhmin's visibility over the half vector (kinds/sheen_half_vector.h): bounded at every texel
// and level, and the max estimate below the kind's ladder (expected_error), so that method = auto
// stops at the level the ladder names.
TEST(SheenEstimate, HalfVectorBoundsTheTrueErrorAtEveryTexelAndLevel) {
  const std::vector<LevelAccuracy> levels = check_every_texel_and_level(SheenVisibility::ashikhmin);
  for (size_t l = 0; l < all_levels.size(); ++l) {
    const Level level = all_levels[l];
    EXPECT_LT(levels[l].max_estimate, kind_named("sheen").expected_error[level]) << name(level);
    // Measured (6 x 6): the max estimate, the lower order's error, is 21-610 times the max true error.
    EXPECT_LT(levels[l].max_estimate, 1e4 * std::max(levels[l].max_true, 1e-16)) << name(level);
  }
}

// At mu = 0.28, r = 0.71 (texel (4, 13) of a 16 x 16 glTF table) the fit's 4 n.l mu (1 + L(l))
// exceeds 1 only for n.l in ~ (7e-5, 8.5e-5): two kinks of the clamped V within one scan step.
// Unsplit, production erred by 8.6e-12, five times its estimate, and finest by 6.5e-12.
TEST(SheenEstimate, SplitsAPairOfClampKinksBetweenScanSteps) {
  Job s = test::node_spec("sheen", {16, 16});
  s.distribution = Distribution::charlie;
  s.visibility = SheenVisibility::gltf_fit;
  s.grid = Grid::texel_center;
  s.roughness = Mapping::squared;
  for (const Level level : {Level::production, Level::finest}) {
    s.quadrature_level = level;
    const Table t = bake(s);
    ASSERT_DOUBLE_EQ(t.axes[0].parameter_at(4), 0.28125);
    ASSERT_DOUBLE_EQ(t.axes[1].parameter_at(13), 0.7119140625);
    const double err = std::abs(t.at(4, 13, 0) - test::reference_E(s.visibility, 0.28125, 0.7119140625));
    EXPECT_LE(err, t.error[t.index(4, 13, 0, 0)]) << name(level);
    EXPECT_LT(err, 1e-13) << name(level);
  }
}

}  // namespace
}  // namespace brdfbake
