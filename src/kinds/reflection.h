// SPDX-License-Identifier: MIT
// The microfacet reflection integrands of the dfg, energy and eavg tables, per ds dphi of the
// half-vector quadrature (integrate/half_vector_quadrature.h):
//
//   p_s(t^2) * G2(v, l) / mu * (v.h) / (n.h) * w_c(v.h),
//
// the single-scattering BRDF times n.l, times the reflection Jacobian 4 (v.h), divided by the
// measure D (n.h) (Walter et al. 2007, eq. 14 and 38), with the channel weights w_c: 1 for the
// albedo E, 1 - Fc and Fc for the split-sum scale A and bias B, Fc = (1 - v.h)^5 (Karis 2013,
// "Real Shading in Unreal Engine 4", eq. 8; Schlick 1994). Each factor is a fraction, so a node
// costs one division.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "integrate/half_vector_quadrature.h"
#include "integrate/vector_clones.h"
#include "brdfbake/integrate/parallel.h"
#include "brdfbake/physics/beckmann.h"
#include "brdfbake/physics/constants.h"
#include "physics/fresnel.h"
#include "brdfbake/physics/ggx.h"
#include "brdfbake/physics/microfacet.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/kind.h"
#include "kinds/expected_error.h"
#include "brdfbake/tables/table.h"

