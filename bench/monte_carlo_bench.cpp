// SPDX-License-Identifier: MIT
// Cost of one Monte Carlo sample for each sampler and point set (ns per sample), at a typical
// texel (mu = 0.5, alpha = 0.25), and of the peers' float NDF estimator.
#include <benchmark/benchmark.h>

#include "kinds/reflection_mc.h"

namespace {

using namespace brdfbake;

void sample_cost(benchmark::State& state, Sampler s, PointSet p, bool single) {
  McSettings mc;
  mc.sampler = s, mc.points = p, mc.samples = 4096, mc.replicas = 8, mc.single_precision = single;
  uint64_t texel = 0;
  for (auto _ : state) {
    const auto e = reflection::monte_carlo_texel<reflection::ScaleBias>(mc, Distribution::ggx, Masking::height_correlated,
                                                                        0.5, 0.25, texel++);
    benchmark::DoNotOptimize(e);
  }
  // Seconds per sample, printed with SI prefixes ("60n" = 60 ns).
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(state.iterations()) * mc.samples,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void register_all() {
  for (Sampler s : {Sampler::uniform, Sampler::cosine, Sampler::ndf, Sampler::vndf, Sampler::vndf_caps, Sampler::vndf_bounded}) {
    for (PointSet p : {PointSet::hammersley, PointSet::sobol, PointSet::prng}) {
      const std::string name = "sample/" + std::string(brdfbake::name(s)) + "/" + std::string(brdfbake::name(p));
      benchmark::RegisterBenchmark(name.c_str(), sample_cost, s, p, false);
    }
  }
  benchmark::RegisterBenchmark("sample/ndf/hammersley/float", sample_cost, Sampler::ndf, PointSet::hammersley, true);
}

const bool registered = (register_all(), true);

}  // namespace

BENCHMARK_MAIN();
