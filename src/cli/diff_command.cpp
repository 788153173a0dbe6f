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

void add_mapping_options(CLI::App* cmd, CandidateMapping& m) {
  cmd->add_option("--channels", m.channels,
                  "NEW file only: pick and order its channels, by the file's names, letters R,G,B,A or indices (--channels R,G)")
      ->delimiter(',')
      ->type_name("C,C,...");
  cmd->add_flag("--transpose", m.transpose, "NEW file only: swap its x and y axes (after --channels)");
  cmd->add_flag("--flip-y", m.flip_y, "NEW file only: reverse its rows (after --transpose)");
  cmd->add_flag("--srgb", m.srgb,
                "NEW file only: decode its values through the sRGB EOTF (a LUT stored sRGB-encoded by mistake); the rounding allowance follows the curve. "
                "All four apply to every pair of a directory diff");
}

int report_diff(const PathDiff& d, bool json) {
  std::cout << (json ? diff_json(d).dump(2) + "\n" : diff_text(d));
  return d.equal() ? 0 : 1;
}

int run_diff(const DiffCommand& o) {
  if (!o.heatmap.empty()) image_module("diff --heatmap");  // without the module: exit 2 before any work
  const PathDiff d = diff_paths(o.golden, o.candidate, o.tolerance, o.mapping);
  if (!o.heatmap.empty()) {
    if (d.tables.size() != 1 || !d.tables[0].mismatches.empty()) {
      throw UsageError("--heatmap " + o.heatmap + ": needs one pair of tables of the same shape");
    }
    write_diff_heatmap(d.tables[0], o.heatmap);
  }
  return report_diff(d, o.json);
}

}  // namespace brdfbake::cli
