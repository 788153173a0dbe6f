// SPDX-License-Identifier: MIT
#include "chart/machine.h"

#include <sstream>
#include <thread>

#include "platform/input_file.h"

namespace brdfbake {

namespace {

/// "value" of a "key<tabs> : value" line, or "" if the line is not about `key`.
std::string field(const std::string& line, const std::string& key) {
  if (line.rfind(key, 0) != 0) return "";
  const size_t colon = line.find(':', key.size());
  if (colon == std::string::npos || line.find_first_not_of(" \t", key.size()) != colon) return "";
  const size_t start = line.find_first_not_of(" \t", colon + 1);
  return start == std::string::npos ? "" : line.substr(start, line.find_last_not_of(" \t\r") + 1 - start);
}

}  // namespace

Machine machine_from_cpuinfo(const std::string& cpuinfo) {
  Machine m;
  bool named = false;
  std::istringstream in(cpuinfo);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("processor", 0) == 0 && line.find(':') != std::string::npos) ++m.cpus;
    if (const std::string model = field(line, "model name"); !named && !model.empty()) m.cpu = model, named = true;
  }
  return m;
}

Machine this_machine() {
  Machine m;
  try {
    // A few KiB per logical CPU; 16 MiB holds thousands of them.
    m = machine_from_cpuinfo(read_input("/proc/cpuinfo", 16u << 20, "the CPU description"));
  } catch (const InputError&) {
    // The chart still runs: it says it does not know the machine.
  }
  if (m.cpus == 0) m.cpus = static_cast<int>(std::thread::hardware_concurrency());
  return m;
}

}  // namespace brdfbake
