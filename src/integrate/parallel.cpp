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
#include <thread>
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

/// How long the calling thread works alone before it starts the pool: about what loading the
/// module and starting oneTBB's threads costs (~2 ms measured for a 2x2 bake), so that a table
/// done sooner never starts them. Usually the pace of the first items tells sooner (a 128 x 128 DFG
/// after its first column). Which thread runs an item changes no value (see parallel.h).
constexpr std::chrono::microseconds serial_start{3000};

/// The pool, started on a thread of its own: loading the module, oneTBB and its allocator library
/// and starting the workers took 3-8 ms of a default-recipe bake's wall time when the calling
/// thread waited for it; it keeps baking instead and hands over once the pool is up. Started at
/// most once per process, and always joined by what started it (the parallel_items call, or an
/// EarlyPoolStart), so no thread outlives the work that needed it.
class PoolStart {
 public:
  /// Starts loading (once); true once the pool is up (or the module is missing).
  bool ready() {
    std::call_once(started_, [this] {
      begun_ = true;
      loader_ = std::thread([this] {
        const LoadedModule<brdfbake_parallel_module>& pool = loaded_module<brdfbake_parallel_module>(parallel_spec);
        if (pool.table) pool.table->run(0, 64, thread_cap, [](void*, int) {}, nullptr);  // starts the workers
        table_ = pool.table;
        up_ = true;
      });
    });
    return up_;
  }
  bool begun() const { return begun_; }
  ~PoolStart() {  // never joinable here: its starter (a parallel_items call, an EarlyPoolStart) joined it
    if (loader_.joinable()) loader_.join();
  }
  /// Joins the loader (waiting for it if need be): the module's table, or nullptr if there is none
  /// or no start has begun.
  const brdfbake_parallel_module* join() {
    std::lock_guard<std::mutex> guard(lock_);
    if (loader_.joinable()) loader_.join();
    return table_;
  }

 private:
  std::once_flag started_;
  std::atomic<bool> begun_{false}, up_{false};
  std::mutex lock_;
  std::thread loader_;
  const brdfbake_parallel_module* table_ = nullptr;
};

PoolStart pool_start;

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
  // Whatever happens (an item may throw), a loader this call may have started is joined before it
  // returns.
  struct JoinLoader {
    ~JoinLoader() { pool_start.join(); }
  } join_loader;
  int k = 0;
  for (; k < count && !stop_requested(); ++k) {
    if (may_share && (pool_start.begun() || k > 0)) {
      // Start the pool once the items done so far say the run would outlast serial_start (or it
      // has), and hand over as soon as it is up.
      const auto elapsed = std::chrono::steady_clock::now() - start;
      const bool long_run = pool_start.begun() || elapsed > serial_start || elapsed / k * count > serial_start;
      if (long_run && pool_start.ready()) break;
    }
    run(k);
  }
  const brdfbake_parallel_module* pool = pool_start.join();
  if (k < count && !stop_requested()) {
    if (!pool) {  // no module (not installed): the calling thread does the rest
      for (; k < count && !stop_requested(); ++k) run(k);
    } else {
      ModuleRun r{run};
      pool->run(k, count, thread_cap, ModuleRun::body, &r);
      if (r.failure) std::rethrow_exception(r.failure);
    }
  }
  throw_if_stopped();
}

EarlyPoolStart::EarlyPoolStart(bool worth) {
  if (worth && !serial_only && worker_count() > 1) pool_start.ready();
}

EarlyPoolStart::~EarlyPoolStart() { pool_start.join(); }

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
