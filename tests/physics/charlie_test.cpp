// SPDX-License-Identifier: MIT
// The Charlie NDF, glTF's fitted Lambda and the exact Smith Lambda of the Charlie NDF, against the
// oracles and against integrals computed here with tanh-sinh (tests/support/tanh_sinh.h), which
// shares no code with the library's Gauss-Legendre panels.
#include "physics/charlie.h"

#include <gtest/gtest.h>

#include <cmath>

#include "integrate/smith_lambda.h"
#include "../support/oracles.h"
#include "../support/tanh_sinh.h"

namespace brdfbake {
namespace {

IsotropicNdf charlie_ndf(double r) {
  return {[r](double tan2) { return charlie::D_tan2(tan2, r); }, 1.0, false};
}

/// Rows of the oracle file whose quantity starts with `prefix` (any masking column).
std::vector<test::Oracle> charlie_rows(const std::string& prefix) {
  std::vector<test::Oracle> rows;
  for (const test::Oracle& o : test::oracles()) {
    if (o.quantity.rfind(prefix, 0) == 0 && o.distribution == "Charlie") rows.push_back(o);
  }
  return rows;
}

TEST(Charlie, NormalisationOracles) {
  const auto rows = charlie_rows("Int D cos dw");
  ASSERT_EQ(rows.size(), 3u);
  for (const test::Oracle& o : rows) {
    // integral over the hemisphere of D cos = 2 pi integral_0^{pi/2} D(theta) cos sin dtheta; the
    // sin^(1/r) factor has an endpoint singularity at 0, which tanh-sinh takes in its stride.
    const double r = o.alpha;
    const double sum = test::tanh_sinh(
        [r](double theta) { return 2 * pi * charlie::D(std::cos(theta), r) * std::cos(theta) * std::sin(theta); }, 0,
        pi / 2, 6);
    EXPECT_NEAR(sum, o.value, 1e-12) << o.quantity;
  }
}

TEST(Charlie, NormalisedForEveryWidth) {
  for (double r : {1e-3, 0.01, 0.07, 0.3, 0.77, 1.0}) {
    const double sum = test::tanh_sinh(
        [r](double c) { return 2 * pi * charlie::D(c, r) * c; }, 0, 1, 7);  // dw = dcos dphi
    EXPECT_NEAR(sum, 1.0, 1e-10) << r;
  }
}

TEST(Charlie, FittedLambdaOracles) {
  const auto rows = charlie_rows("Lambda fit Estevez-Kulla/glTF");
  ASSERT_EQ(rows.size(), 4u);
  for (const test::Oracle& o : rows) {
    EXPECT_NEAR(charlie::Lambda_fit(o.mu, o.alpha), o.value, 1e-12 * o.value) << o.mu;
  }
  // The mirror about 0.5 is continuous there.
  for (double r : {0.0, 0.3, 1.0}) {
    const double below = charlie::Lambda_fit(std::nextafter(0.5, 0.0), r);
    EXPECT_NEAR(charlie::Lambda_fit(0.5, r), below, 1e-12) << r;
  }
}

TEST(Charlie, ExactLambdaOracles) {
  const auto rows = charlie_rows("Lambda exact Smith");
  ASSERT_EQ(rows.size(), 4u);
  for (const test::Oracle& o : rows) {
    const Estimate<1> e = lambda_numeric(charlie_ndf(o.alpha), o.mu);
    EXPECT_NEAR(e.value[0], o.value, 1e-9 * o.value) << o.mu;
    EXPECT_LT(e.error[0], 1e-9 * o.value);
  }
}

TEST(Charlie, ExactLambdaAtHalfWidthIsAPolynomialRatio) {
  // For r = 1/2, D = 2 sin^2 / pi, and the projected-area integral gives
  // Lambda = (1 - mu)(3 + mu) / (4 mu): it reproduces the four oracle rows above exactly.
  for (double mu : {1e-3, 0.02, 0.25, 0.5, 0.9, 0.999}) {
    const double exact = (1 - mu) * (3 + mu) / (4 * mu);
    const Estimate<1> e = lambda_numeric(charlie_ndf(0.5), mu);
    EXPECT_NEAR(e.value[0], exact, 1e-11 * (1 + exact)) << mu;
    EXPECT_LE(std::abs(e.value[0] - exact), std::max(e.error[0], 1e-15 * exact)) << mu;
  }
}

/// integral over the hemisphere of max(0, o.m) D(m) dm, by tanh-sinh over theta_m (split at the
/// kink pi/2 - theta_o) and phi_m in [0, phi_c] where o.m > 0, directly from o.m.
double front_projected_area(double mu, double r) {
  const double sin_o = std::sqrt(1 - mu * mu), theta_k = pi / 2 - std::acos(mu);
  auto inner = [&](double theta) {
    const double st = std::sin(theta), ct = std::cos(theta);
    const double c = sin_o * st > 0 ? -mu * ct / (sin_o * st) : -2;
    const double phi_c = c <= -1 ? pi : c >= 1 ? 0 : std::acos(c);
    const double area = test::tanh_sinh(
        [&](double phi) { return std::max(0.0, sin_o * st * std::cos(phi) + mu * ct); }, 0, phi_c, 5);
    return 2 * area * charlie::D(ct, r) * st;
  };
  return test::integrate(inner, {0, theta_k, pi / 2}, 5);
}

TEST(Charlie, ExactLambdaSatisfiesTheProjectedAreaConstraint) {
  // Heitz 2014 eq. 16: integral G1(o, m) <o.m> D(m) dm = mu_o with G1 = 1 / (1 + Lambda).
  for (double r : {0.05, 0.3, 0.8, 1.0}) {
    for (double mu : {0.05, 0.4, 0.85}) {
      const double lambda = lambda_numeric(charlie_ndf(r), mu).value[0];
      EXPECT_NEAR(front_projected_area(mu, r) / (1 + lambda), mu, 1e-9) << r << " " << mu;
    }
  }
}

TEST(Charlie, GrazingProjectedAreaIsWallis) {
  // mu Lambda(mu) -> integral <-o.m>_+ D dm for a horizontal o, computed here over theta_m.
  for (double r : {0.02, 0.4, 1.0}) {
    const double direct = test::tanh_sinh(
        [r](double theta) { return 2 * charlie::D(std::cos(theta), r) * std::sin(theta) * std::sin(theta); }, 0,
        pi / 2, 6);
    EXPECT_NEAR(charlie::mu_Lambda_at_grazing(r), direct, 1e-12) << r;
    const double mu = 1e-6;
    EXPECT_NEAR(mu * lambda_numeric(charlie_ndf(r), mu).value[0], direct, 1e-5) << r;
  }
}

TEST(Charlie, NeubeltVisibility) {
  EXPECT_DOUBLE_EQ(charlie::V_neubelt(1, 1), 0.25);
  EXPECT_DOUBLE_EQ(charlie::V_neubelt(0.5, 0.5), 1 / (4 * 0.75));
  EXPECT_DOUBLE_EQ(charlie::V_neubelt(0, 0.2), 1 / 0.8);
}

}  // namespace
}  // namespace brdfbake
