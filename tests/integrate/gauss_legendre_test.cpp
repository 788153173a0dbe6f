// SPDX-License-Identifier: MIT
// The Gauss-Legendre rules: exact for polynomials of degree 2n - 1, and bit for bit the nodes of
// the plain 100-step Newton iteration (the early exit on a two-value cycle changes no bit).
#include "integrate/gauss_legendre.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "brdfbake/physics/constants.h"

namespace brdfbake {
namespace {

TEST(GaussLegendre, IntegratesEveryPolynomialOfDegreeTwoNMinusOneExactly) {
  for (int n = 1; n <= 64; ++n) {
    const Rule1D& r = gauss_legendre(n);
    for (int d : {0, 1, 2 * n - 2, 2 * n - 1}) {
      if (d < 0) continue;
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += r.w[i] * std::pow(r.x[i], d);
      EXPECT_NEAR(sum, 1.0 / (d + 1), 8e-16) << "n " << n << ", x^" << d;
    }
  }
}

/// Root i of P_n by the Newton iteration as first written: 100 steps unless |dz| < 1e-17.
double plain_newton_root(int n, int i) {
  double z = std::cos(pi * (i + 0.75) / (n + 0.5));
  for (int iter = 0; iter < 100; ++iter) {
    double p0 = 1, p1 = z;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1, p1 = p2;
    }
    const double dz = p1 / (n * (z * p1 - p0) / (z * z - 1));
    z -= dz;
    if (std::abs(dz) < 1e-17) break;
  }
  return z;
}

TEST(GaussLegendre, TheEarlyExitGivesThePlainIterationsNodesToTheBit) {
  for (int n = 2; n <= 100; ++n) {
    const Rule1D& r = gauss_legendre(n);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(std::bit_cast<uint64_t>(r.x[n - 1 - i]), std::bit_cast<uint64_t>((1 + plain_newton_root(n, i)) / 2)) << n << " " << i;
    }
  }
}

}  // namespace
}  // namespace brdfbake
