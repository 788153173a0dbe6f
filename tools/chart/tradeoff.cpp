// SPDX-License-Identifier: MIT
#include "chart/tradeoff.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {

namespace {

/// The tables the ladders were measured on: 128 x 128 DFG, 64 x 64 g1, 32 x 32 energy.
Job model_spec(const KindInfo& kind, bool quick) {
  Job s;
  s.kind = &kind;
  s.name = std::string(kind.name);
  const int n = kind.name == "dfg" ? (quick ? 32 : 128) : kind.name == "g1" ? (quick ? 16 : 64) : (quick ? 16 : 32);
  s.size = {n, n};
  return s;
}

ChartMethod monte_carlo_method(const KindInfo& kind, bool quick, Sampler s, PointSet p, bool peers = false) {
  ChartMethod m;
  m.spec = model_spec(kind, quick);
  m.spec.method = Method::mc;
  m.spec.mc.sampler = s;
  m.spec.mc.points = p;
  if (peers) {
    // Per texel, plain Hammersley points, NDF importance sampling, float: UE4, Filament, LearnOpenGL.
    m.spec.mc.replicas = 1;
    m.spec.mc.single_precision = true;
    m.label = "peers: ndf hammersley float";
  } else {
    m.label = "mc " + std::string(name(s)) + " " + std::string(name(p));
  }
  m.ladder = quick ? std::vector<int>{16, 64, 256} : std::vector<int>{16, 64, 256, 1024, 4096, 16384, 65536};
  m.heatmap = true;
  return m;
}

/// Max and RMS of |t - ref| over every value, and the map of |t - ref| per texel and channel.
void compare(const Table& t, const Table& ref, ChartPoint& p, Table* map) {
  double sum2 = 0;
  for (size_t k = 0; k < t.values.size(); ++k) {
    const double e = std::abs(t.values[k] - ref.values[k]);
    p.max_error = std::max(p.max_error, e);
    sum2 += e * e;
    if (map) map->values[k] = e;
  }
  p.rms_error = std::sqrt(sum2 / t.values.size());
  p.max_estimate = t.max_error();
}

/// `spec` baked `repeats` times: the first bake and the timing of all. Every bake gives the same
/// values (the bytes do not depend on threads or runs), so only the time needs repeating.
std::pair<Table, Timing> timed_bake(const Job& spec, int repeats) {
  Table first = bake(spec);
  std::vector<double> times{first.integration_ms};
  for (int i = 1; i < repeats; ++i) times.push_back(bake(spec).integration_ms);
  return {std::move(first), timing_of(std::move(times))};
}

/// "x: label" for an axis of the heatmap: the physical name and, if it is not the axis's own
/// parameter, the mapping (the plotted coordinate is linear in r for alpha = r^2).
std::string axis_label(const Axis& a) {
  if (a.parameter == "mu") return "NoV (mu)";
  if (a.mapping == Mapping::squared) return "perceptual roughness r (" + a.mapping_text() + ")";
  return a.name + " (" + a.mapping_text() + ")";
}

/// The axis coordinates the map's cells span: the first and last sample, half a step beyond.
std::string extent(const Axis& a) {
  const double half = a.size > 1 ? (a.coordinate(1) - a.coordinate(0)) / 2 : 0.5;
  return format_number(a.coordinate(0) - half, 6) + " " + format_number(a.coordinate(a.size - 1) + half, 6);
}

/// `rows` as a table of aligned columns, two spaces apart: the first `left` columns left-aligned
/// (names), the others right-aligned (numbers); no trailing spaces.
std::string aligned(const std::vector<std::vector<std::string>>& rows, size_t left) {
  std::vector<size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()));
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      line += (c ? "  " : "") + (c < left ? r[c] + pad : pad + r[c]);
    }
    out += line.substr(0, line.find_last_not_of(' ') + 1) + "\n";
  }
  return out;
}

}  // namespace

