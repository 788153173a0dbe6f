// SPDX-License-Identifier: MIT
// Rough dielectric albedo by deterministic quadrature over the microfacet normal h, in polar
// coordinates about the view v: c = v.h and the azimuth psi about v (psi = 0 towards n), so that
// d omega_h = dc dpsi and n.h = c mu + sin(theta_v) sqrt(1 - c^2) cos(psi). In these coordinates
// every edge of the integrand is simple: total internal reflection is c = c_crit, and the
// horizons of the reflected and the refracted direction and n.h = 0 are n.h = a(c), i.e. psi =
// acos(...) for each c. The inner rule in psi ends exactly at those edges; the outer rule in c
// is split where an edge appears (a square-root point, removed by clustering the nodes there) and
// graded towards the NDF's lobe at h = n (c = mu, psi = 0).
#include "kinds/glass.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "platform/cancel.h"
#include "integrate/gauss_legendre.h"
#include "physics/dielectric.h"
#include "physics/fresnel.h"
#include "tables/keys.h"
#include "brdfbake/tables/kind.h"
#include "kinds/expected_error.h"
#include "kinds/ior_keys.h"

namespace brdfbake {

namespace {

constexpr double eps = 0x1p-53;

/// Gauss-Legendre nodes per panel (value, estimate) at each ladder level, draft ... fine.
struct Orders {
  int high, low;
};
constexpr PerLevel<Orders> glass_orders{{5, 3}, {6, 4}, {7, 5}, {8, 6}, {10, 8}, {14, 11}};
Orders orders_at(Level level) { return glass_orders[level]; }

/// Everything one texel's integrand needs.
struct Texel {
  GlassModel model;
  double mu, s, theta_v;  ///< n.v, sin(theta_v), theta_v
  double alpha, eta, c_crit;
  bool smooth_refraction;  ///< |eta - 1| within the model's smooth_refraction_within
  double mu_lambda_v;  ///< mu Lambda(v), finite at mu = 0
  double log_gamma_v;  ///< ln Gamma(1 + Lambda(v)), the Beta masking's factor of v (one lgamma less per node)
  /// The n.h below which D is dropped: 0 for GGX; for Beckmann where D (n.h) < e^-45 / (pi
  /// alpha^2 cos^3) (< 1e-17 of the albedo): its exp(-tan^2 / alpha^2) is not analytic at n.h = 0,
  /// which would slow the convergence of every panel ending there.
  double z_floor;
  /// The width in n.l (n.t) of G2's layer at the horizon for a grazing view: Lambda(l) ~ alpha /
  /// (2 n.l) meets 1 + Lambda(v) ~ alpha / (2 mu) at n.l ~ mu (floored at 0.01: below, the layer
  /// costs more panels than its share of the albedo is worth).
  double layer;
};

/// The psi in [0, pi] up to which n.h = c mu + s w cos(psi) exceeds a: pi if it does at every
/// psi, 0 if at none.
double psi_above(const Texel& t, double c, double w, double a) {
  const double mid = c * t.mu, half = t.s * w;
  if (a <= mid - half) return pi;
  if (a >= mid + half) return 0;
  return std::acos(std::clamp((a - mid) / half, -1.0, 1.0));
}

/// The psi interval of the h at v.h = c whose mirror direction is above the horizon.
std::pair<double, double> reflection_range(const Texel& t, double c, double w) {
  if (t.model.masking_only_full_sphere) return {0, psi_above(t, c, w, t.z_floor)};
  return {0, c > 0 ? psi_above(t, c, w, std::max(t.mu / (2 * c), t.z_floor)) : 0};  // n.l = 2 c n.h - mu > 0
}

/// The psi interval of the h at v.h = c that refract v (no TIR) below the horizon: n.h > 0, and
/// for eta < 1, where t = -v / eta + k h with k > 0, n.t < 0 needs n.h < mu / (eta k).
std::pair<double, double> transmission_range(const Texel& t, double c, double w) {
  if (c <= t.c_crit) return {0, 0};
  const double k = dielectric::refraction_coefficient(c, t.eta);
  const bool upwards = k > 0 && !t.model.masking_only_full_sphere;
  return {upwards ? psi_above(t, c, w, t.mu / (t.eta * k)) : 0, psi_above(t, c, w, t.z_floor)};
}

/// G2 / mu of reflection for n.l = lz, finite at mu = 0: mu Lambda(l) = mu_Lambda(l) mu / lz.
double reflection_masking_over_mu(const Texel& t, double lz) {
  const double g1v_over_mu = 1 / (t.mu + t.mu_lambda_v);
  if (t.model.masking_only_full_sphere) return g1v_over_mu;
  if (lz <= 0) return 0;
  const Distribution d = t.model.distribution;
  switch (t.model.masking) {
    case Masking::height_correlated: return 1 / (t.mu + t.mu_lambda_v + mu_Lambda(d, lz, t.alpha) * (t.mu / lz));
    case Masking::separable: return g1v_over_mu * G1(d, lz, t.alpha);
    case Masking::schlick_k: return G1_schlick_k(lz, t.alpha) / (t.mu * (1 - t.alpha / 2) + t.alpha / 2);
  }
  return 0;
}

/// G2 / mu of refraction for n.t = tz < 0, finite at mu = 0 (where the Beta form vanishes).
double transmission_masking_over_mu(const Texel& t, double tz) {
  const double g1v_over_mu = 1 / (t.mu + t.mu_lambda_v);
  if (t.model.masking_only_full_sphere) return g1v_over_mu;
  if (tz >= 0) return 0;
  const double mu_lambda_t = mu_Lambda(t.model.distribution, -tz, t.alpha);
  switch (t.model.transmission) {
    case TransmissionMasking::pbrt_cycles: return 1 / (t.mu + t.mu_lambda_v + mu_lambda_t * (t.mu / -tz));
    case TransmissionMasking::separable: return g1v_over_mu * G1(t.model.distribution, -tz, t.alpha);
    case TransmissionMasking::height_correlated:
      if (t.mu == 0 || !std::isfinite(t.log_gamma_v)) return 0;
      return dielectric::beta_masking_given_v(t.log_gamma_v, t.mu_lambda_v / t.mu, mu_lambda_t / -tz) / t.mu;
  }
  return 0;
}

/// Appends `rule` mapped to [a, b], its nodes clustered quadratically at the flagged ends
/// (x - a ~ u^2): a square-root behaviour there becomes analytic in u.
void add_panel(const Rule1D& rule, double a, double b, bool cluster_a, bool cluster_b, Rule1D& out) {
  for (int i = 0; i < rule.size(); ++i) {
    const double u = rule.x[i];
    double x = u, dx = 1;
    if (cluster_a && cluster_b) x = u * u * (3 - 2 * u), dx = 6 * u * (1 - u);
    else if (cluster_a) x = u * u, dx = 2 * u;
    else if (cluster_b) x = 1 - (1 - u) * (1 - u), dx = 2 * (1 - u);
    out.x.push_back(a + (b - a) * x);
    out.w.push_back(rule.w[i] * (b - a) * dx);
  }
}

/// A break of the outer rule: where an edge of the integrand appears (clustered) or the lobe.
struct Break {
  double x;
  bool kink;
};

/// The composite rule on [lo, hi] split at `breaks`, clustered at each kink; each piece is
/// halved and each half graded (ratio 2, from `finest`) towards its end: the lobe, or an edge
/// whose neighbourhood carries the G2 layer of a grazing direction.
Rule1D piecewise_rule(const Rule1D& gl, std::vector<Break> breaks, double lo, double hi, double finest) {
  breaks.push_back({lo, false});
  breaks.push_back({hi, false});
  std::erase_if(breaks, [&](const Break& b) { return !(b.x >= lo && b.x <= hi); });
  std::sort(breaks.begin(), breaks.end(), [](const Break& a, const Break& b) { return a.x < b.x; });
  std::vector<Break> merged;
  for (const Break& b : breaks) {
    if (!merged.empty() && b.x - merged.back().x < 1e-13) merged.back().kink |= b.kink;
    else merged.push_back(b);
  }
  // The grading at a break reaches down to the distance of its neighbours, whose singularities
  // would otherwise sit just outside a wide panel and spoil its convergence.
  std::vector<double> fine(merged.size(), finest);
  for (size_t i = 0; i + 1 < merged.size(); ++i) {
    const double gap = merged[i + 1].x - merged[i].x;
    fine[i] = std::min(fine[i], gap / 2), fine[i + 1] = std::min(fine[i + 1], gap / 2);
  }
  Rule1D out;
  for (size_t i = 0; i + 1 < merged.size(); ++i) {
    const Break a = merged[i], b = merged[i + 1];
    const double m = (a.x + b.x) / 2;
    for (const Panel& p : graded_panels(a.x, m, a.x, fine[i], 0.25)) add_panel(gl, p.a, p.b, a.kink && p.a == a.x, false, out);
    for (const Panel& p : graded_panels(m, b.x, b.x, fine[i + 1], 0.25)) add_panel(gl, p.a, p.b, false, b.kink && p.b == b.x, out);
  }
  return out;
}

/// The roots of f on (a, b) where it changes sign between 48 equal steps, by bisection.
template <class F>
void add_roots(const F& f, double a, double b, std::vector<Break>& out) {
  constexpr int steps = 48;
  double x0 = a, f0 = f(a);
  for (int i = 1; i <= steps; ++i) {
    const double x1 = a + (b - a) * i / steps, f1 = f(x1);
    if ((f0 < 0) != (f1 < 0)) {
      double l = x0, r = x1;
      for (int k = 0; k < 60 && r - l > 1e-16; ++k) {
        const double m = (l + r) / 2;
        ((f(m) < 0) == (f0 < 0) ? l : r) = m;
      }
      out.push_back({(l + r) / 2, true});
    }
    x0 = x1, f0 = f1;
  }
}

/// Where edges appear or vanish in c: the c at which n.h = a(c) touches the extremes c mu +- s w
/// of n.h over psi. n.h > 0 at c = s; the reflection horizon a = mu / (2c) at c^2 = (1 +- s) / 2
/// (the roots of 4 c^4 - 4 c^2 + mu^2); the refraction horizon of eta < 1 numerically.
std::vector<Break> edges(const Texel& t, bool transmission) {
  std::vector<Break> b{{t.mu, false}, {1, true}};  // n.h ~ sqrt(1 - c) at c = 1 when mu = 0
  if (t.c_crit > 0) b.push_back({t.c_crit, true});
  // n.h = z_floor at the extremes cos(theta_c -+ theta_v) of n.h over psi (c = s for GGX)
  const double floor_angle = std::acos(t.z_floor);
  b.push_back({std::cos(floor_angle - t.theta_v), true});
  if (floor_angle + t.theta_v < pi / 2) b.push_back({std::cos(floor_angle + t.theta_v), true});
  if (t.z_floor > 0 && !transmission) b.push_back({t.mu / (2 * t.z_floor), true});  // max(mu / 2c, z_floor)
  if (!transmission && !t.model.masking_only_full_sphere) {
    b.push_back({std::sqrt((1 + t.s) / 2), true});
    b.push_back({std::sqrt((1 - t.s) / 2), true});
  }
  if (transmission && t.eta < 1 && !t.model.masking_only_full_sphere) {
    for (const double sign : {1.0, -1.0}) {
      add_roots([&](double c) {
        const double w = std::sqrt(sin2_of(c)), k = dielectric::refraction_coefficient(c, t.eta);
        return c * t.mu + sign * t.s * w - t.mu / (t.eta * k);
      }, t.c_crit, 1, b);
    }
  }
  return b;
}

/// The panel edges in psi on [lo, hi]: graded from psi = 0, where the lobe of D sits for c near
/// mu, its width there ~ max(alpha, |theta_c - theta_v|) / sqrt(s w), and from the horizons
/// (edges inside (0, pi)), next to which G2 has its layer, n.l or n.t ~ alpha (and Beckmann's D
/// its essential singularity at n.h = 0, z_floor away).
void psi_edges(const Texel& t, double c, double w, double lo, double hi, std::vector<double>& e) {
  const double sw = t.s * w;
  const double lobe = std::max(t.alpha, std::abs(std::acos(c) - t.theta_v));
  const double first = sw > 0 ? std::max(lobe / (2 * std::sqrt(sw)), 1e-9) : pi;
  e.assign({lo, hi});
  for (double x = first; x < hi; x = std::min(2 * x, x + 0.6)) {
    if (x > lo) e.push_back(x);
  }
  const double layer = std::max(std::min(t.z_floor > 0 ? std::min(t.alpha, t.z_floor) : t.alpha, t.layer) / 2, 1e-9);
  for (double x = layer; x < (hi - lo) / 2; x = std::min(2 * x, x + 0.6)) {
    if (lo > 0) e.push_back(lo + x);
    if (hi < pi) e.push_back(hi - x);
  }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
}

/// 2 integral over psi in [lo, hi] of f(n.h) (the mirror half psi < 0 alike).
template <class F>
double psi_integral(const Texel& t, const Rule1D& gl, double c, double w, std::pair<double, double> range, const F& f) {
  const auto [lo, hi] = range;
  if (hi <= lo) return 0;
  // Per-thread scratch: this runs once per outer node, and allocating here cost ~5% of a bake (perf).
  thread_local std::vector<double> e;
  thread_local Rule1D nodes;
  psi_edges(t, c, w, lo, hi, e);
  nodes.x.clear(), nodes.w.clear();
  for (size_t i = 0; i + 1 < e.size(); ++i) add_panel(gl, e[i], e[i + 1], i == 0 && lo > 0, i + 2 == e.size() && hi < pi, nodes);
  double sum = 0;
  for (int i = 0; i < nodes.size(); ++i) sum += nodes.w[i] * f(c * t.mu + t.s * w * std::cos(nodes.x[i]));
  return 2 * sum;
}

/// What part_at_order integrates: E_R, E_T, or what a smooth refraction loses to reflection,
/// integral F(v.h) G1(v) D (v.h) / mu dh over the visible normals.
enum class Part { reflection, transmission, smooth_loss };

/// The part's integral at one order: outer rule in c, inner in psi.
double part_at_order(const Texel& t, Part part, const Rule1D& gl, const std::vector<Break>& breaks) {
  const bool transmission = part == Part::transmission;
  const double lo = transmission ? t.c_crit : 0;
  const double lobe = (t.alpha * t.s + t.alpha * t.alpha) / 4;
  const double finest = std::min(t.z_floor > 0 ? std::min(lobe, t.z_floor / 2) : lobe, t.layer / 4);  // Beckmann's layer at z_floor
  const Rule1D outer = piecewise_rule(gl, breaks, lo, 1, finest);
  const Distribution d = t.model.distribution;
  double sum = 0;
  for (int i = 0; i < outer.size(); ++i) {
    const double c = outer.x[i], w = std::sqrt(sin2_of(c)), f = fresnel::dielectric(c, t.eta);
    double inner;
    if (transmission) {
      const double k = dielectric::refraction_coefficient(c, t.eta);
      inner = (1 - f) * psi_integral(t, gl, c, w, transmission_range(t, c, w), [&](double hz) {
        return D(d, hz, t.alpha) * transmission_masking_over_mu(t, -t.mu / t.eta + k * hz);
      });
    } else if (part == Part::reflection) {
      inner = f * psi_integral(t, gl, c, w, reflection_range(t, c, w), [&](double hz) {
        return D(d, hz, t.alpha) * reflection_masking_over_mu(t, dielectric::reflected_z(t.mu, c, hz));
      });
    } else {
      inner = f * psi_integral(t, gl, c, w, {0, psi_above(t, c, w, t.z_floor)}, [&](double hz) {
        return D(d, hz, t.alpha) / (t.mu + t.mu_lambda_v);
      });
    }
    sum += outer.w[i] * c * inner;
  }
  return sum;
}

Texel texel_of(const GlassModel& model, double mu, double alpha, double eta) {
  mu = std::clamp(mu, 0.0, 1.0);
  const double s = std::sqrt(sin2_of(mu));
  const double z_floor = model.distribution == Distribution::beckmann ? 1 / std::sqrt(1 + 45 * alpha * alpha) : 0;
  const double mu_lambda_v = mu_Lambda(model.distribution, mu, alpha);
  const bool smooth = std::abs(eta - 1) < model.smooth_refraction_within;
  return {model, mu, s, std::atan2(s, mu), alpha, eta, dielectric::critical_cos(eta), smooth,
          mu_lambda_v, mu > 0 ? dielectric::log_gamma(1 + mu_lambda_v / mu) : INFINITY, z_floor, std::max(mu, 0.01)};
}

}  // namespace

namespace {

/// glass_albedo, without its error estimate (about half the work at the production level) unless
/// `with_error`.
Estimate<2> albedo(const GlassModel& model, double mu, double alpha, double eta, Level level, bool with_error) {
  Estimate<2> e;
  if (alpha == 0) {  // a smooth interface: the mirror and Snell's direction
    const double f = eta == 1 ? 0 : fresnel::dielectric(std::clamp(mu, 0.0, 1.0), eta);  // F(0) = 1 but at eta = 1
    e.value = {f, 1 - f};
    e.error = {4 * eps, 4 * eps};
    return e;
  }
  const Texel t = texel_of(model, mu, alpha, eta);
  const Orders o = orders_at(level);
  for (int part = 0; part < 2; ++part) {
    // A smooth refraction passes 1 - F at every visible normal, whose weights integrate to 1
    // exactly (Heitz 2014 eq. 7): E_T is 1 minus the loss, which keeps it below 1 (the rule's
    // own sum of the visible normals is off by ~4e-12 at its finest level).
    const Part p = part == 0 ? Part::reflection : t.smooth_refraction ? Part::smooth_loss : Part::transmission;
    const std::vector<Break> breaks = edges(t, part == 1);
    const double high = part_at_order(t, p, gauss_legendre(o.high), breaks);
    e.value[part] = p == Part::smooth_loss ? 1 - high : high;
    if (!with_error) continue;
    // Two lower orders, lest one of them agree with the value by chance (a sign change of its
    // error): on 12^3 GGX tables against the finest level, |high - low| or |high - lower| alone
    // fall short of the true error (by up to 15x) at a few texels of the cheaper levels.
    const double low = part_at_order(t, p, gauss_legendre(o.low), breaks);
    const double lower = part_at_order(t, p, gauss_legendre(o.low - 1), breaks);
    e.error[part] = std::max(std::abs(high - low), std::abs(high - lower)) + 256 * eps * e.value[part];
  }
  return e;
}

}  // namespace

Estimate<2> glass_albedo(const GlassModel& model, double mu, double alpha, double eta, Level level) {
  return albedo(model, mu, alpha, eta, level, true);
}

GlassModel glass_model(const Job& spec) {
  return {spec.distribution, spec.masking, spec.transmission, false, spec.smooth_refraction_within};
}

double glass_eta(const Job& spec, double ior) { return spec.side == GlassSide::enter ? ior : 1 / ior; }

namespace {

/// The IOR axis of a glass table. Entering, its parameter is the relative eta; leaving, the
/// relative eta is 1 / IOR, and the axis says so.
Axis ior_axis_of(const Job& spec, int size) {
  Axis a = spec.ior;
  a.size = size;
  if (spec.side == GlassSide::leave) a.name = "IOR (leaving: relative eta = 1 / IOR)", a.parameter = "IOR";
  return a;
}

/// Stores the three channels E_R, E_T, E = E_R + E_T of one texel.
void store(Table& t, size_t texel, const Estimate<2>& e) {
  for (int c = 0; c < 2; ++c) t.values[3 * texel + c] = e.value[c], t.error[3 * texel + c] = e.error[c];
  t.values[3 * texel + 2] = e.value[0] + e.value[1];
  t.error[3 * texel + 2] = e.error[0] + e.error[1] + eps * t.values[3 * texel + 2];
}

std::string rule_description(Level level) {
  const Orders o = orders_at(level);
  return "deterministic quadrature over the microfacet normal h in double precision, polar "
         "coordinates about v (c = v.h, azimuth psi): Gauss-Legendre panels in c split at total "
         "internal reflection and where the horizons of the reflected and refracted directions "
         "appear (nodes clustered there), graded towards the NDF lobe at h = n; in psi panels "
         "ending exactly at those horizons and graded towards psi = 0; value at " +
         std::to_string(o.high) + " nodes per panel, error estimate = max |value - the same panels at " +
         std::to_string(o.low) + " or " + std::to_string(o.low - 1) + " nodes| + rounding (level " + name(level) + ")";
}

/// The refraction masking G2_T of a form, written out with its source.
std::string transmission_form(TransmissionMasking m) {
  switch (m) {
    case TransmissionMasking::height_correlated:
      return "G2_T = B(1 + Lambda(v), 1 + Lambda(t)) = Gamma(1 + Lambda(v)) Gamma(1 + Lambda(t)) / Gamma(2 + Lambda(v) + "
             "Lambda(t)), the height-correlated Beta form of refraction (Heitz 2014 eq. 101)";
    case TransmissionMasking::separable:
      return "G2_T = G1(v) G1(t) = 1 / ((1 + Lambda(v)) (1 + Lambda(t))), separable (Walter 2007 eq. 23)";
    case TransmissionMasking::pbrt_cycles:
      return "G2_T = 1 / (1 + Lambda(v) + Lambda(t)), the height-correlated form of reflection, which pbrt-v4 "
             "(DielectricBxDF) and Blender Cycles (bsdf_microfacet_eval, bsdf_microfacet_sample) use for refraction too";
  }
  return "?";
}

void describe(Table& t, const Job& spec, const std::string& method) {
  t.method = "quadrature";
  t.attributes.push_back({"method", method});
  t.attributes.push_back({"transmission_masking.form", transmission_form(spec.transmission)});
  if (spec.smooth_refraction_within > 0) {
    t.attributes.push_back({"smooth_refraction_within",
                            format_number(spec.smooth_refraction_within) + ": where |eta - 1| < " +
                                format_number(spec.smooth_refraction_within) +
                                ", refraction is a smooth interface's: every visible normal passes 1 - F(v.h), E_T = 1 - "
                                "integral F(v.h) G1(v) D (v.h) / mu dh over the visible normals (no masking of t), as Cycles' "
                                "bsdf_microfacet_sample: \"If "
                                "the IOR is close enough to 1.0, just treat the interaction as specular\" (1e-4)"});
  }
  t.attributes.push_back({"albedo", "flux albedo (importance transport, no 1 / eta^2): E_R = integral F(v.h) G2_R D (v.h) / mu "
                                    "dh over h whose mirror direction is above the horizon, E_T = integral (1 - F) G2_T D "
                                    "(v.h) / mu dh over h refracting below it; exact dielectric Fresnel with total "
                                    "internal reflection"});
}

const std::vector<Channel> albedo_channels{
    {"E_R", "reflection flux albedo integral F G2 D (v.h) / mu dh (mirror direction above the horizon)"},
    {"E_T", "transmission flux albedo integral (1 - F) G2 D (v.h) / mu dh (refracted direction below the horizon)"},
    {"E", "E_R + E_T, the albedo of the rough dielectric interface"}};

/// The outer rule over mu for E_avg: graded towards mu = 0 (the horizon layer of E, ~alpha wide,
/// and its mu ln mu term, as in energy.cpp)
/// and, for eta < 1, split at the critical cosine, where E has a square-root point, graded
/// towards it from both sides.
Rule1D mu_rule(const Rule1D& gl, double alpha, double eta) {
  const double finest = alpha > 0 ? std::clamp(alpha / 4, 0x1p-30, 0x1p-10) : 0x1p-6;
  const double cc = dielectric::critical_cos(eta);
  std::vector<Break> breaks;
  if (cc > 0) breaks = {{cc / 2, false}, {cc, true}};
  return piecewise_rule(gl, breaks, 0, 1, finest);
}

/// 2 integral E(mu) mu dmu of both parts at one outer order; the inner estimates add up in the
/// error (if `with_error`: the lower outer order needs only values).
Estimate<2> average_at_order(const GlassModel& m, const Rule1D& outer, double alpha, double eta, Level level, bool with_error) {
  Estimate<2> sum;
  for (int i = 0; i < outer.size(); ++i) {
    throw_if_stopped();  // per node (a texel's albedo): one average can take minutes at the finest level
    const Estimate<2> e = albedo(m, outer.x[i], alpha, eta, level, with_error);
    for (int c = 0; c < 2; ++c) {
      sum.value[c] += 2 * outer.x[i] * outer.w[i] * e.value[c];
      sum.error[c] += 2 * outer.x[i] * outer.w[i] * e.error[c];
    }
  }
  return sum;
}

Estimate<2> glass_average(const GlassModel& m, double alpha, double eta, Level level) {
  const Orders o = orders_at(level);
  const Estimate<2> high = average_at_order(m, mu_rule(gauss_legendre(o.high), alpha, eta), alpha, eta, level, true);
  const Estimate<2> low = average_at_order(m, mu_rule(gauss_legendre(o.low), alpha, eta), alpha, eta, level, false);
  Estimate<2> e;
  for (int c = 0; c < 2; ++c) {
    e.value[c] = high.value[c];
    e.error[c] = std::abs(high.value[c] - low.value[c]) + high.error[c] + 64 * eps * high.value[c];
  }
  return e;
}

Table bake_glass(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "glass",
                       {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1]),
                        ior_axis_of(spec, spec.size[2])},
                       albedo_channels);
  const GlassModel m = glass_model(spec);
  const int nx = t.width(), ny = t.height();
  const Level level = spec.level();
  parallel_items(nx * ny * t.depth(), [&](int i) {
    const int x = i % nx, y = i / nx % ny, z = i / nx / ny;
    const double eta = glass_eta(spec, t.axes[2].parameter_at(z));
    store(t, i, glass_albedo(m, t.axes[0].parameter_at(x), t.axes[1].parameter_at(y), eta, level));
  }, progress);
  describe(t, spec, rule_description(level));
  return t;
}

