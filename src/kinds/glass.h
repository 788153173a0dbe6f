// SPDX-License-Identifier: MIT
// Rough dielectric energy tables (Kulla & Conty 2017; Walter et al. 2007): reflection and
// transmission albedo over (mu, roughness, IOR), entering or leaving, and their averages over mu.
#pragma once

#include "integrate/estimate.h"
#include "brdfbake/integrate/level.h"
#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The interface whose albedo one texel holds.
struct GlassModel {
  Distribution distribution = Distribution::ggx;
  Masking masking = Masking::height_correlated;  ///< G2 of reflection
  TransmissionMasking transmission = TransmissionMasking::height_correlated;  ///< G2 of refraction
  /// The furnace of Heitz 2014: G1(v) alone for both parts and the outgoing direction over the
  /// whole sphere (reflections below the horizon and refractions above it count), so that
  /// E_R + E_T = 1 exactly. For tests.
  bool masking_only_full_sphere = false;
  /// Refraction through an interface with |eta - 1| below this is that of a smooth interface:
  /// E_T = integral (1 - F(v.h)) G1(v) D (v.h) / mu dh over the visible normals, the
  /// visible-normal average of 1 - F (t ~ -v, no masking of t), as Cycles' bsdf_microfacet_sample
  /// treats it ("If the IOR is close enough to 1.0, just treat the interaction as specular":
  /// 1e-4). 0: never.
  double smooth_refraction_within = 0;
};

/// The flux albedo of reflection (value[0]) and transmission (value[1]) at mu = n.v, GGX or
/// Beckmann width alpha and relative IOR eta = n_t / n_i, by the quadrature of glass.cpp at ladder
/// level `level`, with its error estimates.
Estimate<2> glass_albedo(const GlassModel& model, double mu, double alpha, double eta, Level level);
/// The same at `order` (5 ... 24) nodes per panel for both parts (the ladder integrates reflection
/// at more nodes than refraction), refraction's null-rule estimate uncapped: the ladder's rule
/// past its finest level, a reference for the estimates' tests.
Estimate<2> glass_albedo_at_order(const GlassModel& model, double mu, double alpha, double eta, int order);

/// The interface a glass or glass_eavg spec asks for.
GlassModel glass_model(const Job& spec);
/// The relative eta = n_t / n_i at an IOR of the spec's IOR axis: IOR entering, 1 / IOR leaving.
double glass_eta(const Job& spec, double ior);

}  // namespace brdfbake
