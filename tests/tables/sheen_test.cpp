// SPDX-License-Identifier: MIT
// Kind sheen (E_sheen of the Charlie NDF) and kind g1 with the Charlie NDF: oracles, a second
// integration written here from the vectors (tanh-sinh over (mu_l, phi_l)), Filament's own
// estimator, closed forms at n.v = 0, bounds and the honesty of the error estimate.
#include "integrate/smith_lambda.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "../support/oracles.h"
#include "../support/sheen_reference.h"
#include "../support/tanh_sinh.h"
#include "bake_support.h"
#include "integrate/smith_lambda.h"
#include "physics/charlie.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

using test::lambda_fast;
using test::reference_E;

Job sheen_spec(SheenVisibility vis, std::vector<int> size) {
  Job s = test::node_spec("sheen", std::move(size));
  s.distribution = Distribution::charlie;
  s.visibility = vis;
  return s;
}

/// The generic numeric Lambda of integrate/smith_lambda.h (not the table's own Charlie rule).
double lambda_exact(double mu, double r) {
  const IsotropicNdf ndf{[r](double t2) { return charlie::D_tan2(t2, r); }, 1.0, false};
  return lambda_numeric(ndf, mu, {24, 20}).value[0];
}

TEST(SheenTable, Oracles) {
  for (const test::Oracle& o : test::oracles()) {
    if (o.quantity.rfind("E_sheen", 0) != 0) continue;
    const SheenVisibility vis = o.masking.find("Ashikhmin") != std::string::npos ? SheenVisibility::ashikhmin
                                                                                 : SheenVisibility::gltf_fit;
    const Table t = bake(sheen_spec(vis, {3, 3}));  // node (1, 1): mu = 0.5, r = 0.5
    ASSERT_EQ(t.axes[0].parameter_at(1), o.mu);
    ASSERT_EQ(t.axes[1].parameter_at(1), o.alpha);
    EXPECT_NEAR(t.at(1, 1, 0), o.value, 1e-9) << o.masking;
    EXPECT_LT(t.error[t.index(1, 1, 0, 0)], 1e-8);
  }
}

TEST(SheenTable, MatchesAnIndependentIntegration) {
  for (SheenVisibility vis : {SheenVisibility::gltf_fit, SheenVisibility::ashikhmin, SheenVisibility::smith}) {
    const Table t = bake(sheen_spec(vis, {5, 5}));
    for (auto [i, j] : {std::pair{1, 1}, {2, 4}, {4, 3}}) {
      const double mu = t.axes[0].parameter_at(i), r = t.axes[1].parameter_at(j);
      const double ref = reference_E(vis, mu, r);
      EXPECT_NEAR(t.at(i, j, 0), ref, 2e-8) << name(vis) << " mu " << mu << " r " << r;
    }
  }
}

/// Filament's DFV_Charlie_Uniform (cmgen, libs/ibl/src/CubemapIBL.cpp): h uniform over the
/// hemisphere, l = reflect(-v, h), sum of V D n.l (v.h), times 4 (the Jacobian) 2 pi (the pdf)
/// / N; here in double with N Hammersley points.
double filament_cloth(double mu, double r, uint32_t n) {
  const double s = std::sqrt(1 - mu * mu);
  double sum = 0;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    const double u1 = (i + 0.5) / n, u2 = bits * 0x1p-32;
    const double phi = 2 * pi * u1, cos_h = 1 - u2, sin_h = std::sqrt(1 - cos_h * cos_h);
    const double hx = sin_h * std::cos(phi), hz = cos_h;
    const double voh = s * hx + mu * hz, nol = 2 * voh * hz - mu;
    if (nol <= 0 || voh <= 0) continue;
    sum += charlie::V_neubelt(mu, nol) * charlie::D(cos_h, r) * nol * voh;
  }
  return sum * 4 * 2 * pi / n;
}

