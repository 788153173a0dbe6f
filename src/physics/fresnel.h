// SPDX-License-Identifier: MIT
// Fresnel reflectance: Schlick's approximation and the exact unpolarised dielectric form.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace brdfbake::fresnel {

/// Schlick's weight (1 - cos)^5 (Schlick 1994, eq. 24): F = F0 + (F90 - F0) * weight, for cos in
/// [0, 1] (callers clamp: the integrators' v.h is in range by construction, and a clamp here
/// would cost the vector kernels four compares and blends per block).
template <class Real>
inline Real schlick_weight(Real cos_theta) {
  const Real m = 1 - cos_theta;
  const Real m2 = m * m;
  return m2 * m2 * m;
}

/// Schlick's approximation F0 + (F90 - F0) (1 - cos)^5 (Schlick 1994, eq. 24).
inline double schlick(double f0, double f90, double cos_theta) {
  return f0 + (f90 - f0) * schlick_weight(std::clamp(cos_theta, 0.0, 1.0));
}

/// Normal-incidence reflectance ((eta - 1) / (eta + 1))^2 of an interface with relative IOR eta.
inline double f0_from_ior(double eta) {
  const double r = (eta - 1) / (eta + 1);
  return r * r;
}

/// Exact unpolarised Fresnel reflectance from both cosines (Walter 2007 eq. 22 in the amplitude
/// form): cos_i, cos_t >= 0, not both 0, related by Snell's law 1 - cos_i^2 = eta^2 (1 - cos_t^2).
/// For callers that know cos_t more accurately than sqrt(1 - sin2_t) gives it (near the critical
/// angle of eta < 1, where that difference cancels).
inline double dielectric_from_cosines(double cos_i, double cos_t, double eta) {
  const double r_s = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const double r_p = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return (r_s * r_s + r_p * r_p) / 2;
}

/// Exact unpolarised Fresnel reflectance of a dielectric interface (Walter 2007 eq. 22 in the
/// amplitude form), eta = n_t / n_i, cos_i = |cos| of the incident angle. Total internal
/// reflection (sin_t >= 1, possible for eta < 1) gives 1.
inline double dielectric(double cos_i, double eta) {
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  const double sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  return dielectric_from_cosines(cos_i, std::sqrt(1 - sin2_t), eta);
}

}  // namespace brdfbake::fresnel
