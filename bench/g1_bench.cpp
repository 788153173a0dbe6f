// SPDX-License-Identifier: MIT
// The g1 kind's ladder on the default recipe's table (64 x 64, texel centres, perceptual
// roughness alpha = r^2), GGX and Beckmann: per level, us per texel on one thread (the fastest of
// `reps` bakes), the max true error of Lambda against the closed forms (physics/microfacet.h), the
// max stated estimate, their ratio, the texels whose estimate is below their true error, and the
// largest true error / estimate. Beckmann's closed form is evaluated in long double: in double,
// its erfc form cancels to ~3e-15 of Lambda (at mu = 0.7, alpha = 0.8, against 40 digits).
//   g1_bench [SIZE] [REPS]
// Not Google Benchmark: one line per level, for the README's ladder.
#include "brdfbake/integrate/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace {

using namespace brdfbake;

Job default_g1(Distribution d, int size, Level level) {
  Job s;
  s.name = "g1";
  s.kind = &kind_named("g1");
  s.size = {size, size};
  s.distribution = d;
  s.grid = Grid::texel_center;
  s.roughness = Mapping::squared;
  s.method = Method::quadrature;
  s.quadrature_level = level;
  return s;
}

/// Beckmann's Lambda = exp(-c^2) / (2 c sqrt(pi)) - erfc(c) / 2, c = mu / (alpha sin), in long double.
double beckmann_reference(double mu, double alpha) {
  const long double c = mu / (alpha * std::sqrt(1 - (long double)mu * mu));
  return double(std::exp(-c * c) / (2 * c * std::sqrt(3.14159265358979323846264338327950288L)) - std::erfc(c) / 2);
}

/// Lambda's max true error, max estimate and unbounded texels over the table.
void print_accuracy(const Table& t, Distribution d, double us) {
  double truth = 0, estimate = 0;
  int unbounded = 0;
  double worst = 0;
  for (int j = 0; j < t.height(); ++j) {
    for (int i = 0; i < t.width(); ++i) {
      const double mu = t.axes[0].parameter_at(i), alpha = t.axes[1].parameter_at(j);
      const double exact = d == Distribution::beckmann ? beckmann_reference(mu, alpha) : Lambda(d, mu, alpha);
      const double error = std::abs(t.at(i, j, 0) - exact), stated = t.error[t.index(i, j, 0, 0)];
      truth = std::max(truth, error), estimate = std::max(estimate, stated);
      unbounded += error > stated;
      if (std::getenv("BENCH_SHOW") && error > stated)
        std::printf("  mu %.9g alpha %.9g value %.17g exact %.17g est %.3g true/est %.3g\n", mu, alpha, t.at(i, j, 0), exact, stated, error / stated);
      worst = std::max(worst, error / stated);
    }
  }
  std::printf(" %9.3f  %9.2e  %9.2e  %7.2f  %9d  %6.2f\n", us, truth, estimate, estimate / truth, unbounded, worst);
}

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::stoi(argv[1]) : 64, reps = argc > 2 ? std::stoi(argv[2]) : 3;
  const brdfbake::WorkerLimit one_thread(1);
  for (Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    std::printf("g1 %s %dx%d (texel centres, alpha = r^2), 1 thread\nlevel        us/texel   max_true   max_est    ratio  unbounded  worst\n",
                std::string(name(d)).c_str(), size, size);
    for (const Level level : all_levels) {
      if (std::getenv("BENCH_LEVEL") && name(level) != std::getenv("BENCH_LEVEL")) continue;
      double best = INFINITY;
      Table t;
      for (int r = 0; r < reps; ++r) {
        const auto start = std::chrono::steady_clock::now();
        t = bake(default_g1(d, size, level));
        best = std::min(best, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      }
      std::printf("%-12s", std::string(name(level)).c_str());
      print_accuracy(t, d, best / (size * size));
    }
  }
}
