// SPDX-License-Identifier: MIT
// brdfbake::fixed (integrate/fixed_math.h) against glibc, and its vectorised loops against the
// scalar path, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "integrate/fixed_math.h"
#include "integrate/vector_clones.h"

namespace brdfbake {
namespace {

/// |a - b| in units of the last place of b (glibc's value, itself within an ulp of the truth).
double ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::abs(b), HUGE_VAL) - std::abs(b);
  return std::abs(a - b) / (b == 0 ? std::numeric_limits<double>::denorm_min() : ulp);
}

/// Points from lo to hi, n of them, geometrically spaced if `geometric` (lo > 0), with a little
/// irrational jitter so they do not sit on round numbers.
std::vector<double> points(double lo, double hi, int n, bool geometric = false) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5 * std::fmod(i * 0.6180339887498949, 1.0)) / (n - 1);
    x[i] = geometric ? lo * std::pow(hi / lo, std::min(t, 1.0)) : lo + (hi - lo) * std::min(t, 1.0);
  }
  return x;
}

double worst_ulps(const std::vector<double>& x, double (*ours)(double), double (*libm)(double)) {
  double worst = 0;
  for (double v : x) worst = std::max(worst, ulps(ours(v), libm(v)));
  return worst;
}

double std_exp(double x) { return std::exp(x); }
double std_expm1(double x) { return std::expm1(x); }
double std_log(double x) { return std::log(x); }
double std_log1p(double x) { return std::log1p(x); }
double std_sin(double x) { return std::sin(x); }
double std_cos(double x) { return std::cos(x); }
double std_atan(double x) { return std::atan(x); }

TEST(FixedMath, ExpWithinTwoUlpOverTheNormalRange) {
  EXPECT_LE(worst_ulps(points(-708, 709, 200001), fixed::exp, std_exp), 2.0);
  EXPECT_LE(worst_ulps(points(-1, 1, 100001), fixed::exp, std_exp), 2.0);
  EXPECT_EQ(fixed::exp(0), 1.0);
  EXPECT_EQ(fixed::exp(-800), 0.0);
  EXPECT_EQ(fixed::exp(-HUGE_VAL), 0.0);
  EXPECT_EQ(fixed::exp(710), HUGE_VAL);
  // Subnormal results: within an ulp of the subnormal spacing.
  for (double x : points(-745, -708.5, 1001)) EXPECT_LE(std::abs(fixed::exp(x) - std::exp(x)), 0x1p-1074) << x;
}

TEST(FixedMath, Expm1KeepsSmallArgumentsRelative) {
  EXPECT_LE(worst_ulps(points(-40, 709, 200001), fixed::expm1, std_expm1), 2.0);
  EXPECT_LE(worst_ulps(points(1e-300, 1, 20001, true), fixed::expm1, std_expm1), 2.0);
  std::vector<double> negative = points(1e-300, 1, 20001, true);
  for (double& v : negative) v = -v;
  EXPECT_LE(worst_ulps(negative, fixed::expm1, std_expm1), 2.0);
  EXPECT_EQ(fixed::expm1(-100), -1.0);
}

TEST(FixedMath, LogWithinTwoUlpIncludingSubnormals) {
  EXPECT_LE(worst_ulps(points(1e-307, 1e307, 200001, true), fixed::log, std_log), 2.0);
  EXPECT_LE(worst_ulps(points(0.5, 2, 100001), fixed::log, std_log), 2.0);
  EXPECT_LE(worst_ulps(points(5e-324, 1e-308, 10001, true), fixed::log, std_log), 2.0);
  EXPECT_EQ(fixed::log(1), 0.0);
  EXPECT_EQ(fixed::log(0), -HUGE_VAL);
  EXPECT_EQ(fixed::log(HUGE_VAL), HUGE_VAL);
  EXPECT_TRUE(std::isnan(fixed::log(-1)));
}

TEST(FixedMath, Log1pKeepsSmallArgumentsRelative) {
  EXPECT_LE(worst_ulps(points(1e-300, 1e300, 100001, true), fixed::log1p, std_log1p), 2.0);
  EXPECT_LE(worst_ulps(points(-0.999999, 1, 100001), fixed::log1p, std_log1p), 2.0);
  EXPECT_EQ(fixed::log1p(0), 0.0);
  EXPECT_EQ(fixed::log1p(1e-300), 1e-300);
}

