// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>

namespace brdfbake {

/// Values of a set of integrals and their error estimates, channel by channel.
template <int N>
struct Estimate {
  std::array<double, N> value{};
  std::array<double, N> error{};
};

/// The error of the finest of three rules of rising order, from their differences d_fine =
/// |Q_fine - Q_mid| and d_mid = |Q_mid - Q_coarse|, for rules that converge geometrically at equal
/// steps of order (Gauss-Legendre on an integrand analytic about its panels): each step multiplies
/// the error by about r = d_fine / d_mid, so Q_fine errs by about d_fine r. Twice that, since r
/// is itself estimated; and d_fine alone (what Q_mid errs by, a bound for Q_fine) where the
/// differences do not yet contract by 2 per step, or d_mid is within `noise` (rounding) of 0.
inline double geometric_error(double d_fine, double d_mid, double noise) {
  if (!(d_mid > noise) || 2 * d_fine > d_mid) return d_fine;
  return std::min(d_fine, 2 * d_fine * (d_fine / d_mid));
}

}  // namespace brdfbake
