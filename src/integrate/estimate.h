// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace brdfbake {

/// Values of a set of integrals and their error estimates, channel by channel.
template <int N>
struct Estimate {
  std::array<double, N> value{};
  std::array<double, N> error{};
};

/// Whether the differences d_fine = |Q_fine - Q_mid| and d_mid = |Q_mid - Q_coarse| of three rules
/// of rising order contract by at least 2 per step, with d_mid above `noise` (rounding).
inline bool contracting(double d_fine, double d_mid, double noise) { return d_mid > noise && !(2 * d_fine > d_mid); }

/// The error of the finest of three rules of rising order, from their differences d_fine =
/// |Q_fine - Q_mid| and d_mid = |Q_mid - Q_coarse|, for rules that converge geometrically at equal
/// steps of order (Gauss-Legendre on an integrand analytic about its panels): each step multiplies
/// the error by about r = d_fine / d_mid, so Q_fine errs by about d_fine r. Twice that, since r
/// is itself estimated; and d_fine alone (what Q_mid errs by, a bound for Q_fine) where the
/// differences do not yet contract by 2 per step, or d_mid is within `noise` (rounding) of 0.
inline double geometric_error(double d_fine, double d_mid, double noise) {
  if (!contracting(d_fine, d_mid, noise)) return d_fine;
  return std::min(d_fine, 2 * d_fine * (d_fine / d_mid));
}

/// geometric_error at half the contraction rate and with the factor 8: 8 d_fine sqrt(d_fine /
/// d_mid), never above d_fine, for rules that are not yet converging at their asymptotic rate
/// (low orders, panels graded to a non-smooth point, which converge algebraically). Sheen's
/// estimate; the factor is calibrated there (kinds/sheen.cpp).
inline double half_rate_error(double d_fine, double d_mid, double noise) {
  if (!contracting(d_fine, d_mid, noise)) return d_fine;
  return std::min(d_fine, 8 * d_fine * std::sqrt(d_fine / d_mid));
}

}  // namespace brdfbake
