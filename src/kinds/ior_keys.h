// SPDX-License-Identifier: MIT
// The IOR axis keys of the kinds tabulated over an index of refraction (favg, glass, glass_eavg).
#pragma once

#include "brdfbake/tables/job.h"
#include "tables/keys.h"

namespace brdfbake {

/// ior_mapping, ior_clamp and ior = [lo, hi] into job.ior: 0 < lo < hi, and lo >= 1 where
/// `at_least_one` (glass, whose side key chooses the direction) or the mapping is f0-sqrt.
void read_ior_axis(KeySource& keys, Job& job, bool at_least_one);

}  // namespace brdfbake
