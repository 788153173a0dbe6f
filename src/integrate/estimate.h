// SPDX-License-Identifier: MIT
#pragma once

#include <array>

namespace brdfbake {

/// Values of a set of integrals and their error estimates, channel by channel.
template <int N>
struct Estimate {
  std::array<double, N> value{};
  std::array<double, N> error{};
};

}  // namespace brdfbake
