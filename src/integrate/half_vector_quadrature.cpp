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

/// Appends a Gauss-Legendre panel [d0, d1] in delta (weights in ds = d delta).
template <class Table>
void add_panel(double d0, double d1, const Rule1D& rule, Table& t) {
  for (int i = 0; i < rule.size(); ++i) {
    const double delta = d0 + (d1 - d0) * rule.x[i];
    t.w.push_back((d1 - d0) * rule.w[i]);
    t.e.push_back(std::exp(-delta));
    t.m.push_back(-std::expm1(-delta));
  }
}

/// Appends a Gauss-Legendre rule in y on [0, 1] for u = u_top e_1 y (the bottom rule, on
/// [0, u_top e_1]) or, with `top`, for u = u_top e_1 / y (on [u_top e_1, infinity), where m is
/// unused); either way ds = du / u = dy / y.
template <class Table>
void add_rule_in_y(double e_1, bool top, const Rule1D& rule, Table& t) {
  for (int i = 0; i < rule.size(); ++i) {
    t.w.push_back(rule.w[i] / rule.x[i]);
    t.e.push_back(top ? e_1 / rule.x[i] : e_1 * rule.x[i]);
    t.m.push_back(top ? 0.0 : 1 - e_1 * rule.x[i]);
  }
}

/// A phi node before the s range is fixed: weight (times 2 for the symmetry), sin(theta_v)
/// cos(phi), mu u_max(phi) and u_max(phi).
struct PhiPoint {
  double weight, sin_cos, m_u, u_max;
};

/// Beyond this distance of the nearest singularity (for GGX; in proportion to the strip for other
/// profiles) the trapezoid rule's error is set by the integrand's own singularities (found by
/// experiment: larger values under-resolve mu -> 1).
constexpr double max_distance = 1.5;

/// The trapezoid rule in theta for mu > 0 (header, item 5): T cos(phi) = sinh(A cos(theta)),
/// A = asinh(T), so mu u_max = mu e^{A cos(theta)} and sin(theta_v) cos(phi) =
/// mu sinh(A cos(theta)) exactly, and dphi / dtheta = A sin(theta) cosh(A cos(theta)) /
/// (T sin(phi)). With x = cos(phi), 1 -+ x = 2 cosh(A c^2) sinh(A s^2) / T (s, c = sin, cos of
/// theta / 2, in either order) keep sin(phi) = sqrt((1 - x)(1 + x)) free of cancellation; at
/// theta = 0, pi dphi / dtheta = sqrt(A cosh(A) / T). At T = 0 (mu = 1) theta = phi. The
/// singularities lie at Im(theta) = asinh(strip / A) for a profile analytic in |Im s| < strip.
std::vector<PhiPoint> theta_rule(double mu, double sin_v, int n_phi, double strip) {
  const double T = sin_v / mu, A = std::asinh(T);
  const double ratio = T > 0 ? A / T : 1.0;
  auto sinh_over_T = [&](double y) { return T > 0 ? std::sinh(A * y) / T : y; };
  const double cap = max_distance * strip / (pi / 2);
  const double distance = A > 0 ? std::asinh(strip / A) : cap;
  const int M = static_cast<int>(std::ceil(n_phi / std::min(distance, cap)));
  std::vector<PhiPoint> points;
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
    points.push_back({2 * weight, mu * std::sinh(A * c), mu * e, e});
  }
  return points;
}

/// mu = 0: only phi < pi/2 is visible, where u_max is infinite. n.l <= cos(phi) vanishes at pi/2
/// for every theta_h, so a masking term in n.l (G1(l) of separable masking) switches on over
/// cos(phi) ~ alpha: Gauss-Legendre panels graded towards pi/2 down to 1e-9, whatever the rows'
/// alphas (a texel's rule must not depend on the others), and at most pi/8 wide (Beckmann's
/// Lambda is not analytic at l = n, at phi = 0 here).
std::vector<PhiPoint> grazing_rule(const Rule1D& rule) {
  const Rule1D phi = composite(rule, graded_panels(0, pi / 2, pi / 2, 1e-9, pi / 8));
  std::vector<PhiPoint> points;
  for (int i = 0; i < phi.size(); ++i) {
    const double c = std::cos(phi.x[i]);
    points.push_back({2 * phi.w[i], c, 2 * c, HUGE_VAL});
  }
  return points;
}

