// SPDX-License-Identifier: MIT
// The diffuse table's value in closed form, derived apart from the quadrature: with c = cos(phi_l),
// F_D90 - 1 = G + b c, G = c0 + c1 mu_l (c0 = bias + r - 1, c1 = r mu_v), b = r sin_l sin_v
// (2 (l.h)^2 = 1 + l.v), so the phi average of (1 + g w_l)(1 + g w_v) is
// 1 + G (w_l + w_v) + (G^2 + b^2 / 2) w_l w_v, and 2 integral mu_l (...) dmu_l needs only the
// moments of mu_l against (1 - mu_l)^5.
#pragma once

#include <cmath>

#include "physics/disney.h"

namespace brdfbake::test {

inline double diffuse_closed_form(double mu_v, double alpha) {
  // Beta-function moments integral_0^1 m^k (1 - m)^5 dm = k! 5! / (k + 6)!.
  constexpr double N1 = 1.0 / 42, N2 = 1.0 / 168, N3 = 1.0 / 504;
  const double r = std::sqrt(alpha), w_v = std::pow(1 - mu_v, 5);
  const double c0 = disney::energy_bias(r) + r - 1, c1 = r * mu_v;
  const double linear = 2 * c0 * (N1 + w_v / 2) + 2 * c1 * (N2 + w_v / 3);
  const double quadratic = 2 * w_v * (c0 * c0 * N1 + 2 * c0 * c1 * N2 + c1 * c1 * N3);
  const double retro = w_v * r * r * (1 - mu_v * mu_v) * (N1 - N3);
  return disney::energy_factor(r) * (1 + linear + quadratic + retro);
}

}  // namespace brdfbake::test
