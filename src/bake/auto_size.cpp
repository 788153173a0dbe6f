// SPDX-License-Identifier: MIT
#include "tables/auto_size.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "bake/stated_lookup_error.h"
#include "brdfbake/tables/bake.h"

namespace brdfbake {

double lookup(const Table& t, int c, double x, double y, Precision storage) {
  const double at[2] = {x, y};
  return gpu_lookup(t, c, std::span(at, t.dimensions()), storage);
}

LookupError lookup_error(const Table& t, const Table& truth, Precision storage, double min_nov) {
  return measured_lookup_error(t, truth, storage, min_nov);
}

namespace {

/// The smallest power-of-two size (up to max_table_size) at which an error of `error` at `n` falls to
/// `tolerance`, where the error falls like 1/N^2 (bilinear interpolation of a smooth function).
int predicted_size(int n, double error, double tolerance) {
  const double needed = n * std::sqrt(error / tolerance);
  int m = n;
  while (m < max_table_size && m < needed) m *= 2;
  return m;
}

}  // namespace

std::string auto_size_note(const std::vector<int>& size, Precision storage, double error, double tolerance, bool last) {
  const int n = size.front();
  std::string s = size_text(size) + " " + name(storage) + ": lookup error " + format_number(error, 2);
  if (error <= tolerance) return s + " <= " + format_number(tolerance, 2) + ": chosen";
  s += " > " + format_number(tolerance, 2);
  if (last) return s + ": stopping here, the tolerance is not met";
  const int predicted = predicted_size(n, error, tolerance);
  std::vector<int> at(size.size(), predicted), next(size.size(), 2 * n);
  return s + "; falling like 1/N^2, about " + size_text(at) + " meets it; next " + size_text(next);
}

Table bake_auto_size(const Job& spec, const ProgressFn& progress, const AutoSizeObserver& observer) {
  const auto start = std::chrono::steady_clock::now();
  const bool one_d = spec.size.size() == 1;
  Job s = spec;
  s.auto_size = false;
  // The integration error must stay well inside the lookup budget.
  s.tolerance = std::min(spec.effective_tolerance(), spec.lookup_tolerance / 100);
  auto sized = [&](int n, Grid grid) {
    Job r = s;
    r.size = one_d ? std::vector<int>{n} : std::vector<int>{n, n};
    r.grid = grid;
    return r;
  };
  std::vector<double> history;
  for (int n = 4;; n *= 2) {
    const Job trial = sized(n, spec.grid), reference = sized(4 * n + 1, Grid::node);
    const auto reporter = [&](const std::string& stage) { return observer.stage ? observer.stage(stage) : progress; };
    Table t = bake(trial, reporter("trial " + size_text(trial.size)));
    const Table truth = bake(reference, reporter("reference " + size_text(reference.size) + " for " + size_text(trial.size)));
    // The lookups read the stored values: a precision key's own (a unorm quantum is in the
    // budget), or half where half meets the tolerance, else float.
    const LookupError as_half = lookup_error(t, truth, Precision::half, spec.lookup_min_nov);
    const bool half_ok = spec.auto_precision && as_half.inside <= spec.lookup_tolerance;
    const Precision chosen = spec.auto_precision ? (half_ok ? Precision::half : Precision::float32) : spec.precision;
    const LookupError err = chosen == Precision::half ? as_half : lookup_error(t, truth, chosen, spec.lookup_min_nov);
    // Stop where no larger size helps: from 64 on (before, the clamped edges cover much of the
    // table and the error need not fall), the error fell by less than a quarter over two doublings.
    const bool stalled = n >= 64 && err.inside > 0.75 * history[history.size() - 2];
    history.push_back(err.inside);
    const bool last = err.inside <= spec.lookup_tolerance || n == max_table_size || stalled;
    if (observer.log) observer.log(auto_size_note(trial.size, chosen, err.inside, spec.lookup_tolerance, last));
    if (last) {
      const std::string size = size_text(trial.size);
      t.attributes.push_back({"auto_size", "size = auto, lookup_tolerance " + format_number(spec.lookup_tolerance, 3) +
                                               ": chose " + size + " " + name(chosen) + "; bilinear lookup error " +
                                               format_number(err.inside, 3) + " where the GPU interpolates and NoV >= " +
                                               format_number(spec.lookup_min_nov, 3) + ", " + format_number(err.everywhere, 3) +
                                               " everywhere (clamped edges, grazing layer), at the texel centres, midpoints "
                                               "and quarter points"});
      t.attributes.push_back({"lookup_error", format_number(err.inside, 3)});
      t.attributes.push_back({"lookup_error_everywhere", format_number(err.everywhere, 3)});
      t.lookup_error = err.inside;
      t.storage = chosen;
      t.integration_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (err.inside > spec.lookup_tolerance) {
        t.warnings.push_back(std::string(stalled ? "the lookup error stopped falling at " + size : "no size up to " + std::to_string(max_table_size)) +
                             ": lookup_tolerance " + format_number(spec.lookup_tolerance, 3) + " is not met (lookup error " +
                             format_number(err.inside, 3) + ")");
      }
      return t;
    }
  }
}

}  // namespace brdfbake
