// SPDX-License-Identifier: MIT
// Rough dielectric albedo by deterministic quadrature over the microfacet normal h, in polar
// coordinates about the view v: c = v.h and the azimuth psi about v (psi = 0 towards n), so that
// d omega_h = dc dpsi and n.h = c mu + sin(theta_v) sqrt(1 - c^2) cos(psi). In these coordinates
// every edge of the integrand is simple: total internal reflection is c = c_crit, and the
// horizons of the reflected and the refracted direction and n.h = 0 are n.h = a(c), i.e. psi =
// acos(...) for each c. The inner rule in psi ends exactly at those edges; the outer rule in c
// is split where an edge appears (a square-root point, removed by clustering the nodes there) and
// graded towards the NDF's lobe at h = n (c = mu, psi = 0).
// For eta >= 1 none of these edges depends on eta (no total internal reflection, no refraction
// upwards), so a table's column over the IOR axis makes its nodes, D and the reflection's psi
// integrals once (only F(c) and the masking of t change with eta); the refraction integrand of the
// default model (GGX, the Beta masking, its Gamma ratio in two logs and an exp: glass_masking.h)
// and its reflection integrand (GGX, height-correlated) are branch-free loops, vectorised.
// Orders and error estimates. Refraction, integrated anew for every eta (~80% of a bake), converges
// ~100x faster than reflection at the same order, and reflection's psi integrals serve every eta
// of a column (~7% of a bake): each level integrates reflection at two nodes per panel more than
// refraction (three at medium, one at production), so that the two parts' errors are of one size
// (GlassRule).
// Refraction's estimate is the sum over panels (in psi per outer node, then in c) of the decay of
// each panel's last four Legendre coefficients, from null rules on the value's own nodes
// (glass_null_rules.h; Berntsen & Espelid 1991), carried to the rule's degree. These overstate a
// resolved refraction by 1e5 - 1e7 on some texels (fine: 6.5e-7 stated where the error is 1e-13):
// the last four coefficients of panels at the NDF lobe decay faster and faster (a_{n-1} / a_{n-2}
// ~ 0.14 where a_{n-2} / a_{n-3} ~ 0.26), which a constant carry cannot see, and a sharper carry
// (the power squared, or to the 3/2) left values unbounded (squared: 3 at fine, 432 at coarse; 3/2:
// 93 at coarse). So where a texel's null-rule estimate exceeds its level's trust (~half the
// level's reflection estimate), it is capped by max |value - the same panels at one and two nodes
// fewer|, an extra pass on 5% of the texels at fine. Reflection keeps max |value - the same panels
// at two and three nodes fewer|: the error of Gauss-Legendre panels at the grazing layer of its
// G2 (n.l ~ mu) oscillates in sign with the order, which the coefficients do not show (the null
// rules fell short of it by up to 250x); so does a smooth refraction's loss (albedo_on). Measured
// on a 12 x 12 x 4 table against the rule at 20 nodes per panel (bench/glass_bench.cpp,
// tests/tables/glass_estimate_test.cpp), every value of every level is bounded but 4 at
// production and finest (reflection at alpha = 0.0017, NoV = 0.96: errors of 4e-14 - 6e-13, 3x
// their estimates, below the tests' floor of 1e-12); the max estimate is 2.6x the max true error
// at finest, 5.5x at production, 9.5x at fine, 50x at medium, 490x at coarse and 1100x at draft,
// where refraction's estimate, capped by the difference to 5 and 4 (4 and 3) nodes, is still ~500x
// its error. On the default 16^3 table (method = "auto" at 1e-7) medium states 4.7e-8 where its
// true error is ~1.5e-9, and is auto's level (5.2e-8 on a 64 x 64 x 4 table: reflection at 9
// nodes per panel stated 9.7e-8 there, too close to 1e-7 for larger tables).
#include "kinds/glass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "platform/cancel.h"
#include "integrate/gauss_legendre.h"
#include "integrate/fixed_math.h"
#include "integrate/vector_clones.h"
#include "physics/dielectric.h"
#include "physics/fresnel.h"
#include "tables/keys.h"
#include "brdfbake/tables/kind.h"
#include "kinds/glass_masking.h"
#include "kinds/glass_null_rules.h"
#include "kinds/ior_keys.h"

