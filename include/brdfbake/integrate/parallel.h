// SPDX-License-Identifier: MIT
// Independent work items run in parallel with oneTBB (through brdfbake's oneTBB module, loaded
// when the work is worth sharing). Each item writes only its own outputs and computes them in a
// fixed order, so results are identical for any thread count.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

namespace brdfbake {

/// Receives the fraction of the work done so far; called from worker threads, at most once per
/// finished item.
using ProgressFn = std::function<void(double fraction)>;

/// Runs item(i) for i in [0, count), each item as its own task (items may differ a lot in cost),
/// in a spread order (a stride through [0, count), so that progress samples the whole table),
/// reporting progress after each item. The calling thread runs items alone until their pace says
/// the run would take longer than ~3 ms (what starting the pool costs), or for 3 ms at most;
/// what is left then goes to oneTBB's workers. `weight(i)` (optional) is the relative cost of item i,
/// for a smoother progress line. Throws Interrupted (integrate/cancel.h) if a stop was requested:
/// the items not started are skipped, and an item may throw it itself (its loops check per texel).
void parallel_items(int count, const std::function<void(int)>& item, const ProgressFn& progress,
                    const std::function<double(int)>& weight = {});

/// While alive, oneTBB's pool is starting on a thread of its own (if `worth` and more than one
/// worker is allowed), for a caller that knows that work worth sharing is coming (a bake of many
/// texels): the pool loads while the caller prepares, on a core that would idle. Its destructor
/// waits for the start to finish, so that no loader thread outlives the bake that started it (one
/// still starting oneTBB when a failed bake returned from main crashed in the static destructors).
class EarlyPoolStart {
 public:
  explicit EarlyPoolStart(bool worth);
  ~EarlyPoolStart();
  EarlyPoolStart(const EarlyPoolStart&) = delete;
  EarlyPoolStart& operator=(const EarlyPoolStart&) = delete;
};

/// How many workers parallel_items may use now: 1 under a one-thread limit, else the
/// WorkerLimit's count, at most the cores this process may run on.
int worker_count();

/// While alive, parallel_items uses at most `threads` workers (0: all cores, no limit). With one,
/// every item runs on the calling thread and oneTBB is never started (its pool and its allocator
/// library cost a small bake more than its texels); with more, each run's oneTBB arena has that
/// many threads.
class WorkerLimit {
 public:
  explicit WorkerLimit(int threads);
  ~WorkerLimit();
  WorkerLimit(const WorkerLimit&) = delete;
  WorkerLimit& operator=(const WorkerLimit&) = delete;

 private:
  bool serial_before_;
  int cap_before_;
};

}  // namespace brdfbake
