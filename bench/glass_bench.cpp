// SPDX-License-Identifier: MIT
// Google Benchmark cases for glass (kinds/glass.cpp): a 12 x 12 x 4 table (texel centres,
// perceptual roughness, IOR 1 ... 3 entering, GGX, the Beta masking of refraction) at each level
// of the ladder, on 1 thread, with ms per texel, the max true error against the same rule at 20
// nodes per panel, the max stated estimate, their ratio, the smallest estimate / true error of
// any texel (>= 1: every estimate bounds its error) and the number of values it does not bound
// beyond the reference's own estimate.
#include <benchmark/benchmark.h>
#include "brdfbake/integrate/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"
#include "kinds/glass.h"

namespace {

using namespace brdfbake;

Job ladder_spec(Level level) {
  Job s;
  s.name = "bench";
  s.kind = &kind_named("glass");
  s.size = {12, 12, 4};
  s.ior = ior_axis(4, Grid::texel_center, Mapping::linear, 1.0, 3.0);
  s.method = Method::quadrature;
  s.quadrature_level = level;
  return s;
}

/// The reference of every value of the ladder's table and its own estimate, computed once.
struct Reference {
  std::vector<double> value, error;
};

const Reference& reference() {
  static const Reference r = [] {
    const Job s = ladder_spec(Level::draft);
    const Table t = bake(s);
    Reference out{std::vector<double>(t.values.size()), std::vector<double>(t.values.size())};
    for (int z = 0; z < t.depth(); ++z) {
      for (int y = 0; y < t.height(); ++y) {
        for (int x = 0; x < t.width(); ++x) {
          const double eta = glass_eta(s, t.axes[2].parameter_at(z));
          const Estimate<2> e = glass_albedo_at_order(glass_model(s), t.axes[0].parameter_at(x), t.axes[1].parameter_at(y), eta, 20);
          const size_t i = 3 * (x + t.width() * (y + size_t(t.height()) * z));
          out.value[i] = e.value[0], out.value[i + 1] = e.value[1], out.value[i + 2] = e.value[0] + e.value[1];
          out.error[i] = e.error[0], out.error[i + 1] = e.error[1], out.error[i + 2] = e.error[0] + e.error[1];
        }
      }
    }
    return out;
  }();
  return r;
}

void BM_GlassLadder(benchmark::State& state) {
  const Level level = all_levels[state.range(0)];
  const Reference& ref = reference();
  const brdfbake::WorkerLimit one_thread(1);
  Table t;
  double cpu_ms = 0;
  for (auto _ : state) {
    const std::clock_t start = std::clock();
    t = bake(ladder_spec(level));
    cpu_ms += 1e3 * double(std::clock() - start) / CLOCKS_PER_SEC;
  }
  double true_error = 0, estimate = 0, cover = INFINITY;
  double part_true[2] = {0, 0}, part_estimate[2] = {0, 0};  // E_R, E_T
  int unbounded = 0;
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double e = std::abs(t.values[i] - ref.value[i]);
    true_error = std::max(true_error, e), estimate = std::max(estimate, t.error[i]);
    if (i % 3 < 2) part_true[i % 3] = std::max(part_true[i % 3], e), part_estimate[i % 3] = std::max(part_estimate[i % 3], t.error[i]);
    if (e > 1e-15) cover = std::min(cover, t.error[i] / e);
    if (e > t.error[i] + ref.error[i]) {  // the reference's own estimate counts
      ++unbounded;
      const size_t texel = i / 3;
      std::fprintf(stderr, "%s: unbounded texel (%zu, %zu, %zu) channel %zu: error %.3g, estimate %.3g, reference's %.3g\n",
                   std::string(name(level)).c_str(), texel % 12, texel / 12 % 12, texel / 144, i % 3, e, t.error[i], ref.error[i]);
    }
  }
  state.SetLabel(std::string(name(level)));
  state.counters["cpu_ms_per_texel"] = cpu_ms / double(state.iterations()) / double(t.values.size() / 3);
  state.counters["true_error"] = true_error;
  state.counters["estimate"] = estimate;
  state.counters["est_over_true"] = estimate / true_error;
  state.counters["min_texel_cover"] = cover;
  state.counters["unbounded"] = unbounded;
  state.counters["R_true"] = part_true[0], state.counters["R_estimate"] = part_estimate[0];
  state.counters["T_true"] = part_true[1], state.counters["T_estimate"] = part_estimate[1];
}
BENCHMARK(BM_GlassLadder)->DenseRange(0, level_count - 1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
