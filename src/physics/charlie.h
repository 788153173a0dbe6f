// SPDX-License-Identifier: MIT
// The Charlie sheen microfacet distribution and the visibility terms used with it.
//   Estevez & Kulla 2017, "Production Friendly Microfacet Sheen BRDF" (Sony Pictures Imageworks):
//   the NDF (eq. 2) and the fitted Lambda (section 3, the curve a / (1 + b x^c) + d x + e).
//   Khronos KHR_materials_sheen / glTF-Sample-Viewer: the fit's coefficient sets for r = 0 and
//   r = 1, mixed by (1 - r)^2, mirrored about mu = 0.5, and Lambda = exp(fit).
//   Neubelt & Pettineo 2013, "Crafting a Next-Gen Material Pipeline for The Order: 1886": V.
// Pure functions of scalars. r is the Charlie width, the NDF's exponent being 1 / r: glTF's
// alphaG = sheenRoughness^2 and Filament's linearRoughness = perceptualRoughness^2 (both feed
// 1 / r to the sine's exponent), so r is the table's roughness parameter (alpha), not the
// perceptual value. Domain: r in (0, 1].
#pragma once

#include <cmath>

#include "brdfbake/physics/constants.h"

namespace brdfbake::charlie {

/// D(m) = (2 + 1/r) sin(theta_m)^(1/r) / (2 pi) from sin^2(theta_m) (Estevez & Kulla 2017, eq. 2);
/// normalised: integral D (n.m) dm = 1. Peaks at theta_m = 90 degrees.
inline double D_sin2(double sin2, double r) {
  return (2 + 1 / r) * std::pow(sin2, 0.5 / r) / (2 * pi);
}

/// D(m) for cos_m = n.m (0 below the horizon).
inline double D(double cos_m, double r) { return cos_m <= 0 ? 0.0 : D_sin2(sin2_of(cos_m), r); }

/// D(m) from tan^2(theta_m), the form the numeric Lambda (integrate/smith_lambda.h) asks for.
inline double D_tan2(double tan2, double r) {
  return std::isinf(tan2) ? D_sin2(1.0, r) : D_sin2(tan2 / (1 + tan2), r);
}

/// The fitted exponent L(x) = a / (1 + b x^c) + d x + e, its coefficients mixed between the r = 0
/// and r = 1 sets by t = (1 - r)^2 (Estevez & Kulla 2017, table 1, as KHR_materials_sheen and
/// glTF-Sample-Viewer give them).
inline double lambda_fit_exponent(double x, double r) {
  const double t = (1 - r) * (1 - r);
  auto mix = [t](double at_r1, double at_r0) { return at_r1 + (at_r0 - at_r1) * t; };
  const double a = mix(21.5473, 25.3245), b = mix(3.82987, 3.32435), c = mix(0.19823, 0.16801);
  const double d = mix(-1.97760, -1.27393), e = mix(-4.32054, -4.85967);
  return a / (1 + b * std::pow(x, c)) + d * x + e;
}

/// glTF's fitted Charlie Lambda(mu): exp(L(mu)) below mu = 0.5, exp(2 L(0.5) - L(1 - mu)) above
/// (the mirror keeps Lambda(1) small and C1 at 0.5). Finite at mu = 0 (exp(a + e)), unlike the
/// exact Smith Lambda: not the Smith Lambda of the Charlie NDF (math.md, section 5).
inline double Lambda_fit(double mu, double r) {
  if (mu < 0.5) return std::exp(lambda_fit_exponent(mu, r));
  return std::exp(2 * lambda_fit_exponent(0.5, r) - lambda_fit_exponent(1 - mu, r));
}

/// mu Lambda(mu) of the exact Smith Lambda at mu = 0, where Lambda itself is infinite: the
/// back-facing projected area of a horizontal direction, integral <-o.m>_+ D dm =
/// 2 integral_0^{pi/2} D sin^2 = (2 + k) / pi * W(k + 2), k = 1/r, with Wallis' integral
/// W(n) = integral_0^{pi/2} sin^n = (sqrt(pi) / 2) Gamma((n + 1) / 2) / Gamma(n / 2 + 1)
/// (Heitz 2014, JCGT 3(2), eq. 22, with the closed-form phi integral of math.md, section 1).
inline double mu_Lambda_at_grazing(double r) {
  const double k = 1 / r;
  return (2 + k) / pi * (sqrt_pi / 2) * std::exp(std::lgamma((k + 3) / 2) - std::lgamma((k + 4) / 2));
}

/// Ashikhmin / Neubelt cloth visibility V = 1 / (4 (n.l + n.v - n.l n.v)) (Neubelt & Pettineo
/// 2013), with f = D V; finite wherever n.l + n.v > 0.
inline double V_neubelt(double mu_v, double mu_l) { return 1 / (4 * (mu_l + mu_v - mu_l * mu_v)); }

/// Height-correlated Smith G2 = 1 / (1 + Lambda(v) + Lambda(l)) (Heitz 2014, eq. 99).
inline double G2(double lambda_v, double lambda_l) { return 1 / (1 + lambda_v + lambda_l); }

}  // namespace brdfbake::charlie
