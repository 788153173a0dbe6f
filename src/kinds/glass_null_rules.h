// SPDX-License-Identifier: MIT
// Error estimates of a Gauss-Legendre panel from its own nodes: null rules (Lyness 1965;
// Berntsen & Espelid 1991, "Error estimation in automatic quadrature routines", ACM TOMS 17).
// On the n Gauss nodes u_j of [0, 1] with weights w_j, the weights w_j (2m + 1) P_m(2 u_j - 1),
// m < n, integrate every polynomial of degree < m to 0 and give the m-th Legendre coefficient
// a_m of the integrand (aliased only with coefficients of degree > 2n - 1 - m). The panel's error
// is that of its coefficients from degree 2n on: from the last four, a_{n-1} ... a_{n-4}, their
// decay rate q per degree, and the error ~ max(|a_{n-1}|, |a_{n-2}|) q^(n+1) - with no extra
// evaluation of the integrand, so that the value's nodes are the only ones computed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "integrate/gauss_legendre.h"

namespace brdfbake::glass_null {

/// The number of null rules used: degrees n - 1 ... n - 4 (n >= 5).
inline constexpr int count = 4;
/// The largest order with null rules.
inline constexpr int max_order = 24;

/// The null rules of the n-point rule: factor[k][j] = (2m + 1) P_m(2 u_j - 1), m = n - 1 - k, so
/// that sum_j W_j factor[k][j] f_j on a panel whose node j has weight W_j is a_m.
struct NullRules {
  int n = 0;
  std::array<std::array<double, max_order>, count> factor{};
};

/// The factors at the nodes of gauss_legendre(n), from gauss_legendre.h's legendre(). Below
/// n = 5 they are 0: no estimate (a panel_error of 0).
inline NullRules make_null_rules(int n) {
  NullRules r;
  r.n = n;
  if (n <= count) return r;
  const Rule1D& gl = gauss_legendre(n);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < count; ++k) {
      const int m = n - 1 - k;
      r.factor[k][j] = (2 * m + 1) * legendre(m, 2 * gl.x[j] - 1);
    }
  }
  return r;
}

/// The null rules of order n (1 <= n <= max_order), made once.
inline const NullRules& null_rules(int n) {
  static const std::array<NullRules, max_order + 1> all = [] {
    std::array<NullRules, max_order + 1> a;
    for (int k = 1; k <= max_order; ++k) a[k] = make_null_rules(k);
    return a;
  }();
  return all[n];
}

/// The four Legendre coefficients a_{n-1} ... a_{n-4} of one panel, summed node by node.
struct Coefficients {
  double a[count] = {0, 0, 0, 0};
  /// Adds node j (0 ... n - 1 within its panel) with weighted value wf = W_j f_j.
  void add(const NullRules& r, int j, double wf) {
    for (int k = 0; k < count; ++k) a[k] += r.factor[k][j] * wf;
  }
};

/// The error estimate of an n-point Gauss-Legendre panel from its coefficients: with E1 =
/// max(|a_{n-1}|, |a_{n-2}|) and E2 = max(|a_{n-3}|, |a_{n-4}|) (pairs, since a symmetric
/// integrand has every other coefficient ~ 0), the decay per degree q = sqrt(E1 / E2) carried
/// from degree n - 1 to 2n: E1 q^(n+1), times `safety`. A panel whose coefficients do not decay
/// (q >= 1: not resolved) states E1, the size of its unresolved part. Without branches, so that
/// a loop over panels vectorises (its division and square root were a stall per panel).
inline double panel_error(const Coefficients& c, int n, double safety) {
  const double e1 = std::max(std::abs(c.a[0]), std::abs(c.a[1])), e2 = std::max(std::abs(c.a[2]), std::abs(c.a[3]));
  const bool decaying = e1 < e2;
  const double q2 = e1 / (decaying ? e2 : 1);
  // q^(n+1) = sqrt(q2)^((n+1) % 2) q2^((n+1) / 2), the power by squaring over the bits of
  // (n + 1) / 2 < 16 (a pow per panel was 13% of a bake)
  const int half = (n + 1) / 2;
  double power = (n + 1) % 2 ? std::sqrt(q2) : 1, square = q2;
  for (int bit = 0; bit < 4; ++bit) {
    power *= (half >> bit) & 1 ? square : 1;
    square *= square;
  }
  const double stated = safety * e1;
  return e1 > 0 ? (decaying ? stated * power : stated) : 0;
}

}  // namespace brdfbake::glass_null
