// SPDX-License-Identifier: MIT
// Elementary functions for the hot kernels, written so that a vectorised loop gives the same bits
// in every lane, at every vector width and on the scalar path: each is one fixed sequence of IEEE
// additions, multiplications, divisions and bit operations, with no branch (the cases are selects),
// no table and no call into libm. GCC vectorises loops that call them, also under the target_clones
// of integrate/vector_clones.h; glibc's vector math (libmvec) would not give the scalar bits.
//
// The reductions and polynomials are the classic ones: Cody & Waite's argument reduction, with the
// kernels of Sun's fdlibm (e_exp.c, e_log.c, k_sin.c, k_cos.c; the same as musl's) and Cephes'
// atan (Moshier 1989, "Methods and Programs for Mathematical Functions"). Accuracy, checked against
// glibc in tests/integrate/fixed_math_test.cpp: within 2 ulp of the correctly rounded value on the
// ranges stated per function (-ffp-contract=off keeps every product rounded as written).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace brdfbake::fixed {

namespace detail {

/// 2^n for an integer-valued double n in [-1022, 1023]: 2^52 + 1023 + n carries the biased
/// exponent in its low mantissa bits, which the shift moves into place.
inline double pow2i(double n) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(n + (0x1p52 + 1023)) << 52);
}

/// The nearest integer to x, |x| < 2^51, as a double (round-half-even, no conversion).
inline double round_to_int(double x) { return (x + 0x1.8p52) - 0x1.8p52; }

/// The low bits of an integer-valued double n, |n| < 2^51, two's complement.
inline std::uint64_t int_bits(double n) { return std::bit_cast<std::uint64_t>(n + 0x1.8p52); }

inline double select(bool c, double a, double b) { return c ? a : b; }

inline double clamp(double x, double lo, double hi) {
  x = x < lo ? lo : x;
  return x > hi ? hi : x;
}

constexpr double ln2_hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: k ln2_hi is exact
constexpr double ln2_lo = 1.90821492927058770002e-10;
constexpr double inv_ln2 = 1.44269504088896338700e+00;

/// exp(r) - 1 for |r| <= ln2 / 2: Taylor to r^13, whose truncation (< 4e-18) is below an ulp.
inline double expm1_reduced(double r) {
  const double p =
      1.0 / 2 +
      r * (1.0 / 6 +
           r * (1.0 / 24 +
                r * (1.0 / 120 +
                     r * (1.0 / 720 +
                          r * (1.0 / 5040 +
                               r * (1.0 / 40320 +
                                    r * (1.0 / 362880 +
                                         r * (1.0 / 3628800 +
                                              r * (1.0 / 39916800 +
                                                   r * (1.0 / 479001600 + r * (1.0 / 6227020800)))))))))));
  return r + (r * r) * p;
}

/// x = k ln2 + r, |r| <= ln2 / 2 (Cody & Waite: k ln2_hi is exact for |k| < 2^21).
struct Reduced {
  double k, r;
};
inline Reduced reduce_ln2(double x) {
  const double k = round_to_int(x * inv_ln2);
  return {k, (x - k * ln2_hi) - k * ln2_lo};
}

}  // namespace detail

/// e^x. Any finite x: below -745.2 the result is 0, above 709.8 +inf (clamped first, so -inf and
/// +inf work too; NaN gives an unspecified value).
inline double exp(double x) {
  using namespace detail;
  const Reduced q = reduce_ln2(clamp(x, -746.0, 710.0));
  // 2^k as two factors, both normal: k in [-1076, 1024] gets e.g. 2^-54 * 2^-1022 or 2 * 2^1023.
  const double k2 = clamp(q.k, -1022.0, 1023.0);
  return ((1 + expm1_reduced(q.r)) * pow2i(q.k - k2)) * pow2i(k2);
}

/// e^x - 1 for x <= 709, accurate also for small |x| (relative error within 2 ulp); -1 below
/// x = -40.
inline double expm1(double x) {
  using namespace detail;
  const Reduced q = reduce_ln2(clamp(x, -40.0, 709.0));
  const double s = pow2i(clamp(q.k, -1022.0, 1023.0));
  // 2^k (1 + p) - 1 = 2^k p + (2^k - 1), where 2^k - 1 is exact for k in [-53, 53].
  return s * expm1_reduced(q.r) + (s - 1);
}

/// Natural logarithm: x > 0 (subnormals included); log(0) = -inf, log(+inf) = +inf, x < 0: NaN.
inline double log(double x) {
  using namespace detail;
  // Subnormals are scaled into the normal range first.
  const bool tiny = x < 0x1p-1022;
  const double xs = select(tiny, x * 0x1p54, x);
  // x = 2^k m with m in [sqrt(1/2), sqrt(2)) (as musl's log: subtract sqrt(1/2)'s bits, so that
  // the exponent field of the difference is k).
  constexpr std::uint64_t sqrt_half = 0x3fe6a09e667f3bcdULL;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(xs);
  const std::uint64_t tmp = bits - sqrt_half;
  const std::uint64_t k_field = tmp >> 52;  // k mod 4096 (the shift is logical)
  const double k_wrapped =
      std::bit_cast<double>(k_field | 0x4330000000000000ULL) - 0x1p52;  // exact, in [0, 4096)
  const double k = select(k_wrapped >= 2048, k_wrapped - 4096, k_wrapped) - select(tiny, 54.0, 0.0);
  const double m = std::bit_cast<double>(bits - (tmp & 0xfff0000000000000ULL));
  // log(1 + f) = f - hfsq + s (hfsq + R(z)), s = f / (2 + f) (fdlibm e_log.c).
  const double f = m - 1, s = f / (2 + f), z = s * s, w = z * z;
  const double t1 = w * (3.999999999940941908e-01 +
                         w * (2.222219843214978396e-01 + w * 1.531383769920937332e-01));
  const double t2 =
      z * (6.666666666666735130e-01 +
           w * (2.857142874366239149e-01 + w * (1.818357216161805012e-01 + w * 1.479819860511658591e-01)));
  const double R = t2 + t1, hfsq = 0.5 * f * f;
  const double y = k * ln2_hi - ((hfsq - (s * (hfsq + R) + k * ln2_lo)) - f);
  constexpr double inf = std::numeric_limits<double>::infinity();
  return select(x > 0, select(x < inf, y, inf), select(x == 0, -inf, std::numeric_limits<double>::quiet_NaN()));
}