Table bake_glass_eavg(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "glass_eavg",
                       {roughness_axis(spec.size[0], spec.grid, spec.roughness), ior_axis_of(spec, spec.size[1])},
                       {{"E_R_avg", "2 integral_0^1 E_R(mu) mu dmu"},
                        {"E_T_avg", "2 integral_0^1 E_T(mu) mu dmu"},
                        {"E_avg", "2 integral_0^1 E(mu) mu dmu, E = E_R + E_T"}});
  const GlassModel m = glass_model(spec);
  const int nx = t.width();
  const Level level = spec.level();
  parallel_items(nx * t.height(), [&](int i) {
    const double eta = glass_eta(spec, t.axes[1].parameter_at(i / nx));
    store(t, i, glass_average(m, t.axes[0].parameter_at(i % nx), eta, level));
  }, progress);
  const Orders o = orders_at(level);
  describe(t, spec, "E_avg = 2 integral E(mu) mu dmu: Gauss-Legendre in mu on panels graded towards mu = 0 and split "
                    "at the critical cosine (" + std::to_string(o.high) + " and " + std::to_string(o.low) +
                    " nodes per panel; estimate = their difference + the inner estimates), E by " + rule_description(level));
  return t;
}

/// transmission_masking (the old name "uncorrelated" is refused: it said G1(i) G1(o) while the
/// form was pbrt's), side, smooth_refraction_within and the IOR axis.
void read_options(KeySource& keys, Job& job) {
  if (keys.text("transmission_masking") == "uncorrelated") {
    keys.fail("transmission_masking", keys.key_in("transmission_masking") +
                                          " is 'uncorrelated', a name no longer used (it computed 1 / (1 + Lambda_i + Lambda_o)): "
                                          "expected " + KeySource::one_of(transmission_masking_names.names()) +
                                          " (\"pbrt-cycles\" is that form, \"separable\" is G1(i) G1(o))");
  }
  job.transmission = keys.choice("transmission_masking", transmission_masking_names, TransmissionMasking::height_correlated);
  const std::string form = keys.key_in("smooth_refraction_within") + " must be a number in [0, 1) (Cycles: 1e-4)";
  if (const auto v = keys.number("smooth_refraction_within", form); v) {
    if (!(*v >= 0 && *v < 1)) keys.fail("smooth_refraction_within", form);
    job.smooth_refraction_within = *v;
  }
  job.side = keys.choice("side", glass_side_names, GlassSide::enter);
  read_ior_axis(keys, job, true);
}

