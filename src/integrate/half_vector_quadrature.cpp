// SPDX-License-Identifier: MIT
#include "integrate/half_vector_quadrature.h"

#include "integrate/vector_clones.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace brdfbake {

namespace {

/// Appends node i of a rule with weight `w` (in ds) and its null-rule weights (gauss_legendre.h:
/// NullRules, on the panel).
template <class Table>
void add_weights(const LegendreAtNodes& p, int i, double w, Table& t) {
  t.w.push_back(w);
  t.null1.push_back(w * p.p1[i]);
  t.null2.push_back(w * p.p2[i]);
}

/// The null rules' measure of the Legendre coefficients a_{n-1}, a_{n-2} becomes an error estimate
/// of the n-point Gauss-Legendre rule, whose error is set by a_{2n}, as if the coefficients fell
/// geometrically like rho^-k (Bernstein ellipse of parameter rho): error ~ rho^-(n + 1) |a_{n-1}|
/// or rho^-(n + 2) |a_{n-2}| (texel_estimate). On panels W = 0.9 wide rho = 5 bounds every texel
/// of the DFG and E tables at n = 7, 8, 10 (measured rates 5.4 to 7; the profile's poles pi/2
/// from the panel's centre give the ellipse a + sqrt(a^2 + 1) = 7.1, a = pi / W). At fewer nodes
/// the coefficients are not yet falling at that rate (the rule in 1 / u of the grazing column, at
/// mu = 0, misses by up to 5x with rho = 5): rho = 3 there. Wider panels lower the rate less than
/// the ellipse (the poles are that close to a few panels only): rho scales with its 0.7th power,
/// 4.13 at W = 1.2, where 8 nodes converge at 4.5 and up on the DFG and E tables (the panels'
/// error alone, theta resolved to 1e-15: every texel bounded with rho up to 4.5).
double null_rate(int n, double W) {
  const auto ellipse = [](double width) {
    const double a = pi / width;
    return a + std::sqrt(a * a + 1);
  };
  return (n >= 7 ? 5.0 : 3.0) * std::pow(ellipse(W) / ellipse(0.9), 0.7);
}

/// Appends a Gauss-Legendre panel [d0, d1] in delta (weights in ds = d delta).
template <class Table>
void add_panel(double d0, double d1, const Rule1D& rule, Table& t) {
  const LegendreAtNodes& p = legendre_at_nodes(rule.size());
  for (int i = 0; i < rule.size(); ++i) {
    const double delta = d0 + (d1 - d0) * rule.x[i];
    add_weights(p, i, (d1 - d0) * rule.w[i], t);
    t.e.push_back(std::exp(-delta));
    t.m.push_back(-std::expm1(-delta));
  }
}

/// Appends a Gauss-Legendre rule in y on [0, 1] for u = u_top e_1 y (the bottom rule, on
/// [0, u_top e_1]) or, with `top`, for u = u_top e_1 / y (on [u_top e_1, infinity), where m is
/// unused); either way ds = du / u = dy / y.
template <class Table>
void add_rule_in_y(double e_1, bool top, const Rule1D& rule, Table& t) {
  const LegendreAtNodes& p = legendre_at_nodes(rule.size());
  for (int i = 0; i < rule.size(); ++i) {
    add_weights(p, i, rule.w[i] / rule.x[i], t);
    t.e.push_back(top ? e_1 / rule.x[i] : e_1 * rule.x[i]);
    t.m.push_back(top ? 0.0 : 1 - e_1 * rule.x[i]);
  }
}

/// A phi node before the s range is fixed: weight (times 2 for the symmetry), sin(theta_v)
/// cos(phi), mu u_max(phi) and u_max(phi).
struct PhiPoint {
  double weight;
  int half;
  double sin_cos, m_u, u_max;
};

/// Beyond this distance of the nearest singularity (for GGX; in proportion to the strip for other
/// profiles) the trapezoid rule's error is set by the integrand's own singularities (found by
/// experiment: larger values under-resolve mu -> 1).
constexpr double max_distance = 1.5;

/// Below 10 steps (a check rule of 4) the check rule is not yet converging at its asymptotic rate
/// where d is not capped: at mu 0.66 to 0.78, 8 steps err by up to 50x their estimate.
constexpr int min_nested_steps = 10;

/// The trapezoid rule in theta for mu > 0 (header, item 5): T cos(phi) = sinh(A cos(theta)),
/// A = asinh(T), so mu u_max = mu e^{A cos(theta)} and sin(theta_v) cos(phi) =
/// mu sinh(A cos(theta)) exactly, and dphi / dtheta = A sin(theta) cosh(A cos(theta)) /
/// (T sin(phi)). With x = cos(phi), 1 -+ x = 2 cosh(A c^2) sinh(A s^2) / T (s, c = sin, cos of
/// theta / 2, in either order) keep sin(phi) = sqrt((1 - x)(1 + x)) free of cancellation; at
/// theta = 0, pi dphi / dtheta = sqrt(A cosh(A) / T). At T = 0 (mu = 1) theta = phi. The
/// singularities lie at Im(theta) = asinh(strip / A) for a profile analytic in |Im s| < strip.
/// M is even, so that every other node forms the trapezoid rule of M / 2 steps (nested: its sum
/// is free). Returns the modelled ratio of the errors of the rules of M and M / 2 steps,
/// exp(-M d) (Trefethen & Weideman 2014, sec. 3: the error of M steps falls like exp(-2 M d)),
/// with d the distance of the singularity; where the distance is capped, the integrand's own
/// features set the rate, `rate.capped` times the cap, and towards grazing view it may converge
/// faster than d says (ThetaRate, as the integrand states it: half_vector_detail::theta_rate).
/// Twice that ratio: at single texels the errors do not fall at the modelled rate from M / 2 steps
/// to M (measured on the DFG table at `fine`: short of it by up to 1.03x at mu = 0.57, alpha = 1,
/// and at mu = 0.004, alpha = 0.04).
/// Steps: n_phi per unit of 1 / d, fewer towards grazing view (QuadratureOrder::
/// n_phi_grazing_slope), and at least `min_nested_steps` where d is not capped.
double theta_rule(double mu, double sin_v, const QuadratureOrder& order, double strip, ThetaRate rate,
                  std::vector<PhiPoint>& points) {
  const double T = sin_v / mu, A = std::asinh(T);
  const double ratio = T > 0 ? A / T : 1.0;
  auto sinh_over_T = [&](double y) { return T > 0 ? std::sinh(A * y) / T : y; };
  const double cap = max_distance * strip / (pi / 2);
  const double distance = A > 0 ? std::asinh(strip / A) : cap;
  const double d = std::min(distance, cap);
  const double steps = order.n_phi - order.n_phi_grazing_slope * std::max(0.0, A - 1.3);
  int M = 2 * static_cast<int>(std::ceil(steps / (2 * d)));
  if (distance < cap) M = std::max(M, min_nested_steps);
  points.clear();
  for (int k = 0; k <= M; ++k) {
    const double theta = k * pi / M, c = std::cos(theta);
    const double s2 = std::sin(theta / 2), c2 = std::cos(theta / 2);
    double dphi = std::sqrt(ratio * std::cosh(A));
    if (k > 0 && k < M) {
      const double one_minus_x = 2 * std::cosh(A * c2 * c2) * sinh_over_T(s2 * s2);
      const double one_plus_x = 2 * std::cosh(A * s2 * s2) * sinh_over_T(c2 * c2);
      dphi = ratio * std::sin(theta) * std::cosh(A * c) / std::sqrt(one_minus_x * one_plus_x);
    }
    const double weight = (k == 0 || k == M ? 0.5 : 1.0) * (pi / M) * dphi;
    const double e = std::exp(A * c);
    points.push_back({2 * weight, k % 2, mu * std::sinh(A * c), mu * e, e});
  }
  const double rate_d = distance < cap ? d * (1 + rate.grazing_slope * std::max(0.0, A - 2.5)) : rate.capped * cap;
  return 2 * std::exp(-M * rate_d);
}

/// mu = 0: only phi < pi/2 is visible, where u_max is infinite. n.l <= cos(phi) vanishes at pi/2
/// for every theta_h, so a masking term in n.l (G1(l) of separable masking) switches on over
/// cos(phi) ~ alpha: Gauss-Legendre panels graded towards pi/2 down to 1e-9, whatever the rows'
/// alphas (a texel's rule must not depend on the others), and at most pi/8 wide (Beckmann's
/// Lambda is not analytic at l = n, at phi = 0 here). The check rule, of lower order on the same
/// panels, does not nest: its nodes join as the second partial sum (one column of a table).
void grazing_rule(const Rule1D& value, const Rule1D& check, std::vector<PhiPoint>& points) {
  points.clear();
  const std::vector<Panel> panels = graded_panels(0, pi / 2, pi / 2, 1e-9, pi / 8);
  for (int r = 0; r < 2; ++r) {
    const Rule1D phi = composite(r == 0 ? value : check, panels);
    for (int i = 0; i < phi.size(); ++i) {
      const double c = std::cos(phi.x[i]), w = 2 * phi.w[i];
      points.push_back({w, r, c, 2 * c, HUGE_VAL});
    }
  }
}

/// The geometry of the nodes [begin, end) at one phi node, computed in double and stored in Real.
/// The arrays are distinct (restrict, ivdep): without ivdep GCC 12 vectorises the loop for some
/// targets and Reals and not others (not the AVX-512 double one), its dependence analysis
/// failing on the inlined pointers.
template <class Real>
inline void fill_nodes(double mu, const auto& p, const auto& t, int begin, int end, auto& nodes) {
  const double* __restrict tw = t.w.data();
  const double* __restrict tn1 = t.null1.data();
  const double* __restrict tn2 = t.null2.data();
  const double* __restrict te = t.e.data();
  const double* __restrict tm = t.m.data();
  Real* __restrict w = nodes.w.data();
  Real* __restrict null1 = nodes.null1.data();
  Real* __restrict null2 = nodes.null2.data();
  Real* __restrict u2 = nodes.u2.data();
  Real* __restrict nl = nodes.nl.data();
  Real* __restrict vh_over_nh = nodes.vh_over_nh.data();
  Real* __restrict vh = nodes.vh.data();
  const double weight = p.weight, sin_cos = p.sin_cos, m_u = p.m_u, inv_u_max = p.inv_u_max,
               u_top = p.u_top, omb_top = p.omb_top;
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) {
    const double u = u_top * te[i];
    w[i] = static_cast<Real>(weight * tw[i]);
    null1[i] = static_cast<Real>(weight * tn1[i]);
    null2[i] = static_cast<Real>(weight * tn2[i]);
    const double omb = omb_top + (1 - omb_top) * tm[i];  // 1 - u / u_max
    const double cos2 = 1 / (1 + u * u);
    const double vn = sin_cos * u + mu;
    u2[i] = static_cast<Real>(u * u);
    nl[i] = static_cast<Real>(cos2 * (m_u * omb) * (u + inv_u_max));
    vh_over_nh[i] = static_cast<Real>(vn);
    vh[i] = static_cast<Real>(vn * std::sqrt(cos2));
  }
}