namespace brdfbake {

namespace {

constexpr double eps = 0x1p-53;

/// The rule of one ladder level: Gauss-Legendre nodes per panel (in c and in psi) of each part,
/// and where refraction's null-rule estimate is checked against lower orders.
struct GlassRule {
  /// Refraction's order: its integrand, per eta, is ~80% of a bake, and it converges ~100x
  /// faster than reflection's at the same order (the G2 layer at grazing views is reflection's).
  int refraction;
  /// Reflection's order, above refraction's: its psi integrals serve every eta of a column
  /// (~7% of a bake at fine), and its error is what a level's error is.
  int reflection;
  /// Refraction's null-rule estimate above this is capped by the difference to the same panels
  /// at one and two nodes fewer (albedo_on). The null rules overstate a resolved refraction by
  /// up to 1e7 (their last four coefficients decay faster than the carry assumes); the
  /// threshold, ~half the level's max reflection estimate on the default 16^3 table, limits the
  /// extra passes to the few texels where that overstatement would be the table's estimate
  /// (fine: 5% of the texels).
  double trust;
};

/// The ladder, draft ... finest; glass_albedo_at_order's rule at `order` is {order, order, inf}.
constexpr PerLevel<GlassRule> glass_rules{{5, 7, 3e-7}, {6, 8, 1e-7}, {7, 10, 3e-8}, {8, 10, 1e-8}, {10, 11, 1e-9}, {14, 16, 1e-10}};
const GlassRule& rule_at(Level level) { return glass_rules[level]; }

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
  /// The width of that layer in c, where the outer rule is graded towards the edges: layer, but
  /// for refraction at eta > 1 (refraction_texel) layer / eta.
  double c_layer;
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
      return glass_masking::beta_masking_given_v(t.log_gamma_v, t.mu_lambda_v / t.mu, mu_lambda_t / -tz) / t.mu;
  }
  return 0;
}

/// Whether ggx_beta_integrands computes this texel's refraction integrand (GGX, the Beta form,
/// mu > 0): the default model, and the costliest (the Gamma ratio at every node and eta).
bool has_vector_refraction(const Texel& t) {
  return t.model.distribution == Distribution::ggx && t.model.transmission == TransmissionMasking::height_correlated &&
         !t.model.masking_only_full_sphere && t.mu > 0 && std::isfinite(t.log_gamma_v);
}

/// D G2_T / mu at n psi nodes (n.h = hz, D = d) of the outer node with refraction coefficient
/// k: transmission_masking_over_mu's Beta case as one loop without branches, which GCC
/// vectorises (fixed_math keeps the bits of the scalar path at every width).
BRDFBAKE_FLATTENED_VECTOR_CLONES void ggx_beta_integrands(const Texel& t, double k, int n, const double* hz, const double* d,
                                                          double* out) {
  const double a2 = t.alpha * t.alpha, log_gamma_v = t.log_gamma_v, lambda_v = t.mu_lambda_v / t.mu;
  const double tz0 = -t.mu / t.eta, over_mu = 1 / t.mu;
  for (int j = 0; j < n; ++j) {
    const double tz = tz0 + k * hz[j];
    const bool below = tz < 0;  // else t is above the horizon: 0
    const double x = below ? -tz : 1;
    // Lambda(t) = mu_Lambda(x) / x (ggx::mu_Lambda) with one division
    const double a2_sin2 = a2 * sin2_of(x), lambda_t = a2_sin2 / (2 * x * (x + std::sqrt(x * x + a2_sin2)));
    const double g2_over_mu = glass_masking::beta_masking_given_v(log_gamma_v, lambda_v, lambda_t) * over_mu;
    out[j] = below ? d[j] * g2_over_mu : 0;
  }
}

/// Whether ggx_reflection_integrands computes this texel's reflection integrand: GGX with the
/// height-correlated G2 of the default model.
bool has_vector_reflection(const Texel& t) {
  return t.model.distribution == Distribution::ggx && t.model.masking == Masking::height_correlated && !t.model.masking_only_full_sphere;
}

