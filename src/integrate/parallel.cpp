// SPDX-License-Identifier: MIT
#include "brdfbake/integrate/parallel.h"

#include "platform/cancel.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <vector>

namespace brdfbake {

namespace {

/// Set by a WorkerLimit of one thread: parallel_items runs everything inline.
std::atomic<bool> serial_only{false};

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

}  // namespace

void parallel_items(int count, const std::function<void(int)>& item, const ProgressFn& progress,
                    const std::function<double(int)>& weight) {
  std::vector<double> w(count, 1.0);
  double total = 0;
  for (int i = 0; i < count; ++i) total += w[i] = weight ? weight(i) : 1.0;
  std::mutex lock;
  double done = 0;
  const int64_t stride = spread_stride(count);
  auto run = [&](int k) {
    const int i = static_cast<int>(k * stride % count);
    item(i);
    if (progress) {
      std::lock_guard<std::mutex> guard(lock);
      done += w[i];
      progress(total > 0 ? done / total : 1.0);
    }
  };
  // One worker allowed (-j 1) or one item: the calling thread does them, and TBB's pool (its
  // threads, its allocator library) is never started, a third of a small bake's start-up.
  if (count <= 1 || serial_only || tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == 1) {
    for (int k = 0; k < count && !stop_requested(); ++k) run(k);
  } else {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, count, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k != r.end(); ++k) {
            if (stop_requested()) return;  // the remaining items are skipped; see below
            run(k);
          }
        },
        tbb::simple_partitioner());
  }
  throw_if_stopped();
}

int worker_count() {
  if (serial_only) return 1;
  return static_cast<int>(std::min<size_t>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism),
                                           static_cast<size_t>(tbb::this_task_arena::max_concurrency())));
}

struct WorkerLimit::Tbb {
  tbb::global_control control;
};

WorkerLimit::WorkerLimit(int threads) : serial_before_(serial_only) {
  if (threads == 1) serial_only = true;
  else if (threads > 1) tbb_ = std::make_unique<Tbb>(Tbb{{tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads)}});
}

WorkerLimit::~WorkerLimit() { serial_only = serial_before_; }

}  // namespace brdfbake
