// SPDX-License-Identifier: MIT
// Independent work items run in parallel with oneTBB. Each item writes only its own outputs
// and computes them in a fixed order, so results are identical for any thread count.
#pragma once

#include <atomic>
#include <functional>

namespace brdfbake {

/// Receives the fraction of the work done so far; called from worker threads, at most once per
/// finished item.
using ProgressFn = std::function<void(double fraction)>;

/// Runs item(i) for i in [0, count), each item as its own task (items may differ a lot in cost),
/// in a spread order (a stride through [0, count), so that progress samples the whole table),
/// reporting progress after each item. `weight(i)` (optional) is the relative cost of item i,
/// for a smoother progress line. Throws Interrupted (integrate/cancel.h) if a stop was requested:
/// the items not started are skipped, and an item may throw it itself (its loops check per texel).
void parallel_items(int count, const std::function<void(int)>& item, const ProgressFn& progress,
                    const std::function<double(int)>& weight = {});

}  // namespace brdfbake
