// SPDX-License-Identifier: MIT
// The lookup argument of a stored sample, from the axis' own arithmetic (axis.cpp), not the
// shader generator's: the tests' reference for where the generated lookup must read.
#pragma once

#include <cmath>

#include "brdfbake/tables/axis.h"

namespace brdfbake::shader_test {

/// The shader argument of stored sample i: the plain grid's sample size-1-i on a flipped axis (the
/// shared contract), r = sqrt(alpha) on a roughness axis, the parameter itself otherwise.
inline double argument_of_sample(const Axis& a, int i) {
  Axis plain = a;
  plain.flipped = false;
  const double p = plain.parameter_at(a.flipped ? a.size - 1 - i : i);
  return a.parameter == "alpha" ? std::sqrt(p) : p;
}

}  // namespace brdfbake::shader_test