/// log(1 + x) for x > -1, accurate for small |x|: with u = 1 + x rounded, log(u) plus the
/// first-order correction (x - (u - 1)) / u for the rounding of u (u - 1 is exact by Sterbenz's
/// lemma where the correction matters).
inline double log1p(double x) {
  const double u = 1 + x;
  return log(u) + (x - (u - 1)) / u;
}

/// x^y = e^{y log x} for x > 0 (relative error ~ |y log x| ulp, as for any such product).
inline double pow(double x, double y) { return exp(y * log(x)); }

struct SinCos {
  double sin, cos;
};

/// sin and cos together, for |x| < 2^19 pi / 2 (beyond that the three-part reduction loses bits).
inline SinCos sincos(double x) {
  using namespace detail;
  // x = j pi/2 + r, |r| <= pi/4: pi/2 in three parts, the first two with trailing zeros
  // (fdlibm's pio2_1, pio2_2, pio2_3).
  const double j = round_to_int(x * 6.36619772367581382433e-01);
  const double r = ((x - j * 1.57079632673412561417e+00) - j * 6.07710050630396597660e-11) -
                   j * 2.02226624879595063154e-21;
  // fdlibm's k_sin.c and k_cos.c on [-pi/4, pi/4].
  const double z = r * r, v = z * r;
  const double sin_r =
      r + v * (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 +
                              z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double c = z * (4.16666666666666019037e-02 +
                        z * (-1.38888888888741095749e-03 +
                             z * (2.48015872894767294178e-05 +
                                  z * (-2.75573143513906633035e-07 +
                                       z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1 - hz;
  const double cos_r = w + (((1 - w) - hz) + z * c);
  // The quadrant j mod 4: odd swaps sin and cos; sin changes sign in quadrants 2, 3, cos in 1, 2.
  const std::uint64_t n = int_bits(j);
  const bool odd = (n & 1) != 0;
  const std::uint64_t sin_sign = (n & 2) << 62, cos_sign = ((n + 1) & 2) << 62;
  const double s = select(odd, cos_r, sin_r), co = select(odd, sin_r, cos_r);
  return {std::bit_cast<double>(std::bit_cast<std::uint64_t>(s) ^ sin_sign),
          std::bit_cast<double>(std::bit_cast<std::uint64_t>(co) ^ cos_sign)};
}

inline double sin(double x) { return sincos(x).sin; }
inline double cos(double x) { return sincos(x).cos; }

/// arctan, any x (+-inf included): Cephes' atan.c, reduced to |x| <= 0.66 by
/// atan(x) = pi/4 + atan((x - 1) / (x + 1)) and atan(x) = pi/2 - atan(1 / x).
inline double atan(double x) {
  using namespace detail;
  constexpr double tan_3pi_8 = 2.41421356237309504880, pio2 = 1.57079632679489661923,
                   pio4 = 7.85398163397448309616e-01, more_bits = 6.123233995736765886130e-17;
  const std::uint64_t sign = std::bit_cast<std::uint64_t>(x) & 0x8000000000000000ULL;
  const double a = std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ sign);  // |x|
  const bool big = a > tan_3pi_8, mid = !big && a > 0.66;
  const double num = select(big, -1.0, select(mid, a - 1, a));
  const double den = select(big, a, select(mid, a + 1, 1.0));
  const double t = num / den, z = t * t;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) * z - 1.228866684490136173410e+02) * z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) * z + 4.853903996359136964868e+02) * z +
                   1.945506571482613964425e+02;
  const double base = select(big, pio2, select(mid, pio4, 0.0));
  const double tail = select(big, more_bits, select(mid, 0.5 * more_bits, 0.0));
  const double y = base + ((t * (z * p / q) + t) + tail);
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(y) ^ sign);
}

/// The angle of (x, y) in (-pi, pi], as std::atan2 for finite arguments not both 0 (atan2(0, 0)
/// gives 0 here).
inline double atan2(double y, double x) {
  using namespace detail;
  constexpr double pi = 3.14159265358979323846;
  const double r = select(x == 0, 0.0, atan(y / select(x == 0, 1.0, x)));
  const double half = std::bit_cast<double>(std::bit_cast<std::uint64_t>(pi / 2) |
                                            (std::bit_cast<std::uint64_t>(y) & 0x8000000000000000ULL));
  const double turn = select(y < 0, -pi, pi);
  return select(x == 0, select(y == 0, 0.0, half), select(x < 0, r + turn, r));
}

}  // namespace brdfbake::fixed
