// SPDX-License-Identifier: MIT
// Monte Carlo integration over randomised point sets, with an error estimate from independent
// replicas (Owen 1997; L'Ecuyer & Lemieux 2002, "Recent advances in randomized quasi-Monte Carlo
// methods"): R independent randomisations of an (N / R)-point set give R unbiased estimates; their
// mean is the value and t_{0.975, R-1} s / sqrt(R) (s their standard deviation) a 95% error bound.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "platform/cancel.h"
#include "integrate/estimate.h"
#include "brdfbake/integrate/mc_settings.h"
#include "integrate/point_sets.h"
#include "integrate/sampling.h"

namespace brdfbake {

/// Samples between two checks for a stop request (integrate/cancel.h): well under a millisecond.
inline constexpr int stop_check_samples = 4096;

/// Two-sided 97.5% quantile of Student's t with r - 1 degrees of freedom (r >= 2).
double student_t_975(int r);

/// Runs estimator(u) (u in [0, 1)^3, `dims` coordinates used, returning N channel values) over settings.samples points
/// in settings.replicas independent randomisations keyed by `texel`, and returns the mean and
/// the 95% error bound from the replicas, at least 3 / N (infinity with one replica: nothing to
/// compare).
/// Sums are in double whatever the estimator's arithmetic, and run in a fixed order.
template <int N, class Estimator>
Estimate<N> monte_carlo(const McSettings& settings, uint64_t texel, const Estimator& estimator,
                        int dims = 2) {
  const int r_count = settings.replicas;
  const int per = settings.samples / r_count;
  std::array<double, N> mean{}, square{};
  for (int r = 0; r < r_count; ++r) {
    const uint64_t seed = r_count == 1 && settings.points == PointSet::hammersley
                              ? 0  // the plain set, unrandomised, as peers bake it
                              : derive_seed(settings.seed, texel, static_cast<uint64_t>(r));
    const PointGenerator points(settings.points, per, seed, dims);
    std::array<double, N> sum{};
    // A texel may take 2^24 samples (~1 s): a stop is seen between blocks of them. The blocks
    // change no sum (the same samples, in the same order).
    for (int block = 0; block < per; block += stop_check_samples) {
      throw_if_stopped();
      for (int i = block; i < std::min(per, block + stop_check_samples); ++i) {
        const std::array<double, N> f = estimator(points.point(static_cast<uint32_t>(i)));
        for (int c = 0; c < N; ++c) sum[c] += f[c];
      }
    }
    for (int c = 0; c < N; ++c) {
      const double m = sum[c] / per;
      mean[c] += m;
      square[c] += m * m;
    }
  }
  Estimate<N> e;
  for (int c = 0; c < N; ++c) {
    const double m = mean[c] / r_count;
    e.value[c] = m;
    if (r_count < 2) {
      e.error[c] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double var = std::max(0.0, (square[c] - r_count * m * m) / (r_count - 1));
    // What no sample reached can still hold ~3 / N of a quantity bounded by 1 (the rule of three
    // at 95%): replicas that all miss a rare region agree, and their spread alone would say 0.
    e.error[c] = std::max(student_t_975(r_count) * std::sqrt(var / r_count), 3.0 / settings.samples);
  }
  return e;
}

/// Replicas can only measure the spread of what their samples see: a sampler that puts fewer than
/// ~10 samples per replica into the lobe of width alpha that holds the integral (uniform or
/// cosine sampling at low roughness) gives replicas that agree and are all wrong. `lobe` is the
/// probability of one sample landing in that lobe; below the threshold the error estimate is
/// raised to `bound`, the largest error the quantity allows.
inline double coverage_floor(double lobe, const McSettings& s, double bound) {
  const double hits = lobe * (static_cast<double>(s.samples) / s.replicas);
  return hits < 10 ? bound : 0.0;
}

}  // namespace brdfbake
