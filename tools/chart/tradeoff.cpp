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

/// Max and RMS of |t - ref| over every value, and the map of the largest channel per texel.
void compare(const Table& t, const Table& ref, ChartPoint& p, Table* map) {
  double sum2 = 0;
  const int n = t.channel_count();
  for (size_t k = 0; k < t.values.size(); ++k) {
    const double e = std::abs(t.values[k] - ref.values[k]);
    p.max_error = std::max(p.max_error, e);
    sum2 += e * e;
    if (map) map->values[k / n] = std::max(map->values[k / n], e);
  }
  p.rms_error = std::sqrt(sum2 / t.values.size());
  p.max_estimate = t.max_error();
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

ChartResult run_chart(const ChartOptions& options) {
  ChartResult result;
  const int peer_samples = options.quick ? 256 : 1024;
  auto log = [&](const std::string& m) {
    if (options.log) options.log(m);
  };
  Table dfg_reference;
  for (const KindInfo* charted : {&kind_named("dfg"), &kind_named("energy"), &kind_named("g1")}) {
    const KindInfo& kind = *charted;
    Job ref_spec = model_spec(kind, options.quick);
    ref_spec.method = Method::quadrature;
    ref_spec.quadrature_level = Level::finest;
    const Table ref = bake(ref_spec);
    if (kind.name == "dfg") dfg_reference = ref;
    for (const ChartMethod& m : chart_methods(kind, options.quick)) {
      double last_time = 0;
      int last_step = 0;
      for (int step : m.ladder) {
        const bool mc = m.spec.method == Method::mc;
        if (mc && last_step > 0 && last_time * step / last_step > options.budget_ms) break;
        Job s = m.spec;
        if (mc) {
          s.mc.samples = std::max(step, s.mc.replicas);
        } else {
          s.quadrature_level = all_levels[step];
        }
        const Table t = bake(s);
        ChartPoint p{std::string(kind.name), m.label, mc ? std::to_string(step) : name(all_levels[step]), t.integration_ms};
        const bool map_here = m.heatmap && (mc ? step == peer_samples : step == 0);
        ErrorMap map{std::string(kind.name), m.label, make_table("error", std::string(kind.name), t.axes, {{"|error|", "largest over channels"}})};
        compare(t, ref, p, map_here ? &map.errors : nullptr);
        if (map_here) result.maps.push_back(std::move(map));
        result.points.push_back(p);
        log(p.kind + " / " + p.method + " / " + p.parameter + ": " + format_number(p.time_ms, 4) + " ms, max error " +
            format_number(p.max_error, 3));
        last_time = std::max(t.integration_ms, 1e-3), last_step = step;
      }
    }
  }
  // The peers' method against auto at tolerance 1e-6, on the same DFG table in the same run.
  const ChartPoint* peer = nullptr;
  for (const ChartPoint& p : result.points) {
    if (p.kind == "dfg" && p.method.rfind("peers", 0) == 0 && p.parameter == std::to_string(peer_samples)) peer = &p;
  }
  Job a = model_spec(kind_named("dfg"), options.quick);
  a.method = Method::automatic;
  a.tolerance = 1e-6;
  const Table automatic = bake(a);
  ChartPoint ap{"dfg", "auto 1e-6", automatic.method, automatic.integration_ms};
  compare(automatic, dfg_reference, ap, nullptr);
  result.points.push_back(ap);
  if (peer) {
    const std::string size = std::to_string(a.size[0]) + "x" + std::to_string(a.size[1]);
    char line[512];
    std::snprintf(line, sizeof line,
                  "DFG %s: peers (ndf, %d plain Hammersley, float, per texel): %.1f ms, max error %.2e\n"
                  "DFG %s: method = auto, tolerance 1e-6 (%s): %.1f ms, max error %.2e\n"
                  "auto is %.1fx faster and %.0fx more accurate\n",
                  size.c_str(), peer_samples, peer->time_ms, peer->max_error,
                  size.c_str(), automatic.method.c_str(), ap.time_ms, ap.max_error,
                  peer->time_ms / ap.time_ms, peer->max_error / ap.max_error);
    result.comparison = line;
  }
  return result;
}

std::string tradeoff_csv(const std::vector<ChartPoint>& points) {
  std::string s = "kind,method,parameter,time_ms,max_error,rms_error,max_estimate\n";
  for (const ChartPoint& p : points) {
    s += p.kind + "," + p.method + "," + p.parameter + "," + format_number(p.time_ms, 6) + "," +
         format_number(p.max_error, 6) + "," + format_number(p.rms_error, 6) + "," + format_number(p.max_estimate, 6) + "\n";
  }
  return s;
}

std::string tradeoff_summary(const std::vector<ChartPoint>& points) {
  const double thresholds[4] = {1e-3, 1e-4, 1e-5, 1e-6};
  std::string out = "time (ms) to reach max error   1e-3       1e-4       1e-5       1e-6   best error\n";
  std::vector<std::pair<std::string, std::string>> seen;
  for (const ChartPoint& p : points) {
    if (std::find(seen.begin(), seen.end(), std::pair{p.kind, p.method}) != seen.end()) continue;
    seen.push_back({p.kind, p.method});
    char line[256];
    std::snprintf(line, sizeof line, "%-6s %-28s", p.kind.c_str(), p.method.c_str());
    out += line;
    double best = std::numeric_limits<double>::infinity();
    for (double thr : thresholds) {
      double fastest = std::numeric_limits<double>::infinity();
      for (const ChartPoint& q : points) {
        if (q.kind == p.kind && q.method == p.method) {
          best = std::min(best, q.max_error);
          if (q.max_error <= thr) fastest = std::min(fastest, q.time_ms);
        }
      }
      std::snprintf(line, sizeof line, " %10s", std::isfinite(fastest) ? format_number(fastest, 4).c_str() : "-");
      out += line;
    }
    std::snprintf(line, sizeof line, "   %.2e\n", best);
    out += line;
  }
  return out;
}

std::string file_stem(const ErrorMap& m) {
  std::string s = "heatmap_" + m.kind + "_";
  for (char c : m.method) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

std::string error_map_csv(const ErrorMap& m) {
  std::string s;
  for (int y = 0; y < m.errors.height(); ++y) {
    for (int x = 0; x < m.errors.width(); ++x) s += (x ? "," : "") + format_number(m.errors.at(x, y, 0), 4);
    s += "\n";
  }
  return s;
}

}  // namespace brdfbake