/// D G2_R / mu at n psi nodes (n.h = hz, D = d) of the outer node c: reflection_masking_over_mu's
/// height-correlated GGX case as one loop without branches, the same operations and so the same
/// bits (a scalar division chain per node was ~4% of a bake).
BRDFBAKE_FLATTENED_VECTOR_CLONES void ggx_reflection_integrands(const Texel& t, double c, int n, const double* hz, const double* d,
                                                                double* out) {
  const double mu = t.mu, mu_lambda_v = t.mu_lambda_v, alpha = t.alpha;
  for (int j = 0; j < n; ++j) {
    const double lz = dielectric::reflected_z(mu, c, hz[j]);
    const bool above = lz > 0;  // else the mirror direction is below the horizon: 0
    const double x = above ? lz : 1;
    const double g2_over_mu = 1 / (mu + mu_lambda_v + ggx::mu_Lambda(x, alpha) * (mu / x));
    out[j] = above ? d[j] * g2_over_mu : 0;
  }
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
  // c = 1 (h = v) is a square-root point only at mu = 0, where n.h = 0 appears there (c = s = 1):
  // for mu > 0 the psi range near c = 1 is the whole [0, pi] (n.h ~ mu everywhere), over which the
  // psi integral is even in w = sqrt(1 - c^2) and so analytic in c. Clustered there anyway, the
  // last panel's coefficients decayed slowly: refraction's estimate at coarse was 14x larger.
  std::vector<Break> b{{t.mu, false}, {1, t.mu == 0}};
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

/// The psi nodes of one outer node c on `range`, appended to `nodes` (with their weights): panels
/// from psi_edges, clustered at a horizon inside (0, pi).
void add_psi_nodes(const Texel& t, const Rule1D& gl, double c, double w, std::pair<double, double> range, Rule1D& nodes) {
  const auto [lo, hi] = range;
  if (hi <= lo) return;
  // Per-thread scratch: this runs once per outer node, and allocating here cost ~5% of a bake (perf).
  thread_local std::vector<double> e;
  psi_edges(t, c, w, lo, hi, e);
  for (size_t i = 0; i + 1 < e.size(); ++i) add_panel(gl, e[i], e[i + 1], i == 0 && lo > 0, i + 2 == e.size() && hi < pi, nodes);
}

/// One part's nodes over h at one order, and what of the integrand does not depend on eta: the
/// outer rule in c and, per outer node, either the whole psi integral (reflection: only F(c)
/// depends on eta) or the psi nodes' n.h and D (refraction, whose masking of t does). For eta >= 1
/// nothing here depends on eta (no total internal reflection, no refraction upwards), so one
/// HalfVectorNodes serves a whole IOR column of a table.
struct HalfVectorNodes {
  int order = 0;                   ///< nodes per panel, in c and in psi
  Rule1D outer;
  std::vector<double> reflection;  ///< per outer node: 2 integral D G2_R / mu dpsi
  std::vector<int> begin;          ///< per outer node + 1: its first psi node (refraction)
  std::vector<double> hz, weight, d;
};

/// The safety factor of glass_null::panel_error: on the 12 x 12 x 4 table of bench/glass_bench.cpp
/// and the texels of tests/tables/glass_estimate_test.cpp, measured against 20 nodes per panel.
constexpr double null_safety = 1;

/// A sum over panels and its error estimate, the sum of the panels' null-rule estimates (no
/// cancellation between panels).
struct PanelSum {
  double value = 0, error = 0;
};

/// glass_null::panel_error of `count` panels of n nodes, as one loop that GCC vectorises.
BRDFBAKE_VECTOR_CLONES void panel_errors(const glass_null::Coefficients* c, int count, int n, double* out) {
  for (int p = 0; p < count; ++p) out[p] = glass_null::panel_error(c[p], n, null_safety);
}

/// sum_j w[j] f[j] over `count` nodes in panels of n (from a panel's first node), summed panel by
/// panel; with_error, the sum of the panels' null-rule estimates too.
PanelSum panel_sum(const glass_null::NullRules& rules, const double* w, const double* f, int count, bool with_error = true) {
  const int n = rules.n, panels = count / n;
  thread_local std::vector<glass_null::Coefficients> coefficients;
  thread_local std::vector<double> errors;
  if (with_error) coefficients.resize(panels), errors.resize(panels);
  PanelSum out;
  for (int p = 0; p < panels; ++p) {
    glass_null::Coefficients c;
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      const double wf = w[p * n + j] * f[p * n + j];
      sum += wf;
      if (with_error) c.add(rules, j, wf);
    }
    out.value += sum;
    if (with_error) coefficients[p] = c;
  }
  if (!with_error) return out;
  panel_errors(coefficients.data(), panels, n, errors.data());
  for (int p = 0; p < panels; ++p) out.error += errors[p];
  return out;
}

/// The psi interval of the h at v.h = c that a refraction part integrates over: the smooth
/// interface's visible normals, or those of transmission_range.
std::pair<double, double> refraction_range(const Texel& t, double c, double w) {
  return t.smooth_refraction ? std::pair{0.0, psi_above(t, c, w, t.z_floor)} : transmission_range(t, c, w);
}