/// The geometry of the nodes [begin, end) at one phi node, computed in double and stored in Real
/// (restrict: the loop vectorises).
template <class Real>
inline void fill_nodes(double mu, const auto& p, const double* __restrict tw,
                       const double* __restrict te, const double* __restrict tm, int begin,
                       int end, Real* __restrict w, Real* __restrict u2, Real* __restrict nl,
                       Real* __restrict vh_over_nh, Real* __restrict vh) {
  const double weight = p.weight, sin_cos = p.sin_cos, m_u = p.m_u, inv_u_max = p.inv_u_max,
               u_top = p.u_top, omb_top = p.omb_top;
  for (int i = begin; i < end; ++i) {
    const double u = u_top * te[i];
    const double omb = omb_top + (1 - omb_top) * tm[i];  // 1 - u / u_max
    const double cos2 = 1 / (1 + u * u);
    const double vn = sin_cos * u + mu;
    w[i] = static_cast<Real>(weight * tw[i]);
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
  for (auto* v : {&nodes.w, &nodes.u2, &nodes.nl, &nodes.vh_over_nh, &nodes.vh}) v->resize(size);
  const int begin[4] = {t.first, t.run + (max_levels - levels) * t.n, t.bottom, t.top};
  const int count[4] = {(levels + 1) * t.n, (levels + panels) * t.n, (panels + 1) * t.n,
                        tops * t.n};
  for (int r = 0; r < 4; ++r) {
    if (count[r] == 0) continue;
    fill_nodes<Real>(mu, p, t.w.data(), t.e.data(), t.m.data(), begin[r],
                     std::min(begin[r] + count[r] + pad, size), nodes.w.data(), nodes.u2.data(),
                     nodes.nl.data(), nodes.vh_over_nh.data(), nodes.vh.data());
  }
}

}  // namespace

HalfVectorQuadrature::HalfVectorQuadrature(QuadratureOrder order) : order_(order) {
  if (!(order.panel_width > 0) ||
      std::min({order.n_s_high, order.n_s_low, order.n_phi_high, order.n_phi_low,
                order.n_grazing_high, order.n_grazing_low}) < 1) {
    throw std::invalid_argument("HalfVectorQuadrature: orders must be >= 1, panel width > 0");
  }
  for (int d = 1; d <= max_divisor; ++d) s_rules_[d - 1] = s_rules(order.panel_width / d, order);
  grazing_rule_ = {gauss_legendre(order.n_grazing_high), gauss_legendre(order.n_grazing_low)};
}

HalfVectorQuadrature::SRules HalfVectorQuadrature::s_rules(double W, const QuadratureOrder& order) {
  SRules s;
  s.width = W;
  // Enough W-wide panels to go from u = e^{s_cap} down to s = -1 at alpha = 1e-11.
  s.max_panels = static_cast<int>(std::ceil((38.0 + 26.0 + 1.0) / W)) + 1;
  const int n_s[2] = {order.n_s_high, order.n_s_low};
  for (int o = 0; o < 2; ++o) {
    const Rule1D rule = gauss_legendre(n_s[o]);
    NodeTable& t = s.table[o];
    t.n = rule.size();
    t.first = 0;
    for (int L = 0; L <= max_levels; ++L) add_panel(0, std::ldexp(W, -L), rule, t);
    t.run = static_cast<int>(t.w.size());
    for (int k = max_levels - 1; k >= 0; --k) {
      add_panel(std::ldexp(W, -k - 1), std::ldexp(W, -k), rule, t);
    }
    for (int k = 0; k < s.max_panels; ++k) add_panel(W * (k + 1), W * (k + 2), rule, t);
    t.bottom = static_cast<int>(t.w.size());
    for (int K = 0; K <= s.max_panels; ++K) add_rule_in_y(std::exp(-W * (K + 1)), false, rule, t);
    t.top = static_cast<int>(t.w.size());
    for (int K = 0; K <= s.max_panels; ++K) add_rule_in_y(std::exp(-W * (K + 1)), true, rule, t);
    for (int l = 0; l < max_lanes; ++l) {
      t.w.push_back(0);
      t.e.push_back(t.e.back());
      t.m.push_back(t.m.back());
    }
  }
  return s;
}

