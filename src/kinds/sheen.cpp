// SPDX-License-Identifier: MIT
// E_sheen(mu, r) = integral over the hemisphere of f_sheen(v, l) (n.l) dl, F = 1, sheenColor = 1.
//
// Over the light direction l = (mu_l, phi), phi measured from the plane of incidence:
//
//   E = integral_0^1 W(mu_l) P(mu_l) dmu_l,   P(mu_l) = integral_0^{2 pi} D(h) dphi,
//
//   W = n.l V = mu_l / (4 (mu_l + mu - mu_l mu))      ashikhmin (Neubelt & Pettineo 2013)
//   W = G2 / (4 mu) = 1 / (4 (mu (1 + L(l)) + mu L(v)))  smith (Heitz 2014 eq. 99)
//   W = min(G2 / (4 mu), mu_l)                          gltf_fit: glTF-Sample-Viewer's V_Sheen
//                                                       clamps V = G2 / (4 mu mu_l) to [0, 1]
//
// h = (v + l) / |v + l| has tan^2(theta_h) = H / Z with H = (s - s_l)^2 + 4 s s_l cos^2(phi/2)
// (s = sin theta_v, s_l = sin theta_l) and Z = (mu + mu_l)^2, so D depends on sin^2 = H / (H + Z)
// alone, computed as 1 - Z / (H + Z) inside log1p: no cancellation for any width.
//
// W depends on mu_l only (and on mu through a constant), so Lambda is tabulated once per
// roughness row at the mu_l nodes: the mu_l rule is the same for the whole row. It is
// Gauss-Legendre on [0, 1/2] graded towards mu_l = 0 (the fit's x^c, Ashikhmin's layer at
// mu_l ~ mu, D's horizon layer of width ~ sqrt(r)) and on [1/2, 1] graded towards 1 down to
// 2^-20 (the fit's mirrored (1 - x)^c, a branch point at 1 that a coarser last panel leaves both
// orders erring alike, by ~ 5e-13 at r ~ 0.4; D's (1 - mu_l)^(1/2r) at normal view); the fit's
// mirror at 1/2 is a panel edge. phi: Gauss-Legendre on [0, pi] (x2), panels graded towards pi
// as deep as the node needs (phi_level): there h swings towards the normal, where D = sin^(1/r)
// has a cone unless 1/(2r) is an integer. The cone also makes P(mu_l) non-smooth at mu_l = mu,
// ~ |mu_l - mu|^(1/r + 1): in those rows each texel replaces the panels next to mu by sub-panels
// halved towards it, with Lambda interpolated on the panel's own nodes (panel_nodes). The clamp
// of gltf_fit puts a kink in W where V = 1 (clamp_kinks): a texel splits the panels holding one
// there, and grades the piece of the first panel beyond it away from the fit's branch point at 0
// (graded_from_origin). Three orders on the same panels (n, n - d, n - 2d) give the value and the
// estimate: per panel, the value's two differences extrapolated at half their contraction rate
// (half_rate_error). That bounds the value's error only where every rule resolves every
// non-smooth point, which is what the gradings above are sized for (each was found where the
// estimate fell below the true error). Before issue 15 the estimate was the difference to the
// second order alone, the lower order's error: 60-8000x the value's. mu = 0 and r = 0 are closed forms. The phi sum runs in fixed blocks of nodes,
// branch-free with fixed_math's exp and log1p, so it vectorises.
// Null rules on the value's own nodes (Berntsen & Espelid 1991, kinds/glass_null_rules.h), per
// mu_l panel and per phi panel, were measured in issue 15's fourth round and left: on the 16 x 16
// table against tanh-sinh the max estimate was 20-20000 times the max true error (2.3e3 at
// draft, 2e4 at coarse, 1.7e3 at fine), and texels were unbounded by up to 5.8x (draft) and 34x
// (fine). At r ~ 1e-3, D falls by e^-80 across a panel whose last Legendre coefficients are still
// on their plateau: the panel states them (4.5e-7 where the value erred by 3e-11). At r = 0.94
// (k = 1.07), degrees n - 4 ... n - 1 of sin^k are those of its smooth part, the weak cone only
// dominating beyond: their decay extrapolated to 1e-16 per panel where the 10-node phi rule
// erred by 1e-12 of each panel's value. Nor did the three orders' full contraction rate
// (geometric_error) hold in the rows without a cone, on panels without a kink: 55 texels of the
// 128 x 128 table were unbounded at coarse, by up to 8x.
//
// That is the rule for gltf_fit and smith. Ashikhmin's W is rational and analytic on [0, 1]
// (its pole sits at n.l = -mu / (1 - mu)), so its E is integrated over the half vector instead
// (kinds/sheen_half_vector.h), where D's cone is the fixed point h = n, and its estimate is, per
// theta panel, the difference to the same panels at two nodes fewer in theta and phi
// (half_vector_orders): the lower order's error, 7-900 times the value's on the 16 x 16 table.
// The three orders' extrapolation was tried and left: with half_rate_error's factor 2, 4 and 8,
// geometric_error, and steps of 1, 2 and 3, 1-98 texels of the 16 x 16 or the 6 x 6 table were
// unbounded against tanh-sinh at some level (D = sin^k is an exponential in theta, and single
// orders err anomalously: at mu = 0.58, r = 0.17 the 10-node rule erred by 1.6e-12, the 11-node
// one by 5e-14).
// gltf_fit over the half vector was measured and left: the fit's branch points at n.l = 0 and 1
// (x^c and (1 - x)^c, c ~ 0.2), its C1 mirror at n.l = 1/2 and the clamp's kinks are curves in h
// that each need phi and theta grading, and Lambda_fit costs three transcendentals per (theta,
// phi) node: 110-740 us per texel against the light-space rule's ~300.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "platform/cancel.h"
#include "integrate/fixed_math.h"
#include "integrate/estimate.h"
#include "integrate/gauss_legendre.h"
#include "integrate/smith_lambda.h"
#include "integrate/vector_clones.h"
#include "physics/charlie.h"
#include "kinds/sheen_half_vector.h"
#include "tables/keys.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {

