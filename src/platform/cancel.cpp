// SPDX-License-Identifier: MIT
#include "platform/cancel.h"

#include <atomic>

namespace brdfbake {

namespace {
// The one piece of process state: a signal handler can reach nothing else.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "request_stop must be async-signal-safe");
}  // namespace

void request_stop(int signal) noexcept {
  int none = 0;
  stop_signal.compare_exchange_strong(none, signal);
}

int stop_requested() noexcept { return stop_signal.load(); }

void throw_if_stopped() {
  if (const int s = stop_requested()) throw Interrupted(s);
}

}  // namespace brdfbake
