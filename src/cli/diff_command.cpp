// SPDX-License-Identifier: MIT
// `brdfbake diff GOLDEN NEW`: files or directories against their golden copies.
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "platform/image_module.h"

namespace brdfbake::cli {

namespace {

/// A tolerance is a finite number >= 0 (strtod reads "nan" and "inf"; CLI11's own range check
/// printed its 309-digit bound). The message is short and names what was given.
CLI::Validator tolerance_value(bool integer) {
  return CLI::Validator(
      [integer](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        const bool whole = !s.empty() && *end == '\0';
        if (whole && std::isfinite(v) && v >= 0 && (!integer || v == std::floor(v))) return "";
        return "must be " + std::string(integer ? "a whole number" : "a finite number") + " >= 0, not '" + one_line(s) + "'";
      },
      integer ? "N>=0" : "X>=0");
}

}  // namespace

void add_tolerance_options(CLI::App* cmd, DiffTolerance& t) {
  cmd->add_option_function<double>("--abs-tol", [&t](double v) { t.abs = v; }, "Absolute tolerance")->check(tolerance_value(false));
  cmd->add_option_function<double>("--rel-tol", [&t](double v) { t.rel = v; }, "Relative tolerance")->check(tolerance_value(false));
  cmd->add_option_function<int64_t>("--ulps", [&t](int64_t v) { t.ulps = v; }, "Tolerance in units in the last place of the storage precision")
      ->check(tolerance_value(true));
  cmd->add_flag("--ignore-metadata", t.ignore_metadata,
                "Compare values by position only (dimensions, axis sizes and channel count must agree): for tables without brdfbake's attributes");
}

int report_diff(const PathDiff& d, bool json) {
  std::cout << (json ? diff_json(d).dump(2) + "\n" : diff_text(d));
  return d.equal() ? 0 : 1;
}

int run_diff(const DiffCommand& o) {
  if (!o.heatmap.empty()) image_module("diff --heatmap");  // without the module: exit 2 before any work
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
