// SPDX-License-Identifier: MIT
#include "brdfbake/tables/bake.h"

#include <chrono>
#include <cmath>
#include <string>

#include "brdfbake/tables/auto_size.h"
#include "brdfbake/tables/combine.h"
#include "brdfbake/tables/dfg.h"
#include "brdfbake/tables/diffuse.h"
#include "brdfbake/tables/energy.h"
#include "brdfbake/tables/favg.h"
#include "brdfbake/tables/g1.h"
#include "brdfbake/tables/glass.h"
#include "brdfbake/tables/ladder.h"
#include "brdfbake/tables/sheen.h"

namespace brdfbake {

namespace {

Table bake_kind(const TableSpec& spec, const ProgressFn& progress) {
  switch (spec.kind) {
    case TableKind::dfg: return bake_dfg(spec, progress);
    case TableKind::energy: return bake_energy(spec, progress);
    case TableKind::eavg: return bake_eavg(spec, progress);
    case TableKind::g1: return bake_g1(spec, progress);
    case TableKind::sheen: return bake_sheen(spec, progress);
    case TableKind::diffuse: return bake_diffuse(spec, progress);
    case TableKind::favg: return bake_favg(spec, progress);
    case TableKind::glass: return bake_glass(spec, progress);
    case TableKind::glass_eavg: return bake_glass_eavg(spec, progress);
  }
  throw InternalError("unknown table kind");
}

/// The model the table was baked for, first in the self-description.
std::vector<std::pair<std::string, std::string>> model_attributes(const TableSpec& spec) {
  const TableKind k = spec.kind;
  const bool microfacet = k != TableKind::diffuse && k != TableKind::favg;
  const bool glass = k == TableKind::glass || k == TableKind::glass_eavg;
  std::vector<std::pair<std::string, std::string>> a;
  if (microfacet) a.push_back({"distribution", std::string(name(spec.distribution))});
  if (k == TableKind::dfg || k == TableKind::energy || k == TableKind::eavg || glass) {
    a.push_back({"masking", std::string(name(spec.masking))});
  }
  if (k == TableKind::dfg) a.push_back({"layout", name(spec.layout)});
  if (k == TableKind::sheen) a.push_back({"visibility", name(spec.visibility)});
  if (k == TableKind::favg) a.push_back({"fresnel", name(spec.fresnel)});
  if (glass) {
    a.push_back({"transmission_masking", name(spec.transmission)});
    a.push_back({"side", name(spec.side)});
  }
  return a;
}

/// The largest value channel `c` of a table of `spec` may hold (its quantity's bound): albedos,
/// split-sum terms, F_avg and G1 are at most 1; Lambda, the glTF-fit and Neubelt sheen albedos
/// (not energy-bounded models) have none; the renormalised Disney diffuse peaks at 1.024 (r = 1,
/// grazing view), so 1.1 catches a broken integrand without flagging the model.
double upper_bound(const TableSpec& spec, const std::string& channel) {
  switch (spec.kind) {
    case TableKind::g1: return channel == "G1" ? 1.0 : INFINITY;
    case TableKind::sheen: return spec.visibility == SheenVisibility::smith ? 1.0 : INFINITY;
    case TableKind::diffuse: return 1.1;
    default: return 1.0;
  }
}


/// The engine layout keys the kind must honour through spec_mu_axis() / spec_roughness_axis():
/// a kind that built its axes otherwise computed the plain grid, and the file would not say the truth.
void check_engine_axes(const TableSpec& spec, const Table& t) {
  if (t.dimensions() < 2) return;
  const bool clamp_ok = spec.min_mu == 0 || t.axes[0].min_x == spec.min_mu;
  const bool shift_ok = !spec.compat_shipped || t.axes[1].shift == 1;
  if (clamp_ok && shift_ok) return;
  throw InternalError("kind " + name(spec.kind) + " does not honour " + (clamp_ok ? "compat_shipped" : "min_mu") +
                      " yet: its file must build the axes with spec_mu_axis(spec) and spec_roughness_axis(spec)");
}

/// Swaps the x and y axes (mu and roughness): Blender Cycles indexes its tables [mu][sqrt(alpha)],
/// x = sqrt(alpha) fastest.
Table transposed(const Table& t) {
  std::vector<Axis> axes = t.axes;
  std::swap(axes[0], axes[1]);
  Table out = t;
  out.axes = axes;
  for (int z = 0; z < t.depth(); ++z) {
    for (int y = 0; y < t.height(); ++y) {
      for (int x = 0; x < t.width(); ++x) {
        for (int c = 0; c < t.channel_count(); ++c) {
          out.values[out.index(y, x, z, c)] = t.values[t.index(x, y, z, c)];
          out.error[out.index(y, x, z, c)] = t.error[t.index(x, y, z, c)];
        }
      }
    }
  }
  return out;
}

}  // namespace

void check_bounds(const Table& t, const TableSpec& spec) {
  const int n = t.channel_count();
  std::vector<double> bound(n);
  // Monte Carlo values scatter past the bound by their noise, which their estimate states.
  for (int c = 0; c < n; ++c) bound[c] = spec.method == Method::mc ? INFINITY : upper_bound(spec, t.channels[c].name);
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i], e = t.error[i];
    const double top = bound[i % n] + (std::isfinite(e) ? e : 0) + 1e-12;
    if (std::isfinite(v) && v >= 0 && v <= top && !std::isnan(e) && e >= 0) continue;
    throw InternalError("table '" + t.name + "': channel " + t.channels[i % n].name + " at texel (" + t.texel_label(i / n) + ") is " +
                        format_number(v) + " (error estimate " + format_number(e) + "), outside [0, " +
                        format_number(bound[i % n]) + "]");
  }
}