TEST(FixedMath, SinAndCosWithinTwoUlp) {
  // Relative to the function's value, away from its zeros, where an absolute error of an ulp of
  // the argument is all any reduction keeps.
  using Fn = double (*)(double);
  for (const auto& [ours, libm] : {std::pair<Fn, Fn>{fixed::sin, std_sin}, std::pair<Fn, Fn>{fixed::cos, std_cos}}) {
    double worst = 0, worst_abs = 0;
    for (double x : points(-1000, 1000, 400001)) {
      const double ref = libm(x);
      worst_abs = std::max(worst_abs, std::abs(ours(x) - ref));
      if (std::abs(ref) > 1e-3) worst = std::max(worst, ulps(ours(x), ref));
    }
    EXPECT_LE(worst, 2.0);
    EXPECT_LE(worst_abs, 0x1p-52);
  }
  EXPECT_LE(worst_ulps(points(1e-300, 0.7, 20001, true), fixed::sin, std_sin), 2.0);
  const fixed::SinCos sc = fixed::sincos(2.5);
  EXPECT_EQ(sc.sin, fixed::sin(2.5));
  EXPECT_EQ(sc.cos, fixed::cos(2.5));
}

TEST(FixedMath, AtanWithinTwoUlpAndAtan2InEveryQuadrant) {
  EXPECT_LE(worst_ulps(points(-20, 20, 200001), fixed::atan, std_atan), 2.0);
  EXPECT_LE(worst_ulps(points(1e-300, 1e300, 100001, true), fixed::atan, std_atan), 2.0);
  EXPECT_EQ(fixed::atan(HUGE_VAL), std::atan(HUGE_VAL));
  EXPECT_EQ(fixed::atan(-HUGE_VAL), std::atan(-HUGE_VAL));
  double worst = 0;
  for (double y : points(-3, 3, 301)) {
    for (double x : points(-3, 3, 301)) worst = std::max(worst, ulps(fixed::atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(fixed::atan2(1, 0), std::atan2(1, 0));
  EXPECT_EQ(fixed::atan2(-1, 0), std::atan2(-1, 0));
  EXPECT_EQ(fixed::atan2(0, -1), std::atan2(0, -1));
}

// The same loop vectorised (cloned for every width) and kept scalar: the bits must agree.
BRDFBAKE_VECTOR_CLONES void vector_loop(const double* x, double* out, int n) {
  for (int i = 0; i < n; ++i) {
    const fixed::SinCos sc = fixed::sincos(x[i]);
    out[i] = fixed::exp(x[i]) + fixed::log1p(x[i] * x[i]) + sc.sin * sc.cos + fixed::atan2(sc.sin, x[i]) +
             fixed::expm1(x[i] / 8) * fixed::atan(x[i]);
  }
}

#if defined(__clang__)
#define BRDFBAKE_SCALAR_ONLY __attribute__((noinline))
#else
#define BRDFBAKE_SCALAR_ONLY __attribute__((noinline, optimize("no-tree-vectorize")))
#endif
BRDFBAKE_SCALAR_ONLY void scalar_loop(const double* x, double* out, int n) {
  for (int i = 0; i < n; ++i) {
    const fixed::SinCos sc = fixed::sincos(x[i]);
    out[i] = fixed::exp(x[i]) + fixed::log1p(x[i] * x[i]) + sc.sin * sc.cos + fixed::atan2(sc.sin, x[i]) +
             fixed::expm1(x[i] / 8) * fixed::atan(x[i]);
  }
}

TEST(FixedMath, VectorisedLoopGivesTheScalarBits) {
  const std::vector<double> x = points(-30, 30, 4099);
  std::vector<double> vec(x.size()), sca(x.size());
  vector_loop(x.data(), vec.data(), static_cast<int>(x.size()));
  scalar_loop(x.data(), sca.data(), static_cast<int>(x.size()));
  EXPECT_EQ(std::memcmp(vec.data(), sca.data(), x.size() * sizeof(double)), 0);
  // And the loop computes what it says (a check that the comparison is not of two zero arrays).
  EXPECT_NEAR(vec[100], std::exp(x[100]) + std::log1p(x[100] * x[100]) + std::sin(x[100]) * std::cos(x[100]) +
                            std::atan2(std::sin(x[100]), x[100]) + std::expm1(x[100] / 8) * std::atan(x[100]),
              1e-12);
}

}  // namespace
}  // namespace brdfbake
