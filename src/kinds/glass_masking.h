// SPDX-License-Identifier: MIT
// The Beta masking of refraction (Heitz 2014 eq. 101) without lgamma, for glass's inner loops:
// branch-free and on fixed_math, so that a vectorised loop gives the scalar bits at every width.
#pragma once

#include "integrate/fixed_math.h"

namespace brdfbake::glass_masking {

/// The Stirling series of ln Gamma(z) - ((z - 1/2) ln z - z + ln(2 pi) / 2), sum over k = 1 ... 7
/// of B_2k / (2k (2k - 1) z^(2k - 1)) (Abramowitz & Stegun 6.1.40), given r = 1 / z: for z >= 9
/// the first term left out, 3617 / (122400 z^15), is below 1.5e-16. Every coefficient a constant
/// (r2 / 156 was a division at run time, two a node of glass).
inline double stirling_series(double r) {
  const double r2 = r * r;
  return r * (1.0 / 12 + r2 * (-1.0 / 360 + r2 * (1.0 / 1260 + r2 * (-1.0 / 1680 + r2 * (1.0 / 1188 + r2 * (-691.0 / 360360 + r2 * (1.0 / 156)))))));
}

/// Gamma(x) / Gamma(x + d) for x >= 1, d >= 0 and x + d < 2^90 as e^exponent * factor, without
/// lgamma: both shifted by 8 (the recurrence Gamma(x + 1) = x Gamma(x)) into the range of
/// stirling_series, factor = den / num the ratio of the two shifts' products (which stay finite
/// below 2^90), and the difference of the Stirling terms written so that nothing large cancels:
/// (z1 - 1/2) ln z1 - (z2 - 1/2) ln z2 + d = -(z1 - 1/2) log1p(d / z1) - d ln z2 + d. Two of
/// fixed_math's logs and one division for two lgamma (glass's costliest piece): 1 / z1, 1 / z2
/// and den / num from 1 / (z1 z2 num) (< 2^900), and log1p's 1 / (1 + d / z1) as z1 / z2. The
/// factor is left out of the exponent, a log fewer, for the caller to multiply by (an exp of the
/// exponent underflows only where the ratio is below 2^-360).
struct GammaRatio {
  double exponent, factor;
};

/// The rising factorial x (x + 1) ... (x + 7) for x >= 1, in 8 operations instead of 14: with w =
/// x (x + 7), the pairs (x + j)(x + 7 - j) are w, w + 6, w + 10 and w + 12 (sums of positive
/// terms: a few ulps, as the product of the eight factors).
inline double rising_factorial_8(double x) {
  const double w = x * (x + 7);
  return (w * (w + 6)) * ((w + 10) * (w + 12));
}

inline GammaRatio gamma_ratio(double x, double d) {
  constexpr int shift = 8;
  const double num = rising_factorial_8(x), den = rising_factorial_8(x + d);
  const double z1 = x + shift, z2 = z1 + d;
  const double z12 = z1 * z2, inverse = 1 / (z12 * num);
  const double r1 = z2 * num * inverse, r2 = z1 * num * inverse;  // 1 / z1, 1 / z2
  // log1p(y) = log(u) + (y - (u - 1)) / u for u = 1 + y rounded (fixed::log1p), 1 / u = z1 / z2
  const double y = d * r1, u = 1 + y;
  const double log1p_y = fixed::log(u) + (y - (u - 1)) * (z1 * r2);
  return {-(z1 - 0.5) * log1p_y - d * fixed::log(z2) + d + stirling_series(r1) - stirling_series(r2), den * z12 * inverse};
}

/// ln Gamma(x) - ln Gamma(x + d), from gamma_ratio (for x >= 1, d >= 0, x + d < 2^90).
inline double log_gamma_ratio(double x, double d) {
  const GammaRatio g = gamma_ratio(x, d);
  return g.exponent + fixed::log(g.factor);
}

/// The height-correlated masking of refraction B(1 + Lambda_v, 1 + Lambda_t) (Heitz 2014 eq.
/// 101, dielectric::beta_masking_given_v) with ln Gamma(1 + Lambda_v) given, for a quadrature that
/// keeps v fixed, and the Gamma ratio of t by gamma_ratio.
inline double beta_masking_given_v(double log_gamma_v, double lambda_v, double lambda_t) {
  // B(1 + a, 1 + b) <= 1 / (1 + max(a, b)): below 2^-88 past gamma_ratio's range. Selects, no
  // branch, so that loops over nodes vectorise (fixed_math's exp and logs give the same bits).
  const bool in_range = lambda_v + lambda_t < 0x1p89;
  const double a = in_range ? lambda_v : 0, b = in_range ? lambda_t : 0;
  const GammaRatio g = gamma_ratio(1 + b, 1 + a);
  const double beta = fixed::exp(log_gamma_v + g.exponent) * g.factor;
  return in_range ? beta : 0;
}

}  // namespace brdfbake::glass_masking
