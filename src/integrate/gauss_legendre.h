// SPDX-License-Identifier: MIT
// Gauss-Legendre rules on [0, 1] and a composite rule over a list of panels.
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
