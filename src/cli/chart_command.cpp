// SPDX-License-Identifier: MIT
// `brdfbake chart`: speed against accuracy for every method, as CSV and (python3) a plot.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>


#include "chart/tradeoff.h"
#include "platform/cancel.h"
#include "platform/atomic_file.h"
#include "brdfbake/pipeline.h"
#include "brdfbake/recipe/presets.h"
#include "platform/install_location.h"
#include "commands.h"

extern char** environ;

namespace brdfbake::cli {

namespace {

/// The script that draws the chart: $BRDFBAKE_CHART_SCRIPT, else an installed binary's own
/// PREFIX/share/brdfbake/scripts/chart.py, else the source tree's (a build-tree binary).
std::string chart_script() {
  const char* env = std::getenv("BRDFBAKE_CHART_SCRIPT");
  if (env && *env) return env;
  const std::string installed = installed_data_directory(executable_path());
  if (!installed.empty()) return installed + "/scripts/chart.py";
  return BRDFBAKE_CHART_SCRIPT;
}

/// Debian's own interpreter, where apt installs matplotlib, even if another python3 comes first.
std::string python() { return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3"; }

/// What `argv` (searched in PATH, no shell: every argument reaches the program as it is) ended
/// with: "" for exit 0, else what went wrong. A stop request (SIGINT, SIGTERM) is passed on to
/// the program, and then thrown as Interrupted once it has ended.
std::string run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ); e != 0) {
    return "cannot start " + argv[0] + ": " + std::strerror(e);
  }
  int status = 0;
  bool passed_on = false;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return std::string("waiting for ") + argv[0] + ": " + std::strerror(errno);
    if (stop_requested() && !passed_on) {
      kill(pid, stop_requested());
      passed_on = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw_if_stopped();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return WIFEXITED(status) ? argv[0] + " exited with " + std::to_string(WEXITSTATUS(status))
                           : argv[0] + " was killed by signal " + std::to_string(WTERMSIG(status));
}

}  // namespace

int run_chart(const ChartCommand& o) {
  const auto threads = thread_limit(o.threads);
  ChartOptions options;
  options.quick = o.quick;
  options.repeats = o.repeats > 0 ? o.repeats : default_repeats(o.quick);
  options.budget_ms = o.budget_ms;
  if (!o.quiet) options.log = [](const std::string& m) { std::cerr << "brdfbake chart: " << m << "\n"; };
  const ChartSetup setup{this_machine(), worker_count(), o.quick, options.repeats};
  const ChartResult r = run_chart(options);
  ensure_directory(o.output_dir);
  write_text_file(o.output_dir + "/tradeoff.csv", tradeoff_csv(r.points, setup));
  for (const ErrorMap& m : r.maps) write_text_file(o.output_dir + "/" + file_stem(m) + ".csv", error_map_csv(m));
  std::cout << tradeoff_summary(r.points, setup) << "\n" << r.comparison;
  if (!o.plot) return 0;
  const std::vector<std::string> command = {python(), chart_script(), o.output_dir};
  if (!o.quiet) std::cerr << "brdfbake chart: drawing with " << command[0] << " " << command[1] << "\n";
  if (const std::string failed = run_program(command); !failed.empty()) {
    throw UsageError("drawing the chart failed (" + failed + "): python3 with matplotlib is needed; the CSV is in " +
                     o.output_dir);
  }
  if (!o.quiet) std::cerr << "brdfbake chart: wrote " << o.output_dir << "/tradeoff.{csv,png,svg} and heatmaps\n";
  return 0;
}

}  // namespace brdfbake::cli