/// n.h = base + amplitude cos(psi) and D(n.h) at n psi nodes: one loop without branches, which
/// GCC vectorises for GGX (fixed::cos gives the scalar bits at every width).
BRDFBAKE_FLATTENED_VECTOR_CLONES void normals_at(double base, double amplitude, const double* psi, int n, Distribution dist,
                                                 double alpha, double* hz, double* d) {
  for (int j = 0; j < n; ++j) hz[j] = base + amplitude * fixed::cos(psi[j]);
  if (dist == Distribution::ggx) {
    for (int j = 0; j < n; ++j) d[j] = ggx::D(hz[j], alpha);
  } else {
    for (int j = 0; j < n; ++j) d[j] = D(dist, hz[j], alpha);
  }
}

/// Fills `n` (its memory reused: one per thread and order) with the part's nodes at t.
void make_half_vector_nodes(const Texel& t, bool transmission, const Rule1D& gl, HalfVectorNodes& n) {
  const double lo = transmission ? t.c_crit : 0;
  const double lobe = (t.alpha * t.s + t.alpha * t.alpha) / 4;
  const double finest = std::min(t.z_floor > 0 ? std::min(lobe, t.z_floor / 2) : lobe, t.c_layer / 4);  // Beckmann's layer at z_floor
  n.order = gl.size();
  n.outer = piecewise_rule(gl, edges(t, transmission), lo, 1, finest);
  n.reflection.clear(), n.begin.assign(1, 0), n.hz.clear(), n.weight.clear(), n.d.clear();
  const glass_null::NullRules& rules = glass_null::null_rules(n.order);
  thread_local Rule1D psi;
  thread_local std::vector<double> hz, d, integrand;
  for (int i = 0; i < n.outer.size(); ++i) {
    const double c = n.outer.x[i], w = std::sqrt(sin2_of(c));
    psi.x.clear(), psi.w.clear();
    add_psi_nodes(t, gl, c, w, transmission ? refraction_range(t, c, w) : reflection_range(t, c, w), psi);
    hz.resize(psi.size()), d.resize(psi.size());
    normals_at(c * t.mu, t.s * w, psi.x.data(), psi.size(), t.model.distribution, t.alpha, hz.data(), d.data());
    if (transmission) {
      n.hz.insert(n.hz.end(), hz.begin(), hz.end());
      n.d.insert(n.d.end(), d.begin(), d.end());
      n.weight.insert(n.weight.end(), psi.w.begin(), psi.w.end());
      n.begin.push_back(static_cast<int>(n.hz.size()));
      continue;
    }
    integrand.resize(psi.size());
    if (has_vector_reflection(t)) {
      ggx_reflection_integrands(t, c, psi.size(), hz.data(), d.data(), integrand.data());
    } else {
      for (int j = 0; j < psi.size(); ++j) integrand[j] = d[j] * reflection_masking_over_mu(t, dielectric::reflected_z(t.mu, c, hz[j]));
    }
    // Summed panel by panel as refraction's is; its estimate is by_difference's, not the null rules'.
    n.reflection.push_back(2 * panel_sum(rules, psi.w.data(), integrand.data(), psi.size(), false).value);  // psi < 0 alike
  }
}

/// What part_at_eta integrates: E_R, E_T, or what a smooth refraction loses to reflection,
/// integral F(v.h) G1(v) D (v.h) / mu dh over the visible normals.
enum class Part { reflection, transmission, smooth_loss };

/// The part's integral over h at t.eta on nodes made for it (or for any eta >= 1 if t.eta >= 1),
/// and its error estimate: the outer panels' null rules on the inner integrals, plus the inner
/// integrals' own estimates.
PanelSum part_at_eta(const Texel& t, Part part, const HalfVectorNodes& n) {
  const bool vector_refraction = part == Part::transmission && has_vector_refraction(t);
  const glass_null::NullRules& rules = glass_null::null_rules(n.order);
  thread_local std::vector<double> outer, integrand;
  outer.resize(n.outer.size());
  double inner_error = 0;
  for (int i = 0; i < n.outer.size(); ++i) {
    const double c = n.outer.x[i], f = fresnel::dielectric(c, t.eta);
    PanelSum inner;
    double factor;
    if (part == Part::reflection) {
      factor = f, inner = {n.reflection[i], 0};  // reflection's error: by_difference
    } else {
      const double k = dielectric::refraction_coefficient(c, t.eta);
      const int first = n.begin[i], count = n.begin[i + 1] - first;
      integrand.resize(std::max<size_t>(integrand.size(), count));
      if (vector_refraction) {
        ggx_beta_integrands(t, k, count, n.hz.data() + first, n.d.data() + first, integrand.data());
      } else {
        for (int j = 0; j < count; ++j) {
          const double d = n.d[first + j];
          integrand[j] = part == Part::transmission ? d * transmission_masking_over_mu(t, -t.mu / t.eta + k * n.hz[first + j])
                                                    : d / (t.mu + t.mu_lambda_v);
        }
      }
      const PanelSum psi = panel_sum(rules, n.weight.data() + first, integrand.data(), count);
      factor = part == Part::transmission ? 1 - f : f;
      inner = {2 * psi.value, 2 * psi.error};
    }
    outer[i] = c * factor * inner.value;
    inner_error += n.outer.w[i] * c * factor * inner.error;
  }
  PanelSum sum = panel_sum(rules, n.outer.w.data(), outer.data(), n.outer.size());
  sum.error += inner_error;
  return sum;
}

