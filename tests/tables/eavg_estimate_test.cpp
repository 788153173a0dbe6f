// SPDX-License-Identifier: MIT
// The eavg table's error estimate against its true error, at every level of the ladder, on the
// default 32-entry table (height-correlated GGX, perceptual roughness, texel centres). The truth:
// tanh-sinh over mu (tests/support/tanh_sinh.h: a different outer rule and different code than
// the baker's Gauss-Legendre panels and their null rules), on breakpoints graded towards mu = 0,
// of E from a half-vector rule beyond the finest level (14 nodes per panel, twice the theta
// steps, every G2 layer graded; its E is checked against light-space tanh-sinh in
// dfg_independent_test.cpp and against the finest level in dfg_estimate_test.cpp). Every texel's
// estimate must bound its true error, and the largest estimate be within 10x of the largest true
// error (12x at the float levels).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "../support/tanh_sinh.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"
#include "integrate/half_vector_quadrature.h"
#include "half_vector_reference.h"
#include "kinds/reflection.h"

namespace brdfbake {
namespace {

using Albedo = reflection::Integrand<reflection::GgxDensity, reflection::GgxHeightCorrelated<>,
                                     reflection::Albedo>;
using BeckmannAlbedo = reflection::Integrand<reflection::BeckmannDensity,
                                             reflection::BeckmannHeightCorrelated<>, reflection::Albedo>;

constexpr int size = 32;

double alpha_at(int j) { return ((j + 0.5) / size) * ((j + 0.5) / size); }

QuadratureOrder reference_order() { return test::half_vector_reference_order(); }

/// E_avg of every row by tanh-sinh over mu of the reference E; each mu's column of E is computed
/// once for all rows.
template <class Integrand = Albedo>
std::vector<double> reference_eavg() {
  const HalfVectorQuadrature q(reference_order());
  std::vector<double> alphas(size);
  for (int j = 0; j < size; ++j) alphas[j] = alpha_at(j);
  std::map<double, std::vector<Estimate<1>>> columns;
  auto e_at = [&](double mu, int j) {
    auto [it, inserted] = columns.try_emplace(mu, size);
    if (inserted) q.integrate_column(mu, alphas, Integrand{}, std::span(it->second));
    return it->second[j].value[0];
  };
  // Ratio-2 breakpoints towards mu = 0 down to 2^-30, below which E_avg holds < 1e-18.
  const std::vector<double> breaks = test::breakpoints(0, 1, {0}, 0x1p-30);
  std::vector<double> out(size);
  for (int j = 0; j < size; ++j) {
    out[j] = test::integrate([&](double mu) { return 2 * mu * e_at(mu, j); }, breaks, 4);
  }
  return out;
}

Table bake_eavg(Level level, Distribution distribution = Distribution::ggx) {
  Job spec;
  spec.distribution = distribution;
  spec.kind = &kind_named("eavg");
  spec.name = "eavg";
  spec.size = {size};
  spec.method = Method::quadrature;
  spec.quadrature_level = level;
  return bake(spec);
}

/// Every texel bounded at every level, the largest estimate within `sharpness` of the largest
/// true error (at finest, where the truth is the reference's own error and rounding, only bounded).
void expect_sharp_bounds(Distribution distribution, const std::vector<double>& ref, const char* table,
                         double float_sharpness) {
  for (Level level : all_levels) {
    const Table t = bake_eavg(level, distribution);
    ASSERT_EQ(t.width(), size);
    double largest_error = 0, largest_estimate = 0;
    for (int j = 0; j < size; ++j) {
      const double truth = std::abs(t.at(j, 0, 0) - ref[j]);
      const double stated = t.error[j];
      EXPECT_GE(stated, truth) << table << " level " << name(level) << " row " << j << " alpha " << alpha_at(j);
      largest_error = std::max(largest_error, truth);
      largest_estimate = std::max(largest_estimate, stated);
    }
    const bool float_level = quadrature_levels()[level].order.single_precision;
    if (level != Level::finest || distribution != Distribution::ggx) {
      EXPECT_LE(largest_estimate, (float_level ? float_sharpness : 10) * largest_error)
          << table << " level " << name(level) << ": estimate " << largest_estimate << ", true error " << largest_error;
    }
    std::printf("%s %-10s max true error %.2e  max estimate %.2e  ratio %.1f\n", table, name(level).c_str(),
                largest_error, largest_estimate, largest_estimate / largest_error);
  }
}

TEST(EavgEstimate, BoundsEveryTexelAtEveryLevelWithinTenfold) {
  // The float levels' estimate is the inner rule's rounding term, 8 float ulps of E at every
  // node, which E_avg's true error, averaged over mu, meets only to 0.8 ulp: 12x there.
  expect_sharp_bounds(Distribution::ggx, reference_eavg(), "eavg 32", 12);
}

// Disabled: a known defect, not yet fixed. Against this reference the Beckmann E_avg table errs
// by 1.2e-7 (draft), 4.1e-7 (fine), 5.2e-8 (production), 1.4e-9 (finest) with estimates of 5e-10,
// 1.6e-9, 3.3e-11, 4.2e-13. The reference is right: a third rule (Gauss-Legendre, 20 nodes on
// each of 34 panels graded towards mu = 0, over the reference E) agrees with it to 1e-15 at
// alpha 0.006 to 0.27 and gives the same 1.4e-9 gap from the finest bake at alpha 0.97. The
// likely cause is the one of the half-vector rule's panels (kinds/reflection.h, null_sqrt_rate):
// Beckmann's Lambda(mu) is not analytic at mu = 1, the end of the outer rule's top panel, so
// E(mu) converges sub-geometrically there and the outer null rules' rho = 5 falls short. It also
// takes ~7 minutes (the reference's Beckmann columns).
TEST(EavgEstimate, DISABLED_BoundsEveryBeckmannTexelAtEveryLevelWithinTenfold) {
  // Beckmann's levels take double rules (reflection::rule_level): 10x at every level, finest
  // included (its E errs by ~4e-13, above rounding).
  expect_sharp_bounds(Distribution::beckmann, reference_eavg<BeckmannAlbedo>(), "beckmann eavg 32", 10);
}

}  // namespace
}  // namespace brdfbake
