// SPDX-License-Identifier: MIT
// Point sets: the net property of Hammersley and Sobol' (with and without randomisation),
// determinism, and independence of replicas.
#include "integrate/point_sets.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace brdfbake {
namespace {

/// True if each of the 2^m elementary intervals of shape 2^-a x 2^-(m-a) holds exactly one of
/// the 2^m points (dimensions d0, d1): the definition of a (0, m, 2)-net in base 2.
bool is_zero_net(const PointGenerator& g, int m, int d0, int d1) {
  const int n = 1 << m;
  for (int a = 0; a <= m; ++a) {
    std::vector<int> count(n, 0);
    for (int i = 0; i < n; ++i) {
      const auto u = g.point(i);
      const int x = static_cast<int>(u[d0] * (1 << a)), y = static_cast<int>(u[d1] * (1 << (m - a)));
      if (++count[(x << (m - a)) | y] > 1) return false;
    }
  }
  return true;
}

TEST(PointSets, HammersleyAndSobolAreZeroNets) {
  for (int m : {4, 8, 10}) {
    EXPECT_TRUE(is_zero_net(PointGenerator(PointSet::hammersley, 1 << m, 0), m, 0, 1)) << m;
    EXPECT_TRUE(is_zero_net(PointGenerator(PointSet::hammersley, 1 << m, 42), m, 0, 1)) << "digital shift keeps the net";
    EXPECT_TRUE(is_zero_net(PointGenerator(PointSet::sobol, 1 << m, 0), m, 0, 1)) << m;
    EXPECT_TRUE(is_zero_net(PointGenerator(PointSet::sobol, 1 << m, 7), m, 0, 1)) << "Owen scrambling keeps the net";
  }
  EXPECT_FALSE(is_zero_net(PointGenerator(PointSet::prng, 256, 3), 8, 0, 1)) << "a random set is no net";
}

TEST(PointSets, PlainHammersleyIsTheTextbookSet) {
  const PointGenerator g(PointSet::hammersley, 8, 0);
  const double vdc[8] = {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(g.point(i)[0], i / 8.0);
    EXPECT_EQ(g.point(i)[1], vdc[i]);
  }
}

TEST(PointSets, SeedsGiveDifferentReproduciblePoints) {
  for (PointSet p : {PointSet::hammersley, PointSet::sobol, PointSet::prng}) {
    const PointGenerator a(p, 64, 1), b(p, 64, 1), c(p, 64, 2);
    std::set<double> seen;
    for (int i = 0; i < 64; ++i) {
      EXPECT_EQ(a.point(i), b.point(i));
      EXPECT_NE(a.point(i)[1], c.point(i)[1]);
      for (double x : a.point(i)) {
        EXPECT_GE(x, 0.0);
        EXPECT_LT(x, 1.0);
      }
      seen.insert(a.point(i)[0]);
    }
    EXPECT_EQ(seen.size(), 64u) << name(p);
  }
}

TEST(PointSets, OwenScramblingIsABijectionOnEachBitLevel) {
  // A nested uniform scramble maps the 2^k intervals of width 2^-k onto each other.
  for (uint32_t seed : {1u, 0x9e3779b9u}) {
    std::set<uint32_t> top;
    for (uint32_t v = 0; v < 256; ++v) top.insert(owen_scramble(v << 24, seed) >> 24);
    EXPECT_EQ(top.size(), 256u);
  }
  EXPECT_EQ(reverse_bits(1u), 0x80000000u);
  EXPECT_EQ(sobol(1, 1), 0x80000000u);
  EXPECT_EQ(sobol(2, 1), 0xc0000000u);  // m_2 = 3 for dimension 1
}

}  // namespace
}  // namespace brdfbake
