// SPDX-License-Identifier: MIT
// Monte Carlo estimators of the reflection tables (dfg, energy, eavg): the same integrals as
// reflection.h's quadrature integrands, sampled by the direction samplers of sampling.h over the
// randomised point sets of point_sets.h (integrate/monte_carlo.h gives value and error).
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "integrate/monte_carlo.h"
#include "integrate/sampling.h"
#include "kinds/reflection.h"

namespace brdfbake::reflection {

/// D(h) of the distribution from the components of h (tan^2 = (hx^2 + hy^2) / hz^2: exact near
/// h = n, where a cosine cannot resolve it).
template <class Real>
Real ndf_at(Distribution d, const Vec3<Real>& h, Real alpha) {
  if (h.z <= 0) return 0;
  const Real tan2 = (h.x * h.x + h.y * h.y) / (h.z * h.z);
  return d == Distribution::ggx ? ggx::D_tan2(tan2, alpha) : beckmann::D_tan2(tan2, alpha);
}

/// One Monte Carlo sample of the reflection integrals at (mu, alpha): a direction from u by the
/// sampler, and f_ss n.l w_c(v.h) divided by the direction's pdf (sampling.h), with
/// f_ss n.l = D G2 / (4 mu) for F = 1:
///   uniform  2 pi D (G2/mu) / 4          cosine  pi D (G2/mu) / (4 n.l)
///   ndf      (G2/mu) (v.h) / (n.h)       vndf    G2 / G1(v) = (G2/mu) (mu + mu Lambda(v))
///   bounded  (G2/mu) (k mu + t) / 2, t = sqrt(alpha^2 sin^2 + mu^2) (Eto & Tokuyoshi 2023)
/// Directions with n.l <= 0 count as 0 (they stay in the sample count). Real is the arithmetic of
/// one sample: float as GPU bakers compute it, or double.
template <class Real, class Form, class Weights>
struct SampleEstimator {
  static constexpr int N = Weights::count;
  Sampler sampler;
  Distribution distribution;
  Real mu, alpha;
  Vec3<Real> v;
  Form g2_over_mu;
  Real vndf_scale, bounded_k, bounded_scale;

  SampleEstimator(Sampler s, Distribution d, double mu_v, double a)
      : sampler(s), distribution(d), mu(Real(mu_v)), alpha(Real(a)),
        v{Real(std::sqrt(sin2_of(mu_v))), 0, Real(mu_v)}, g2_over_mu(mu, alpha),
        vndf_scale(mu + ggx::mu_Lambda(mu, alpha)), bounded_k(bounded_vndf_k(v, alpha)),
        bounded_scale((bounded_k * mu + std::sqrt(alpha * alpha * v.x * v.x + mu * mu)) / 2) {}