/// The node geometry of the stretches a column uses at one phi node, each followed by `pad` nodes
/// for a texel's last block: the panels at the edge up to `levels`, the run from
/// graded[levels - 1] to bulk[panels - 1], the bottom rules up to bottom[panels] and `tops` top
/// rules (HalfVectorQuadrature::NodeTable).
template <class Real>
inline void fill_stretches(double mu, const auto& p, const auto& t, int levels, int panels,
                           int tops, int max_levels, int pad, auto& nodes) {
  const int size = static_cast<int>(t.w.size());
  for (auto* v : {&nodes.w, &nodes.null1, &nodes.null2, &nodes.u2, &nodes.nl, &nodes.vh_over_nh, &nodes.vh}) {
    if (static_cast<int>(v->size()) < size) v->resize(size);  // kept across columns
  }
  const int begin[4] = {t.first, t.run + (max_levels - levels) * t.n, t.bottom, t.top};
  const int count[4] = {(levels + 1) * t.n, (levels + panels) * t.n, (panels + 1) * t.n,
                        tops * t.n};
  for (int r = 0; r < 4; ++r) {
    if (count[r] == 0) continue;
    fill_nodes<Real>(mu, p, t, begin[r], std::min(begin[r] + count[r] + pad, size), nodes);
  }
}

}  // namespace

