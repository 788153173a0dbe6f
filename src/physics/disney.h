// SPDX-License-Identifier: MIT
// Burley's diffuse (Burley 2012, "Physically-Based Shading at Disney", section 5.3) with
// Frostbite's energy renormalisation (Lagarde & de Rousiers 2014, "Moving Frostbite to PBR",
// listing 1: Fr_DisneyDiffuse). `linear_roughness` is Frostbite's linearRoughness, the perceptual
// roughness r = sqrt(alpha): its DFG pre-integration (section 4.9) passes sqrt(roughness), with
// roughness the GGX alpha, and its shading divides Fr_DisneyDiffuse by pi.
#pragma once

#include <algorithm>

#include "physics/fresnel.h"

namespace brdfbake::disney {

/// Frostbite's energyBias = lerp(0, 0.5, linearRoughness) (Lagarde & de Rousiers 2014, listing 1).
inline double energy_bias(double linear_roughness) { return 0.5 * linear_roughness; }

/// Frostbite's energyFactor = lerp(1, 1 / 1.51, linearRoughness) (Lagarde & de Rousiers 2014,
/// listing 1): brings the albedo of the rough end back to about 1.
inline double energy_factor(double linear_roughness) { return 1 + (1 / 1.51 - 1) * linear_roughness; }

/// (l.h)^2 = (1 + l.v) / 2 for the half vector h of unit l and v (half-angle identity): no
/// normalisation of l + v, which vanishes when l = -v at the horizon; clamped at 0 against
/// rounding of l.v below -1.
inline double cos2_theta_d(double l_dot_v) { return std::max(0.0, (1 + l_dot_v) / 2); }

/// The retro-reflection term F_D90 = energyBias + 2 (l.h)^2 linearRoughness (Burley 2012 eq. in
/// section 5.3, renormalised as in Lagarde & de Rousiers 2014, listing 1).
inline double fd90(double l_dot_h, double linear_roughness) {
  return energy_bias(linear_roughness) + 2 * l_dot_h * l_dot_h * linear_roughness;
}

/// Fr_DisneyDiffuse (Lagarde & de Rousiers 2014, listing 1): the renormalised Disney diffuse
/// without its 1/pi, (1 + (F_D90 - 1)(1 - n.l)^5)(1 + (F_D90 - 1)(1 - n.v)^5) energyFactor.
inline double renormalized_diffuse(double n_dot_v, double n_dot_l, double l_dot_h, double linear_roughness) {
  const double f90 = fd90(l_dot_h, linear_roughness);
  return fresnel::schlick(1, f90, n_dot_l) * fresnel::schlick(1, f90, n_dot_v) * energy_factor(linear_roughness);
}

}  // namespace brdfbake::disney
