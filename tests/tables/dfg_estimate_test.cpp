// SPDX-License-Identifier: MIT
// The half-vector quadrature's embedded error estimate against the true error, at every level of
// the ladder, on the default-sized tables: the 128 x 128 DFG table and the 32 x 32 E table
// (height-correlated GGX, perceptual roughness, texel centres). Every texel's estimate must bound
// its own true error, and the table's largest estimate must be within 10x of its largest true
// error (sharp enough for method = "auto" to stop at the cheapest level that meets a tolerance).
// The truth: a rule beyond the finest level (twice its theta steps, 14 nodes per panel, every G2
// layer graded), whose own error is at the rounding level (its difference from the finest level
// is checked against the finest level's estimate).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "integrate/half_vector_quadrature.h"
#include "half_vector_reference.h"
#include "kinds/reflection.h"

namespace brdfbake {
namespace {

using Dfg = reflection::Integrand<reflection::GgxDensity, reflection::GgxHeightCorrelated<>,
                                  reflection::ScaleBias>;
using Albedo = reflection::Integrand<reflection::GgxDensity, reflection::GgxHeightCorrelated<>,
                                     reflection::Albedo>;

template <int N>
using TexelTable = std::vector<std::vector<Estimate<N>>>;

template <class Integrand, int N = Integrand::channels>
TexelTable<N> integrate(const HalfVectorQuadrature& q, int size) {
  std::vector<double> alphas(size);
  for (int j = 0; j < size; ++j) alphas[j] = ((j + 0.5) / size) * ((j + 0.5) / size);
  TexelTable<N> t(size, std::vector<Estimate<N>>(size));
  for (int i = 0; i < size; ++i) {
    q.integrate_column((i + 0.5) / size, alphas, Integrand{}, std::span(t[i]));
  }
  return t;
}

QuadratureOrder reference_order() { return test::half_vector_reference_order(); }

/// Whether some level of Beckmann's tables bakes with the rule of `rule`.
bool beckmann_bakes_with(Level rule) {
  Job beckmann;
  beckmann.distribution = Distribution::beckmann;
  return std::any_of(all_levels.begin(), all_levels.end(), [&](Level level) {
    beckmann.quadrature_level = level;
    return reflection::rule_level(beckmann) == rule;
  });
}

/// What `fine` and `finest` must reach on a table (their true errors).
struct Limits {
  double fine = 1e-9;     ///< the default tolerance's level: the cheapest rule measured below 1e-9
  double finest = 1e-14;  ///< the reference is right to within the finest level's estimate
  /// Only the rules Beckmann's tables bake with (reflection::rule_level), its own sharpness at
  /// production.
  bool beckmann_rules = false;
  double production_sharpness = 10.0;
};

/// The largest estimate must be within `sharpness` of the largest true error.
template <class Integrand>
void expect_sharp_bounds(int size, const char* table, double fine_sharpness, Limits limits = {}) {
  constexpr int N = Integrand::channels;
  const TexelTable<N> ref = integrate<Integrand>(HalfVectorQuadrature(reference_order()), size);
  for (Level level : all_levels) {
    if (limits.beckmann_rules && !beckmann_bakes_with(level)) continue;
    const TexelTable<N> t = integrate<Integrand>(half_vector_rule(level), size);
    double largest_error = 0, largest_estimate = 0, tightest = HUGE_VAL;
    int unbounded = 0;
    for (int i = 0; i < size; ++i) {
      for (int j = 0; j < size; ++j) {
        for (int c = 0; c < N; ++c) {
          const double truth = std::abs(t[i][j].value[c] - ref[i][j].value[c]);
          const double stated = t[i][j].error[c];
          if (!(stated >= truth) && unbounded++ < 5) {
            ADD_FAILURE() << table << " level " << name(level) << " texel (" << i << ", " << j
                          << ") channel " << c << ": true error " << truth << " > estimate " << stated;
          }
          largest_error = std::max(largest_error, truth);
          largest_estimate = std::max(largest_estimate, stated);
          if (truth > 0) tightest = std::min(tightest, stated / truth);
        }
      }
    }
    EXPECT_EQ(unbounded, 0) << table << " level " << name(level);
    const double sharpness = level == Level::fine         ? fine_sharpness
                             : level == Level::production ? limits.production_sharpness
                                                          : 10.0;
    EXPECT_LE(largest_estimate, sharpness * largest_error)
        << table << " level " << name(level) << ": estimate " << largest_estimate << ", true error "
        << largest_error;
    if (level == Level::fine) {
      EXPECT_LT(largest_error, limits.fine) << table;
    }
    if (level == Level::finest) {
      EXPECT_LT(largest_error, limits.finest) << table;
    }
    std::printf("%s %-10s max true error %.2e  max estimate %.2e  ratio %.1f  unbounded %d  "
                "tightest texel %.2f\n",
                table, name(level).c_str(), largest_error, largest_estimate,
                largest_estimate / largest_error, unbounded, tightest);
  }
}

TEST(EmbeddedEstimate, BoundsEveryTexelOfTheDfgTableWithinTenfold) {
  expect_sharp_bounds<Dfg>(128, "dfg 128^2", 10.0);
}

TEST(EmbeddedEstimate, BoundsEveryTexelOfTheAlbedoTable) {
  // E's theta rule converges faster than the DFG's B where the strip distance is capped
  // (Integrand::capped_rate): at the rate of the DFG, E's estimate at `fine` was 12.9x its true
  // error.
  expect_sharp_bounds<Albedo>(32, "E 32^2", 10.0);
}

template <class Masking, class Weights>
using Beckmann = reflection::Integrand<reflection::BeckmannDensity, Masking, Weights>;

/// Beckmann's tables, whose Smith Lambda is not analytic at l = n (kinds/reflection.h:
/// null_sqrt_rate): every texel bounded at every level, within 10x. Their `fine` errs by 3.6e-10
/// and their `finest` by 4.6e-13 (its panels in s converge sub-geometrically), the measured
/// figures these tables are held to. 48 x 48 for the DFG (the reference costs 7x the GGX one).
template <class Masking, class Weights>
using Beckmann = reflection::Integrand<reflection::BeckmannDensity, Masking, Weights>;

TEST(EmbeddedEstimate, BoundsEveryTexelOfTheBeckmannTablesWithinTenfold) {
  using reflection::BeckmannHeightCorrelated, reflection::BeckmannSeparable;
  const Limits beckmann{4e-10, 5e-13};
  expect_sharp_bounds<Beckmann<BeckmannHeightCorrelated<>, reflection::ScaleBias>>(48, "beckmann dfg 48^2", 10.0, beckmann);
  expect_sharp_bounds<Beckmann<BeckmannHeightCorrelated<>, reflection::Albedo>>(32, "beckmann E 32^2", 10.0, beckmann);
  expect_sharp_bounds<Beckmann<BeckmannSeparable<>, reflection::ScaleBias>>(48, "beckmann separable dfg 48^2", 10.0, beckmann);
  expect_sharp_bounds<Beckmann<BeckmannSeparable<>, reflection::Albedo>>(32, "beckmann separable E 32^2", 10.0, beckmann);
}

// Schlick-Smith masking over the Beckmann NDF: analytic at l = n, geometric rates
// (BeckmannProfile::null_rho_scale), at the rules Beckmann's tables use. At production the
// estimate is the bound on the ungraded G2 layers (layer_threshold), ~90x the true error.
TEST(EmbeddedEstimate, BoundsEveryTexelOfTheBeckmannSchlickTables) {
  Limits limits{1e-10, 1e-14, true, 100.0};
  expect_sharp_bounds<Beckmann<reflection::SchlickK<>, reflection::ScaleBias>>(48, "beckmann schlick dfg 48^2", 10.0, limits);
  expect_sharp_bounds<Beckmann<reflection::SchlickK<>, reflection::Albedo>>(32, "beckmann schlick E 32^2", 10.0, limits);
}

TEST(EmbeddedEstimate, BoundsEveryTexelOfTheSeparableGgxTables) {
  // Separable GGX's E keeps the DFG's capped rate (0.75, Integrand::capped_rate): 15.7x at fine,
  // bounded everywhere.
  using G = reflection::GgxDensity;
  expect_sharp_bounds<reflection::Integrand<G, reflection::GgxSeparable<>, reflection::ScaleBias>>(48, "ggx separable dfg 48^2", 10.0);
  expect_sharp_bounds<reflection::Integrand<G, reflection::GgxSeparable<>, reflection::Albedo>>(32, "ggx separable E 32^2", 16.0);
}

}  // namespace
}  // namespace brdfbake
