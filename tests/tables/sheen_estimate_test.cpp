// SPDX-License-Identifier: MIT
// Kind sheen (glTF's fitted visibility, the default): the stored error estimate bounds the true
// error, texel by texel, at every level of the ladder. The truth is the tanh-sinh integration
// over (mu_l, phi_l) written from the vectors (tests/support/sheen_reference.h), which shares with
// the baker only charlie.h's D and fit. Issue 15.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../support/sheen_reference.h"
#include "bake_support.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

TEST(SheenEstimate, BoundsTheTrueErrorAtEveryTexelAndLevel) {
  Job s = test::node_spec("sheen", {6, 6});
  s.distribution = Distribution::charlie;
  s.visibility = SheenVisibility::gltf_fit;
  s.grid = Grid::texel_center;  // glTF's axes: texel centres, perceptual r
  s.roughness = Mapping::squared;
  s.quadrature_level = Level::draft;
  const Table axes = bake(s);  // for its axes
  std::vector<double> truth;
  for (int j = 0; j < axes.height(); ++j) {
    for (int i = 0; i < axes.width(); ++i) {
      truth.push_back(test::reference_E(s.visibility, axes.axes[0].parameter_at(i), axes.axes[1].parameter_at(j)));
    }
  }
  for (const Level level : all_levels) {
    s.quadrature_level = level;
    const Table t = bake(s);
    double max_true = 0, max_estimate = 0;
    for (int j = 0; j < t.height(); ++j) {
      for (int i = 0; i < t.width(); ++i) {
        const double err = std::abs(t.at(i, j, 0) - truth[j * t.width() + i]), estimate = t.error[t.index(i, j, 0, 0)];
        EXPECT_LE(err, estimate) << name(level) << " texel " << i << ", " << j;
        max_true = std::max(max_true, err), max_estimate = std::max(max_estimate, estimate);
      }
    }
    // Measured (6 x 6): the max estimate is 16-210 times the max true error (the three orders'
    // extrapolation; the difference to one lower order it replaced was 10^2-10^4 times), not yet
    // the 10x; this catches an estimate that falls back to the lower order's error.
    EXPECT_LT(max_estimate, 1e3 * std::max(max_true, 1e-16)) << name(level);
  }
}

}  // namespace
}  // namespace brdfbake
