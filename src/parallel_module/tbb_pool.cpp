// SPDX-License-Identifier: MIT
// The oneTBB module (parallel_module/abi.h): one parallel_for per call, each index its own task
// (simple_partitioner, grain 1: items differ a lot in cost), in an arena of the caller's size.
#include "parallel_module/abi.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/version.h>

#include <string>

namespace {

void run(int first, int count, int max_threads, void (*body)(void*, int), void* context) {
  tbb::task_arena arena(max_threads > 0 ? max_threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(first, count, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k != r.end(); ++k) body(context, k);
        },
        tbb::simple_partitioner());
  });
}

const std::string library = "oneTBB " + std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR);

const brdfbake_parallel_module table{BRDFBAKE_PARALLEL_MODULE_ABI, library.c_str(), run};

}  // namespace

extern "C" __attribute__((visibility("default"))) const brdfbake_parallel_module* brdfbake_parallel_module_v1() { return &table; }