std::vector<ChartMethod> chart_methods(const KindInfo& kind, bool quick) {
  std::vector<ChartMethod> methods;
  ChartMethod q;
  q.label = "quadrature";
  q.spec = model_spec(kind, quick);
  q.spec.method = Method::quadrature;
  for (size_t level = 0; level + 1 < level_count; ++level) q.ladder.push_back(static_cast<int>(level));  // the finest is the reference
  q.heatmap = true;
  methods.push_back(q);
  const bool lambda = kind.mc_needs_back_facing_normals;
  const std::vector<Sampler> samplers =
      lambda ? std::vector<Sampler>{Sampler::uniform, Sampler::cosine, Sampler::ndf}
             : std::vector<Sampler>{Sampler::uniform, Sampler::cosine, Sampler::ndf, Sampler::vndf, Sampler::vndf_caps, Sampler::vndf_bounded};
  for (Sampler s : samplers) methods.push_back(monte_carlo_method(kind, quick, s, PointSet::sobol));
  const Sampler best = lambda ? Sampler::ndf : Sampler::vndf_caps;
  for (PointSet p : {PointSet::hammersley, PointSet::prng}) methods.push_back(monte_carlo_method(kind, quick, best, p));
  if (!lambda) methods.push_back(monte_carlo_method(kind, quick, Sampler::ndf, PointSet::hammersley, true));
  return methods;
}

int default_repeats(bool quick) { return quick ? 3 : 5; }

Timing timing_of(std::vector<double> times_ms) {
  std::sort(times_ms.begin(), times_ms.end());
  const size_t n = times_ms.size();
  return {(times_ms[(n - 1) / 2] + times_ms[n / 2]) / 2, times_ms.front(), times_ms.back()};
}

void sort_by_cost(std::vector<ChartPoint>& points) {
  for (auto begin = points.begin(); begin != points.end();) {
    auto end = std::find_if(begin, points.end(), [&](const ChartPoint& p) { return p.kind != begin->kind || p.method != begin->method; });
    std::stable_sort(begin, end, [](const ChartPoint& a, const ChartPoint& b) { return a.time.median_ms < b.time.median_ms; });
    begin = end;
  }
}

namespace {

/// Method `m` at ladder step `step`: samples per texel, or the index of a quadrature level.
Job step_spec(const ChartMethod& m, int step) {
  Job s = m.spec;
  if (m.spec.method == Method::mc) {
    s.mc.samples = std::max(step, s.mc.replicas);
  } else {
    s.quadrature_level = all_levels[step];
  }
  return s;
}

std::string step_name(const ChartMethod& m, int step) {
  return m.spec.method == Method::mc ? std::to_string(step) : name(all_levels[step]);
}

/// |t - ref| of method `m` at `step`, for its heatmap.
ErrorMap error_map(const ChartMethod& m, int step, const Table& t, const Table& ref) {
  ErrorMap map{std::string(m.spec.kind->name), m.label, m.spec.method == Method::mc ? std::to_string(step) + " samples" : "level " + step_name(m, step),
               make_table("error", t.kind, t.axes, t.channels)};
  ChartPoint unused;
  compare(t, ref, unused, &map.errors);
  return map;
}

/// Method `m`'s ladder, timed, into `result` (ladder order), with its heatmap at `map_step`: a
/// step the budget skipped is baked once, untimed, for the map alone.
void climb(const ChartMethod& m, const Table& ref, int map_step, const ChartOptions& options, ChartResult& result) {
  const bool mc = m.spec.method == Method::mc;
  double last_time = 0;
  int last_step = 0;
  bool mapped = !m.heatmap;
  for (int step : m.ladder) {
    if (mc && last_step > 0 && last_time * step / last_step > options.budget_ms) break;
    const auto [t, time] = timed_bake(step_spec(m, step), options.repeats);
    ChartPoint p{std::string(m.spec.kind->name), m.label, step_name(m, step), time};
    compare(t, ref, p, nullptr);
    if (!mapped && step == map_step) result.maps.push_back(error_map(m, step, t, ref)), mapped = true;
    result.points.push_back(p);
    if (options.log) {
      options.log(p.kind + " / " + p.method + " / " + p.parameter + ": " + format_number(time.median_ms, 4) + " ms (median of " +
                  std::to_string(options.repeats) + "), max error " + format_number(p.max_error, 3));
    }
    last_time = std::max(time.median_ms, 1e-3), last_step = step;
  }
  if (!mapped) result.maps.push_back(error_map(m, map_step, bake(step_spec(m, map_step)), ref));
}

}  // namespace

