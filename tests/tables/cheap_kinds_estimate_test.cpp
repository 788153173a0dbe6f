// SPDX-License-Identifier: MIT
// The error estimates of the diffuse and favg kinds at every ladder level: per texel they bound the
// error against an independent reference (diffuse: its closed form; favg: tanh-sinh quadrature and
// Schlick's closed form), and on the default-sized tables the largest estimate is within 10x of
// the largest error (or at the rounding floor both share).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../support/tanh_sinh.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"
#include "physics/disney.h"
#include "physics/fresnel.h"

namespace brdfbake {
namespace {

/// Beta-function moments integral_0^1 m^k (1 - m)^5 dm = k! 5! / (k + 6)!.
constexpr double N1 = 1.0 / 42, N2 = 1.0 / 168, N3 = 1.0 / 504;

/// The diffuse table's value in closed form (derived in diffuse_test.cpp).
double diffuse_closed_form(double mu_v, double alpha) {
  const double r = std::sqrt(alpha), w_v = std::pow(1 - mu_v, 5);
  const double c0 = disney::energy_bias(r) + r - 1, c1 = r * mu_v;
  const double linear = 2 * c0 * (N1 + w_v / 2) + 2 * c1 * (N2 + w_v / 3);
  const double quadratic = 2 * w_v * (c0 * c0 * N1 + 2 * c0 * c1 * N2 + c1 * c1 * N3);
  const double retro = w_v * r * r * (1 - mu_v * mu_v) * (N1 - N3);
  return disney::energy_factor(r) * (1 + linear + quadratic + retro);
}

/// F_avg = 2 integral F mu dmu by tanh-sinh on panels graded towards 0 and split at the critical
/// cosine: a different rule and a different variable than the kind's.
double favg_reference(double eta) {
  const double mu_c = eta < 1 ? std::sqrt((1 - eta) * (1 + eta)) : 0;
  const std::vector<double> x = test::breakpoints(0, 1, {0.0, mu_c}, 1e-12);
  return 2 * test::integrate([eta](double mu) { return fresnel::dielectric(mu, eta) * mu; }, x, 6);
}

struct Sharpness {
  double worst_error = 0, worst_estimate = 0, worst_unbounded = 0;
};

/// Each texel's |value - truth| against its estimate, over a baked table.
template <class Truth>
Sharpness sharpness(const Table& t, Truth truth) {
  Sharpness s;
  for (int i = 0; i < t.width(); ++i) {
    for (int j = 0; j < t.height(); ++j) {
      const double err = std::abs(t.at(i, j, 0) - truth(i, j)), est = t.error[t.index(i, j, 0, 0)];
      s.worst_error = std::max(s.worst_error, err);
      s.worst_estimate = std::max(s.worst_estimate, est);
      s.worst_unbounded = std::max(s.worst_unbounded, err - est);
    }
  }
  return s;
}

Job level_spec(std::string_view kind, std::vector<int> size, Level level) {
  Job s;
  s.name = "t";
  s.kind = &kind_named(kind);
  s.size = std::move(size);
  s.method = Method::quadrature;
  s.quadrature_level = level;
  return s;
}

/// The references' own error and the rounding of a value near 1: below this, error and estimate
/// are both rounding and their ratio means nothing.
constexpr double rounding_floor = 2e-15;

void expect_sharp(const Sharpness& s, Level level) {
  std::printf("  %-10s max error %.3g, max estimate %.3g, ratio %.3g\n", name(level).c_str(), s.worst_error,
              s.worst_estimate, s.worst_estimate / std::max(s.worst_error, 1e-300));
  EXPECT_LE(s.worst_unbounded, 1e-15) << name(level) << ": an estimate below its texel's error";
  EXPECT_LE(s.worst_estimate, 10 * std::max(s.worst_error, rounding_floor)) << name(level);
}

TEST(CheapKindEstimates, DiffuseBoundsItsErrorAndIsWithinTenTimesOfIt) {
  for (Level level : all_levels) {
    const Table t = bake(level_spec("diffuse", {32, 32}, level));
    expect_sharp(sharpness(t, [&](int i, int j) {
                   return diffuse_closed_form(t.axes[0].parameter_at(i), t.axes[1].parameter_at(j));
                 }),
                 level);
  }
}

TEST(CheapKindEstimates, FavgBoundsItsErrorAndIsWithinTenTimesOfIt) {
  std::vector<double> reference;
  for (Level level : all_levels) {
    const Table t = bake(level_spec("favg", {32}, level));
    if (reference.empty()) {
      for (int i = 0; i < t.width(); ++i) reference.push_back(favg_reference(t.axes[0].parameter_at(i)));
    }
    expect_sharp(sharpness(t, [&](int i, int) { return reference[i]; }), level);
  }
}

}  // namespace
}  // namespace brdfbake
