// SPDX-License-Identifier: MIT
// The errors method = "auto" expects of the kinds that have no measured ladder of their own.
#pragma once

#include "brdfbake/integrate/level.h"

namespace brdfbake {

/// The max estimate of the half-vector rule on the 128 x 128 DFG table at each level
/// (integrate/half_vector_quadrature.cpp): what dfg and energy reach, and what the kinds with no
/// measured ladder (diffuse, favg) are assumed to.
const PerLevel<double>& dfg_expected_error();

}  // namespace brdfbake
