// SPDX-License-Identifier: MIT
// Google Benchmark cases for the half-vector quadrature: the 128 x 128 DFG table (A and B,
// height-correlated GGX, perceptual roughness, texel centres) at each level of the accuracy
// ladder, on 1 thread and on 2 (columns shared out, wall time), with the table's max error
// estimate, its max TRUE error (against a reference rule finer than the finest level, computed
// once) and their ratio, and the cost per texel and per node evaluation as counters; and the
// 1024 x 1024 table on 1 thread, whose time per texel should match the 128 x 128 one's (no
// allocation per column). BENCH_ORDER="N_S N_PHI" measures that rule, in double, in place of each
// level's (what a candidate rung would cost and give).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>

#include "integrate/vector_clones.h"
#include "integrate/half_vector_quadrature.h"
#include "kinds/reflection.h"

namespace {

using namespace brdfbake;
using Dfg = reflection::Integrand<reflection::GgxDensity, reflection::GgxHeightCorrelated<>,
                                  reflection::ScaleBias>;
/// Beckmann's, whose null rules model sub-geometric convergence (kinds/reflection.h).
using BeckmannDfg = reflection::Integrand<reflection::BeckmannDensity,
                                          reflection::BeckmannHeightCorrelated<>, reflection::ScaleBias>;
using DfgTable = std::vector<std::vector<Estimate<2>>>;

double mu_at(int i, int size) { return (i + 0.5) / size; }

std::vector<double> alphas(int size) {
  std::vector<double> a(size);
  for (int j = 0; j < size; ++j) a[j] = ((j + 0.5) / size) * ((j + 0.5) / size);
  return a;
}

// Cloned and flattened as the table code's integrate_column is.
template <class Integrand>
BRDFBAKE_FLATTENED_VECTOR_CLONES void column(
    const HalfVectorQuadrature& q, int i, const std::vector<double>& alphas, DfgTable& table) {
  const int size = static_cast<int>(table.size());
  q.integrate_column(mu_at(i, size), alphas, Integrand{}, std::span(table[i]));
}

template <class Integrand = Dfg>
void integrate_table(const HalfVectorQuadrature& q, const std::vector<double>& alphas,
                     DfgTable& table, int threads) {
  const int size = static_cast<int>(table.size());
  if (threads == 1) {
    for (int i = 0; i < size; ++i) column<Integrand>(q, i, alphas, table);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i; (i = next++) < size;) column<Integrand>(q, size - 1 - i, alphas, table);  // grazing last
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
}

/// Counts the integrand evaluations of a table (lanes, padding included): what a node costs.
template <class ProfileOf>
struct CountingIntegrand {
  static constexpr int channels = 1;
  using Profile = ProfileOf;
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

template <class Profile>
long evaluations(const HalfVectorQuadrature& q, const std::vector<double>& alphas) {
  const int size = static_cast<int>(alphas.size());
  long count = 0;
  std::vector<Estimate<1>> out(size);
  for (int i = 0; i < size; ++i) {
    q.integrate_column(mu_at(i, size), alphas, CountingIntegrand<Profile>{&count}, std::span(out));
  }
  return count;
}

/// The true-error reference: a rule beyond the finest level (more nodes in s and theta, every G2
/// layer graded), whose own error on the DFG table is at the rounding level.
QuadratureOrder reference_order() {
  QuadratureOrder o = quadrature_levels()[Level::finest].order;
  o.n_s += 4;
  o.n_phi += 8;
  o.layer_threshold = 0;
  return o;
}

/// The reference table of a size, computed once per size and integrand.
template <class Integrand>
const DfgTable& reference(int size) {
  static std::map<int, DfgTable> tables;
  auto [it, inserted] = tables.try_emplace(size, size, std::vector<Estimate<2>>(size));
  if (inserted) integrate_table<Integrand>(HalfVectorQuadrature(reference_order()), alphas(size), it->second, 2);
  return it->second;
}

/// Max stated estimate, max true error, and the smallest ratio estimate / true error of any
/// texel and channel (>= 1: every texel's estimate bounds its error).
struct Accuracy {
  double estimate = 0, error = 0, worst_ratio = HUGE_VAL;
};
Accuracy accuracy(const DfgTable& table, const DfgTable& ref) {
  Accuracy a;
  for (size_t i = 0; i < table.size(); ++i) {
    for (size_t j = 0; j < table[i].size(); ++j) {
      for (int c = 0; c < 2; ++c) {
        const double stated = table[i][j].error[c];
        const double truth = std::abs(table[i][j].value[c] - ref[i][j].value[c]);
        a.estimate = std::max(a.estimate, stated);
        a.error = std::max(a.error, truth);
        if (truth > 0) a.worst_ratio = std::min(a.worst_ratio, stated / truth);
      }
    }
  }
  return a;
}

/// The level's order, or with BENCH_ORDER="n_s n_phi" (a rule to try, in double) that one.
QuadratureOrder order_to_measure(Level l) {
  QuadratureOrder o = quadrature_levels()[l].order;
  if (const char* tried = std::getenv("BENCH_ORDER"); tried && std::sscanf(tried, "%d %d", &o.n_s, &o.n_phi) == 2) {
    o.single_precision = false;
  }
  return o;
}

template <class Integrand>
void table_of(benchmark::State& state) {
  const Level l = all_levels[state.range(0)];
  const int threads = static_cast<int>(state.range(1));
  const int size = static_cast<int>(state.range(2));
  state.SetLabel(name(l));
  const HalfVectorQuadrature q(order_to_measure(l));
  const std::vector<double> a = alphas(size);
  DfgTable table(size, std::vector<Estimate<2>>(size));
  for (auto _ : state) {
    integrate_table<Integrand>(q, a, table, threads);
    benchmark::DoNotOptimize(table.data());
    benchmark::ClobberMemory();
  }
  const double nodes = static_cast<double>(evaluations<typename Integrand::Profile>(q, a));
  state.counters["nodes_per_texel"] = nodes / (double(size) * size);
  // Seconds of wall time per texel and per node evaluation (on 2 threads, both threads' work).
  state.counters["time_per_texel"] =
      benchmark::Counter(double(size) * size,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["time_per_node"] = benchmark::Counter(
      nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (size <= 128) {  // the reference of a larger table would cost minutes
    const Accuracy acc = accuracy(table, reference<Integrand>(size));
    state.counters["max_estimate"] = acc.estimate;
    state.counters["max_true_error"] = acc.error;
    state.counters["estimate_over_error"] = acc.estimate / acc.error;
    state.counters["worst_texel_ratio"] = acc.worst_ratio;
  }
}

void dfg_table(benchmark::State& state) { table_of<Dfg>(state); }
/// The Beckmann DFG table at each level on 1 thread: its own ladder (kinds/reflection.cpp).
void beckmann_dfg_table(benchmark::State& state) { table_of<BeckmannDfg>(state); }

void ladder(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    for (int l = 0; l < static_cast<int>(level_count); ++l) b->Args({l, threads, 128});
  }
  b->ArgNames({"level", "threads", "size"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(dfg_table)->Apply(ladder);
BENCHMARK(beckmann_dfg_table)->Apply([](benchmark::internal::Benchmark* b) {
  for (int l = 0; l < static_cast<int>(level_count); ++l) b->Args({l, 1, 128});
  b->ArgNames({"level", "threads", "size"})->Unit(benchmark::kMillisecond)->UseRealTime();
});
// The large table: per texel as fast as the 128 x 128 one at the same level.
BENCHMARK(dfg_table)
    ->Args({static_cast<int>(production_level), 1, 1024})
    ->ArgNames({"level", "threads", "size"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