/// method = "auto": the cheapest quadrature level whose measured error (on the DFG table) meets
/// the tolerance, then up the ladder until the table's own estimate does. The chart
/// (`brdfbake chart`) measures the other methods too: none reaches 1e-3 as cheaply as the
/// cheapest level, so the ladder is where the cheapest sufficient method lies.
Table bake_automatic(const TableSpec& spec, const ProgressFn& progress) {
  const double tolerance = spec.effective_tolerance();
  const auto& ladder = quadrature_ladder();
  int level = 0;
  while (level + 1 < static_cast<int>(ladder.size()) && ladder[level].expected_error(spec.kind) > tolerance) ++level;
  std::string tried;
  for (;; ++level) {
    TableSpec s = spec;
    s.method = Method::quadrature;
    s.quadrature_level = level;
    Table t = bake_kind(s, progress);
    const bool met = t.max_error() <= tolerance;
    tried += (tried.empty() ? "" : ", ") + ladder[level].name + " (" + format_number(t.max_error(), 3) + ")";
    if (met || level + 1 == static_cast<int>(ladder.size())) {
      t.method = "auto:" + ladder[level].name;
      t.attributes.push_back({"auto", "method = auto, tolerance " + format_number(tolerance, 3) + ": chose quadrature level " +
                                          ladder[level].name + "; tried " + tried});
      if (!met) t.warnings.push_back("the error estimate " + format_number(t.max_error(), 3) + " exceeds the tolerance " + format_number(tolerance, 3));
      return t;
    }
  }
}

namespace {

Table bake_single(const TableSpec& spec, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  Table t = spec.method == Method::automatic ? bake_automatic(spec, progress) : bake_kind(spec, progress);
  check_engine_axes(spec, t);
  if (spec.transposed) t = transposed(t);
  t.integration_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  check_bounds(t, spec);
  auto model = model_attributes(spec);
  t.attributes.insert(t.attributes.begin(), model.begin(), model.end());
  return t;
}

}  // namespace

Table bake(const TableSpec& spec, const ProgressFn& progress) {
  if (spec.auto_size) return bake_auto_size(spec, progress);
  Table t = spec.combined() ? bake_combined(spec, progress) : bake_single(spec, progress);
  t.storage = spec.precision;
  t.ktx2_components = spec.ktx2_components;
  t.attributes.push_back({"recipe_entry", spec.recipe_entry});
  return t;
}

}  // namespace brdfbake