namespace brdfbake::reflection {

/// A quotient kept apart so that products of factors cost one division at the end.
template <class Real = double>
struct Fraction {
  Real num;
  Real den;
};

/// GGX radial profile t^2 / (pi (1 + t^2)^2) (Walter 2007 eq. 33 in t = tan(theta_h) / alpha).
struct GgxDensity {
  using Profile = GgxProfile;
  template <class Real = double>
  static Fraction<Real> p(Real t2) {
    const Real q = 1 + t2;
    return {Real(inv_pi) * t2, q * q};
  }
};

/// Beckmann radial profile t^2 exp(-t^2) / pi (Walter 2007 eq. 25 in t = tan(theta_h) / alpha).
struct BeckmannDensity {
  using Profile = BeckmannProfile;
  template <class Real = double>
  static Fraction<Real> p(Real t2) {
    return {Real(inv_pi) * t2 * std::exp(-t2), Real(1)};
  }
};

/// G2 / mu_v as a function of mu_l = n.l, for fixed mu_v and alpha. Every form stays finite at
/// mu_v = 0 through mu Lambda (ggx.h, beckmann.h).
///
/// GGX, height-correlated (Heitz 2014 eq. 99 with eq. 72): with S(x) = sqrt(x^2 (1 - a^2) + a^2),
/// 1 + Lambda(v) + Lambda(l) = (n.l S(mu_v) + mu_v S(n.l)) / (2 mu_v n.l), so
/// G2 / mu_v = 2 n.l / (n.l S(mu_v) + mu_v S(n.l)) (the folded form Filament uses).
template <class Real = double>
struct GgxHeightCorrelated {
  Real mu, a2, s_v;
  GgxHeightCorrelated(Real mu_v, Real alpha)
      : mu(mu_v), a2(alpha * alpha), s_v(std::sqrt(mu_v * mu_v * (1 - a2) + a2)) {}
  Fraction<Real> operator()(Real nl) const {
    return {2 * nl, nl * s_v + mu * std::sqrt(nl * nl * (1 - a2) + a2)};
  }
};

/// GGX, separable G1(v) G1(l) (Heitz 2014 eq. 98): G1(l) / (mu_v (1 + Lambda(v))), with
/// G1(l) = 2 n.l / (n.l + S(n.l)).
template <class Real = double>
struct GgxSeparable {
  Real a2, den_v;
  GgxSeparable(Real mu_v, Real alpha)
      : a2(alpha * alpha), den_v(mu_v + ggx::mu_Lambda(mu_v, alpha)) {}
  Fraction<Real> operator()(Real nl) const {
    return {2 * nl, (nl + std::sqrt(nl * nl * (1 - a2) + a2)) * den_v};
  }
};

/// Schlick-Smith with k = alpha / 2, UE4's IBL choice (Karis 2013, p. 3):
/// G1(x) = x / (x (1 - k) + k), so G2 / mu_v = n.l / ((n.l (1 - k) + k) (mu_v (1 - k) + k)).
template <class Real = double>
struct SchlickK {
  Real k, den_v;
  SchlickK(Real mu_v, Real alpha) : k(alpha / 2), den_v(mu_v * (1 - alpha / 2) + alpha / 2) {}
  Fraction<Real> operator()(Real nl) const { return {nl, (nl * (1 - k) + k) * den_v}; }
};

/// Beckmann, height-correlated: n.l / (mu_v (n.l + n.l Lambda(l)) + n.l mu_v Lambda(v)).
template <class Real = double>
struct BeckmannHeightCorrelated {
  Real mu, alpha, mu_lambda_v;
  BeckmannHeightCorrelated(Real mu_v, Real a)
      : mu(mu_v), alpha(a), mu_lambda_v(beckmann::mu_Lambda(mu_v, a)) {}
  Fraction<Real> operator()(Real nl) const {
    return {nl, mu * (nl + beckmann::mu_Lambda(nl, alpha)) + nl * mu_lambda_v};
  }
};

/// Beckmann, separable: G1(l) / (mu_v + mu_v Lambda(v)), G1(l) = n.l / (n.l + n.l Lambda(l)).
template <class Real = double>
struct BeckmannSeparable {
  Real alpha, den_v;
  BeckmannSeparable(Real mu_v, Real a) : alpha(a), den_v(mu_v + beckmann::mu_Lambda(mu_v, a)) {}
  Fraction<Real> operator()(Real nl) const {
    return {nl, (nl + beckmann::mu_Lambda(nl, alpha)) * den_v};
  }
};

/// Channel weights as functions of v.h.
struct Albedo {  ///< E with F = 1
  static constexpr int count = 1;
  template <class Real>
  static std::array<Real, 1> weights(Real) {
    return {Real(1)};
  }
};
struct ScaleBias {  ///< (A, B) = (1 - Fc, Fc)
  static constexpr int count = 2;
  template <class Real>
  static std::array<Real, 2> weights(Real vh) {
    const Real fc = fresnel::schlick_weight(vh);
    return {1 - fc, fc};
  }
};
struct BiasAlbedo {  ///< Filament's (B, E) = (Fc, 1)
  static constexpr int count = 2;
  template <class Real>
  static std::array<Real, 2> weights(Real vh) {
    return {fresnel::schlick_weight(vh), Real(1)};
  }
};

/// A masking form Form<double> in the arithmetic Real: Form<Real>.
template <class Form, class Real>
struct InReal;
template <template <class> class Form, class Real>
struct InReal<Form<double>, Real> {
  using type = Form<Real>;
};

/// The integrand for HalfVectorQuadrature: density x masking x Jacobian x channel weights.
template <class Density, class MaskingForm, class Weights>
struct Integrand {
  static constexpr int channels = Weights::count;
  using Profile = typename Density::Profile;
  static constexpr bool ggx_height_correlated =
      std::is_same_v<Density, GgxDensity> && std::is_same_v<MaskingForm, GgxHeightCorrelated<>>;
  /// The theta rule's rate where the strip distance is capped, in units of the cap
  /// (integrate/half_vector_quadrature.h: ThetaRate): the DFG's B channel converges the slowest,
  /// at 0.75; the E of height-correlated GGX, alone, at the cap itself (measured on the E table at
  /// every level, tests/tables/dfg_estimate_test.cpp; the other models' E keep 0.75, unmeasured).
  static constexpr double capped_rate = ggx_height_correlated && std::is_same_v<Weights, Albedo> ? 1.0 : 0.75;
  /// Towards grazing view (A = asinh(tan(theta_v)) > 2.5, mu < 0.16) height-correlated GGX
  /// converges faster than the strip distance d says: the rate d (1 + 0.07 (A - 2.5)) still bounds
  /// every texel of the DFG and E tables at every level (dfg_estimate_test; the largest error
  /// there converges at 1.56 d at mu = 0.004, where this says 1.26 d); the other models keep d
  /// (unmeasured).
  static constexpr double grazing_rate_slope = ggx_height_correlated ? (std::is_same_v<Weights, Albedo> ? 0.15 : 0.07) : 0.0;

