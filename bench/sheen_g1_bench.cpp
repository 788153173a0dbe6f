// SPDX-License-Identifier: MIT
// The sheen and g1 kernels at each level of the quadrature ladder (issue 15): ms per texel on one
// thread (the fastest of `reps` bakes), and the table's max true error against an independent
// reference next to its max stated estimate. References: g1 GGX and Beckmann, the closed-form
// Lambda (physics/microfacet.h); sheen, tanh-sinh over (mu_l, phi_l) from the vectors
// (tests/support/sheen_reference.h). Not Google Benchmark: one line per level, for the report.
//   sheen_g1_bench g1 ggx|beckmann SIZE [REPS]
//   sheen_g1_bench sheen gltf-fit|ashikhmin|smith SIZE [REPS] [finest]
// With `finest`, the sheen reference is the finest level's table (for sizes whose tanh-sinh
// reference takes too long); the finest level's own line then shows 0. Environment: BENCH_LEVEL
// runs one level only; BENCH_REF_FILE caches the finest table's values, BENCH_TRUTH_FILE the
// tanh-sinh references; BENCH_SHOW=1 lists the
// texels whose estimate is below their true error, BENCH_SHOW=2 with sheen's tanh-sinh there too;
// BENCH_MAX=1 names the texel of the largest estimate.
#include "brdfbake/integrate/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../tests/support/sheen_reference.h"
#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace {

using namespace brdfbake;

/// The max true error and max estimate over every finite texel and channel.
struct Accuracy {
  double true_error = 0, estimate = 0;
  int unbounded = 0;  ///< texels whose estimate is below their true error
  double worst = 0;   ///< the largest true error / estimate
};

SheenVisibility shown_visibility = SheenVisibility::gltf_fit;  ///< the bench's, for show_unbounded

/// One texel whose estimate is below its true error: where it is, and, for sheen, the tanh-sinh
/// reference next to the one compared with (which is the finest level's with `finest`).
void show_unbounded(const Table& t, size_t k, double value, double reference, double estimate) {
  const int i = static_cast<int>(k % t.width()), j = static_cast<int>(k / t.width());
  const double mu = t.axes[0].parameter_at(i), p = t.axes[1].parameter_at(j);
  std::printf("  unbounded texel (%d, %d) mu %.6g p %.6g: value %.17g ref %.17g est %.3g true/est %.3g", i, j, mu, p, value,
              reference, estimate, std::abs(value - reference) / estimate);
  if (t.kind == "sheen" && std::getenv("BENCH_SHOW")[0] == '2') {
    const double ts = test::reference_E(shown_visibility, mu, p);
    std::printf(" tanh-sinh %.17g: true/est %.3g", ts, std::abs(value - ts) / estimate);
  }
  std::printf("\n");
}

Accuracy accuracy(const Table& t, const std::vector<double>& reference, int channel) {
  Accuracy a;
  const int n = t.channel_count();
  size_t at_max = 0;
  for (size_t k = 0; k < reference.size(); ++k) {
    if (!std::isfinite(reference[k])) continue;
    const double truth = std::abs(t.values[k * n + channel] - reference[k]), e = t.error[k * n + channel];
    if (e > a.estimate) at_max = k;
    a.true_error = std::max(a.true_error, truth), a.estimate = std::max(a.estimate, e);
    a.unbounded += truth > e;
    a.worst = std::max(a.worst, truth / e);
    if (std::getenv("BENCH_SHOW") && truth > e) show_unbounded(t, k, t.values[k * n + channel], reference[k], e);
  }
  if (std::getenv("BENCH_MAX")) {
    std::printf("  largest estimate at mu %.17g p %.17g: true %.3g est %.3g\n", t.axes[0].parameter_at(static_cast<int>(at_max % t.width())),
                t.axes[1].parameter_at(static_cast<int>(at_max / t.width())), std::abs(t.values[at_max * n + channel] - reference[at_max]),
                t.error[at_max * n + channel]);
  }
  return a;
}

