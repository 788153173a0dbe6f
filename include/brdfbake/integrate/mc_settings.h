// SPDX-License-Identifier: MIT
// What a Monte Carlo bake is asked for: the sampler, the point set and the sample counts
// (integrate/monte_carlo.h runs it; integrate/sampling.h and point_sets.h implement the choices).
#pragma once

#include <cstdint>
#include <string_view>

#include "brdfbake/util/enum_names.h"

namespace brdfbake {

/// How a Monte Carlo estimator picks directions.
enum class Sampler {
  uniform,       ///< l uniform on the hemisphere, pdf 1 / (2 pi)
  cosine,        ///< l cosine-distributed, pdf n.l / pi
  ndf,           ///< h from D(h) (n.h): UE4, Filament, LearnOpenGL, glTF-IBL-Sampler
  vndf,          ///< h from the visible normals, Heitz 2018 ("Sampling the GGX Distribution of
                 ///< Visible Normals", JCGT 7(4)): GGX only
  vndf_caps,     ///< the same distribution by spherical caps (Dupuy & Benyoub 2023): GGX only
  vndf_bounded,  ///< bounded VNDF (Eto & Tokuyoshi 2023): fewer reflections below the horizon;
                 ///< GGX reflection only
};

inline constexpr EnumNames sampler_names{
    std::pair{Sampler::uniform, std::string_view("uniform")}, std::pair{Sampler::cosine, std::string_view("cosine")},
    std::pair{Sampler::ndf, std::string_view("ndf")}, std::pair{Sampler::vndf, std::string_view("vndf")},
    std::pair{Sampler::vndf_caps, std::string_view("vndf-caps")},
    std::pair{Sampler::vndf_bounded, std::string_view("vndf-bounded")}};
inline std::string_view name(Sampler s) { return sampler_names(s); }

/// The points a Monte Carlo estimator runs over.
enum class PointSet {
  hammersley,  ///< (i / N, radical inverse of i in base 2); randomised by a digital shift
  sobol,       ///< Sobol' (first three dimensions), Owen-scrambled (Burley 2020)
  prng,        ///< independent uniform numbers from a counter-based hash (SplitMix64)
};

inline constexpr EnumNames point_set_names{std::pair{PointSet::hammersley, std::string_view("hammersley")},
                                           std::pair{PointSet::sobol, std::string_view("sobol")},
                                           std::pair{PointSet::prng, std::string_view("prng")}};
inline std::string_view name(PointSet p) { return point_set_names(p); }

struct McSettings {
  Sampler sampler = Sampler::vndf_caps;
  PointSet points = PointSet::sobol;
  int samples = 1024;          ///< per texel, over all replicas
  int replicas = 8;            ///< independent randomisations (1: no randomisation, no estimate)
  uint64_t seed = 1;           ///< with the texel's index, fixes every point
  bool single_precision = false;  ///< evaluate each sample in float, as GPU bakers do

  friend bool operator==(const McSettings&, const McSettings&) = default;
};
}  // namespace brdfbake
