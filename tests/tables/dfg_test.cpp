// SPDX-License-Identifier: MIT
// The dfg and energy tables against the oracles, the closed forms and the delta limit.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/oracles.h"
#include "bake_support.h"
#include "kinds/reflection.h"
#include "physics/fresnel.h"

namespace brdfbake {
namespace {

/// Texel (mu, alpha) of a node-grid table with 11 x 11 entries (steps of 0.1).
struct At {
  int i, j;
};
At at(double mu, double alpha) { return {int(std::lround(mu * 10)), int(std::lround(alpha * 10))}; }

void expect_oracles(Masking m, const std::string& masking_name, Distribution d, const std::string& dist) {
  Job spec = test::node_spec("dfg", {11, 11}, m, d);
  const Table ab = bake(spec);
  spec.layout = DfgLayout::filament;
  const Table be = bake(spec);
  int checked = 0;
  for (const std::string q : {"splitsum_A", "splitsum_B", "E (F=1)"}) {
    for (const test::Oracle& o : test::oracles()) {
      if (o.quantity.rfind(q, 0) != 0 || o.distribution != dist || o.masking.find(masking_name) == std::string::npos ||
          o.mu < 0 || o.alpha <= 0 || o.quantity.find("closed form") != std::string::npos) {
        continue;
      }
      const auto [i, j] = at(o.mu, o.alpha);
      const double got = q == "splitsum_A" ? ab.at(i, j, 0) : q == "splitsum_B" ? ab.at(i, j, 1) : be.at(i, j, 1);
      EXPECT_NEAR(got, o.value, 1e-9) << q << " " << masking_name << " mu " << o.mu << " alpha " << o.alpha;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(Dfg, HeightCorrelatedGgxMatchesOracles) {
  expect_oracles(Masking::height_correlated, "smith_height_correlated", Distribution::ggx, "GGX");
}
TEST(Dfg, SeparableGgxMatchesOracles) {
  expect_oracles(Masking::separable, "smith_separable", Distribution::ggx, "GGX");
}
TEST(Dfg, SchlickKMatchesOracles) { expect_oracles(Masking::schlick_k, "schlick_ggx", Distribution::ggx, "GGX"); }
TEST(Dfg, BeckmannAlbedoMatchesOracle) {
  expect_oracles(Masking::height_correlated, "smith_height_correlated", Distribution::beckmann, "Beckmann");
}

TEST(Dfg, ErrorEstimateBoundsTheTrueError) {
  const Table t = bake(test::node_spec("dfg", {11, 11}));
  for (const test::Oracle& o : test::oracles_where("splitsum_A", "GGX", "smith_height_correlated")) {
    const auto [i, j] = at(o.mu, o.alpha);
    if (j == 0) continue;
    EXPECT_LE(std::abs(t.at(i, j, 0) - o.value), t.error[(j * 11 + i) * 2] + o.est_error);
  }
}

// Beckmann's ladder (reflection::beckmann_expected_error): each level's rule is more accurate than
// the one below (its draft and coarse take fine's rule, its fine medium's), the stated guide holds
// a 32 x 32 table's max estimate, and method = auto at 1e-9 stops at medium, whose estimate meets
// it (on GGX's ladder it tried fine, whose estimate, 1.9e-9, does not, and then production).
TEST(Dfg, BeckmannLadderFallsInErrorAndAutoStopsWhereItsEstimateMeetsTheTolerance) {
  Job spec = test::node_spec("dfg", {32, 32}, Masking::height_correlated, Distribution::beckmann);
  spec.grid = Grid::texel_center;
  spec.roughness = Mapping::squared;
  double below = INFINITY;
  for (Level level : all_levels) {
    spec.quadrature_level = level;
    const double estimate = bake(spec).max_error();
    EXPECT_LE(estimate, reflection::beckmann_expected_error()[level]) << name(level);
    EXPECT_LE(estimate, below) << name(level);
    below = estimate;
  }
  spec.method = Method::automatic;
  spec.quadrature_level.reset();
  spec.tolerance = 1e-9;
  const Table t = bake(spec);
  EXPECT_EQ(t.method, "auto:medium");
  EXPECT_LE(t.max_error(), 1e-9);
}

TEST(Dfg, DeltaLimitAtAlphaZero) {
  // alpha -> 0: h = n, so A = 1 - (1 - mu)^5 and B = (1 - mu)^5 (oracles at mu = 0.2, 0.5).
  const Table t = bake(test::node_spec("dfg", {11, 11}));
  for (int i = 0; i <= 10; ++i) {
    const double fc = std::pow(1 - i / 10.0, 5);
    EXPECT_DOUBLE_EQ(t.at(i, 0, 0), 1 - fc);
    EXPECT_DOUBLE_EQ(t.at(i, 0, 1), fc);
  }
  EXPECT_NEAR(t.at(2, 0, 1), 0.32768, 1e-15);
  EXPECT_NEAR(t.at(5, 0, 0), 0.96875, 1e-15);
  // The integrated values approach the limit: texel-centre row 0 of a 4096-row perceptual
  // axis has alpha = (0.5 / 4096)^2 = 1.5e-8.
  Job tiny = test::node_spec("dfg", {5, 4096});
  tiny.grid = Grid::texel_center;
  tiny.roughness = Mapping::squared;
  const Table u = bake(tiny);
  for (int i = 0; i < 5; ++i) {
    const double fc = std::pow(1 - (i + 0.5) / 5, 5);
    EXPECT_NEAR(u.at(i, 0, 0), 1 - fc, 1e-9);
    EXPECT_NEAR(u.at(i, 0, 1), fc, 1e-9);
  }
}

TEST(Energy, AlphaOneRowIsTheClosedForm) {
  // E(mu, 1) = 1 - mu ln(1 + 1/mu) for height-correlated GGX (D = 1/pi), E(0, 1) = 1.
  const Table t = bake(test::node_spec("energy", {65, 2}));
  for (int i = 0; i < 65; ++i) {
    const double mu = i / 64.0;
    const double exact = mu == 0 ? 1.0 : 1 - mu * std::log1p(1 / mu);
    EXPECT_NEAR(t.at(i, 1, 0), exact, 1e-10) << "mu " << mu;
    EXPECT_EQ(t.at(i, 0, 0), 1.0);  // alpha = 0: a mirror reflects everything
  }
  EXPECT_LT(t.max_error(), 1e-9);
}

TEST(Energy, GrazingViewRisesTowardsOne) {
  // E does not vanish at grazing view (../shared/docs/math.md, section 6): 0.996 at
  // mu = 0.001, alpha = 0.5, and exactly 1 at mu = 0 for the height-correlated form.
  Job s = test::node_spec("energy", {1001, 3});
  const Table t = bake(s);
  EXPECT_NEAR(t.at(0, 1, 0), 1.0, 1e-9);
  EXPECT_NEAR(t.at(1, 1, 0), 0.996287683903, 1e-8);
  for (int i = 0; i < 1001; ++i) {
    EXPECT_GT(t.at(i, 1, 0), 0.0);
    EXPECT_LE(t.at(i, 1, 0), 1.0 + 1e-12);
  }
}

TEST(Tables, ABrokenValueIsAnInternalErrorNamingTableChannelTexelAndValue) {
  Job s = test::node_spec("g1", {4, 3});
  s.name = "masking";
  const Table good = bake(s);
  EXPECT_NO_THROW(check_bounds(good, s));
  auto message = [&](int x, int y, int c, double v) -> std::string {
    Table t = good;
    t.at(x, y, c) = v;
    try {
      check_bounds(t, s);
    } catch (const InternalError& e) {
      return e.what();
    }
    return "accepted";
  };
  const int lambda = 0, g1 = 1;
  EXPECT_EQ(message(2, 1, g1, 1.5), "table 'masking': channel G1 at texel (2, 1) is 1.5 (error estimate " +
                                        format_number(good.error[good.index(2, 1, 0, g1)]) + "), outside [0, 1]");
  EXPECT_NE(message(3, 2, lambda, -0.25).find("channel Lambda at texel (3, 2) is -0.25"), std::string::npos);
  EXPECT_NE(message(0, 0, g1, NAN).find("channel G1 at texel (0, 0) is nan"), std::string::npos) << message(0, 0, g1, NAN);
  EXPECT_EQ(message(1, 1, lambda, 7.0), "accepted") << "Lambda has no upper bound";
  s.method = Method::mc;
  EXPECT_EQ(message(2, 1, g1, 1.0001), "accepted") << "Monte Carlo noise may pass the bound";
}

TEST(Tables, EveryModelBakesFiniteNonNegativeValuesIncludingTheEdges) {
  // bake() throws InternalError on a NaN, an infinity or a negative value.
  for (Grid g : {Grid::node, Grid::texel_center}) {
    for (Masking m : {Masking::height_correlated, Masking::separable, Masking::schlick_k}) {
      for (Distribution d : {Distribution::ggx, Distribution::beckmann}) {
        for (const char* k : {"dfg", "energy"}) {
          Job s = test::node_spec(k, {9, 9}, m, d);
          s.grid = g;
          EXPECT_NO_THROW(bake(s)) << k << " " << name(m) << " " << name(d);
        }
      }
    }
  }
}

}  // namespace
}  // namespace brdfbake
