// SPDX-License-Identifier: MIT
#include "brdfbake/integrate/parallel.h"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <numeric>
#include <vector>

#include "parallel_module/abi.h"
#include "platform/cancel.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

/// Set by a WorkerLimit of one thread: parallel_items runs everything inline.
std::atomic<bool> serial_only{false};
/// Set by a WorkerLimit of more than one thread: the most workers a run may use (0: all cores).
std::atomic<int> thread_cap{0};

constexpr ModuleSpec parallel_spec{"libbrdfbake_tbb.so", "BRDFBAKE_PARALLEL_MODULE", BRDFBAKE_BUILD_PARALLEL_MODULE,
                                   BRDFBAKE_PARALLEL_MODULE_SYMBOL, BRDFBAKE_PARALLEL_MODULE_ABI, "oneTBB", "libtbb-dev"};

/// How long the calling thread works alone before the rest of the items go to the pool: about what
/// loading the module and starting oneTBB's threads costs (~2 ms measured for a 2x2 bake), so that
/// a table done sooner never starts them, and one that is not loses at most this much of its
/// parallel time (usually one item's: the pace of the first items tells), once per process: after the first hand-over the pool is running, and later
/// tables share from their first item. Which thread runs an item changes no value (see parallel.h).
constexpr std::chrono::microseconds serial_start{3000};
std::atomic<bool> pool_running{false};

/// The stride of the order items run in: coprime with `count` and near count / golden ratio, so
/// that the items done at any moment sample every part of the table alike, and the ETA drawn from
/// them holds even where the cost varies along an axis (the smoothest rows of a glass table cost
/// ten times the roughest). Each item writes only its own texels: the order changes no value.
int64_t spread_stride(int count) {
  if (count < 3) return 1;
  int64_t s = std::max<int64_t>(1, std::llround(count * 0.6180339887498949));
  while (std::gcd(s, int64_t{count}) != 1) ++s;
  return s;
}

/// The cores this process may run on (its affinity mask), as oneTBB counts them.
int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  return std::max(1, CPU_COUNT(&set));
}

/// One run's items as the module calls them: the first exception an item throws is kept (none
/// may cross the module's C interface), and the items not yet started are then skipped.
struct ModuleRun {
  const std::function<void(int)>& run;
  std::mutex lock;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};

  static void body(void* self, int k) {
    auto& r = *static_cast<ModuleRun*>(self);
    if (r.failed || stop_requested()) return;  // the remaining items are skipped; see parallel_items
    try {
      r.run(k);
    } catch (...) {
      std::lock_guard<std::mutex> guard(r.lock);
      if (!r.failure) r.failure = std::current_exception();
      r.failed = true;
    }
  }
};

}  // namespace

void parallel_items(int count, const std::function<void(int)>& item, const ProgressFn& progress,
                    const std::function<double(int)>& weight) {
  std::vector<double> w(count, 1.0);
  double total = 0;
  for (int i = 0; i < count; ++i) total += w[i] = weight ? weight(i) : 1.0;
  std::mutex lock;
  double done = 0;
  const int64_t stride = spread_stride(count);
  const std::function<void(int)> run = [&](int k) {
    const int i = static_cast<int>(k * stride % count);
    item(i);
    if (progress) {
      std::lock_guard<std::mutex> guard(lock);
      done += w[i];
      progress(total > 0 ? done / total : 1.0);
    }
  };
  // The calling thread starts alone (serial_start); with one worker allowed (-j 1) it does
  // everything, and the module (its pool, its allocator library) is never loaded.
  const auto start = std::chrono::steady_clock::now();
  const bool may_share = !serial_only && worker_count() > 1;
  int k = 0;
  for (; k < count && !stop_requested() && !(may_share && pool_running); ++k) {
    // Hand over once the items done so far say the whole run would take longer than serial_start
    // (a 128 x 128 DFG after its first column), and in any case after serial_start.
    const auto elapsed = std::chrono::steady_clock::now() - start;
    if (may_share && k > 0 && (elapsed > serial_start || elapsed / k * count > serial_start)) break;
    run(k);
  }
  if (k < count && !stop_requested()) {
    const LoadedModule<brdfbake_parallel_module>& pool = loaded_module<brdfbake_parallel_module>(parallel_spec);
    if (!pool.table) {  // no module (not installed): the calling thread does the rest
      for (; k < count && !stop_requested(); ++k) run(k);
    } else {
      ModuleRun r{run};
      pool_running = true;
      pool.table->run(k, count, thread_cap, ModuleRun::body, &r);
      if (r.failure) std::rethrow_exception(r.failure);
    }
  }
  throw_if_stopped();
}

int worker_count() {
  if (serial_only) return 1;
  const int cores = available_cores();
  return thread_cap > 0 ? std::min<int>(thread_cap, cores) : cores;
}

WorkerLimit::WorkerLimit(int threads) : serial_before_(serial_only), cap_before_(thread_cap) {
  if (threads == 1) serial_only = true;
  else if (threads > 1) thread_cap = threads;
}

WorkerLimit::~WorkerLimit() { serial_only = serial_before_, thread_cap = cap_before_; }

}  // namespace brdfbake
