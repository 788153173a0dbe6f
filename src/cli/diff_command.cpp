// SPDX-License-Identifier: MIT
// `brdfbake diff GOLDEN NEW`: files or directories against their golden copies.
#include <iostream>

#include "commands.h"

namespace brdfbake::cli {

void add_tolerance_options(CLI::App* cmd, DiffTolerance& t) {
  cmd->add_option_function<double>("--abs-tol", [&t](double v) { t.abs = v; }, "Absolute tolerance")->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--rel-tol", [&t](double v) { t.rel = v; }, "Relative tolerance")->check(CLI::NonNegativeNumber);
  cmd->add_option_function<int64_t>("--ulps", [&t](int64_t v) { t.ulps = v; }, "Tolerance in units in the last place of the storage precision")
      ->check(CLI::NonNegativeNumber);
}

int report_diff(const PathDiff& d, bool json) {
  std::cout << (json ? diff_json(d).dump(2) + "\n" : diff_text(d));
  return d.equal() ? 0 : 1;
}

int run_diff(const DiffCommand& o) {
  const PathDiff d = diff_paths(o.golden, o.candidate, o.tolerance);
  if (!o.heatmap.empty()) {
    if (d.tables.size() != 1 || !d.tables[0].mismatches.empty()) {
      throw UsageError("--heatmap " + o.heatmap + ": needs one pair of tables of the same shape");
    }
    write_diff_heatmap(d.tables[0], o.heatmap);
  }
  return report_diff(d, o.json);
}

}  // namespace brdfbake::cli