HalfVectorQuadrature::HalfVectorQuadrature(QuadratureOrder order) : order_(order) {
  if (!(order.panel_width > 0) || order.n_s < 3 ||
      std::min({order.n_phi, order.n_grazing, order.n_grazing_check}) < 1) {
    throw std::invalid_argument(
        "HalfVectorQuadrature: orders must be >= 1 (>= 3 in s), panel width > 0");
  }
  null_rho_ = null_rate(order.n_s, order.panel_width);
  null_factor_ = std::pow(null_rho_, -(order.n_s + 1));
  grazing_rule_ = {gauss_legendre(order.n_grazing), gauss_legendre(order.n_grazing_check)};
}

const HalfVectorQuadrature::SRules& HalfVectorQuadrature::s_rules_for(int divisor) const {
  LazySRules& lazy = s_rules_[divisor - 1];
  std::call_once(lazy.built, [&] { lazy.rules = s_rules(order_.panel_width / divisor, order_); });
  return lazy.rules;
}

HalfVectorQuadrature::SRules HalfVectorQuadrature::s_rules(double W, const QuadratureOrder& order) {
  SRules s;
  s.width = W;
  // Enough W-wide panels to go from u = e^{s_cap} down to s = -1 at alpha = 1e-11.
  s.max_panels = static_cast<int>(std::ceil((38.0 + 26.0 + 1.0) / W)) + 1;
  const Rule1D rule = gauss_legendre(order.n_s);
  NodeTable& t = s.table;
  t.n = rule.size();
  t.first = 0;
  for (int L = 0; L <= max_levels; ++L) add_panel(0, std::ldexp(W, -L), rule, t);
  t.run = static_cast<int>(t.w.size());
  for (int k = max_levels - 1; k >= 0; --k) add_panel(std::ldexp(W, -k - 1), std::ldexp(W, -k), rule, t);
  for (int k = 0; k < s.max_panels; ++k) add_panel(W * (k + 1), W * (k + 2), rule, t);
  t.bottom = static_cast<int>(t.w.size());
  for (int K = 0; K <= s.max_panels; ++K) add_rule_in_y(std::exp(-W * (K + 1)), false, rule, t);
  t.top = static_cast<int>(t.w.size());
  for (int K = 0; K <= s.max_panels; ++K) add_rule_in_y(std::exp(-W * (K + 1)), true, rule, t);
  for (int l = 0; l < max_lanes; ++l) {
    for (auto* v : {&t.w, &t.null1, &t.null2}) v->push_back(0);
    t.e.push_back(t.e.back());
    t.m.push_back(t.m.back());
  }
  return s;
}