ChartResult run_chart(const ChartOptions& options) {
  ChartResult result;
  const int peer_samples = options.quick ? 256 : 1024;
  Table dfg_reference;
  for (const KindInfo* charted : {&kind_named("dfg"), &kind_named("energy"), &kind_named("g1")}) {
    const KindInfo& kind = *charted;
    Job ref_spec = model_spec(kind, options.quick);
    ref_spec.method = Method::quadrature;
    ref_spec.quadrature_level = Level::finest;
    const Table ref = bake(ref_spec);
    if (kind.name == "dfg") dfg_reference = ref;
    for (const ChartMethod& m : chart_methods(kind, options.quick)) climb(m, ref, m.spec.method == Method::mc ? peer_samples : 0, options, result);
  }
  // The peers' method against auto at tolerance 1e-6, on the same DFG table in the same run.
  Job a = model_spec(kind_named("dfg"), options.quick);
  a.method = Method::automatic;
  a.tolerance = 1e-6;
  const auto [automatic, automatic_time] = timed_bake(a, options.repeats);
  ChartPoint ap{"dfg", "auto 1e-6", automatic.method, automatic_time};
  compare(automatic, dfg_reference, ap, nullptr);
  result.points.push_back(ap);
  sort_by_cost(result.points);
  const ChartPoint* peer = nullptr;
  for (const ChartPoint& p : result.points) {
    if (p.kind == "dfg" && p.method.rfind("peers", 0) == 0 && p.parameter == std::to_string(peer_samples)) peer = &p;
  }
  if (peer) {
    const std::string size = std::to_string(a.size[0]) + "x" + std::to_string(a.size[1]);
    char line[512];
    std::snprintf(line, sizeof line,
                  "DFG %s: peers (ndf, %d plain Hammersley, float, per texel): %.1f ms, max error %.2e\n"
                  "DFG %s: method = auto, tolerance 1e-6 (%s): %.1f ms, max error %.2e\n"
                  "auto is %.1fx faster and %.0fx more accurate (median times)\n",
                  size.c_str(), peer_samples, peer->time.median_ms, peer->max_error, size.c_str(), automatic.method.c_str(),
                  ap.time.median_ms, ap.max_error, peer->time.median_ms / ap.time.median_ms, peer->max_error / ap.max_error);
    result.comparison = line;
  }
  return result;
}

std::string charted_tables(bool quick) {
  std::string s;
  for (const char* kind : {"dfg", "energy", "g1"}) s += std::string(s.empty() ? "" : ", ") + kind + " " + size_text(model_spec(kind_named(kind), quick).size);
  return s;
}

std::string setup_comments(const ChartSetup& setup) {
  return "# brdfbake chart: speed against accuracy\n"
         "# tables: " + charted_tables(setup.quick) + "\n"
         "# machine: " + one_line(setup.machine.cpu) + "\n"
         "# cpus: " + std::to_string(setup.machine.cpus) + " logical\n"
         "# threads: " + std::to_string(setup.threads) + "\n"
         "# quick: " + (setup.quick ? "yes" : "no") + "\n"
         "# repeats: " + std::to_string(setup.repeats) + "\n"
         "# time_ms: the median whole-table bake time of the repeats; time_min_ms, time_max_ms: their range\n"
         "# max_error, rms_error: |baked - finest quadrature level| over every value (byte-identical across runs)\n"
         "# rows: per kind and method in cost order (median time)\n";
}

