// SPDX-License-Identifier: MIT
// The machine a chart was timed on, as the chart states it: the CPU model and its logical CPUs.
#pragma once

#include <string>

namespace brdfbake {

struct Machine {
  std::string cpu = "unknown CPU";  ///< /proc/cpuinfo's first "model name"
  int cpus = 0;                     ///< logical CPUs: its "processor" entries
};

/// The machine /proc/cpuinfo's text describes (x86 and most others name "model name"; without
/// one the CPU stays "unknown CPU").
Machine machine_from_cpuinfo(const std::string& cpuinfo);

/// This machine, from /proc/cpuinfo; without it (not Linux, unreadable), "unknown CPU" and
/// std::thread::hardware_concurrency().
Machine this_machine();

}  // namespace brdfbake