  /// Beckmann's Smith Lambda(n.l) holds exp(-c^2), c^2 = n.l^2 / (alpha^2 (1 - n.l^2)): smooth
  /// but not analytic at l = n, which lies in the integration domain (at h halfway between v
  /// and n). The panels in s near it converge sub-geometrically, their Legendre coefficients
  /// falling like exp(-c sqrt(k)) as for exp(-1 / x) at a point (Boyd 2001, "Chebyshev and
  /// Fourier Spectral Methods", ch. 2: subgeometric convergence), not like rho^-k: the null rules' model of the
  /// quadrature takes that rate, measured as c = 7.0 on panels 0.45 wide (the Beckmann DFG and E
  /// tables at every level, tests/tables/dfg_estimate_test.cpp: 7.3 to 7.9 where the tightest
  /// texel's estimate meets its true error; with rho = 5, as for GGX, estimates fell short by up
  /// to 50x). Schlick-Smith's G1 is analytic there: geometric, as for GGX.
  static constexpr bool beckmann_lambda =
      std::is_same_v<MaskingForm, BeckmannHeightCorrelated<>> || std::is_same_v<MaskingForm, BeckmannSeparable<>>;
  static constexpr double null_sqrt_rate = beckmann_lambda ? 7.0 : 0.0;

  /// One texel's integrand in the arithmetic Real: double, or float for the quadrature's float
  /// kernel.
  template <class Real = double>
  struct Row {
    typename InReal<MaskingForm, Real>::type g2_over_mu;
    std::array<Real, channels> operator()(const BasicHalfVectorNode<Real>& node, Real t2) const {
      const Fraction<Real> p = Density::p(t2);
      const Fraction<Real> g = g2_over_mu(node.nl);
      const Real f = p.num * g.num * node.vh_over_nh / (p.den * g.den);
      std::array<Real, channels> out = Weights::weights(node.vh);
      for (Real& v : out) v *= f;
      return out;
    }
  };
  template <class Real = double>
  Row<Real> row(double mu, double alpha) const {
    return {{Real(mu), Real(alpha)}};
  }