std::string tradeoff_csv(const std::vector<ChartPoint>& points, const ChartSetup& setup) {
  std::string s = setup_comments(setup) + "kind,method,parameter,time_ms,max_error,rms_error,max_estimate,time_min_ms,time_max_ms\n";
  for (const ChartPoint& p : points) {
    s += p.kind + "," + p.method + "," + p.parameter + "," + format_number(p.time.median_ms, 6) + "," + format_number(p.max_error, 6) +
         "," + format_number(p.rms_error, 6) + "," + format_number(p.max_estimate, 6) + "," + format_number(p.time.min_ms, 6) + "," +
         format_number(p.time.max_ms, 6) + "\n";
  }
  return s;
}

std::string tradeoff_summary(const std::vector<ChartPoint>& points, const ChartSetup& setup) {
  const double thresholds[4] = {1e-3, 1e-4, 1e-5, 1e-6};
  std::vector<std::vector<std::string>> rows{{"kind", "method", "1e-3", "1e-4", "1e-5", "1e-6", "best error"}};
  std::vector<std::pair<std::string, std::string>> seen;
  for (const ChartPoint& p : points) {
    if (std::find(seen.begin(), seen.end(), std::pair{p.kind, p.method}) != seen.end()) continue;
    seen.push_back({p.kind, p.method});
    std::vector<std::string> row{p.kind, p.method};
    double best = std::numeric_limits<double>::infinity();
    for (double thr : thresholds) {
      double fastest = std::numeric_limits<double>::infinity();
      for (const ChartPoint& q : points) {
        if (q.kind == p.kind && q.method == p.method) {
          best = std::min(best, q.max_error);
          if (q.max_error <= thr) fastest = std::min(fastest, q.time.median_ms);
        }
      }
      row.push_back(std::isfinite(fastest) ? format_number(fastest, 4) : "-");
    }
    char e[32];
    std::snprintf(e, sizeof e, "%.2e", best);
    row.push_back(e);
    rows.push_back(row);
  }
  return "machine: " + one_line(setup.machine.cpu) + ", " + std::to_string(setup.machine.cpus) + " logical CPUs; threads: " +
         std::to_string(setup.threads) + "; " + (setup.quick ? "--quick" : "full ladders") + "; time: the median of " +
         std::to_string(setup.repeats) + " bakes\n" + "median time (ms) to reach max error 1e-3 ... 1e-6, and the best max error:\n" +
         aligned(rows, 2);
}

std::string file_stem(const ErrorMap& m) {
  std::string s = "heatmap_" + m.kind + "_";
  for (char c : m.method) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

std::string error_map_csv(const ErrorMap& m) {
  const Table& t = m.errors;
  std::string s = "# brdfbake chart heatmap: |baked - finest quadrature level| per texel\n"
                  "# kind: " + m.kind + "\n# method: " + m.method + "\n# step: " + m.step + "\n"
                  "# x: " + axis_label(t.axes[0]) + "\n# y: " + axis_label(t.axes[1]) + "\n"
                  "# extent: " + extent(t.axes[0]) + " " + extent(t.axes[1]) + "\n"
                  "# rows: roughness, row 0 = the lowest; columns: NoV, column 0 = the lowest\n";
  for (int c = 0; c < t.channel_count(); ++c) {
    s += "# channel " + t.channels[c].name + ": " + one_line(t.channels[c].meaning) + "\n";
    for (int y = 0; y < t.height(); ++y) {
      for (int x = 0; x < t.width(); ++x) s += format_number(t.at(x, y, c), 4) + (x + 1 < t.width() ? "," : "\n");
    }
  }
  return s;
}

}  // namespace brdfbake