std::vector<HalfVectorQuadrature::PhiNode> HalfVectorQuadrature::phi_nodes(double mu, int o,
                                                                         double s_cap,
                                                                         double phi_strip) const {
  const double sin_v = std::sqrt(std::max(0.0, 1 - mu * mu));
  // Below mu = 1e-300 e^A would overflow; the view is then grazing to any precision.
  const std::vector<PhiPoint> points =
      mu > 1e-300 ? theta_rule(mu, sin_v, o == 0 ? order_.n_phi_high : order_.n_phi_low, phi_strip)
                  : grazing_rule(grazing_rule_[o]);
  const double u_cap = std::exp(s_cap);
  std::vector<PhiNode> nodes;
  for (const PhiPoint& q : points) {
    PhiNode p;
    p.weight = q.weight;
    p.sin_cos = q.sin_cos;
    p.m_u = q.m_u;
    p.inv_u_max = 1 / q.u_max;
    p.u_top = std::min(q.u_max, u_cap);
    p.omb_top = q.u_max > u_cap ? -std::expm1(std::log(u_cap / q.u_max)) : 0.0;
    p.ln_u_top = std::log(p.u_top);
    p.open = q.u_max == HUGE_VAL;
    nodes.push_back(p);
  }
  return nodes;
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

BRDFBAKE_VECTOR_CLONES void
HalfVectorQuadrature::build_nodes(double mu, const PhiNode& p, const NodeTable& t, int levels,
                                  int panels, int tops, NodeArrays<double>& nodes) const {
  fill_stretches<double>(mu, p, t, levels, panels, tops, max_levels, max_lanes, nodes);
}

BRDFBAKE_VECTOR_CLONES void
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

/// A rule of the ladder: orders of the value and the estimate in s and theta.
constexpr QuadratureOrder ladder_order(int n_s_high, int n_s_low, int n_phi_high, int n_phi_low,
                                       bool single_precision, double layer_threshold = 1e-11) {
  QuadratureOrder o;
  o.n_s_high = n_s_high;
  o.n_s_low = n_s_low;
  o.n_phi_high = n_phi_high;
  o.n_phi_low = n_phi_low;
  o.layer_threshold = layer_threshold;
  o.single_precision = single_precision;
  return o;
}

}  // namespace

const PerLevel<QuadratureLevel>& quadrature_levels() {
  // Measured on the 128 x 128 DFG table (max estimate; max true error against a high-order
  // reference; time on 1 thread / wall time on 2 threads, 2-core AVX-512 Zen 5 machine under
  // load from other builds: bench/quadrature_bench.cpp, where the unloaded default took 32 / 18).
  // The float levels' estimates are floored by their rounding term, ~5e-7 where A ~ 1; their
  // true error, ~1.4e-7, is float rounding. The levels' n_s_low, not n_phi, sets the estimate:
  // 3, 4, 5 nodes give 2e-5, 1.3e-6 and 5.4e-7 (the floor).
  static const PerLevel<QuadratureLevel> levels{
      // est 2.2e-5, err 1.4e-7; 18 ms / 11 ms
      {ladder_order(5, 3, 10, 7, true), 2.2e-5},
      // est 1.25e-6, err 1.4e-7; 20 ms / 13 ms
      {ladder_order(6, 4, 10, 8, true), 1.25e-6},
      // est 5.4e-7, err 1.4e-7; 20 ms / 13 ms
      {ladder_order(6, 5, 10, 8, true), 5.4e-7},
      // est 3.4e-8, err 1.3e-10; 33 ms / 21 ms
      {ladder_order(7, 5, 12, 9, false), 3.4e-8},
      // est 4.3e-10, err 6.5e-12 (the skipped G2 layers, within layer_threshold); 41 / 25 ms
      {QuadratureOrder{}, 4.4e-10},
      // est 1.5e-13, err 3e-15; 78 ms / 54 ms
      {ladder_order(10, 8, 20, 16, false, 1e-15), 1.5e-13}};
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
