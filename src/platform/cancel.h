// SPDX-License-Identifier: MIT
// Stopping early (SIGINT, SIGTERM): a signal handler calls request_stop(); the work loops call
// throw_if_stopped() often enough that any command stops within a fraction of a second:
// parallel_items between items, the kinds' loops per texel, Monte Carlo per block of samples
// (integrate/monte_carlo.h), the readers per 64 KiB (io/input_file.h) and the writers between
// files. The bake unwinds, every AtomicFile removes its temporary, and nothing partial is left.
#pragma once

#include <stdexcept>
#include <string>

namespace brdfbake {

/// The bake was stopped by `signal`; the process should exit with 128 + signal.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int s) : std::runtime_error("interrupted by signal " + std::to_string(s)), signal(s) {}
  int signal;
};

/// Async-signal-safe: records the signal (the first one wins).
void request_stop(int signal) noexcept;

/// The signal recorded by request_stop, or 0.
int stop_requested() noexcept;

/// Throws Interrupted if a stop was requested.
void throw_if_stopped();

}  // namespace brdfbake