double HalfVectorQuadrature::phi_nodes(double mu, double s_cap, double phi_strip, ThetaRate rate,
                                       std::vector<PhiNode>& nodes) const {
  const double sin_v = std::sqrt(std::max(0.0, 1 - mu * mu));
  // Below mu = 1e-300 e^A would overflow; the view is then grazing to any precision.
  thread_local std::vector<PhiPoint> points;
  double ratio = 0;
  if (mu > 1e-300) {
    ratio = theta_rule(mu, sin_v, order_, phi_strip, rate, points);
  } else {
    grazing_rule(grazing_rule_[0], grazing_rule_[1], points);
  }
  const double u_cap = std::exp(s_cap);
  nodes.clear();
  for (const PhiPoint& q : points) {
    PhiNode p;
    p.weight = q.weight;
    p.half = q.half;
    p.sin_cos = q.sin_cos;
    p.m_u = q.m_u;
    p.inv_u_max = 1 / q.u_max;
    p.u_top = std::min(q.u_max, u_cap);
    p.omb_top = q.u_max > u_cap ? -std::expm1(std::log(u_cap / q.u_max)) : 0.0;
    p.ln_u_top = std::log(p.u_top);
    p.open = q.u_max == HUGE_VAL;
    nodes.push_back(p);
  }
  return ratio;
}

HalfVectorQuadrature::RowScale HalfVectorQuadrature::row_scale(double mu, double alpha,
                                                               const SRules& s) const {
  const double W = s.width;
  RowScale r{alpha, std::log(alpha), 0};
  const double layer = order_.layer_width * alpha;  // finest panel wanted at the edge, times mu
  if (layer < W * mu) {
    r.levels = std::min(max_levels, static_cast<int>(std::ceil(std::log2(W * mu / layer))));
  }
  return r;
}

// Flattened: fill_stretches and fill_nodes are inlined into each clone, so that the node loop is
// vectorised for the clone's target (out of line it was one scalar copy: 10% of the DFG kernel,
// now 4%; the same IEEE operations, so the same bits).
BRDFBAKE_FLATTENED_VECTOR_CLONES void
HalfVectorQuadrature::build_nodes(double mu, const PhiNode& p, const NodeTable& t, int levels,
                                  int panels, int tops, NodeArrays<double>& nodes) const {
  fill_stretches<double>(mu, p, t, levels, panels, tops, max_levels, max_lanes, nodes);
}

