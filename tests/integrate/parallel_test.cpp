// SPDX-License-Identifier: MIT
// parallel_items: the calling thread works alone for its first ~3 ms, then the rest goes to the
// oneTBB module's workers; every item runs exactly once, an item's exception reaches the caller,
// and a one-thread limit keeps everything on the calling thread.
#include "brdfbake/integrate/parallel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace brdfbake {
namespace {

/// Runs `count` items of `ms` milliseconds each; returns how often each ran and the threads used.
struct Record {
  std::vector<int> runs;
  std::set<std::thread::id> threads;
};

Record run_items(int count, int ms) {
  Record r;
  r.runs.assign(count, 0);
  std::mutex lock;
  parallel_items(count, [&](int i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    std::lock_guard<std::mutex> guard(lock);
    ++r.runs[i];
    r.threads.insert(std::this_thread::get_id());
  }, {});
  return r;
}

// First in the file: once a process has started the pool, later runs share from their first item
// (ctest runs each test in a process of its own).
TEST(ParallelItems, ShortWorkStaysOnTheCallingThread) {
  const Record r = run_items(3, 0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.runs[i], 1) << i;
  EXPECT_EQ(r.threads, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ParallelItems, WorkLongerThanThePoolsStartGoesToTheWorkersEachItemOnce) {
  if (worker_count() < 2) GTEST_SKIP() << "one core";
  // ~400 ms of work: far past the 3 ms the caller works alone and the pool's start, which took
  // over 80 ms under AddressSanitizer on a loaded CI machine (with 40 items the caller had done
  // them all by then).
  const Record r = run_items(400, 1);
  for (int i = 0; i < 400; ++i) EXPECT_EQ(r.runs[i], 1) << i;
  EXPECT_GE(r.threads.size(), 2u);
  const Record again = run_items(3, 0);  // the pool runs now: even short work is shared at once
  for (int i = 0; i < 3; ++i) EXPECT_EQ(again.runs[i], 1) << i;
}

TEST(ParallelItems, AOneThreadLimitKeepsEverythingOnTheCallingThread) {
  const WorkerLimit one(1);
  EXPECT_EQ(worker_count(), 1);
  const Record r = run_items(10, 1);
  EXPECT_EQ(r.threads, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ParallelItems, AnItemsExceptionOnAWorkerReachesTheCaller) {
  if (worker_count() < 2) GTEST_SKIP() << "one core";
  const auto throwing = [](int i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (i == 29) throw std::runtime_error("item 29");
  };
  try {
    parallel_items(40, throwing, {});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 29");
  }
}

}  // namespace
}  // namespace brdfbake
