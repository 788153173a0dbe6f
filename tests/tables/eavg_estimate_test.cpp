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

/// The default table's entries; Beckmann's test takes fewer (its reference E costs ~7x GGX's).
constexpr int default_size = 32;

/// The alpha of entry j of an n-entry table (texel centres, perceptual roughness).
double alpha_at(int j, int n) { return ((j + 0.5) / n) * ((j + 0.5) / n); }

QuadratureOrder reference_order() { return test::half_vector_reference_order(); }

/// E_avg of every row by tanh-sinh over mu of the reference E; each mu's column of E is computed
/// once for all rows.
template <class Integrand = Albedo>
std::vector<double> reference_eavg(int size = default_size) {
  const HalfVectorQuadrature q(reference_order());
  std::vector<double> alphas(size);
  for (int j = 0; j < size; ++j) alphas[j] = alpha_at(j, size);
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

Table bake_eavg(Level level, Distribution distribution, int size) {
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
/// true error (`float_sharpness` at the float levels; at finest, where the truth is the
/// reference's own error and rounding, 2.6e-15 to 5.4e-15, only bounded).
void expect_sharp_bounds(Distribution distribution, const std::vector<double>& ref, const char* table,
                         double float_sharpness, double sharpness = 10) {
  const int size = static_cast<int>(ref.size());
  for (Level level : all_levels) {
    const Table t = bake_eavg(level, distribution, size);
    ASSERT_EQ(t.width(), size);
    double largest_error = 0, largest_estimate = 0;
    for (int j = 0; j < size; ++j) {
      const double truth = std::abs(t.at(j, 0, 0) - ref[j]);
      const double stated = t.error[j];
      EXPECT_GE(stated, truth) << table << " level " << name(level) << " row " << j << " alpha " << alpha_at(j, size);
      largest_error = std::max(largest_error, truth);
      largest_estimate = std::max(largest_estimate, stated);
    }
    const bool float_level = quadrature_levels()[level].order.single_precision;
    if (level != Level::finest) {
      EXPECT_LE(largest_estimate, (float_level ? float_sharpness : sharpness) * largest_error)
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

// Beckmann's Lambda holds exp(-a^2), a^2 = mu^2 / (alpha^2 (1 - mu^2)): E(mu) is smooth but not
// analytic at mu = 1, and with one outer panel [1/2, 1] the table erred by 1.2e-7 (draft), 4.1e-7
// (fine), 5.2e-8 (production) and 1.4e-9 (finest) against estimates of 5e-10, 1.6e-9, 3.3e-11 and
// 4.2e-13 (32 entries; a third rule, 20 Gauss-Legendre nodes on each of 34 panels, confirmed the
// reference). Graded towards 1 (eavg.cpp: finest_top_panel) it errs by 3.0e-11, 3.0e-11, 7.5e-11,
// 7.5e-11, 7.2e-13 and 5.4e-15, every entry bounded; the null rules' rho = 5, sized for GGX's
// rates, then states 9.9-40x that below finest (8 entries: 3.5-63x). 8 entries here (alpha 0.004
// to 0.88): the reference's Beckmann columns take ~6 minutes for 32, 1.5 for 8.
TEST(EavgEstimate, BoundsEveryBeckmannTexelAtEveryLevel) {
  expect_sharp_bounds(Distribution::beckmann, reference_eavg<BeckmannAlbedo>(8), "beckmann eavg 8", 100, 100);
}

}  // namespace
}  // namespace brdfbake