BRDFBAKE_FLATTENED_VECTOR_CLONES void
HalfVectorQuadrature::build_nodes(double mu, const PhiNode& p, const NodeTable& t, int levels,
                                  int panels, int tops, NodeArrays<float>& nodes) const {
  fill_stretches<float>(mu, p, t, levels, panels, tops, max_levels, max_lanes, nodes);
}

bool HalfVectorQuadrature::float_safe(double mu, double alpha, double s_cap) {
  // The largest u of a column is u_max(phi = 0) = e^{asinh(T)}, capped at e^{s_cap}; at mu = 0
  // the rule in 1 / u goes to infinity.
  if (!(mu > 1e-300)) return false;
  const double T = std::sqrt(std::max(0.0, 1 - mu * mu)) / mu;
  return std::min(std::asinh(T), s_cap) - std::log(alpha) < 30 * std::log(2.0);
}

namespace {

/// A rule of the ladder: orders in s and theta.
constexpr QuadratureOrder ladder_order(int n_s, int n_phi, bool single_precision,
                                       double layer_threshold = 1e-11) {
  QuadratureOrder o;
  o.n_s = n_s;
  o.n_phi = n_phi;
  o.layer_threshold = layer_threshold;
  o.single_precision = single_precision;
  return o;
}

/// The cheapest double rule found below 1e-9 on the DFG table: 8 nodes per panel fill the
/// kernel's 8-lane blocks exactly (7 leave a lane of each block at an edge panel or a bottom rule
/// empty), on panels 1.2 wide (fewer nodes than 7 on 0.9 at the same accuracy); 11 theta steps per
/// unit strip, 0.6 fewer per unit of A above 1.3; the rule in u from s = -0.5 (on [0, 0.61 alpha]
/// at most, as far from the profile's poles at u = +-i alpha, relative to its length, as a panel).
constexpr QuadratureOrder wide_panel_order() {
  QuadratureOrder o = ladder_order(8, 11, false);
  o.panel_width = 1.2;
  o.s_bottom = -0.5;
  o.n_phi_grazing_slope = 0.6;
  return o;
}

}  // namespace

const PerLevel<QuadratureLevel>& quadrature_levels() {
  // Measured on the 128 x 128 DFG table (max estimate; max true error against a rule beyond the
  // finest level; bench/quadrature_bench.cpp). Every texel's estimate bounds its true error at
  // every level, on this table and on the 32 x 32 E table (tests/tables/dfg_estimate_test.cpp).
  // The float levels' estimates are their rounding term, ~5e-7 where A ~ 1; their true error,
  // ~1.2e-7, is float rounding. `fine`, the default tolerance's level, is the cheapest double
  // rule (wide_panel_order): 789 nodes per texel against 971 for 7 nodes on panels 0.9 wide with
  // n_phi 12 (est 2.6e-10, err 1.3e-10), 0.70x its time (paired, 1 thread).
  static const PerLevel<QuadratureLevel> levels{
      // est 4.77e-7, err 1.1e-7
      {ladder_order(6, 10, true), 4.8e-7},
      // est 4.77e-7, err 1.4e-7
      {ladder_order(6, 12, true), 4.8e-7},
      // est 4.77e-7, err 1.2e-7
      {ladder_order(7, 12, true), 4.8e-7},
      // est 4.6e-10, err 1.65e-10
      {wide_panel_order(), 4.6e-10},
      // est 2.6e-11, err 6.6e-12 (the skipped G2 layers, within layer_threshold)
      {QuadratureOrder{}, 2.7e-11},
      // est 7.7e-15, err 1.1e-15 (rounding)
      {ladder_order(10, 20, false, 1e-15), 1.0e-14}};
  return levels;
}

const HalfVectorQuadrature& half_vector_rule(Level level) {
  static std::mutex lock;
  static std::array<std::unique_ptr<HalfVectorQuadrature>, level_count> rules;
  std::lock_guard<std::mutex> guard(lock);
  auto& rule = rules[static_cast<size_t>(level)];
  if (!rule) rule = std::make_unique<HalfVectorQuadrature>(quadrature_levels()[level].order);
  return *rule;
}

}  // namespace brdfbake