namespace {

using sheen_half_vector::PhiRule;
using sheen_half_vector::level_for_distance;
using sheen_half_vector::phi_block;
using sheen_half_vector::phi_rules;

/// The value's order and the two lower ones of the estimate (geometric_error).
constexpr int orders = 3;

/// Nodes per panel of the three orders (value, two for the estimate), the same in mu_l and phi,
/// and how many times the mu_l panels next to mu are halved towards it where D has its cone (see
/// cone_row).
struct SheenOrder {
  int n[orders], cone_levels;
};

/// The orders at each level of the ladder: equal steps, as geometric_error assumes.
constexpr PerLevel<SheenOrder> sheen_orders{{{6, 4, 2}, 2},   {{8, 6, 4}, 3},    {{8, 6, 4}, 3},
                                            {{10, 7, 4}, 4}, {{12, 9, 6}, 6}, {{16, 12, 8}, 8}};

/// The orders of the half-vector rule (ashikhmin), in theta and phi alike, at each level: the value
/// and the estimate's order, two below (half_vector_texel; the third entry, unused, repeats it),
/// the estimate's order as high as the light-space value's, so that the estimate stays below the
/// ladder (expected_error).
constexpr PerLevel<SheenOrder> half_vector_orders{{{8, 6, 6}, 0},    {{11, 8, 8}, 0},   {{11, 8, 8}, 0},
                                                  {{12, 10, 10}, 0}, {{15, 12, 12}, 0}, {{18, 15, 15}, 0}};

/// How many halvings of a unit panel a cone of order p needs: next to a singular part ~ |x|^p, a
/// Gauss-Legendre panel of width w errs by ~ w^p relative to the panel's value, so reaching
/// 2^-bits relative takes ~ bits / p halvings. A sharp cone (k = 1/r small) needs them all; for
/// large k the cone is so flat that a few levels meet double precision and deeper grading only
/// costs time.
int cone_depth(int bits, double p) { return static_cast<int>(std::ceil(bits / p)); }

/// The phi level a node needs: the nearer branch point, the cone's capped by cone_depth.
int phi_level(bool cone, double half_k, double a, double b, double z) {
  if (b <= 0) return 0;  // normal view or light: D does not depend on phi
  const int horizon = level_for_distance(2 * std::asinh(std::sqrt((a + z) / b)));
  if (!cone) return horizon;
  // The cone (d^2 + t^2)^(k/2) with t = pi - phi: like |t|^k once panels are wider than d, its
  // integral's singular part ~ w^(k+1); 48 bits relative is below the rules' own rounding. The
  // phi panels start at width pi, not 1: two halvings more (log2 pi < 2). Without them the
  // orders err alike at k ~ 25 (3.5e-11 at r = 0.04, twice the estimate).
  const int cone_level = std::min(level_for_distance(2 * std::asinh(std::sqrt(a / b))), cone_depth(48, 2 * half_k + 1) + 2);
  return std::max(horizon, cone_level);
}

/// D = sin^k(theta_h) is not smooth where h passes the normal (l the mirror image of v) unless k
/// is an even integer. The singular part ~ rho^k falls below double precision only for k >= 128:
/// rows of k = 39-90 treated as smooth erred by up to 1e-11 with both orders alike (measured).
bool cone_row(double r) {
  const double half_k = 0.5 / r;
  return half_k < 64 && std::abs(half_k - std::round(half_k)) > 1e-12;
}

/// The mu_l panels of a row: [0, 1/2] graded towards 0 down to `finest0`, [1/2, 1] towards 1
/// down to 2^-8, none wider than 1/4.
std::vector<Panel> mu_l_panels(double finest0) {
  std::vector<Panel> panels = graded_panels(0, 0.5, 0, finest0, 0.25);
  for (const Panel& p : graded_panels(0.5, 1, 1, 0x1p-20, 0.25)) panels.push_back(p);
  std::sort(panels.begin(), panels.end(), [](const Panel& a, const Panel& b) { return a.a < b.a; });
  return panels;
}

/// Barycentric weights of the n Gauss-Legendre nodes: (-1)^i sqrt((1 - t_i^2) w_i) on [-1, 1]
/// (Berrut & Trefethen 2004, "Barycentric Lagrange Interpolation", SIAM Review 46(3), eq. 5.4).
std::vector<double> barycentric_weights(int n) {
  const Rule1D& g = gauss_legendre(n);
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * g.x[i] - 1;
    w[i] = (i % 2 ? -1 : 1) * std::sqrt((1 - t * t) * 2 * g.w[i]);
  }
  return w;
}