Texel texel_of(const GlassModel& model, double mu, double alpha, double eta) {
  mu = std::clamp(mu, 0.0, 1.0);
  const double s = std::sqrt(sin2_of(mu));
  const double z_floor = model.distribution == Distribution::beckmann ? 1 / std::sqrt(1 + 45 * alpha * alpha) : 0;
  const double mu_lambda_v = mu_Lambda(model.distribution, mu, alpha);
  const bool smooth = std::abs(eta - 1) < model.smooth_refraction_within;
  return {model, mu, s, std::atan2(s, mu), alpha, eta, dielectric::critical_cos(eta), smooth,
          mu_lambda_v, mu > 0 ? dielectric::log_gamma(1 + mu_lambda_v / mu) : INFINITY, z_floor, std::max(mu, 0.01), std::max(mu, 0.01)};
}

}  // namespace

namespace {

/// The nodes of both parts at one texel: reflection at its order and two lower ones (its
/// estimate), refraction at its order (its estimate from the null rules) and, made when first
/// needed, at lower orders: one and two nodes fewer where the null rules are capped, two and three
/// fewer for a smooth refraction's loss.
struct TexelNodes {
  HalfVectorNodes reflection[3];
  std::array<HalfVectorNodes, glass_null::max_order + 1> transmission;  ///< by order
  std::array<bool, glass_null::max_order + 1> made{};  ///< transmission[order] made for this texel
  Texel refraction;  ///< the texel refraction's nodes were made for (refraction_texel)
  GlassRule rule{};
  bool with_error = true;  ///< reflection[1], [2] made: albedo_on estimates the error
};

/// The orders of a value and of its difference estimate's two lower rules.
std::array<int, 3> difference_orders(int order) { return {order, order - 2, order - 3}; }

/// t with the layer of refraction's G2 for etas up to eta_max: for eta > 1, n.t = -mu / eta + k n.h
/// reaches -mu / eta at the horizon n.h = 0 of h, so that Lambda(t) ~ alpha eta / (2 mu) there:
/// the layer is eta times thinner than reflection's. Ungraded in c, it cost refraction 1.4e-7 at
/// the production level at eta = 199 (Cycles' IOR axis), which the null rules did not see; graded,
/// 3e-11 at draft (in psi the reflection's grading suffices: grading it too cost 4% for nothing).
Texel refraction_texel(const Texel& t, double eta_max) {
  Texel r = t;
  r.c_layer = t.layer / std::max(eta_max, 1.0);
  return r;
}

/// Fills `n` with the nodes of t under `rule` (refraction's at its order only: lower orders are
/// made by transmission_nodes when needed), refraction's graded for the etas up to eta_max that
/// share them; reflection's lower orders only `with_error`.
void make_texel_nodes(const Texel& t, const GlassRule& rule, double eta_max, bool with_error, TexelNodes& n) {
  const std::array<int, 3> orders = difference_orders(rule.reflection);
  for (int k = 0; k < (with_error ? 3 : 1); ++k) make_half_vector_nodes(t, false, gauss_legendre(orders[k]), n.reflection[k]);
  n.refraction = refraction_texel(t, eta_max);
  n.made.fill(false);
  make_half_vector_nodes(n.refraction, true, gauss_legendre(rule.refraction), n.transmission[rule.refraction]);
  n.made[rule.refraction] = true;
  n.rule = rule, n.with_error = with_error;
}

/// Refraction's nodes at `order`, made on first use for the texel of `n`.
const HalfVectorNodes& transmission_nodes(TexelNodes& n, int order) {
  if (!n.made[order]) make_half_vector_nodes(n.refraction, true, gauss_legendre(order), n.transmission[order]), n.made[order] = true;
  return n.transmission[order];
}

/// max |high - the same part on two lower rules' nodes| (+ rounding): two lower orders, lest one
/// of them agree with the value by chance (a sign change of its error).
double difference_error(const Texel& t, Part part, double high, const HalfVectorNodes& low, const HalfVectorNodes& lower) {
  const double d_low = std::abs(high - part_at_eta(t, part, low).value), d_lower = std::abs(high - part_at_eta(t, part, lower).value);
  return std::max(d_low, d_lower) + 256 * eps * std::abs(high);
}

/// A part's value on nodes[0] and, `with_error`, difference_error on nodes[1], nodes[2].
Estimate<1> by_difference(const Texel& t, Part part, const HalfVectorNodes& high, const HalfVectorNodes& low,
                          const HalfVectorNodes& lower, bool with_error) {
  const double value = part_at_eta(t, part, high).value;
  return {{value}, {with_error ? difference_error(t, part, value, low, lower) : 0}};
}

/// The albedo at t.eta on nodes made for it (or for any eta >= 1 if t.eta >= 1), with its error
/// estimate. Reflection's estimate is max |value - the same panels at two lower orders|: its G2
/// layer at grazing views (n.l ~ mu) has an error that changes sign with the order and that the
/// null rules do not see (on the 12 x 12 x 4 table they fall short of it by up to 250x at
/// production), while its nodes over h serve every eta of a column, so that the two lower orders
/// cost little. So is a smooth refraction's loss, whose F(v.h) at |eta - 1| < 1e-4 rises from 0
/// to 1 within c ~ sqrt(eta^2 - 1) of 0, which no panel resolves (the null rules missed it by
/// 25x). Refraction's estimate is the null rules' (part_at_eta): its integrand, per eta, is where
/// the time goes. Where that estimate exceeds the rule's trust, it is capped by the difference to
/// the same panels at one and two nodes fewer (min of the two: each bounds the error on the
/// tables of glass_estimate_test). Without n.with_error, reflection's and a smooth loss's errors
/// are 0.
Estimate<2> albedo_on(const Texel& t, TexelNodes& n) {
  Estimate<2> e;
  const Estimate<1> r = by_difference(t, Part::reflection, n.reflection[0], n.reflection[1], n.reflection[2], n.with_error);
  e.value[0] = r.value[0], e.error[0] = r.error[0];
  const int order = n.rule.refraction;
  if (t.smooth_refraction) {
    // A smooth refraction passes 1 - F at every visible normal, whose weights integrate to 1
    // exactly (Heitz 2014 eq. 7): E_T is 1 minus the loss, which keeps it below 1 (the rule's
    // own sum of the visible normals is off by ~4e-12 at its finest level).
    const double loss = part_at_eta(t, Part::smooth_loss, n.transmission[order]).value;
    e.value[1] = 1 - loss;
    if (n.with_error) {
      const std::array<int, 3> orders = difference_orders(order);
      e.error[1] = difference_error(t, Part::smooth_loss, loss, transmission_nodes(n, orders[1]), transmission_nodes(n, orders[2]));
    }
    return e;
  }
  const PanelSum sum = part_at_eta(t, Part::transmission, n.transmission[order]);
  double error = sum.error;
  if (n.with_error && error > n.rule.trust) {
    error = std::min(error, difference_error(t, Part::transmission, sum.value, transmission_nodes(n, order - 1),
                                             transmission_nodes(n, order - 2)));
  }
  e.value[1] = sum.value, e.error[1] = error + 256 * eps * sum.value;
  return e;
}

/// The albedo of a smooth interface (alpha = 0): the mirror and Snell's direction.
Estimate<2> smooth_albedo(double mu, double eta) {
  const double f = eta == 1 ? 0 : fresnel::dielectric(std::clamp(mu, 0.0, 1.0), eta);  // F(0) = 1 but at eta = 1
  return {{f, 1 - f}, {4 * eps, 4 * eps}};
}

/// glass_albedo at every eta of `etas` (one column of a table) under `rule`, the estimates of
/// reflection complete only `with_error` (glass_eavg's lower outer order needs only values). The
/// nodes of every eta >= 1 are the same, and made once.
std::vector<Estimate<2>> albedo_column(const GlassModel& model, double mu, double alpha, const std::vector<double>& etas,
                                       const GlassRule& rule, bool with_error = true) {
  std::vector<Estimate<2>> out;
  if (alpha == 0) {
    for (const double eta : etas) out.push_back(smooth_albedo(mu, eta));
    return out;
  }
  // Per-thread: the nodes' memory is reused from column to column (no allocation once warm).
  thread_local TexelNodes shared, own;
  bool made = false;
  const double eta_max = *std::max_element(etas.begin(), etas.end());
  for (const double eta : etas) {
    const Texel t = texel_of(model, mu, alpha, eta);
    if (eta < 1) {
      make_texel_nodes(t, rule, eta, with_error, own);
      out.push_back(albedo_on(t, own));
      continue;
    }
    if (!made) make_texel_nodes(t, rule, eta_max, with_error, shared), made = true;
    out.push_back(albedo_on(t, shared));
  }
  return out;
}

}  // namespace

