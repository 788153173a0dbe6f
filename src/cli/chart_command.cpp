// SPDX-License-Identifier: MIT
// `brdfbake chart`: speed against accuracy for every method, as CSV and (python3) a plot.
#include <cstdlib>
#include <iostream>

#include "brdfbake/chart/tradeoff.h"
#include "brdfbake/io/atomic_file.h"
#include "commands.h"

namespace brdfbake::cli {

std::unique_ptr<tbb::global_control> thread_limit(int threads) {
  if (threads < 0) throw UsageError("-j must be >= 1");
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
}

int run_chart(const ChartCommand& o) {
  const auto threads = thread_limit(o.threads);
  ChartOptions options;
  options.quick = o.quick;
  options.budget_ms = o.budget_ms;
  if (!o.quiet) options.log = [](const std::string& m) { std::cerr << "brdfbake chart: " << m << "\n"; };
  const ChartResult r = run_chart(options);
  ensure_directory(o.output_dir);
  write_text_file(o.output_dir + "/tradeoff.csv", tradeoff_csv(r.points));
  for (const ErrorMap& m : r.maps) write_text_file(o.output_dir + "/" + file_stem(m) + ".csv", error_map_csv(m));
  std::cout << tradeoff_summary(r.points) << "\n" << r.comparison;
  if (!o.plot) return 0;
  const char* env = std::getenv("BRDFBAKE_CHART_SCRIPT");
  const std::string script = env && *env ? env : BRDFBAKE_CHART_SCRIPT;
  // Debian's own interpreter, where apt installs matplotlib, even if another python3 comes first.
  const std::string python = std::system("test -x /usr/bin/python3") == 0 ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + script + "' '" + o.output_dir + "'";
  if (std::system(command.c_str()) != 0) {
    throw UsageError("drawing the chart failed (" + command + "): python3 with matplotlib is needed; the CSV is in " +
                     o.output_dir);
  }
  if (!o.quiet) std::cerr << "brdfbake chart: wrote " << o.output_dir << "/tradeoff.{csv,png,svg} and heatmaps\n";
  return 0;
}

}  // namespace brdfbake::cli