/// The polynomial through f at the n Gauss-Legendre nodes of [0, 1], at x in [0, 1].
double interpolate(const std::vector<double>& bary, const double* f, int stride, double x) {
  const Rule1D& g = gauss_legendre(static_cast<int>(bary.size()));
  double num = 0, den = 0;
  for (size_t i = 0; i < bary.size(); ++i) {
    if (x == g.x[i]) return f[i * stride];
    const double c = bary[i] / (x - g.x[i]);
    num += c * f[i * stride], den += c;
  }
  return num / den;
}

/// What the visibility needs of mu_l, at one node of a row's mu_l rule.
struct LightNode {
  double mu, sin, weight;
  double lambda = 0, lambda_error = 0;  ///< Lambda(mu_l) (gltf_fit, smith)
};

/// A roughness row: the Charlie width, its exponent and normalisation, each order's mu_l nodes.
struct Row {
  double r, half_k, norm;
  bool cone;
  std::vector<Panel> panels;       ///< the same for every order
  std::vector<LightNode> nodes[orders];  ///< panel by panel, n per panel
  int n[orders];
};

}  // namespace

namespace {

Row make_row(const Job& spec, double r, double finest0, const SheenOrder& o) {
  Row row{r, 0.5 / r, (2 + 1 / r) / (2 * pi), cone_row(r), mu_l_panels(finest0), {}, {o.n[0], o.n[1], o.n[2]}};
  const LambdaOrder& lambda_order = lambda_orders[spec.level()];
  for (int k = 0; k < orders; ++k) {
    const Rule1D rule = composite(gauss_legendre(row.n[k]), row.panels);
    for (int i = 0; i < rule.size(); ++i) {
      LightNode node{rule.x[i], std::sqrt(sin2_of(rule.x[i])), rule.w[i]};
      if (spec.visibility == SheenVisibility::gltf_fit) node.lambda = charlie::Lambda_fit(node.mu, r);
      if (spec.visibility == SheenVisibility::smith) {
        const Estimate<1> e = charlie_mu_lambda(node.mu, r, lambda_order);
        node.lambda = e.value[0] / node.mu, node.lambda_error = e.error[0] / node.mu;
      }
      row.nodes[k].push_back(node);
    }
  }
  return row;
}

/// `panels` with every panel that holds one of `cuts` inside split there.
std::vector<Panel> split_at(const std::vector<Panel>& panels, const std::vector<double>& cuts) {
  std::vector<Panel> out;
  for (Panel p : panels) {
    for (const double x : cuts) {
      if (x > p.a && x < p.b) out.push_back({p.a, x}), p.a = x;
    }
    out.push_back(p);
  }
  return out;
}

/// `panels` with each one that starts at a > 0 but reaches beyond 2a (the first mu_l panel, [0,
/// finest0], once split at a kink of W) graded by ratio 2 away from a: W holds the fit's
/// exp(a / (1 + b x^c)) with c ~ 0.2, a branch point at x = 0 that a Gauss-Legendre panel must
/// not be wider than its distance from. Ungraded, both orders err alike there (by up to 1e-3 of
/// the panel's part, ~ 3e-13 of E at r ~ 1/2), and their difference misses it.
std::vector<Panel> graded_from_origin(const std::vector<Panel>& panels) {
  std::vector<Panel> out;
  for (const Panel& p : panels) {
    if (p.a > 0 && p.b > 2 * p.a) {
      for (const Panel& q : graded_panels(p.a, p.b, p.a, p.a, p.b - p.a)) out.push_back(q);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

/// The nodes of order k that replace panel p for one texel: near the cone (cone_levels > 0),
/// sub-panels halved that many times towards mu (or towards the panel's end nearest mu), where
/// P(mu_l) ~ |mu_l - mu|^(1/r + 1); split at the kinks of W inside it (`kinks`, ascending).
/// Lambda there: the exact one interpolated on the panel's own nodes (analytic inside it), the
/// fit in closed form.
std::vector<LightNode> panel_nodes(const Job& spec, const Row& row, int k, int p, double mu, int cone_levels,
                                   const std::vector<double>& kinks, const std::vector<double>& bary) {
  const Panel& panel = row.panels[p];
  const double focus = std::clamp(mu, panel.a, panel.b), h = panel.b - panel.a;
  std::vector<Panel> sub;
  if (cone_levels == 0) sub = {panel};
  if (cone_levels > 0 && focus > panel.a) sub = graded_panels(panel.a, focus, focus, std::ldexp(focus - panel.a, -cone_levels), h);
  if (cone_levels > 0 && focus < panel.b) {
    for (const Panel& q : graded_panels(focus, panel.b, focus, std::ldexp(panel.b - focus, -cone_levels), h)) sub.push_back(q);
  }
  const Rule1D rule = composite(gauss_legendre(row.n[k]), graded_from_origin(split_at(sub, kinks)));
  const LightNode* own = &row.nodes[k][static_cast<size_t>(p) * row.n[k]];
  std::vector<double> mu_lambda(row.n[k]), mu_error(row.n[k]);
  for (int i = 0; i < row.n[k]; ++i) mu_lambda[i] = own[i].mu * own[i].lambda, mu_error[i] = own[i].mu * own[i].lambda_error;
  std::vector<LightNode> nodes;
  for (int i = 0; i < rule.size(); ++i) {
    LightNode node{rule.x[i], std::sqrt(sin2_of(rule.x[i])), rule.w[i]};
    if (spec.visibility == SheenVisibility::gltf_fit) node.lambda = charlie::Lambda_fit(node.mu, row.r);
    if (spec.visibility == SheenVisibility::smith) {
      const double x = (node.mu - panel.a) / h;
      node.lambda = interpolate(bary, mu_lambda.data(), 1, x) / node.mu;
      node.lambda_error = std::abs(interpolate(bary, mu_error.data(), 1, x)) / node.mu;
    }
    nodes.push_back(node);
  }
  return nodes;
}

/// P(mu_l) / norm = integral_0^{2 pi} sin(theta_h)^(1/r) dphi on the phi rule; `a` = (s - s_l)^2,
/// `b` = 4 s s_l, `z` = (mu + mu_l)^2. sin(theta_h) falls as phi runs towards pi: after a block
/// whose last sin^(1/r) is below e^-80 the rest is skipped, and all of them when even the largest
/// sine, at phi = 0, is. Within a block every node is computed, branch-free, as
/// exp(k/2 log1p(-Z / (H + Z))) with fixed_math's exp and log1p: the loop vectorises, and each
/// lane gives the bits of the scalar path.
BRDFBAKE_VECTOR_CLONES double phi_integral(const PhiRule& phi, double a, double b, double z, double half_k) {
  if (half_k * fixed::log1p(-z / (a + b + z)) < -80) return 0;
  double sum = 0;
  for (size_t j0 = 0; j0 < phi.weight.size(); j0 += phi_block) {
    const double* cos2_half = &phi.cos2_half[j0];
    double exponent[phi_block], power[phi_block];
    for (int t = 0; t < phi_block; ++t) {
      exponent[t] = half_k * fixed::log1p(-z / (a + b * cos2_half[t] + z));
      power[t] = fixed::exp(exponent[t]);
    }
    for (int t = 0; t < phi_block; ++t) sum += phi.weight[j0 + t] * power[t];  // in node order
    if (exponent[phi_block - 1] < -80) break;
  }
  return sum;
}

/// The view-side terms of W: mu and mu Lambda(v) (finite at mu = 0 for smith), and Lambda(v)'s
/// error estimate.
struct ViewTerms {
  double mu, mu_lambda, lambda_error;
};

/// W(mu_l) of the visibility (see the top of the file) and |dW / dLambda| = 4 mu W^2.
double weight(SheenVisibility vis, const ViewTerms& v, const LightNode& l) {
  if (vis == SheenVisibility::ashikhmin) return l.mu * charlie::V_neubelt(v.mu, l.mu);
  const double w = 1 / (4 * (v.mu * (1 + l.lambda) + v.mu_lambda));
  return vis == SheenVisibility::gltf_fit ? std::min(w, l.mu) : w;  // glTF-Sample-Viewer clamps V to 1
}

/// The root of f in [l, r], f(l) and f(r) of opposite signs, bisected to rounding.
template <class F>
double bisected_root(const F& f, double l, double r) {
  const bool below = f(l) < 0;
  while (r - l > 4 * 0x1p-53 * r) {
    const double m = (l + r) / 2;
    ((f(m) < 0) == below ? l : r) = m;
  }
  return (l + r) / 2;
}

/// Where f, sampled at x[0..2] with x[1] its largest (or smallest) sample, peaks in [x[0], x[2]]:
/// golden-section search to rounding (f unimodal there).
template <class F>
double extremum(const F& f, double a, double b, bool maximum) {
  constexpr double g = 0.38196601125010515;  // (3 - sqrt(5)) / 2
  auto better = [&](double x, double y) { return maximum ? f(x) > f(y) : f(x) < f(y); };
  while (b - a > 4 * 0x1p-53 * b) {
    const double x1 = a + g * (b - a), x2 = b - g * (b - a);
    (better(x1, x2) ? b : a) = better(x1, x2) ? x2 : x1;
  }
  return (a + b) / 2;
}

/// Where glTF's clamped V reaches 1 in n.l for a view: the roots of 4 mu mu_l (1 + L(v) + L(l))
/// = 1, where W = min(G2 / (4 mu), mu_l) has its kink; ascending. Each panel of the row is
/// sampled at 8 steps (the one at 0 also at 2^-40, 2^-39, ...), a root bisected to rounding
/// between samples of opposite signs, and a pair of them looked for at every sample that is
/// nearer 0 than both neighbours (the extremum between them found by golden section). The fit's
/// finite Lambda(0) makes 4 n.l mu (1 + L(l)) rise and fall as n.l grows, and at some views it
/// touches 1 from below between two samples: at mu = 0.28, r = 0.71 it exceeds 1 by 1e-3 for
/// n.l in ~ (7e-5, 8.5e-5), both kinks within one step of the panel [0, 2^-11]. Unsplit, the
/// levels disagreed at random by ~ 1e-11 in that panel, and production and finest erred by
/// 8.6e-12 and 6.5e-12 (tanh-sinh), 5 and 3 times their estimates.
std::vector<double> clamp_kinks(const Row& row, const ViewTerms& v) {
  auto f = [&](double x) { return 4 * x * (v.mu * (1 + charlie::Lambda_fit(x, row.r)) + v.mu_lambda) - 1; };
  constexpr int steps = 8;
  std::vector<double> x, roots;
  for (const Panel& p : row.panels) {
    for (int e = -40; p.a == 0 && std::ldexp(1.0, e) < p.b / steps; ++e) x.push_back(std::ldexp(1.0, e));
    for (int i = 0; i < steps; ++i) x.push_back(p.a + (p.b - p.a) * i / steps);
  }
  x.push_back(1);
  std::sort(x.begin(), x.end());
  std::vector<double> fx(x.size());
  for (size_t i = 0; i < x.size(); ++i) fx[i] = f(x[i]);
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    if ((fx[i] < 0) != (fx[i + 1] < 0)) roots.push_back(bisected_root(f, x[i], x[i + 1]));
    if (i == 0) continue;
    // x[i] nearer 0 than both neighbours, all three of one sign: a pair of roots may lie beside it
    const bool negative = fx[i] < 0;
    if ((fx[i - 1] < 0) != negative || (fx[i + 1] < 0) != negative) continue;
    if (negative ? !(fx[i] > fx[i - 1] && fx[i] >= fx[i + 1]) : !(fx[i] < fx[i - 1] && fx[i] <= fx[i + 1])) continue;
    const double peak = extremum(f, x[i - 1], x[i + 1], negative);
    if ((f(peak) < 0) == negative) continue;
    for (const double root : {bisected_root(f, x[i - 1], peak), bisected_root(f, peak, x[i + 1])}) roots.push_back(root);
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

/// The rules a texel shares with its row: phi rules by grading level and the barycentric
/// weights, for each order, and the cone's grading.
struct TexelRules {
  std::vector<PhiRule> phi[orders];
  std::vector<double> bary[orders];
  int cone_levels;
};

// The error of the value's order on one panel, from its differences to the next two orders,
// d_fine = |Q_n - Q_m| and d_mid = |Q_m - Q_l| (n - m = m - l), is integrate/estimate.h's
// half_rate_error, 8 d_fine sqrt(d_fine / d_mid), not geometric_error's full rate: the low
// orders (draft's 2-node rule) are not yet converging at their asymptotic rate, nor are panels
// graded to a non-smooth point, which converge algebraically. Measured (bench/sheen_g1_bench.cpp):
// with the full rate 44 texels of a 16 x 16 gltf_fit table were unbounded at draft (by up to
// 10x) and 8 at coarse; with half of it and the factor 2 a few texels of the 128 x 128 table at
// draft, fine and production (by up to 1.34x), with 4 one of the ashikhmin table at fine (1.63x:
// mu = 1/256, r = 0.0128); with 8 none.

/// E and its estimate at one texel with mu in (0, 1]. In a row with a cone, the panels within half
/// their width of mu, and the panels holding a kink of W, are replaced by panel_nodes.
Estimate<1> light_space_texel(const Job& spec, const Row& row, const TexelRules& rules, const ViewTerms& v) {
  const double s = std::sqrt(sin2_of(v.mu));
  double sum = 0, error = 0, lambda_part = 0, part[orders];
  // P(mu_l) ~ |mu_l - mu|^(k + 1) integrates to a singular part ~ w^(k + 2): the level's halvings
  // are sized for the sharpest cone (k = 1), flatter ones need proportionally fewer.
  const int cone_levels = std::min(rules.cone_levels, cone_depth(3 * rules.cone_levels, 2 * row.half_k + 2));
  auto add = [&](int k, const LightNode& l) {
    const double z = (v.mu + l.mu) * (v.mu + l.mu);
    const double a = (s - l.sin) * (s - l.sin), b = 4 * s * l.sin;
    const double p = phi_integral(rules.phi[k][phi_level(row.cone, row.half_k, a, b, z)], a, b, z, row.half_k);
    if (p == 0) return;
    const double w = weight(spec.visibility, v, l);
    part[k] += l.weight * w * p;
    if (k == 0) lambda_part += l.weight * 4 * v.mu * w * w * p * (l.lambda_error + v.lambda_error);
  };
  const std::vector<double> kinks = spec.visibility == SheenVisibility::gltf_fit ? clamp_kinks(row, v) : std::vector<double>{};
  // Panel by panel: the value, and its half_rate_error from the three orders summed per panel,
  // which does not cancel where the low orders err both ways (at r = 1/16, mu = 1/4 the 8- and
  // 5-node sums agreed to 1e-9 while the 8-node one erred by 1e-8).
  for (int p = 0; p < static_cast<int>(row.panels.size()); ++p) {
    const Panel& panel = row.panels[p];
    const double half = (panel.b - panel.a) / 2;
    const bool cone = row.cone && v.mu > panel.a - half && v.mu < panel.b + half;
    const bool kinked = std::any_of(kinks.begin(), kinks.end(), [&](double x) { return x > panel.a && x < panel.b; });
    for (int k = 0; k < orders; ++k) {
      part[k] = 0;
      if (cone || kinked) {
        for (const LightNode& l : panel_nodes(spec, row, k, p, v.mu, cone ? cone_levels : 0, kinks, rules.bary[k])) add(k, l);
      } else {
        for (int i = 0; i < row.n[k]; ++i) add(k, row.nodes[k][static_cast<size_t>(p) * row.n[k] + i]);
      }
    }
    sum += part[0];
    error += half_rate_error(std::abs(part[0] - part[1]), std::abs(part[1] - part[2]), 0x1p-50 * std::abs(part[0]));
  }
  Estimate<1> e;
  e.value[0] = row.norm * sum;
  // Three orders, and Lambda's own estimate carried through dW/dLambda.
  e.error[0] = row.norm * (error + lambda_part);
  return e;
}

/// E over the whole hemisphere by the half-vector rule (sheen_half_vector.h, Ashikhmin's W) and its
/// estimate.
Estimate<1> half_vector_texel(const Row& row, const TexelRules& rules, double mu) {
  namespace hv = sheen_half_vector;
  hv::Texel tx;
  tx.mu = mu, tx.s = std::sqrt(sin2_of(mu)), tx.theta_v = std::atan2(tx.s, mu), tx.k = 1 / row.r, tx.norm = row.norm;
  tx.x_singular = mu < 1 ? -mu / (1 - mu) : -HUGE_VAL;
  hv::Scratch scratch;
  double sum = 0, error = 0;
  // Panel by panel: the value and its difference to the estimate's order.
  for (const hv::ThetaPanel& p : hv::theta_panels(hv::theta_breaks(tx), tx.k, tx.norm)) {
    const double value = hv::theta_panel_integral(tx, rules.phi[0], row.n[0], p, scratch);
    sum += value;
    error += std::abs(value - hv::theta_panel_integral(tx, rules.phi[1], row.n[1], p, scratch));
  }
  Estimate<1> e;
  // And 2^-43 (1.1e-13) relative: in the rows of r < 0.001 near grazing view production and finest
  // differ from each other and from tanh-sinh by up to 2e-13 of E; and 2^-60 (8.7e-19) absolute:
  // at r < 0.01 and mu near 1 E falls to ~1e-11, which the coarse orders resolve only to ~1e-9 of
  // it, and D's tail is cut at 2^-72 (theta_panels).
  e.value[0] = sum, e.error[0] = error + 0x1p-43 * sum + 0x1p-60;
  return e;
}

/// E and its estimate at one texel with mu in (0, 1]: ashikhmin over the half vector, the others
/// over the light direction.
Estimate<1> sheen_texel(const Job& spec, const Row& row, const TexelRules& rules, const ViewTerms& v) {
  Estimate<1> e = spec.visibility == SheenVisibility::ashikhmin ? half_vector_texel(row, rules, v.mu) : light_space_texel(spec, row, rules, v);
  // Rounding, and 2^-80 (8e-25) absolute: in rows of r < 0.004, whose narrow lobe meets few light
  // directions at some views, E falls to 1e-24-1e-40, which the rules do not resolve relatively
  // (draft erred by 2e-3 of it).
  e.error[0] = e.error[0] + 64 * 0x1p-53 * e.value[0] + 0x1p-80;
  return e;
}

/// E at mu = 0 in closed form. smith: 1, as for any Smith G2 (the back-facing projected area of a
/// horizontal view is the integral of D (v.h) over the valid half-space). ashikhmin: W = 1/4 per
/// unit n.l, E = integral D (v.h) dh = mu Lambda(0) of the Charlie NDF. gltf_fit: Lambda_fit(0)
/// is finite, so G2 / (4 mu n.l) is infinite at mu = 0 and the clamp of V to [0, 1] holds at
/// every l, giving f = D and E = integral D (n.l) dl = 2 (k + 2) / (k + 4), k = 1/r (the limit
/// of the clamped E as mu -> 0).
double sheen_at_grazing(SheenVisibility vis, double r) {
  if (vis == SheenVisibility::smith) return 1.0;
  if (vis == SheenVisibility::ashikhmin) return charlie::mu_Lambda_at_grazing(r);
  const double k = 1 / r;
  return 2 * (k + 2) / (k + 4);
}

/// The finest mu_l panel next to 0 for a table: below the smallest positive mu (Ashikhmin's
/// layer) and the smallest sqrt(r) (D's horizon layer) by 64, as the fit's x^c needs, within
/// [2^-30, 2^-6].
double finest_light_panel(const Table& t) {
  double smallest = 1;
  for (int i = 0; i < t.width(); ++i) {
    if (t.axes[0].parameter_at(i) > 0) smallest = std::min(smallest, t.axes[0].parameter_at(i));
  }
  for (int j = 0; j < t.height(); ++j) {
    if (t.axes[1].parameter_at(j) > 0) smallest = std::min(smallest, std::sqrt(t.axes[1].parameter_at(j)));
  }
  return std::clamp(smallest / 64, 0x1p-30, 0x1p-6);
}

/// The view-side terms at mu > 0.
ViewTerms view_terms(const Job& spec, double mu, double r) {
  if (spec.visibility == SheenVisibility::gltf_fit) return {mu, mu * charlie::Lambda_fit(mu, r), 0};
  if (spec.visibility == SheenVisibility::ashikhmin) return {mu, 0, 0};
  const Estimate<1> e = charlie_mu_lambda(mu, r, lambda_orders[spec.level()]);
  return {mu, e.value[0], e.error[0] / mu};
}

void describe(Table& t, const Job& spec, const SheenOrder& o) {
  const std::string vis = spec.visibility == SheenVisibility::ashikhmin
                              ? "f = D V, V = 1 / (4 (n.l + n.v - n.l n.v)) (Neubelt & Pettineo 2013; Filament's cloth DFG)"
                          : spec.visibility == SheenVisibility::smith
                              ? "f = D G2 / (4 n.v n.l), G2 = 1 / (1 + Lambda(v) + Lambda(l)), Lambda the exact Smith "
                                "Lambda of the Charlie NDF (numeric projected-area integral, Heitz 2014)"
                              : "f = D V, V = min(G2 / (4 n.v n.l), 1) at every (v, l), G2 = 1 / (1 + Lambda(v) + "
                                "Lambda(l)), Lambda glTF's fit (Estevez & Kulla 2017; KHR_materials_sheen), as "
                                "glTF-Sample-Viewer's V_Sheen (source/Renderer/shaders/brdf.glsl): \"return clamp(1.0 / "
                                "((1.0 + lambdaSheen(NdotV, alphaG) + lambdaSheen(NdotL, alphaG)) * (4.0 * NdotV * "
                                "NdotL)), 0.0, 1.0);\"";
  t.method = "quadrature";
  if (spec.visibility == SheenVisibility::ashikhmin) {
    t.attributes.push_back(
        {"method", "E_sheen = integral f (n.l) dl with " + vis + "; D = Charlie (Estevez & Kulla 2017), width r = the "
                   "roughness parameter; over the half vector, dl = 4 (v.h) dh (Walter et al. 2007): Gauss-Legendre in "
                   "theta_h on panels split where n.l = 0 enters the phi range, graded towards them and towards the cone "
                   "at h = n, the end panels mapped by u^2, times Gauss-Legendre in phi_h on [0, phi_max(theta_h)] graded "
                   "away from V's pole; value at " + std::to_string(o.n[0]) + " x " + std::to_string(o.n[0]) +
                   " nodes per panel, error estimate = per theta panel, the value's difference from the same panels at " +
                   std::to_string(o.n[1]) + " x " + std::to_string(o.n[1]) +
                   " nodes, + rounding; n.v = 0 and r = 0 in closed form (level " +
                   name(spec.level()) + ")"});
    return;
  }
  t.attributes.push_back(
      {"method", "E_sheen = integral f (n.l) dl with " + vis + "; D = Charlie (Estevez & Kulla 2017), " +
                     "width r = the roughness parameter; Gauss-Legendre in n.l on panels graded towards 0 "
                     "and 1 (split at 1/2) and, where D = sin^(1/r) has its cone at h = n, towards n.l = n.v" +
                     (spec.visibility == SheenVisibility::gltf_fit ? ", split where the clamped V reaches 1," : ",") + " times "
                     "Gauss-Legendre in phi_l on [0, pi] graded towards pi as deep as each node needs; "
                     "value at " + std::to_string(o.n[0]) + " x " + std::to_string(o.n[0]) +
                     " nodes per panel, error estimate = per panel, the value's differences from the same panels at " +
                     std::to_string(o.n[1]) + " and " + std::to_string(o.n[2]) +
                     " nodes extrapolated at half their contraction rate, + Lambda's estimate + rounding; n.v = 0 and "
                     "r = 0 in closed form (level " + name(spec.level()) + ")"});
}

Table bake(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "sheen",
                       {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1])},
                       {{"E", "Charlie sheen directional albedo with F = 1: integral of f_sheen(v, l) n.l dl (visibility " +
                                  name(spec.visibility) + ")"}});
  const SheenOrder o = spec.visibility == SheenVisibility::ashikhmin ? half_vector_orders[spec.level()] : sheen_orders[spec.level()];
  TexelRules rules;
  for (int k = 0; k < orders; ++k) rules.phi[k] = phi_rules(o.n[k]), rules.bary[k] = barycentric_weights(o.n[k]);
  rules.cone_levels = o.cone_levels;
  const double finest0 = finest_light_panel(t);
  bool clamped = false;
  std::mutex lock;
  parallel_items(
      t.height(),
      [&](int j) {
        const double r = t.axes[1].parameter_at(j);
        const Row row = r > 0 ? make_row(spec, r, finest0, o) : Row{};
        for (int i = 0; i < t.width(); ++i) {
          throw_if_stopped();  // per texel: a row of a fine sheen table takes seconds
          const double mu = t.axes[0].parameter_at(i);
          if (mu == 0) {
            // r = 0 as the limit r -> 0 along mu = 0; Ashikhmin's E(0, r) grows like sqrt(1 / (2 pi r)).
            const double e = r > 0 ? sheen_at_grazing(spec.visibility, r)
                             : spec.visibility == SheenVisibility::smith ? 1.0
                             : spec.visibility == SheenVisibility::gltf_fit ? 2.0
                                                                            : HUGE_VAL;
            if (std::isinf(e)) {
              std::lock_guard<std::mutex> guard(lock);
              clamped = true;
            }
            t.at(i, j, 0) = std::min(e, spec.precision == Precision::half ? 65504.0 : double(std::numeric_limits<float>::max()));
            t.error_at(i, j, 0) = 16 * 0x1p-53 * t.at(i, j, 0);
          } else if (r == 0) {
            t.at(i, j, 0) = 0;  // D is a delta at the horizon: every reflection goes below it
          } else {
            const Estimate<1> e = sheen_texel(spec, row, rules, view_terms(spec, mu, r));
            t.at(i, j, 0) = e.value[0];
            t.error_at(i, j, 0) = e.error[0];
          }
        }
      },
      progress);
  describe(t, spec, o);
  if (clamped) {
    t.warnings.push_back("Ashikhmin E_sheen is infinite at n.v = 0, r = 0: stored as the largest finite " +
                         name(spec.precision) + " value");
  }
  return t;
}

void read_options(KeySource& keys, Job& job) {
  job.visibility = keys.choice("visibility", sheen_visibility_names, SheenVisibility::gltf_fit);
}

std::vector<std::string> channels(const Job&) { return {"E"}; }

/// The Smith visibility's albedo is energy-bounded; the glTF fit and Neubelt's are not models
/// that conserve energy, and have no bound.
double upper_bound(const Job& job, const std::string&) { return job.visibility == SheenVisibility::smith ? 1.0 : INFINITY; }

Attributes model_attributes(const Job& job) {
  return {{"distribution", std::string(name(job.distribution))}, {"visibility", name(job.visibility)}};
}

constexpr Distribution distributions[] = {Distribution::charlie};

}  // namespace

extern const KindInfo sheen_kind{
    .name = "sheen",
    .engine_layout = true,
    .distributions = distributions,
    .read_options = read_options,
    .channels = channels,
    .bake = bake,
    .upper_bound = upper_bound,
    .model_attributes = model_attributes,
    // Max estimate over the presets' 128 x 128 tables (texel centres, perceptual roughness),
    // gltf_fit and ashikhmin, at each level (bench/sheen_g1_bench.cpp): its own ladder, not dfg's,
    // so that method = "auto" starts where sheen meets the tolerance and refuses what even
    // finest cannot reach.
    // Re-measured in issue 15's fourth round (every texel bounded at every level against the
    // finest level): max estimate 1.67e-5, 3.51e-8, 3.51e-8, 1.08e-9, 1.92e-11, 1.33e-13 for
    // gltf_fit (true 3.5e-8, 1.5e-10, 1.5e-10, 5.2e-12, 1.7e-13), 5.56e-6, 1.16e-8, 1.16e-8,
    // 1.17e-10, 1.01e-11, 1.76e-11 for ashikhmin over the half vector. The entries before it
    // (2.4e-7 at coarse, from the light-space Ashikhmin rule) made auto skip coarse at the
    // default tolerance 1e-7 and bake fine, 1.4x the time. At finest the half vector's 2^-43
    // relative floor at E ~ 30 (grazing view, r ~ 1e-4) is above the entry: 1.8e-11 here,
    // 3.3e-12 on the 64 x 64 table; gltf_fit's finest is below it.
    .expected_error = {1.7e-5, 3.6e-8, 3.6e-8, 1.1e-9, 2.0e-11, 3.9e-13},
};

}  // namespace brdfbake