std::vector<std::string> glass_channels(const Job&) { return {"E_R", "E_T", "E"}; }
std::vector<std::string> glass_eavg_channels(const Job&) { return {"E_R_avg", "E_T_avg", "E_avg"}; }

Attributes model_attributes(const Job& job) {
  return {{"distribution", std::string(name(job.distribution))},
          {"masking", std::string(name(job.masking))},
          {"transmission_masking", name(job.transmission)},
          {"side", name(job.side)}};
}

constexpr Distribution distributions[] = {Distribution::ggx, Distribution::beckmann};

/// Glass estimates run ~100x the DFG's two-rule estimates at the same level (16^3 Cycles table:
/// 3e-8 at production), so that auto does not bake the cheaper rungs only to discard them. The
/// DFG's own estimate is embedded and sharper since issue 15; glass keeps its two-rule figures.
PerLevel<double> expected_error() { return {2.2e-3, 1.25e-4, 5.4e-5, 3.4e-6, 4.4e-8, 1.5e-11}; }

}  // namespace

/// Two kinds in one file: glass_eavg averages glass's own albedo integrator over mu.
extern const KindInfo glass_kind{
    .name = "glass",
    .dimensions = 3,
    .axes_text = "a 3-D table over (NoV, roughness, IOR)",
    .engine_layout = true,
    .distributions = distributions,
    .read_options = read_options,
    .channels = glass_channels,
    .bake = bake_glass,
    .model_attributes = model_attributes,
    .expected_error = expected_error(),
};

extern const KindInfo glass_eavg_kind{
    .name = "glass_eavg",
    .axes_text = "a 2-D table over (roughness, IOR)",
    .distributions = distributions,
    .read_options = read_options,
    .channels = glass_eavg_channels,
    .bake = bake_glass_eavg,
    .model_attributes = model_attributes,
    .expected_error = expected_error(),
};

}  // namespace brdfbake