Job job_of(const std::string& kind, const std::string& model, int size) {
  Job s;
  s.name = "bench";
  s.kind = &kind_named(kind);
  s.size = {size, size};
  s.method = Method::quadrature;
  if (kind == "g1") s.distribution = model == "beckmann" ? Distribution::beckmann : Distribution::ggx;
  if (kind == "sheen") {
    s.distribution = Distribution::charlie;
    s.visibility = model == "ashikhmin" ? SheenVisibility::ashikhmin : model == "smith" ? SheenVisibility::smith : SheenVisibility::gltf_fit;
  }
  return s;
}

/// The reference at each texel (NaN where the table's value is a closed form or infinite).
std::vector<double> reference_of(const Job& s, const Table& t) {
  std::vector<double> ref(static_cast<size_t>(t.width()) * t.height(), NAN);
  for (int j = 0; j < t.height(); ++j) {
    for (int i = 0; i < t.width(); ++i) {
      const double mu = t.axes[0].parameter_at(i), p = t.axes[1].parameter_at(j);
      if (mu <= 0 || p <= 0) continue;
      ref[t.index(i, j, 0, 0) / t.channel_count()] =
          s.kind->name == std::string("g1") ? Lambda(s.distribution, mu, p) : test::reference_E(s.visibility, mu, p);
    }
  }
  return ref;
}

/// Per-texel values cached in the file the environment variable `variable` names, if set: read
/// from it when it exists, else computed by `compute` and written to it.
template <class F>
std::vector<double> cached(const char* variable, F compute) {
  const char* file = std::getenv(variable);
  std::vector<double> values;
  if (file) {
    if (FILE* f = std::fopen(file, "rb")) {
      double x;
      while (std::fread(&x, sizeof x, 1, f) == 1) values.push_back(x);
      std::fclose(f);
      return values;
    }
  }
  values = compute();
  if (file) {
    FILE* f = std::fopen(file, "wb");
    std::fwrite(values.data(), sizeof(double), values.size(), f);
    std::fclose(f);
  }
  return values;
}

/// reference_of, cached in BENCH_TRUTH_FILE: the tanh-sinh references of a table take minutes.
std::vector<double> cached_reference(const Job& s, const Table& t) {
  return cached("BENCH_TRUTH_FILE", [&] { return reference_of(s, t); });
}

/// The finest level's values, cached in BENCH_REF_FILE, for repeated runs at one level (BENCH_LEVEL).
std::vector<double> finest_values(Job s) {
  return cached("BENCH_REF_FILE", [&] {
    s.quadrature_level = Level::finest;
    const Table t = bake(s);
    std::vector<double> ref;
    for (size_t k = 0; k < t.values.size(); k += t.channel_count()) ref.push_back(t.values[k]);
    return ref;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s g1|sheen MODEL SIZE [REPS] [finest]\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1], model = argv[2];
  if (kind == "sheen-ref") {  // sheen-ref MODEL MU R: the tanh-sinh reference at one point
    std::printf("%.17g\n", test::reference_E(job_of("sheen", model, 1).visibility, std::stod(argv[3]), std::stod(argv[4])));
    return 0;
  }
  const int size = std::stoi(argv[3]), reps = argc > 4 ? std::stoi(argv[4]) : 3;
  const bool finest_reference = argc > 5 && std::string(argv[5]) == "finest";
  const brdfbake::WorkerLimit one_thread(1);
  Job s = job_of(kind, model, size);
  shown_visibility = s.visibility;
  std::vector<double> ref;
  if (finest_reference) ref = finest_values(s);
  std::printf("%s %s %dx%d, 1 thread\nlevel        ms/texel   max_true   max_est    est/true  unbounded  worst true/est\n", kind.c_str(),
              model.c_str(), size, size);
  for (const Level level : all_levels) {
    if (std::getenv("BENCH_LEVEL") && name(level) != std::getenv("BENCH_LEVEL")) continue;
    s.quadrature_level = level;
    double best = INFINITY;
    Table t;
    for (int r = 0; r < reps; ++r) {
      const auto start = std::chrono::steady_clock::now();
      t = bake(s);
      best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    if (ref.empty()) ref = cached_reference(s, t);
    const Accuracy a = accuracy(t, ref, 0);
    std::printf("%-12s %9.5f  %9.2e  %9.2e  %8.2f  %9d  %8.2f\n", std::string(name(level)).c_str(), best / (size * size),
                a.true_error, a.estimate, a.estimate / a.true_error, a.unbounded, a.worst);
    std::fflush(stdout);
  }
}