TEST(SheenTable, AshikhminIsFilamentsClothChannel) {
  const Table t = bake(sheen_spec(SheenVisibility::ashikhmin, {5, 5}));
  for (auto [i, j] : {std::pair{1, 2}, {2, 2}, {3, 4}, {4, 3}}) {
    const double mu = t.axes[0].parameter_at(i), r = t.axes[1].parameter_at(j);
    EXPECT_NEAR(t.at(i, j, 0), filament_cloth(mu, r, 1u << 20), 2e-4) << mu << " " << r;
  }
}

TEST(SheenTable, GrazingColumnInClosedFormAndContinuous) {
  for (SheenVisibility vis : {SheenVisibility::smith, SheenVisibility::ashikhmin, SheenVisibility::gltf_fit}) {
    Job s = sheen_spec(vis, {2, 5});
    const Table t = bake(s);
    for (int j = 1; j < 5; ++j) {
      const double r = t.axes[1].parameter_at(j), k = 1 / r;
      const bool check_limit = j == 1 || j == 4;
      // smith: 1; ashikhmin: 2 integral D sin^2 dtheta; gltf_fit (V clamped to 1, every l): 2 (k + 2) / (k + 4).
      const double expected = vis == SheenVisibility::smith ? 1.0
                              : vis == SheenVisibility::gltf_fit
                                  ? 2 * (k + 2) / (k + 4)
                                  : test::tanh_sinh([r](double th) { return 2 * charlie::D(std::cos(th), r) * std::sin(th) * std::sin(th); }, 0, pi / 2, 6);
      EXPECT_NEAR(t.at(0, j, 0), expected, 1e-12) << name(vis) << " " << r;
      if (check_limit) {
        // Continuous. The fit's Lambda(0) = e^(a + e) ~ 1e7 ... 1e9 is finite, so its V passes 1
        // at every l only once mu Lambda(v) << 1: at mu ~ 1e-13, not 1e-6.
        const double grazing = vis == SheenVisibility::gltf_fit ? 1e-13 : 1e-6;
        EXPECT_NEAR(reference_E(vis, grazing, r), expected, 1e-3) << name(vis) << " " << r;
      }
    }
  }
}

TEST(SheenTable, GltfFitClampsTheWholeVAsTheViewerDoes) {
  // glTF-Sample-Viewer's V_Sheen clamps V = G2 / (4 n.v n.l) to [0, 1] at every (v, l), not only
  // at n.v = 0: at grazing view the unclamped fit's E is larger (by 0.06 to 0.13 here, without
  // bound as n.v -> 0). The table against the reference integration of the viewer's V.
  const Table t = bake(sheen_spec(SheenVisibility::gltf_fit, {33, 9}));  // mu = i / 32, r = j / 8
  for (auto [i, j] : {std::pair{1, 1}, {1, 8}, {2, 4}}) {
    const double mu = t.axes[0].parameter_at(i), r = t.axes[1].parameter_at(j);
    const double viewer = reference_E(SheenVisibility::gltf_fit, mu, r), unclamped = reference_E(SheenVisibility::gltf_fit, mu, r, false);
    EXPECT_NEAR(t.at(i, j, 0), viewer, 2e-8) << "mu " << mu << " r " << r;
    EXPECT_GT(unclamped - viewer, 0.05) << "mu " << mu << " r " << r;
  }
  // The file quotes the viewer's line.
  EXPECT_NE(t.attribute("method").find("clamp(1.0 / ((1.0 + lambdaSheen(NdotV, alphaG) + lambdaSheen(NdotL, alphaG)) * "
                                       "(4.0 * NdotV * NdotL)), 0.0, 1.0)"),
            std::string::npos)
      << t.attribute("method");
}

