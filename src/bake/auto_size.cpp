// SPDX-License-Identifier: MIT
#include "tables/auto_size.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "brdfbake/tables/bake.h"

namespace brdfbake {

namespace {

/// Texel-space coordinate and clamped neighbours along one axis.
struct Tap {
  int i0, i1;
  double f;
};
Tap tap(const Axis& a, double x) {
  const double s = a.texture_coordinate(x);  // a flipped axis is stored in reverse (axis.h)
  const double u = a.grid == Grid::texel_center ? s * a.size - 0.5 : s * (a.size - 1);
  const double fl = std::floor(u);
  const int i = static_cast<int>(fl);
  return {std::clamp(i, 0, a.size - 1), std::clamp(i + 1, 0, a.size - 1), u - fl};
}

}  // namespace

double lookup(const Table& t, int c, double x, double y, Precision storage) {
  const Tap tx = tap(t.axes[0], x);
  auto v = [&](int i, int j) { return stored_value(t.at(i, j, c), storage); };
  if (t.axes.size() == 1) return (1 - tx.f) * v(tx.i0, 0) + tx.f * v(tx.i1, 0);
  const Tap ty = tap(t.axes[1], y);
  const double lo = (1 - tx.f) * v(tx.i0, ty.i0) + tx.f * v(tx.i1, ty.i0);
  const double hi = (1 - tx.f) * v(tx.i0, ty.i1) + tx.f * v(tx.i1, ty.i1);
  return (1 - ty.f) * lo + ty.f * hi;
}

namespace {

/// True if x lies between the first and the last sample of the axis (no clamping), in either order.
bool interpolated(const Axis& a, double x) {
  const double first = a.coordinate(0), last = a.coordinate(a.size - 1);
  return x >= std::min(first, last) && x <= std::max(first, last);
}

}  // namespace

LookupError lookup_error(const Table& t, const Table& truth, Precision storage, double min_nov) {
  LookupError e;
  const bool two_d = t.axes.size() > 1;
  for (int j = 0; j < truth.height(); ++j) {
    const double y = two_d ? truth.axes[1].coordinate(j) : 0;
    bool inside_y = !two_d || interpolated(t.axes[1], y);
    for (int i = 0; i < truth.width(); ++i) {
      const double x = truth.axes[0].coordinate(i);
      const bool grazing = two_d && truth.axes[0].parameter == "mu" && truth.axes[0].parameter_at(i) < min_nov;
      const bool inside = inside_y && interpolated(t.axes[0], x) && !grazing;
      for (int c = 0; c < t.channel_count(); ++c) {
        const double v = truth.at(i, j, c);
        const double d = std::abs(lookup(t, c, x, y, storage) - v) / std::max(1.0, std::abs(v));
        e.everywhere = std::max(e.everywhere, d);
        if (inside) e.inside = std::max(e.inside, d);
      }
    }
  }
  return e;
}

namespace {

std::string size_text(const std::vector<int>& size) {
  std::string s;
  for (int n : size) {
    if (!s.empty()) s += 'x';
    s += std::to_string(n);
  }
  return s;
}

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
