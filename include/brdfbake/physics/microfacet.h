// SPDX-License-Identifier: MIT
// The microfacet model as data: which NDF, which masking-shadowing form, and the functions that
// dispatch on them. Each formula lives in ggx.h / beckmann.h; this file only chooses.
#pragma once

#include <cmath>
#include <string_view>

#include "brdfbake/physics/beckmann.h"
#include "brdfbake/physics/ggx.h"
#include "brdfbake/util/enum_names.h"

namespace brdfbake {

/// The NDFs. charlie (Estevez & Kulla 2017, physics/charlie.h) is a sheen NDF: it serves the
/// sheen and g1 kinds only, and the dispatchers below (GGX / Beckmann reflection) never see it.
enum class Distribution { ggx, beckmann, charlie };

/// How the reflection G2 is built from the Smith terms (Heitz 2014, JCGT 3(2), section 6).
enum class Masking {
  height_correlated,  ///< G2 = 1 / (1 + Lambda(v) + Lambda(l)) (Heitz 2014 eq. 99)
  separable,          ///< G2 = G1(v) G1(l) (Heitz 2014 eq. 98)
  schlick_k,          ///< UE4 IBL: G1 = mu / (mu (1 - k) + k), k = alpha / 2 (Karis 2013, p. 3)
};

inline constexpr EnumNames distribution_names{std::pair{Distribution::ggx, std::string_view("ggx")},
                                              std::pair{Distribution::beckmann, std::string_view("beckmann")},
                                              std::pair{Distribution::charlie, std::string_view("charlie")}};
inline constexpr EnumNames masking_names{std::pair{Masking::height_correlated, std::string_view("height-correlated")},
                                         std::pair{Masking::separable, std::string_view("separable")},
                                         std::pair{Masking::schlick_k, std::string_view("schlick-k")}};

inline std::string_view name(Distribution d) { return distribution_names(d); }
inline std::string_view name(Masking m) { return masking_names(m); }

/// D(m) of the chosen distribution for cos_m = n.m.
inline double D(Distribution d, double cos_m, double alpha) {
  return d == Distribution::ggx ? ggx::D(cos_m, alpha) : beckmann::D(cos_m, alpha);
}

/// mu * Lambda(mu): the finite form of Smith Lambda, valid at mu = 0.
inline double mu_Lambda(Distribution d, double mu, double alpha) {
  return d == Distribution::ggx ? ggx::mu_Lambda(mu, alpha) : beckmann::mu_Lambda(mu, alpha);
}

/// Smith Lambda(mu) in closed form (+inf at mu = 0).
inline double Lambda(Distribution d, double mu, double alpha) {
  return d == Distribution::ggx ? ggx::Lambda(mu, alpha) : beckmann::Lambda(mu, alpha);
}

/// Smith G1(mu) = 1 / (1 + Lambda(mu)) in closed form.
inline double G1(Distribution d, double mu, double alpha) {
  return d == Distribution::ggx ? ggx::G1(mu, alpha) : beckmann::G1(mu, alpha);
}

/// Schlick-Smith G1 with k = alpha / 2, UE4's IBL choice (Karis 2013, "Real Shading in Unreal
/// Engine 4", p. 3).
inline double G1_schlick_k(double mu, double alpha) {
  const double k = alpha / 2;
  return mu / (mu * (1 - k) + k);
}

/// Reflection G2(v, l) of the chosen masking form, for mu_v = n.v and mu_l = n.l in (0, 1].
inline double G2(Distribution d, Masking m, double mu_v, double mu_l, double alpha) {
  switch (m) {
    case Masking::height_correlated:
      return 1 / (1 + Lambda(d, mu_v, alpha) + Lambda(d, mu_l, alpha));
    case Masking::separable: return G1(d, mu_v, alpha) * G1(d, mu_l, alpha);
    case Masking::schlick_k: return G1_schlick_k(mu_v, alpha) * G1_schlick_k(mu_l, alpha);
  }
  return 0;
}

}  // namespace brdfbake