TEST(SheenTable, FiniteAndBoundedEverywhereIncludingTheEdges) {
  for (SheenVisibility vis : {SheenVisibility::smith, SheenVisibility::ashikhmin, SheenVisibility::gltf_fit}) {
    Job s = sheen_spec(vis, {17, 17});
    const Table t = bake(s);  // node grid: mu = 0 and 1, r = 0 and 1 included
    for (int j = 0; j < 17; ++j) {
      for (int i = 0; i < 17; ++i) {
        const double e = t.at(i, j, 0);
        ASSERT_TRUE(std::isfinite(e) && e >= 0) << name(vis) << " " << i << " " << j;
        // The exact Smith G2 conserves energy; the fit and Neubelt's V do not everywhere.
        if (vis == SheenVisibility::smith) EXPECT_LE(e, 1 + 1e-12) << i << " " << j;
        if (j == 0 && i > 0) EXPECT_EQ(e, 0.0);  // r = 0: D is a delta at the horizon
      }
    }
    EXPECT_EQ(t.attribute("method").find("Charlie") != std::string::npos, true);
  }
  const Table t = bake(sheen_spec(SheenVisibility::ashikhmin, {3, 3}));
  EXPECT_FALSE(t.warnings.empty());  // E = inf at (0, 0), stored as the float max
}

TEST(SheenTable, ErrorEstimateIsHonest) {
  for (SheenVisibility vis : {SheenVisibility::gltf_fit, SheenVisibility::ashikhmin, SheenVisibility::smith}) {
    Job s = sheen_spec(vis, {12, 12});
    s.grid = Grid::texel_center;  // Filament's and glTF's axes: texel centres, perceptual r
    s.roughness = Mapping::squared;
    s.quadrature_level = Level::finest;
    const Table truth = bake(s);
    EXPECT_LT(truth.max_error(), 5e-8) << name(vis);
    for (const Level level : {Level::draft, Level::fine}) {
      s.quadrature_level = level;
      const Table a = bake(s);
      int honest = 0;
      for (size_t n = 0; n < a.values.size(); ++n) {
        honest += std::abs(a.values[n] - truth.values[n]) <= a.error[n] + truth.error[n];
      }
      EXPECT_GE(honest, 0.95 * a.values.size()) << name(vis) << " " << name(level);
      EXPECT_GT(a.max_error(), truth.max_error()) << name(vis) << " " << name(level);
    }
  }
}

TEST(SheenTable, AutoMeetsTheFloatTolerance) {
  Job s = sheen_spec(SheenVisibility::gltf_fit, {32, 32});
  s.method = Method::automatic;
  const Table t = bake(s);
  EXPECT_LE(t.max_error(), 1e-7);
  EXPECT_EQ(t.method.rfind("auto:", 0), 0u);
}

TEST(G1Table, CharlieIsTheNumericLambda) {
  Job s = test::node_spec("g1", {9, 5}, Masking::height_correlated, Distribution::charlie);
  const Table t = bake(s);
  for (int j = 1; j < 5; ++j) {
    for (int i = 1; i < 9; ++i) {
      const double mu = i / 8.0, r = j / 4.0, lambda = lambda_exact(mu, r);
      EXPECT_NEAR(t.at(i, j, 0), lambda, 1e-10 * (1 + lambda)) << mu << " " << r;
      EXPECT_NEAR(t.at(i, j, 1), 1 / (1 + lambda), 1e-10);
      if (j == 2) EXPECT_NEAR(t.at(i, j, 0), (1 - mu) * (3 + mu) / (4 * mu), 1e-10);  // r = 1/2
    }
  }
  EXPECT_EQ(t.attribute("closed_form_max_deviation"), "");
  EXPECT_NE(t.attribute("closed_form").find("no closed-form"), std::string::npos);
}

TEST(G1Table, CharlieByMonteCarlo) {
  Job s = test::node_spec("g1", {5, 3}, Masking::height_correlated, Distribution::charlie);
  s.method = Method::mc;
  s.mc.sampler = Sampler::uniform;
  s.mc.samples = 1 << 14;
  const Table t = bake(s);
  for (int i = 1; i < 4; ++i) {
    const double mu = i / 4.0, lambda = lambda_exact(mu, 0.5);
    EXPECT_NEAR(t.at(i, 1, 0), lambda, 3 * t.error[t.index(i, 1, 0, 0)] + 1e-12) << mu;
    EXPECT_LT(t.error[t.index(i, 1, 0, 0)], 0.02 * lambda) << mu;
  }
  s.mc.sampler = Sampler::ndf;  // there is no Charlie NDF sampler: refused, not an internal error
  EXPECT_THROW(bake(s), std::invalid_argument);
}

}  // namespace
}  // namespace brdfbake
