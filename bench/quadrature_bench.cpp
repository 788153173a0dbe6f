// SPDX-License-Identifier: MIT
// Google Benchmark cases for the half-vector quadrature: the 128 x 128 DFG table (A and B,
// height-correlated GGX, perceptual roughness, texel centres) at each level of the accuracy
// ladder, on 1 thread and on 2 (columns shared out, wall time), with the table's max error
// estimate and the cost per node evaluation as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "integrate/vector_clones.h"
#include "integrate/half_vector_quadrature.h"
#include "kinds/reflection.h"

namespace {

using namespace brdfbake;
using Dfg = reflection::Integrand<reflection::GgxDensity, reflection::GgxHeightCorrelated<>,
                                  reflection::ScaleBias>;
constexpr int size = 128;
using DfgTable = std::vector<std::vector<Estimate<2>>>;

double mu_at(int i) { return (i + 0.5) / size; }

std::vector<double> alphas() {
  std::vector<double> a(size);
  for (int j = 0; j < size; ++j) a[j] = ((j + 0.5) / size) * ((j + 0.5) / size);
  return a;
}

// Cloned and flattened as the table code's integrate_column is.
BRDFBAKE_FLATTENED_VECTOR_CLONES void column(
    const HalfVectorQuadrature& q, int i, const std::vector<double>& alphas, DfgTable& table) {
  q.integrate_column(mu_at(i), alphas, Dfg{}, std::span(table[i]));
}

void integrate_table(const HalfVectorQuadrature& q, const std::vector<double>& alphas,
                     DfgTable& table, int threads) {
  if (threads == 1) {
    for (int i = 0; i < size; ++i) column(q, i, alphas, table);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i; (i = next++) < size;) column(q, size - 1 - i, alphas, table);  // grazing last
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
}

/// Counts the integrand evaluations of a table (lanes, padding included): what a node costs.
struct CountingIntegrand {
  static constexpr int channels = 1;
  using Profile = GgxProfile;
  long* count;
  template <class Real = double>
  struct Row {
    long* count;
    std::array<Real, 1> operator()(const BasicHalfVectorNode<Real>&, Real) const {
      ++*count;
      return {Real(1)};
    }
  };
  template <class Real = double>
  Row<Real> row(double, double) const {
    return {count};
  }
};

long evaluations(const HalfVectorQuadrature& q, const std::vector<double>& alphas) {
  long count = 0;
  std::vector<Estimate<1>> out(size);
  for (int i = 0; i < size; ++i) {
    q.integrate_column(mu_at(i), alphas, CountingIntegrand{&count}, std::span(out));
  }
  return count;
}

void dfg_table(benchmark::State& state) {
  const QuadratureLevel& level = quadrature_levels()[all_levels[state.range(0)]];
  const int threads = static_cast<int>(state.range(1));
  state.SetLabel(name(all_levels[state.range(0)]));
  const HalfVectorQuadrature q(level.order);
  const std::vector<double> a = alphas();
  DfgTable table(size, std::vector<Estimate<2>>(size));
  for (auto _ : state) {
    integrate_table(q, a, table, threads);
    benchmark::DoNotOptimize(table.data());
    benchmark::ClobberMemory();
  }
  double estimate = 0;
  for (const auto& c : table) {
    for (const Estimate<2>& e : c) estimate = std::max({estimate, e.error[0], e.error[1]});
  }
  const double nodes = static_cast<double>(evaluations(q, a));
  state.counters["max_estimate"] = estimate;
  state.counters["nodes_per_texel"] = nodes / (size * size);
  // Seconds of wall time per node evaluation (on 2 threads, both threads' nodes).
  state.counters["time_per_node"] = benchmark::Counter(
      nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void ladder(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    for (int l = 0; l < static_cast<int>(level_count); ++l) b->Args({l, threads});
  }
  b->ArgNames({"level", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(dfg_table)->Apply(ladder);

}  // namespace

BENCHMARK_MAIN();
