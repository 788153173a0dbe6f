// SPDX-License-Identifier: MIT
#include "integrate/point_sets.h"

#include <stdexcept>

namespace brdfbake {

namespace {

constexpr double to_unit = 0x1p-32;

/// Generator matrix columns of the first three Sobol' dimensions (Sobol' 1967; Joe & Kuo 2008):
/// dimension 0 is the van der Corput sequence; dimension 1 has primitive polynomial x + 1 with
/// m_1 = 1; dimension 2 has x^2 + x + 1 with m_1 = 1, m_2 = 3. m_k follows Bratley & Fox's
/// recurrence m_k = 2 a_1 m_{k-1} ^ ... ^ 2^s m_{k-s} ^ m_{k-s}; v_k = m_k 2^(32 - k).
struct SobolMatrices {
  uint32_t v[3][32];
  SobolMatrices() {
    uint64_t m1[33], m2[33];
    m1[1] = 1;
    m2[1] = 1, m2[2] = 3;
    for (int k = 2; k <= 32; ++k) m1[k] = (2 * m1[k - 1]) ^ m1[k - 1];
    for (int k = 3; k <= 32; ++k) m2[k] = (2 * m2[k - 1]) ^ (4 * m2[k - 2]) ^ m2[k - 2];
    for (int k = 1; k <= 32; ++k) {
      v[0][k - 1] = uint32_t(1) << (32 - k);
      v[1][k - 1] = static_cast<uint32_t>(m1[k] << (32 - k));
      v[2][k - 1] = static_cast<uint32_t>(m2[k] << (32 - k));
    }
  }
};

const SobolMatrices& sobol_matrices() {
  static const SobolMatrices m;
  return m;
}

/// The Laine-Karras permutation of the bits of x, which scrambles the higher bits by the lower
/// ones (Burley 2020, listing 1): applied to bit-reversed input it is an Owen scramble.
uint32_t laine_karras(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

}  // namespace

uint32_t reverse_bits(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return i;
}

uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras(reverse_bits(x), seed));
}

uint32_t sobol(uint32_t i, int d) {
  const SobolMatrices& m = sobol_matrices();
  uint32_t x = 0;
  for (int k = 0; i; i >>= 1, ++k) {
    if (i & 1) x ^= m.v[d][k];
  }
  return x;
}

PointGenerator::PointGenerator(PointSet set, int count, uint64_t seed, int dims)
    : set_(set), count_(count), seed_(seed), dims_(dims) {
  if (count < 1) throw std::invalid_argument("PointGenerator: count must be >= 1");
  if (dims < 1 || dims > 3) throw std::invalid_argument("PointGenerator: dims must be 1 to 3");
  if (seed != 0) {
    for (int d = 0; d < 3; ++d) shift_[d] = static_cast<uint32_t>(derive_seed(seed, 0x5eed, d));
  }
}

std::array<double, 3> PointGenerator::point(uint32_t i) const {
  std::array<double, 3> u{};
  switch (set_) {
    case PointSet::hammersley: {
      // i / N as a 32-bit fraction (exact for N a power of two), then the digital shift.
      const uint32_t first = static_cast<uint32_t>((static_cast<uint64_t>(i) << 32) / count_);
      u[0] = (first ^ shift_[0]) * to_unit;
      if (dims_ > 1) u[1] = (reverse_bits(i) ^ shift_[1]) * to_unit;
      if (dims_ > 2) u[2] = (sobol(i, 1) ^ shift_[2]) * to_unit;
      break;
    }
    case PointSet::sobol:
      for (int d = 0; d < dims_; ++d) u[d] = owen_scramble(sobol(i, d), shift_[d]) * to_unit;
      break;
    case PointSet::prng:
      for (int d = 0; d < dims_; ++d) u[d] = (derive_seed(seed_, i, d) >> 11) * 0x1p-53;
      break;
  }
  return u;
}

}  // namespace brdfbake