  /// The delta limit alpha -> 0: h = n, l the mirror direction, G2 = 1, and the integral is
  /// K(h = n) = (v.h)/(mu (n.h)) w_c(mu) = w_c(mu) (../shared/docs/math.md, section 2).
  static std::array<double, channels> delta_limit(double mu) { return Weights::weights(mu); }
};

/// Calls fn(form) with a default-constructed tag of the masking form type (in arithmetic Real)
/// for the chosen distribution and masking; fn uses decltype(form)::type.
template <class T>
struct Tag {
  using type = T;
};
template <class Real, class Fn>
void with_masking_form(Distribution d, Masking m, Fn&& fn) {
  if (m == Masking::schlick_k) return fn(Tag<SchlickK<Real>>{});
  const bool hc = m == Masking::height_correlated;
  if (d == Distribution::ggx) {
    if (hc) return fn(Tag<GgxHeightCorrelated<Real>>{});
    return fn(Tag<GgxSeparable<Real>>{});
  }
  if (hc) return fn(Tag<BeckmannHeightCorrelated<Real>>{});
  return fn(Tag<BeckmannSeparable<Real>>{});
}

/// Calls fn(integrand) with the quadrature integrand for the chosen distribution and masking.
template <class Weights, class Fn>
void with_integrand(Distribution d, Masking m, Fn&& fn) {
  with_masking_form<double>(d, m, [&](auto form) {
    using Form = typename decltype(form)::type;
    if (d == Distribution::ggx) return fn(Integrand<GgxDensity, Form, Weights>{});
    return fn(Integrand<BeckmannDensity, Form, Weights>{});
  });
}


/// The level of the half-vector rule (quadrature_levels()) a table bakes with at the spec's level.
/// GGX: the same. Beckmann has no float kernel (BeckmannProfile::float_rows), so GGX's float
/// rungs cost it more than `fine`'s wide-panel rule in double and err more (the 128 x 128 DFG
/// table: draft 2180 nodes per texel, estimate 3.7e-9; fine 2080, 1.9e-9; medium 2980, 4.2e-10):
/// its draft and coarse take fine's rule and its fine medium's, so that its ladder, like GGX's,
/// falls in error as it rises in cost (beckmann_expected_error).
Level rule_level(const Job& spec);

/// The max estimate of each level's rule on the 128 x 128 Beckmann DFG table (rule_level; the
/// method = "auto" ladder of its dfg and energy tables; bench/quadrature_bench.cpp).
const PerLevel<double>& beckmann_expected_error();
/// KindInfo::model_expected_error of dfg and energy: Beckmann's ladder, or none (GGX's).
const PerLevel<double>* model_expected_error(const Job& spec);

/// The method as the file's self-description states it, for the spec's quadrature level and model.
std::string method_description(const Job& spec);

/// The NDFs of the reflection kinds, GGX the default.
inline constexpr Distribution distributions[] = {Distribution::ggx, Distribution::beckmann};

/// The reflection model of the file's self-description: distribution and masking.
Attributes model_attributes(const Job& job);

/// Relative cost of a column at mu, for the progress line: grazing columns need more phi panels.
inline double column_cost(double mu) { return 1 + std::max(0.0, -std::log2(std::max(mu, 1e-6))); }

/// Integrates column i of a reflection table, at mu, for every row with alpha > 0 (alphas, at
/// rows), and fills the rows with alpha = 0 from the delta limit. Cloned for AVX-512 and AVX2: the vector width
/// changes nothing in the result (no reassociation, no FMA contraction), only the speed.
template <class Integrand>
BRDFBAKE_FLATTENED_VECTOR_CLONES void integrate_column(
    const HalfVectorQuadrature& rule, const Integrand& integrand, Table& t, int i, double mu,
    const std::vector<double>& alphas, const std::vector<int>& rows) {
  constexpr int N = Integrand::channels;
  thread_local std::vector<Estimate<N>> out;  // kept per thread: no allocation per column
  out.resize(alphas.size());
  rule.integrate_column(mu, alphas, integrand, std::span(out));
  for (size_t k = 0; k < rows.size(); ++k) {
    for (int c = 0; c < N; ++c) {
      t.at(i, rows[k], c) = out[k].value[c];
      t.error_at(i, rows[k], c) = out[k].error[c];
    }
  }
  const auto delta = Integrand::delta_limit(mu);
  for (int j = 0; j < t.height(); ++j) {
    if (t.axes[1].parameter_at(j) > 0) continue;
    for (int c = 0; c < N; ++c) t.at(i, j, c) = delta[c];  // exact: error 0
  }
}

/// Fills a 2-D (mu, roughness) table with the integrals of `Weights` for the spec's model by the
/// quadrature.
template <class Weights>
void fill_table_by_quadrature(Table& t, const Job& spec, const ProgressFn& progress) {
  std::vector<double> alphas;
  std::vector<int> rows;
  for (int j = 0; j < t.height(); ++j) {
    const double alpha = t.axes[1].parameter_at(j);
    if (alpha > 0) alphas.push_back(alpha), rows.push_back(j);
  }
  const HalfVectorQuadrature& rule = half_vector_rule(rule_level(spec));
  with_integrand<Weights>(spec.distribution, spec.masking, [&](auto integrand) {
    parallel_items(
        t.width(),
        [&](int i) { integrate_column(rule, integrand, t, i, t.axes[0].parameter_at(i), alphas, rows); },
        progress, [&](int i) { return column_cost(t.axes[0].parameter_at(i)); });
  });
}


}  // namespace brdfbake::reflection
