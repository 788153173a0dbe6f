// SPDX-License-Identifier: MIT
// The pre-integrated renormalised Disney diffuse against closed forms and Monte Carlo.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "bake_support.h"
#include "brdfbake/physics/constants.h"
#include "../support/diffuse_closed_form.h"
#include "physics/disney.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {


/// mu = i / 10, alpha = j / 10 (linear roughness axis, nodes).
Table node_table(std::optional<Level> level = {}) {
  Job s = test::node_spec("diffuse", {11, 11});
  s.quadrature_level = level;
  return bake(s);
}

TEST(DisneyDiffuse, RenormalisedFormAtHandPoints) {
  // r = 1, all cosines 1: F_D90 = 0.5 + 2 = 2.5, both Schlick factors 1, energyFactor 1 / 1.51.
  EXPECT_DOUBLE_EQ(disney::renormalized_diffuse(1, 1, 1, 1), 1 / 1.51);
  // r = 0.5, n.l = 0, n.v = 0.5, l.h = 0.5: F_D90 = 0.25 + 0.25 = 0.5; factors 0.5 and 1 - 0.5 / 32.
  EXPECT_DOUBLE_EQ(disney::renormalized_diffuse(0.5, 0, 0.5, 0.5), 0.5 * (1 - 0.5 / 32) * (1 + (1 / 1.51 - 1) / 2));
  EXPECT_DOUBLE_EQ(disney::cos2_theta_d(0.5), 0.75);  // l.v = cos 60 deg: theta_d = 30 deg
}

TEST(Diffuse, ClosedFormAtZeroRoughness) {
  const Table t = node_table();
  for (int i = 0; i < 11; ++i) {
    const double mu = i / 10.0;
    EXPECT_NEAR(t.at(i, 0, 0), (1 - std::pow(1 - mu, 5)) * 20 / 21, 1e-14) << "mu " << mu;
  }
  EXPECT_EQ(t.at(0, 0, 0), 0.0);  // mu = 0, r = 0: the view factor vanishes
}

TEST(Diffuse, ClosedFormAtNormalView) {
  // mu_v = 1: the view factor is 1 and b = 0, so the value is
  // energyFactor (1 + (bias + r - 1) / 21 + r / 84); 29 / (28 * 1.51) at r = 1.
  const Table t = node_table();
  for (int j = 0; j < 11; ++j) {
    const double r = std::sqrt(j / 10.0);
    EXPECT_NEAR(t.at(10, j, 0), disney::energy_factor(r) * (1 + (r / 2 + r - 1) / 21 + r / 84), 1e-14) << "r " << r;
  }
  EXPECT_NEAR(t.at(10, 10, 0), 29.0 / 28 / 1.51, 1e-14);
}

TEST(Diffuse, MatchesTheClosedFormEverywhereWithinItsEstimate) {
  const Table t = node_table();
  EXPECT_LT(t.max_error(), 1e-10);
  for (int i = 0; i < 11; ++i) {
    for (int j = 0; j < 11; ++j) EXPECT_NEAR(t.at(i, j, 0), test::diffuse_closed_form(i / 10.0, j / 10.0), 1e-13) << i << ", " << j;
  }
  // The cheapest level errs visibly, and its estimate covers what it errs by.
  const Table draft = node_table(Level::draft);
  double worst = 0;
  for (int i = 0; i < 11; ++i) {
    for (int j = 0; j < 11; ++j) {
      const double err = std::abs(draft.at(i, j, 0) - test::diffuse_closed_form(i / 10.0, j / 10.0));
      EXPECT_LE(err, draft.error[draft.index(i, j, 0, 0)] + 1e-15) << i << ", " << j;  // + the closed form's rounding
      worst = std::max(worst, err);
    }
  }
  EXPECT_GT(worst, 1e-12);
}

/// Frostbite's own estimator: cosine-sampled l, l.h from normalize(v + l), the mean of
/// Fr_DisneyDiffuse (pdf n.l / pi cancels the 1/pi and n.l), with its standard error.
std::pair<double, double> monte_carlo(double mu_v, double alpha, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const double sin_v = std::sqrt(1 - mu_v * mu_v), r = std::sqrt(alpha);
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double u1 = u(rng), phi = 2 * pi * u(rng);
    const double lx = std::sqrt(u1) * std::cos(phi), ly = std::sqrt(u1) * std::sin(phi), lz = std::sqrt(1 - u1);
    const double hx = lx + sin_v, hy = ly, hz = lz + mu_v, len = std::sqrt(hx * hx + hy * hy + hz * hz);
    const double f = disney::renormalized_diffuse(mu_v, lz, (lx * hx + ly * hy + lz * hz) / len, r);
    sum += f, sum2 += f * f;
  }
  const double mean = sum / n;
  return {mean, std::sqrt((sum2 / n - mean * mean) / n)};
}

TEST(Diffuse, AgreesWithCosineSampledMonteCarlo) {
  const Table t = node_table();
  const std::pair<int, int> texels[] = {{5, 2}, {1, 8}, {9, 10}, {0, 5}, {3, 0}};
  for (const auto& [i, j] : texels) {
    const auto [mean, sigma] = monte_carlo(i / 10.0, j / 10.0, 1 << 18);
    EXPECT_NEAR(t.at(i, j, 0), mean, 5 * sigma + 1e-12) << i << ", " << j;
    EXPECT_LT(sigma, 1e-3);
  }
}

TEST(Diffuse, DefaultTableThroughBake) {
  Job s;
  s.name = "fd";
  s.kind = &kind_named("diffuse");
  s.size = {128, 128};  // perceptual roughness at texel centres, method auto, tolerance 1e-7
  const Table t = bake(s);
  EXPECT_EQ(t.kind, "diffuse");
  ASSERT_EQ(t.channel_count(), 1);
  EXPECT_EQ(t.channels[0].name, "Fd");
  EXPECT_EQ(t.axes[1].parameter, "alpha");
  EXPECT_LE(t.max_error(), 1e-7);
  EXPECT_NE(t.attribute("method").find("Gauss-Legendre"), std::string::npos);
  EXPECT_EQ(t.attribute("distribution"), "");  // no microfacet model
  for (int i = 0; i < 128; i += 9) {
    for (int j = 0; j < 128; j += 7) {
      const double mu = t.axes[0].parameter_at(i), alpha = t.axes[1].parameter_at(j);
      EXPECT_NEAR(t.at(i, j, 0), test::diffuse_closed_form(mu, alpha), 1e-7);
      EXPECT_LT(t.at(i, j, 0), 1.1);
    }
  }
}

}  // namespace
}  // namespace brdfbake
