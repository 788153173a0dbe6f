// SPDX-License-Identifier: MIT
// Point sets on the unit cube for Monte Carlo estimators, each randomisable by a seed so that
// independent replicas give an error estimate. Every point is a pure function of (set, seed,
// index): results do not depend on which thread computes which texel.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "brdfbake/integrate/mc_settings.h"

namespace brdfbake {


/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit hash.
inline uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// A seed for (base seed, stream a, stream b): replicas and texels get independent randomisations.
inline uint64_t derive_seed(uint64_t seed, uint64_t a, uint64_t b) { return mix64(mix64(seed ^ mix64(a)) ^ b); }

/// Points of a set of `count` points in up to three dimensions, randomised by `seed`
/// (seed 0 with hammersley: the plain, unrandomised set that peers use).
class PointGenerator {
 public:
  /// `dims` (1 to 3) coordinates are computed; the others are 0.
  PointGenerator(PointSet set, int count, uint64_t seed, int dims = 3);
  /// Point i in [0, 1)^3.
  std::array<double, 3> point(uint32_t i) const;

 private:
  PointSet set_;
  int count_;
  uint64_t seed_;
  int dims_;
  std::array<uint32_t, 3> shift_{};  ///< digital shift (hammersley) or scramble seeds (sobol)
};

/// Radical inverse of i in base 2 as a 32-bit fraction (bit reversal).
uint32_t reverse_bits(uint32_t i);

/// Owen scrambling of a 32-bit fraction by a hash-based nested uniform scramble
/// (Burley 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4), listing 3).
uint32_t owen_scramble(uint32_t x, uint32_t seed);

/// Coordinate d (0, 1, 2) of Sobol' point i, as a 32-bit fraction.
uint32_t sobol(uint32_t i, int d);

}  // namespace brdfbake
