// SPDX-License-Identifier: MIT
// Direction samplers for the Monte Carlo estimators: pure functions of the view, the roughness
// and two uniform numbers, templated on the arithmetic (float reproduces how peers bake on the
// GPU; double is the default). Local frame: n = +z, the view v = (sin_v, 0, mu).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "brdfbake/integrate/mc_settings.h"

namespace brdfbake {


template <class Real>
struct Vec3 {
  Real x, y, z;
  Real dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
};

template <class Real>
Vec3<Real> normalize(Vec3<Real> v) {
  const Real inv = Real(1) / std::sqrt(v.dot(v));
  return {v.x * inv, v.y * inv, v.z * inv};
}

/// The mirror direction 2 (v.h) h - v.
template <class Real>
Vec3<Real> reflect(const Vec3<Real>& v, const Vec3<Real>& h) {
  const Real k = 2 * v.dot(h);
  return {k * h.x - v.x, k * h.y - v.y, k * h.z - v.z};
}

template <class Real>
constexpr Real two_pi = Real(6.28318530717958647692);

/// Uniform direction on the hemisphere: z = u1 (pdf 1 / (2 pi)).
template <class Real>
Vec3<Real> sample_uniform_hemisphere(Real u1, Real u2) {
  const Real z = u1, r = std::sqrt(std::max(Real(0), 1 - z * z)), phi = two_pi<Real> * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// Cosine-distributed direction (Malley's method): z = sqrt(1 - u1) (pdf z / pi).
template <class Real>
Vec3<Real> sample_cosine_hemisphere(Real u1, Real u2) {
  const Real r = std::sqrt(u1), phi = two_pi<Real> * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(Real(0), 1 - u1))};
}

/// h from the GGX NDF, pdf D(h) (n.h): cos^2 = (1 - u1) / (1 + (alpha^2 - 1) u1) (Walter 2007
/// eq. 35 solved for cos^2 rather than tan^2, which overflows as u1 -> 1).
template <class Real>
Vec3<Real> sample_ggx_ndf(Real alpha, Real u1, Real u2) {
  const Real cos2 = (1 - u1) / (1 + (alpha * alpha - 1) * u1);
  const Real z = std::sqrt(std::max(Real(0), cos2)), r = std::sqrt(std::max(Real(0), 1 - cos2));
  const Real phi = two_pi<Real> * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// h from the Beckmann NDF, pdf D(h) (n.h): tan^2 = -alpha^2 ln(1 - u1) (Walter 2007 eq. 28).
template <class Real>
Vec3<Real> sample_beckmann_ndf(Real alpha, Real u1, Real u2) {
  const Real tan2 = -alpha * alpha * std::log1p(-u1);
  const Real cos2 = 1 / (1 + tan2);
  const Real z = std::sqrt(cos2), r = std::sqrt(std::max(Real(0), 1 - cos2));
  const Real phi = two_pi<Real> * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// Visible GGX normal by Heitz 2018 (JCGT 7(4), listing 1): stretch v, sample the projected
/// disk of the hemisphere seen from it, reproject, unstretch. The basis T1 falls back to x when v
/// is the normal (section 4.1). pdf D_v(h) = G1(v) max(0, v.h) D(h) / v.z.
template <class Real>
Vec3<Real> sample_ggx_vndf(const Vec3<Real>& v, Real alpha, Real u1, Real u2) {
  const Vec3<Real> vh = normalize(Vec3<Real>{alpha * v.x, alpha * v.y, v.z});
  const Real len2 = vh.x * vh.x + vh.y * vh.y;
  const Vec3<Real> t1 = len2 > 0 ? Vec3<Real>{-vh.y / std::sqrt(len2), vh.x / std::sqrt(len2), 0}
                                 : Vec3<Real>{1, 0, 0};
  const Vec3<Real> t2{vh.y * t1.z - vh.z * t1.y, vh.z * t1.x - vh.x * t1.z, vh.x * t1.y - vh.y * t1.x};
  const Real r = std::sqrt(u1), phi = two_pi<Real> * u2;
  const Real p1 = r * std::cos(phi), s = Real(0.5) * (1 + vh.z);
  const Real p2 = (1 - s) * std::sqrt(std::max(Real(0), 1 - p1 * p1)) + s * r * std::sin(phi);
  const Real pz = std::sqrt(std::max(Real(0), 1 - p1 * p1 - p2 * p2));
  const Vec3<Real> nh{p1 * t1.x + p2 * t2.x + pz * vh.x, p1 * t1.y + p2 * t2.y + pz * vh.y,
                      p1 * t1.z + p2 * t2.z + pz * vh.z};
  return normalize(Vec3<Real>{alpha * nh.x, alpha * nh.y, std::max(Real(0), nh.z)});
}

/// Lower bound b of the spherical cap z in [-b, 1] that the visible normals of the stretched view
/// vs cover: b = vs.z for the full VNDF (Dupuy & Benyoub 2023), b = k vs.z for the bounded one,
/// with k = (1 - a^2) s^2 / (s^2 + a^2 mu^2), s = 1 + sin(theta_v) (Eto & Tokuyoshi 2023, eq. 5-6).
template <class Real>
Real bounded_vndf_k(const Vec3<Real>& v, Real alpha) {
  const Real a2 = std::min(alpha, Real(1)) * std::min(alpha, Real(1));
  const Real s = 1 + std::sqrt(v.x * v.x + v.y * v.y), s2 = s * s;
  return (1 - a2) * s2 / (s2 + a2 * v.z * v.z);
}

/// Visible GGX normal by spherical caps (Dupuy & Benyoub 2023, "Sampling Visible GGX Normals
/// with Spherical Caps", listing 3): h_s = c + vs with c uniform on the cap z >= -b of the unit
/// sphere. `k` = 1 gives the VNDF; bounded_vndf_k gives Eto & Tokuyoshi's bounded variant.
template <class Real>
Vec3<Real> sample_ggx_vndf_cap(const Vec3<Real>& v, Real alpha, Real k, Real u1, Real u2) {
  const Vec3<Real> vs = normalize(Vec3<Real>{alpha * v.x, alpha * v.y, v.z});
  const Real b = v.z > 0 ? k * vs.z : vs.z;
  const Real z = (1 - u1) * (1 + b) - b;
  const Real r = std::sqrt(std::max(Real(0), 1 - z * z)), phi = two_pi<Real> * u2;
  const Vec3<Real> hs{r * std::cos(phi) + vs.x, r * std::sin(phi) + vs.y, z + vs.z};
  return normalize(Vec3<Real>{alpha * hs.x, alpha * hs.y, std::max(Real(0), hs.z)});
}

}  // namespace brdfbake
