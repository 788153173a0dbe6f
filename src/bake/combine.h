// SPDX-License-Identifier: MIT
// Multi-channel tables: channels of several kinds in one texture, as engines pack them (Filament's
// R = B, G = E, B = cloth; Frostbite's A, B, Disney diffuse; MaterialX's A, B, sheen).
#pragma once

#include "brdfbake/integrate/parallel.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Bakes every distinct source job of `job` once (through bake(); sources with same_values()
/// are one), picks each source's channel in order, carries its values and error estimates bit
/// for bit, and records for every channel which kind, options and method produced it
/// (`source.NAME` and `source.NAME.KEY` attributes). The table's kind is "combined".
Table bake_combined(const CombinedJob& job, const ProgressFn& progress = {});

}  // namespace brdfbake