Estimate<2> glass_albedo(const GlassModel& model, double mu, double alpha, double eta, Level level) {
  return albedo_column(model, mu, alpha, {eta}, rule_at(level))[0];
}

Estimate<2> glass_albedo_at_order(const GlassModel& model, double mu, double alpha, double eta, int order) {
  return albedo_column(model, mu, alpha, {eta}, {order, order, INFINITY})[0];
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
  const GlassRule& r = rule_at(level);
  return "deterministic quadrature over the microfacet normal h in double precision, polar "
         "coordinates about v (c = v.h, azimuth psi): Gauss-Legendre panels in c split at total "
         "internal reflection and where the horizons of the reflected and refracted directions "
         "appear (nodes clustered there), graded towards the NDF lobe at h = n; in psi panels "
         "ending exactly at those horizons and graded towards psi = 0; " +
         std::to_string(r.reflection) + " nodes per panel for reflection, " + std::to_string(r.refraction) +
         " for refraction; error estimate of reflection = max |value - the same panels at " + std::to_string(r.reflection - 2) +
         " or " + std::to_string(r.reflection - 3) + " nodes| (of a smooth refraction's loss at " + std::to_string(r.refraction - 2) +
         " or " + std::to_string(r.refraction - 3) + "), of refraction = the sum over panels of the decay of their last "
         "four Legendre coefficients (null rules on the value's own nodes) carried to the rule's degree, above " +
         format_number(r.trust) + " capped by max |value - the same panels at " + std::to_string(r.refraction - 1) + " or " +
         std::to_string(r.refraction - 2) + " nodes|; + rounding (level " + name(level) + ")";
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

/// The etas of an axis that share their mu rule and their nodes over h, as indices into `etas`:
/// all eta >= 1 in one group (no critical cosine), each eta < 1 alone.
std::vector<std::vector<int>> eta_groups(const std::vector<double>& etas) {
  std::vector<std::vector<int>> groups(1);
  for (int z = 0; z < static_cast<int>(etas.size()); ++z) {
    if (etas[z] >= 1) groups[0].push_back(z);
    else groups.push_back({z});
  }
  if (groups[0].empty()) groups.erase(groups.begin());
  return groups;
}

/// 2 integral E(mu) mu dmu of both parts on the mu rule `outer` for every eta of `etas` (which
/// share the rule's critical cosine); the inner estimates add up in the error (complete only
/// `with_error`: the lower outer order needs only values).
std::vector<Estimate<2>> average_on(const GlassModel& m, const Rule1D& outer, double alpha, const std::vector<double>& etas,
                                    const GlassRule& rule, bool with_error) {
  std::vector<Estimate<2>> sum(etas.size());
  for (int i = 0; i < outer.size(); ++i) {
    throw_if_stopped();  // per node (a column of albedos): one average can take minutes at the finest level
    const std::vector<Estimate<2>> e = albedo_column(m, outer.x[i], alpha, etas, rule, with_error);
    for (size_t k = 0; k < etas.size(); ++k) {
      for (int c = 0; c < 2; ++c) {
        sum[k].value[c] += 2 * outer.x[i] * outer.w[i] * e[k].value[c];
        sum[k].error[c] += 2 * outer.x[i] * outer.w[i] * e[k].error[c];
      }
    }
  }
  return sum;
}

/// E_avg of both parts at every eta of `etas` (one group of eta_groups): the mu rule at the
/// level's refraction order, its estimate |the difference from the same panels at two nodes fewer| + the
/// albedos' estimates (the null rules, tried on the mu rule, stated 1.6e-6 on the rows of
/// glass_estimate_test where this states < 2e-7).
std::vector<Estimate<2>> glass_averages(const GlassModel& m, double alpha, const std::vector<double>& etas, Level level) {
  const GlassRule& rule = rule_at(level);
  const int order = rule.refraction;
  const double eta = etas.front();  // the critical cosine of all
  const auto high = average_on(m, mu_rule(gauss_legendre(order), alpha, eta), alpha, etas, rule, true);
  const auto low = average_on(m, mu_rule(gauss_legendre(order - 2), alpha, eta), alpha, etas, rule, false);
  std::vector<Estimate<2>> out(etas.size());
  for (size_t k = 0; k < etas.size(); ++k) {
    for (int c = 0; c < 2; ++c) {
      out[k].value[c] = high[k].value[c];
      out[k].error[c] = std::abs(high[k].value[c] - low[k].value[c]) + high[k].error[c] + 64 * eps * high[k].value[c];
    }
  }
  return out;
}

/// The relative etas of a table's IOR axis `axis`.
std::vector<double> etas_of(const Job& spec, const Axis& axis) {
  std::vector<double> etas;
  for (int z = 0; z < axis.size; ++z) etas.push_back(glass_eta(spec, axis.parameter_at(z)));
  return etas;
}

Table bake_glass(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "glass",
                       {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1]),
                        ior_axis_of(spec, spec.size[2])},
                       albedo_channels);
  const GlassModel m = glass_model(spec);
  const int nx = t.width(), ny = t.height();
  const size_t layer = size_t(nx) * ny;
  const Level level = spec.level();
  const std::vector<double> etas = etas_of(spec, t.axes[2]);
  parallel_items(nx * ny, [&](int i) {  // a column over the IOR axis: its texels share their nodes
    const auto column = albedo_column(m, t.axes[0].parameter_at(i % nx), t.axes[1].parameter_at(i / nx), etas, rule_at(level));
    for (size_t z = 0; z < etas.size(); ++z) store(t, i + z * layer, column[z]);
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
  const std::vector<double> etas = etas_of(spec, t.axes[1]);
  parallel_items(nx, [&](int x) {  // a row over the IOR axis
    for (const std::vector<int>& group : eta_groups(etas)) {
      std::vector<double> group_etas;
      for (const int z : group) group_etas.push_back(etas[z]);
      const auto averages = glass_averages(m, t.axes[0].parameter_at(x), group_etas, level);
      for (size_t k = 0; k < group.size(); ++k) store(t, x + nx * size_t(group[k]), averages[k]);
    }
  }, progress);
  describe(t, spec, "E_avg = 2 integral E(mu) mu dmu: Gauss-Legendre in mu on panels graded towards mu = 0 and split "
                    "at the critical cosine (" + std::to_string(rule_at(level).refraction) +
                    " and " + std::to_string(rule_at(level).refraction - 2) +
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

/// The max estimate of each level, measured with this file's rule (2026-12) on the
/// default 16^3 glass table (texel centres, perceptual roughness, IOR 1 ... 3 entering, GGX, the
/// Beta form) and the 16^2 glass_eavg table, rounded up. auto starts at the cheapest level that
/// meets the tolerance on them, so that it does not bake cheaper rungs only to discard them.
/// Re-measured when reflection's order rose above refraction's and refraction's null rules were
/// capped (glass: 7.54e-5, 1.49e-6, 4.7e-8, 2.99e-8, 8.2e-9, 2.61e-10; glass_eavg: 7e-5, 1.24e-6,
/// 3.04e-8, 6.04e-9, 1.5e-10). glass' finest measured 2.6e-10; 8.1e-10 (an earlier rule's) is
/// kept as the tolerance floor. glass_eavg's finest is an earlier rule's, not re-measured.
constexpr PerLevel<double> glass_expected_error{7.6e-5, 1.5e-6, 4.7e-8, 3e-8, 8.2e-9, 8.1e-10};
constexpr PerLevel<double> glass_eavg_expected_error{7e-5, 1.3e-6, 3.1e-8, 6.1e-9, 1.5e-10, 1e-11};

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
    .expected_error = glass_expected_error,
};

extern const KindInfo glass_eavg_kind{
    .name = "glass_eavg",
    .axes_text = "a 2-D table over (roughness, IOR)",
    .distributions = distributions,
    .read_options = read_options,
    .channels = glass_eavg_channels,
    .bake = bake_glass_eavg,
    .model_attributes = model_attributes,
    .expected_error = glass_eavg_expected_error,
};

}  // namespace brdfbake