  std::array<double, N> operator()(const std::array<double, 3>& u) const {
    const Real u1 = Real(u[0]), u2 = Real(u[1]);
    Vec3<Real> l{}, h{};
    Real pdf_factor = 0;  // the estimator divided by (G2/mu) w_c
    switch (sampler) {
      case Sampler::uniform:
      case Sampler::cosine: {
        l = sampler == Sampler::uniform ? sample_uniform_hemisphere(u1, u2) : sample_cosine_hemisphere(u1, u2);
        h = normalize(Vec3<Real>{v.x + l.x, v.y + l.y, v.z + l.z});
        const Real D = ndf_at(distribution, h, alpha);
        pdf_factor = sampler == Sampler::uniform ? two_pi<Real> * D / 4 : two_pi<Real> / 2 * D / (4 * l.z);
        break;
      }
      case Sampler::ndf:
        h = distribution == Distribution::ggx ? sample_ggx_ndf(alpha, u1, u2) : sample_beckmann_ndf(alpha, u1, u2);
        l = reflect(v, h);
        pdf_factor = v.dot(h) / h.z;
        break;
      case Sampler::vndf:
        h = sample_ggx_vndf(v, alpha, u1, u2);
        l = reflect(v, h);
        pdf_factor = vndf_scale;
        break;
      case Sampler::vndf_caps:
      case Sampler::vndf_bounded: {
        const bool bounded = sampler == Sampler::vndf_bounded;
        h = sample_ggx_vndf_cap(v, alpha, bounded ? bounded_k : Real(1), u1, u2);
        l = reflect(v, h);
        pdf_factor = bounded ? bounded_scale : vndf_scale;
        break;
      }
    }
    std::array<double, N> out{};
    if (!(l.z > 0) || !(pdf_factor > 0)) return out;
    const Fraction<Real> g = g2_over_mu(l.z);
    const Real f = g.num / g.den * pdf_factor;
    const std::array<Real, N> w = Weights::weights(std::clamp(v.dot(h), Real(0), Real(1)));
    for (int c = 0; c < N; ++c) out[c] = double(f * w[c]);
    return out;
  }
};

/// Calls fn(real) with a value of the arithmetic the spec's Monte Carlo samples use.
template <class Fn>
void with_arithmetic(const McSettings& mc, Fn&& fn) {
  if (mc.single_precision) return fn(float{});
  return fn(double{});
}

/// The probability of one uniform or cosine sample of l landing in the GGX/Beckmann lobe around
/// the mirror direction (angular radius ~2 alpha, solid angle 4 pi alpha^2, at n.l ~ mu); 1 for
/// samplers that follow the lobe.
inline double lobe_probability(Sampler s, double mu, double alpha) {
  if (s == Sampler::uniform) return std::min(1.0, 2 * alpha * alpha);
  if (s == Sampler::cosine) return std::min(1.0, 4 * alpha * alpha * std::max(mu, alpha));
  return 1;
}

/// The Monte Carlo estimate of the reflection integrals of `Weights` at (mu, alpha) for the model
/// (d, m), its points keyed by `texel`; alpha = 0 is the exact delta limit.
template <class Weights>
Estimate<Weights::count> monte_carlo_texel(const McSettings& mc, Distribution d, Masking m, double mu,
                                           double alpha, uint64_t texel) {
  Estimate<Weights::count> e;
  if (alpha == 0) {
    e.value = Integrand<GgxDensity, GgxHeightCorrelated<>, Weights>::delta_limit(mu);
    return e;
  }
  with_arithmetic(mc, [&](auto real) {
    using Real = decltype(real);
    with_masking_form<Real>(d, m, [&](auto form) {
      using Estimator = SampleEstimator<Real, typename decltype(form)::type, Weights>;
      e = monte_carlo<Weights::count>(mc, texel, Estimator(mc.sampler, d, mu, alpha));
    });
  });
  const double floor = coverage_floor(lobe_probability(mc.sampler, mu, alpha), mc, 1.0);
  for (double& err : e.error) err = std::max(err, floor);
  return e;
}

/// Fills a 2-D (mu, roughness) table with the integrals of `Weights` for the spec's model by
/// Monte Carlo with the spec's settings.
template <class Weights>
void fill_table_by_monte_carlo(Table& t, const Job& spec, const ProgressFn& progress) {
  parallel_items(t.width(), [&](int i) {
    const double mu = t.axes[0].parameter_at(i);
    for (int j = 0; j < t.height(); ++j) {
      const auto e = monte_carlo_texel<Weights>(spec.mc, spec.distribution, spec.masking, mu,
                                                t.axes[1].parameter_at(j),
                                                static_cast<uint64_t>(j) * t.width() + i);
      for (int c = 0; c < Weights::count; ++c) t.at(i, j, c) = e.value[c], t.error_at(i, j, c) = e.error[c];
    }
  }, progress);
}

/// Fills a reflection table by the spec's method.
template <class Weights>
void fill_table(Table& t, const Job& spec, const ProgressFn& progress) {
  if (spec.method == Method::mc) return fill_table_by_monte_carlo<Weights>(t, spec, progress);
  fill_table_by_quadrature<Weights>(t, spec, progress);
}

/// The method as the file's self-description states it, for a spec's Monte Carlo settings.
std::string monte_carlo_description(const McSettings& mc);

/// Records the method that filled a reflection table (its short name and its description).
void describe_method(Table& t, const Job& spec);

}  // namespace brdfbake::reflection
