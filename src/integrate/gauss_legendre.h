// SPDX-License-Identifier: MIT
// Gauss-Legendre rules on [0, 1], their null rules, and a composite rule over a list of panels.
#pragma once

#include <vector>

namespace brdfbake {

/// An n-point quadrature rule on [0, 1]: integral_0^1 f ~ sum w[i] f(x[i]), nodes ascending.
struct Rule1D {
  std::vector<double> x;
  std::vector<double> w;
  int size() const { return static_cast<int>(x.size()); }
};

/// n-point Gauss-Legendre rule on [0, 1] (exact for polynomials of degree 2n - 1), nodes found by
/// Newton's method on the Legendre recurrence to full double precision. Computed once per n.
const Rule1D& gauss_legendre(int n);

/// Legendre polynomial P_k at x in [-1, 1] (three-term recurrence; P_{-1} = 0).
double legendre(int k, double x);

/// P_{n-1} and P_{n-2} at the nodes of the n-point rule (at 2 x_i - 1): what its null rules
/// (below) weigh. Computed once per n.
struct LegendreAtNodes {
  std::vector<double> p1, p2;
};
const LegendreAtNodes& legendre_at_nodes(int n);

/// The weights of the two null rules of an n-point Gauss-Legendre rule (n >= 3) on [0, 1]:
/// w_i P_{n-1}(2 x_i - 1) and w_i P_{n-2}(2 x_i - 1). Applied to f they integrate P_{n-1} f
/// and P_{n-2} f, so they give 0 on polynomials of degree n - 2 and n - 3 and measure the
/// Legendre coefficients a_{n-1}, a_{n-2} of f (Berntsen & Espelid 1991, "Error estimation in
/// automatic quadrature routines", ACM TOMS 17(2)). For coefficients falling geometrically like
/// rho^-k (f analytic in the Bernstein ellipse of parameter rho), the rule's own error, set by
/// a_{2n}, is about rho^-(n + 1) times them.
struct NullRules {
  std::vector<double> null1, null2;
};
NullRules null_rules(const Rule1D& rule);

/// A panel [a, b] of a composite rule.
struct Panel {
  double a;
  double b;
};

/// Applies `rule` on each panel and returns the composite nodes and weights (in panel order).
Rule1D composite(const Rule1D& rule, const std::vector<Panel>& panels);

/// Splits [a, b] into panels whose widths grow geometrically (ratio 2) away from `focus`, an end
/// of the interval, starting at `finest` and capped at `widest`: the standard graded mesh that
/// keeps Gauss-Legendre exponentially convergent next to an endpoint feature of size `finest`.
std::vector<Panel> graded_panels(double a, double b, double focus, double finest, double widest);

}  // namespace brdfbake
