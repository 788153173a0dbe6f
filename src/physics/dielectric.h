// SPDX-License-Identifier: MIT
// A rough dielectric interface: refraction through a microfacet, the generalised half vector, the
// pieces of the Walter 2007 BTDF and the masking of refraction.
//   Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough Surfaces".
//   Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2).
// eta = n_t / n_i is the relative IOR seen from the incident side; c = v.h > 0 the cosine between
// the incident direction v (pointing away from the surface) and the microfacet normal h.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace brdfbake::dielectric {

using Vec = std::array<double, 3>;

inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// cos^2 of the refracted angle, 1 - (1 - c^2) / eta^2 (Snell's law); negative under total
/// internal reflection.
inline double cos2_transmitted(double c, double eta) { return 1 - (1 - c * c) / (eta * eta); }

/// The cosine v.h below which an interface with eta < 1 reflects totally, sqrt(1 - eta^2); 0 for
/// eta >= 1, which never does.
inline double critical_cos(double eta) { return eta < 1 ? std::sqrt((1 - eta) * (1 + eta)) : 0; }

/// k in t = -v / eta + k h, the refracted direction (Walter 2007 eq. 40): k = c / eta - cos_t.
/// Negative for eta > 1 (t bends towards -h), positive for eta < 1, 0 for eta = 1. Call only
/// without total internal reflection (cos2_transmitted >= 0).
inline double refraction_coefficient(double c, double eta) {
  return c / eta - std::sqrt(std::max(0.0, cos2_transmitted(c, eta)));
}

/// The refracted direction t = -v / eta + k h (Walter 2007 eq. 40), a unit vector below h.
inline Vec refract(const Vec& v, const Vec& h, double eta) {
  const double k = refraction_coefficient(dot(v, h), eta);
  return {-v[0] / eta + k * h[0], -v[1] / eta + k * h[1], -v[2] / eta + k * h[2]};
}

/// n.t of the refracted direction from mu = n.v, c = v.h and hz = n.h (eq. 40 dotted with n).
inline double transmitted_z(double mu, double c, double hz, double eta) {
  return -mu / eta + refraction_coefficient(c, eta) * hz;
}

/// n.l of the mirror direction l = 2 (v.h) h - v.
inline double reflected_z(double mu, double c, double hz) { return 2 * c * hz - mu; }

/// The generalised half vector of refraction h_t = -(v + eta t) / |v + eta t|, turned towards the
/// side of v (Walter 2007 eq. 16): the microfacet normal that refracts v into t.
inline Vec transmission_half_vector(const Vec& v, const Vec& t, double eta) {
  Vec h{v[0] + eta * t[0], v[1] + eta * t[1], v[2] + eta * t[2]};
  const double len = std::sqrt(dot(h, h)) * (dot(h, v) < 0 ? -1 : 1);
  return {h[0] / len, h[1] / len, h[2] / len};
}

/// The Jacobian of refraction d omega_h / d omega_t = eta^2 |t.h| / (v.h + eta t.h)^2 (Walter
/// 2007 eq. 17).
inline double transmission_jacobian(double vh, double th, double eta) {
  const double d = vh + eta * th;
  return eta * eta * std::abs(th) / (d * d);
}

/// Walter's BTDF f_t(v, t) times |n.t| for the flux albedo (importance transport, no 1 / eta^2,
/// Walter 2007 eq. 21): |v.h| |t.h| / (mu |t.n|) eta^2 (1 - F) G2 D / (v.h + eta t.h)^2 |t.n|.
inline double btdf_cosine(double mu, double vh, double th, double eta, double one_minus_f, double g2, double d) {
  return std::abs(vh) / mu * one_minus_f * g2 * d * transmission_jacobian(vh, th, eta);
}

/// ln Gamma(x) for x > 0, reentrant (glibc's lgamma writes the global signgam).
inline double log_gamma(double x) {
  int sign = 0;
  return ::lgamma_r(x, &sign);
}

/// Height-correlated masking-shadowing of refraction, the Beta function B(1 + Lambda_v,
/// 1 + Lambda_t) = Gamma(1 + a) Gamma(1 + b) / Gamma(2 + a + b) (Heitz 2014 eq. 101). 0 when
/// either Lambda is infinite. By glibc's lgamma: the reference of kinds/glass_masking.h's, which
/// glass integrates with.
inline double beta_masking_given_v(double log_gamma_v, double lambda_v, double lambda_t) {
  if (!std::isfinite(lambda_v) || !std::isfinite(lambda_t)) return 0;
  return std::exp(log_gamma_v + log_gamma(1 + lambda_t) - log_gamma(2 + lambda_v + lambda_t));
}

inline double beta_masking(double lambda_v, double lambda_t) {
  if (!std::isfinite(lambda_v)) return 0;
  return beta_masking_given_v(log_gamma(1 + lambda_v), lambda_v, lambda_t);
}

/// The height-correlated form of reflection, 1 / (1 + Lambda_v + Lambda_t) (Heitz 2014 eq. 99), which
/// pbrt-v4 and Blender Cycles use for refraction too.
inline double reflection_form_masking(double lambda_v, double lambda_t) { return 1 / (1 + lambda_v + lambda_t); }

/// The separable form G1(v) G1(t) = 1 / ((1 + Lambda_v) (1 + Lambda_t)) (Walter 2007 eq. 23).
inline double separable_masking(double lambda_v, double lambda_t) { return 1 / ((1 + lambda_v) * (1 + lambda_t)); }

}  // namespace brdfbake::dielectric
