// SPDX-License-Identifier: MIT
// The numeric Lambda (projected-area constraint) against the closed forms, and the constraint
// itself checked by an independent two-dimensional rule.
#include "integrate/smith_lambda.h"

#include <gtest/gtest.h>

#include "../support/tanh_sinh.h"
#include "brdfbake/physics/beckmann.h"
#include "brdfbake/physics/ggx.h"

namespace brdfbake {
namespace {

IsotropicNdf ggx_ndf(double alpha) { return {[alpha](double t2) { return ggx::D_tan2(t2, alpha); }, alpha, false}; }
IsotropicNdf beckmann_ndf(double alpha) {
  return {[alpha](double t2) { return beckmann::D_tan2(t2, alpha); }, alpha, true};
}

const double mus[] = {1e-6, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999999};
const double alphas[] = {1e-6, 1e-3, 0.01, 0.1, 0.3, 0.5, 0.8, 1.0};

/// Numeric Lambda of ndf_of(alpha) against the closed form `exact`, and its estimate's honesty:
/// the two-order estimate (the default order) and the embedded one at every `ladder` order. The
/// closed form itself errs by `reference` of its value (Beckmann's erfc form cancels: at mu = 0.7,
/// alpha = 0.8 it is 0.0097402165860300954 against 0.00974021658603012485 to 40 digits, 3e-15 off,
/// while the numeric value is within 5e-18).
template <class NdfOf, class Exact>
void expect_closed_form(NdfOf ndf_of, Exact exact_of, const std::vector<int>& ladder, double reference) {
  for (double mu : mus) {
    for (double alpha : alphas) {
      const Estimate<1> e = lambda_numeric(ndf_of(alpha), mu);
      const double exact = exact_of(mu, alpha), slack = reference * exact;
      EXPECT_NEAR(e.value[0], exact, 1e-11 * (1 + exact)) << "mu " << mu << " alpha " << alpha;
      EXPECT_LE(std::abs(e.value[0] - exact), e.error[0] + slack) << "estimate too small at mu " << mu << " alpha " << alpha;
      EXPECT_LT(e.error[0], 1e-9 * (1 + exact));
      for (int n : ladder) {
        const Estimate<1> embedded = lambda_numeric(ndf_of(alpha), mu, {n, 0});
        EXPECT_LE(std::abs(embedded.value[0] - exact), embedded.error[0] + slack)
            << "embedded estimate too small at n " << n << " mu " << mu << " alpha " << alpha;
        EXPECT_LT(embedded.error[0], 1e-5 * (1 + exact)) << n << " " << mu << " " << alpha;
      }
      const Estimate<1> finest = lambda_numeric(ndf_of(alpha), mu, {ladder.back(), 0});
      EXPECT_NEAR(finest.value[0], exact, 1e-12 * (1 + exact)) << "mu " << mu << " alpha " << alpha;
    }
  }
}

/// The ladder's orders: lambda_panel_nodes_ggx or _beckmann at every level.
std::vector<int> orders_of(const PerLevel<int>& nodes) {
  std::vector<int> n;
  for (Level level : all_levels) n.push_back(nodes[level]);
  return n;
}

TEST(SmithLambda, NumericMatchesGgxClosedForm) {
  expect_closed_form(ggx_ndf, [](double mu, double alpha) { return ggx::Lambda(mu, alpha); }, orders_of(lambda_panel_nodes_ggx), 0);
}

TEST(SmithLambda, NumericMatchesBeckmannClosedForm) {
  expect_closed_form(beckmann_ndf, [](double mu, double alpha) { return beckmann::Lambda(mu, alpha); },
                     orders_of(lambda_panel_nodes_beckmann), 1e-14);
}

TEST(SmithLambda, EdgesOfTheDomain) {
  EXPECT_EQ(lambda_numeric(ggx_ndf(0.5), 1.0).value[0], 0.0);  // normal view: nothing back-facing
  // alpha = 1, GGX: Lambda = (1/mu - 1)/2 (../shared/docs/math.md)
  EXPECT_NEAR(lambda_numeric(ggx_ndf(1.0), 0.1).value[0], 4.5, 1e-11);
}

/// integral over the hemisphere of <o, m>_+ D(m) dm by tanh-sinh in (theta_m, phi_m), the phi
/// range cut where o.m changes sign: no closed-form phi integral, no shared code.
double projected_area(double mu, double alpha) {
  const double pi = std::acos(-1.0), sin_o = std::sqrt(1 - mu * mu);
  const double theta_k = pi / 2 - std::acos(mu);  // where o.m = 0 first touches the hemisphere
  auto over_phi = [&](double theta) {
    const double a = sin_o * std::sin(theta), b = mu * std::cos(theta);
    const double phi_max = a > b ? std::acos(-b / a) : pi;  // o.m > 0 for phi < phi_max
    const auto f = [&](double phi) { return std::max(0.0, a * std::cos(phi) + b); };
    const double t = std::tan(theta);
    return 2 * ggx::D_tan2(t * t, alpha) * std::sin(theta) * test::integrate(f, {0.0, phi_max}, 5);
  };
  return test::integrate(over_phi, test::breakpoints(0, pi / 2, {0.0, theta_k}, alpha / 4), 5);
}

TEST(SmithLambda, ProjectedAreaConstraintHolds) {
  // Heitz 2014 eq. 22: integral <o,m>_+ D(m) dm = mu (1 + Lambda(mu)), so that the visible
  // normals G1 <o,m> D / mu integrate to 1 (oracle: 0.999999999977 at mu = alpha = 0.5).
  for (auto [mu, alpha] : {std::pair{0.5, 0.5}, {0.2, 0.3}, {0.9, 0.05}, {0.05, 0.8}}) {
    const double lambda = lambda_numeric(ggx_ndf(alpha), mu).value[0];
    EXPECT_NEAR(projected_area(mu, alpha) / (mu * (1 + lambda)), 1.0, 1e-9) << mu << " " << alpha;
  }
}

}  // namespace
}  // namespace brdfbake
