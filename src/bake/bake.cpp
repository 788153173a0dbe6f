// SPDX-License-Identifier: MIT
#include "brdfbake/tables/bake.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "bake/combine.h"
#include "bake/stated_lookup_error.h"
#include "tables/auto_size.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {

namespace {

/// Bakes at the job's method (quadrature or mc) through the kind; a kind without a Monte Carlo
/// estimator refuses one here, the same for every kind (the recipe refuses it before).
Table bake_kind(const Job& job, const ProgressFn& progress) {
  if (job.method == Method::mc && !job.kind->monte_carlo) {
    throw std::invalid_argument("table '" + job.name + "': kind " + std::string(job.kind->name) +
                                " has no Monte Carlo estimator: use method = \"quadrature\" or \"auto\"");
  }
  return job.kind->bake(job, progress);
}

/// The engine layout keys the kind must honour through job_mu_axis() / job_roughness_axis():
/// a kind that built its axes otherwise computed the plain grid, and the file would not say the truth.
void check_engine_axes(const Job& spec, const Table& t) {
  if (t.dimensions() < 2) return;
  const bool clamp_ok = spec.min_mu == 0 || t.axes[0].min_x == spec.min_mu;
  const bool shift_ok = !spec.compat_shipped || t.axes[1].shift == 1;
  if (clamp_ok && shift_ok) return;
  throw InternalError("kind " + std::string(spec.kind->name) + " does not honour " + (clamp_ok ? "compat_shipped" : "min_mu") +
                      " yet: its file must build the axes with job_mu_axis(job) and job_roughness_axis(job, size)");
}

/// flip_y: the rows in reverse order, row 0 the highest y (engines that sample 1 - roughness, or
/// upload with a bottom-left origin); the y axis says so (Axis::flipped).
Table flipped_rows(const Table& t) {
  Table out = t;
  out.axes[1].flipped = !t.axes[1].flipped;
  const size_t row = static_cast<size_t>(t.width()) * t.channel_count();
  for (int z = 0; z < t.depth(); ++z) {
    for (int y = 0; y < t.height(); ++y) {
      const size_t from = t.index(0, y, z, 0), to = out.index(0, t.height() - 1 - y, z, 0);
      std::copy_n(t.values.begin() + from, row, out.values.begin() + to);
      std::copy_n(t.error.begin() + from, row, out.error.begin() + to);
    }
  }
  return out;
}

/// unorm storage: values a hair outside [0, 1] are stored as 0 or 1 and the file says so; values
/// further out are refused (unorm_clamp_note).
void note_unorm_clamps(Table& t) {
  if (const std::string note = unorm_clamp_note(t); !note.empty()) t.attributes.push_back({"unorm_clamped", note});
}

}  // namespace

void check_bounds(const Table& t, const Job& spec) {
  const int n = t.channel_count();
  std::vector<double> bound(n);
  // Monte Carlo values scatter past the bound by their noise, which their estimate states.
  for (int c = 0; c < n; ++c) bound[c] = spec.method == Method::mc ? INFINITY : spec.kind->upper_bound(spec, t.channels[c].name);
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i], e = t.error[i];
    const double top = bound[i % n] + (std::isfinite(e) ? e : 0) + 1e-12;
    if (std::isfinite(v) && v >= 0 && v <= top && !std::isnan(e) && e >= 0) continue;
    throw InternalError("table '" + t.name + "': channel " + t.channels[i % n].name + " at texel (" + t.texel_label(i / n) + ") is " +
                        format_number(v) + " (error estimate " + format_number(e) + "), outside [0, " +
                        format_number(bound[i % n]) + "]");
  }
}

/// method = "auto": the cheapest quadrature level whose measured error (the kind's ladder, or the
/// model's where it has its own: Beckmann reflection) meets the tolerance, then up the ladder until
/// the table's own estimate does, skipping the levels not expected to be more accurate than the one
/// that fell short (sheen's medium is its coarse rule, Beckmann's draft and coarse are fine's:
/// baking one again would state the same estimate). The chart (`brdfbake chart`) measures the
/// other methods too: none reaches 1e-3 as cheaply as the cheapest level, so the ladder is where
/// the cheapest sufficient method lies.
Table bake_automatic(const Job& spec, const ProgressFn& progress) {
  const double tolerance = spec.effective_tolerance();
  const PerLevel<double>* model = spec.kind->model_expected_error ? spec.kind->model_expected_error(spec) : nullptr;
  const PerLevel<double>& expected = model ? *model : spec.kind->expected_error;
  size_t first = 0;
  while (first + 1 < level_count && expected[all_levels[first]] > tolerance) ++first;
  std::string tried;
  for (size_t i = first;;) {
    const Level level = all_levels[i];
    Job s = spec;
    s.method = Method::quadrature;
    s.quadrature_level = level;
    Table t = bake_kind(s, progress);
    const bool met = t.max_error() <= tolerance;
    tried += (tried.empty() ? "" : ", ") + name(level) + " (" + format_number(t.max_error(), 3) + ")";
    if (met || i + 1 == level_count) {
      t.method = "auto:" + name(level);
      t.attributes.push_back({"auto", "method = auto, tolerance " + format_number(tolerance, 3) + ": chose quadrature level " +
                                          name(level) + "; tried " + tried});
      if (!met) t.warnings.push_back("the error estimate " + format_number(t.max_error(), 3) + " exceeds the tolerance " + format_number(tolerance, 3));
      return t;
    }
    do ++i;
    while (i + 1 < level_count && expected[all_levels[i]] >= expected[level]);
  }
}

namespace {

Table bake_single(const Job& spec, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  Table t = spec.method == Method::automatic ? bake_automatic(spec, progress) : bake_kind(spec, progress);
  check_engine_axes(spec, t);
  if (spec.transposed) t = transposed(t);  // Cycles indexes its tables [mu][sqrt(alpha)], x = sqrt(alpha) fastest
  if (spec.flip_y) t = flipped_rows(t);
  t.integration_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  check_bounds(t, spec);
  const Attributes model = spec.kind->model_attributes(spec);
  t.attributes.insert(t.attributes.begin(), model.begin(), model.end());
  return t;
}

}  // namespace

namespace {

/// What every table carries from its recipe entry beyond its values: storage and provenance.
void finish_output(Table& t, const TableOutput& job) {
  t.ktx2_components = job.ktx2_components;
  t.ktx2_2d = job.ktx2_2d;
  note_unorm_clamps(t);
  t.attributes.push_back({"recipe_entry", job.recipe_entry});
}

}  // namespace

Table bake(const Job& job, const ProgressFn& progress) {
  if (job.auto_size) return bake_auto_size(job, progress);  // its trials' bakes finish them
  Table t = bake_single(job, progress);
  t.storage = job.precision;
  if (ships_lookup_code(job)) state_lookup_error(t, job, progress);
  finish_output(t, job);
  return t;
}

Table bake(const CombinedJob& job, const ProgressFn& progress) {
  Table t = bake_combined(job, progress);
  if (ships_lookup_code(job)) state_lookup_error(t, job, progress);
  finish_output(t, job);
  return t;
}

Table bake(const TableJob& job, const ProgressFn& progress) {
  return std::visit([&](const auto& j) { return bake(j, progress); }, job);
}

}  // namespace brdfbake
