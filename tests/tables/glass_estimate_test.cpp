// SPDX-License-Identifier: MIT
// glass and glass_eavg: the error estimate of every ladder level against the true error, taken
// from the same rule far past its finest level (20 nodes per panel, its own estimate from 18 and
// 17 for reflection and from the null rules for refraction), where the integrand is resolved to
// ~1e-11; and how far above the true error it sits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bake_support.h"
#include "brdfbake/tables/bake.h"
#include "kinds/glass.h"

namespace brdfbake {
namespace {

/// The reference: 20 nodes per panel.
Estimate<2> reference(const GlassModel& m, double mu, double alpha, double eta) {
  return glass_albedo_at_order(m, mu, alpha, eta, 20);
}

TEST(GlassEstimate, BoundsTheTrueErrorAtEveryLevel) {
  // Grazing and normal views, smooth to rough, both sides of the interface (eta < 1 with total
  // internal reflection), both NDFs and the three forms of refraction masking.
  const GlassModel models[] = {
      {Distribution::ggx, Masking::height_correlated, TransmissionMasking::height_correlated},
      {Distribution::ggx, Masking::height_correlated, TransmissionMasking::pbrt_cycles},
      {Distribution::beckmann, Masking::separable, TransmissionMasking::separable},
  };
  for (const GlassModel& m : models) {
    for (const double mu : {0.03, 0.3, 0.85}) {
      for (const double alpha : {0.04, 0.3, 0.9}) {
        for (const double eta : {1.5, 1 / 1.5, 99.5}) {  // 99.5: Cycles' IOR axis at z = 0.99
          const Estimate<2> ref = reference(m, mu, alpha, eta);
          for (const Level level : all_levels) {
            const Estimate<2> e = glass_albedo(m, mu, alpha, eta, level);
            for (int c = 0; c < 2; ++c) {
              // The reference's own error counts: its estimate, and 1e-12, the most its values at
              // 20 and 24 nodes per panel differ by on these texels' neighbours (refraction at
              // alpha = 0.0017), which only levels of that error (fine at eta = 99.5: 7.9e-13,
              // finest) can notice.
              const double slack = ref.error[c] + 1e-12;
              EXPECT_LE(std::abs(e.value[c] - ref.value[c]), e.error[c] + slack)
                  << name(level) << " " << name(m.distribution) << " mu " << mu << " alpha " << alpha << " eta " << eta << " part " << c;
            }
          }
        }
      }
    }
  }
}

TEST(GlassEstimate, WithinTenTimesTheTrueErrorAtFineAndProductionOnATable) {
  // bench/glass_bench.cpp's table: 12 x 12 x 4 texel centres, perceptual roughness, IOR 1 ... 3.
  // fine states 9.5x its max true error there, production 5.5x (below fine, refraction's capped
  // estimate is 50 - 1100x: kinds/glass.cpp).
  Job s = test::node_spec("glass", {12, 12, 4});
  s.grid = Grid::texel_center, s.roughness = Mapping::squared;
  s.ior = ior_axis(4, Grid::texel_center, Mapping::linear, 1.0, 3.0);
  std::vector<Estimate<2>> ref;
  for (const Level level : {Level::fine, Level::production}) {
    s.quadrature_level = level;
    const Table t = bake(s);
    double true_error = 0, estimate = 0;
    for (int z = 0; z < 4; ++z) {
      for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 12; ++x) {
          const size_t texel = x + 12 * (y + 12 * z);
          if (ref.size() == texel) {
            ref.push_back(reference(glass_model(s), t.axes[0].parameter_at(x), t.axes[1].parameter_at(y),
                                    glass_eta(s, t.axes[2].parameter_at(z))));
          }
          for (int c = 0; c < 2; ++c) {
            const double e = std::abs(t.at(x, y, z, c) - ref[texel].value[c]);
            // Refraction's true error (~1e-11) is of the size of the reference's own (its
            // null-rule estimate at 20 nodes), which therefore counts, and so does 1e-12: at alpha =
            // 0.0017 the reference's reflection moves by 1.7e-13 between 14 and 24 nodes per panel
            // (NoV 0.96, where production errs by 2.2e-13 and states 7e-14).
            const double slack = ref[texel].error[c] + 1e-12;
            EXPECT_LE(e, t.error[3 * texel + c] + slack) << name(level) << " " << x << " " << y << " " << z << " part " << c;
            true_error = std::max(true_error, e), estimate = std::max(estimate, t.error[3 * texel + c]);
          }
        }
      }
    }
    EXPECT_GT(true_error, 1e-10) << name(level);  // measurable
    EXPECT_LE(estimate, 10 * true_error) << name(level) << ": true " << true_error;
  }
}

TEST(GlassEavg, EstimatesBoundTheirErrorAgainstTheProductionLevel) {
  // Two roughness rows at IOR 1.8, entering and leaving (each eta < 1 has its own mu rule, split
  // at its critical cosine); the production level's own estimate is 1e-9 entering, 9e-8 leaving.
  Job s = test::node_spec("glass_eavg", {2, 1});
  s.grid = Grid::texel_center;
  s.ior = ior_axis(1, Grid::texel_center, Mapping::linear, 1.2, 2.4);
  for (const GlassSide side : {GlassSide::enter, GlassSide::leave}) {
    s.side = side;
    s.quadrature_level = Level::production;
    const Table production = bake(s);
    EXPECT_LT(production.max_error(), 2e-7);
    for (const Level level : {Level::draft, Level::coarse, Level::medium, Level::fine}) {
      s.quadrature_level = level;
      const Table t = bake(s);
      for (size_t i = 0; i < t.values.size(); ++i) {
        EXPECT_LE(std::abs(t.values[i] - production.values[i]), t.error[i] + production.error[i]) << name(level) << " value " << i;
      }
    }
  }
}

}  // namespace
}  // namespace brdfbake
