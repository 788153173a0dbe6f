// SPDX-License-Identifier: MIT
// The sheen albedo with Ashikhmin's visibility over the half vector (kinds/sheen.cpp's rule for
// visibility = "ashikhmin").
//
// With h = (theta, phi) about n, phi from the plane of incidence, and dl = 4 (v.h) dh (Walter et
// al. 2007, "Microfacet Models for Refraction through Rough Surfaces", eq. 14),
//
//   E = integral_0^{theta_top} D(theta) sin(theta) Q(theta) dtheta,
//   Q(theta) = 2 integral_0^{phi_e(theta)} 4 (v.h) W(x) dphi,   x = n.l = A + B cos(phi),
//
// v.h = mu cos(theta) + s sin(theta) cos(phi), A = mu cos(2 theta), B = s sin(2 theta) (s = sin
// theta_v), W = n.l V = x / (4 (x + mu - x mu)) (Neubelt & Pettineo 2013), D = norm sin^k(theta),
// k = 1/r (Estevez & Kulla 2017). x runs over [cos(2 theta + theta_v), cos(2 theta - theta_v)] as
// phi runs from pi to 0, so n.l > 0 holds for every phi below theta_0 = (pi/2 - theta_v) / 2, for
// none above theta_top = (pi/2 + theta_v) / 2, and between them for cos(phi) > -A / B: phi_e is
// in closed form. D depends on theta alone: one exp and one log per theta node and none per
// (theta, phi) node, whose integrand is rational (no transcendental; a cos per node where phi_e
// moves); and D's cone at h = n (l the mirror of v), which over the light direction moves with
// the node and took the l-space rule up to 20 levels of phi grading, is the fixed point theta = 0,
// where D sin(theta) ~ theta^(k + 1) times Q, Q even and analytic in theta.
//
// Where Q is not analytic: theta_0 and theta_top, where n.l = 0 enters the phi range at phi = pi or
// leaves it at phi = 0; there the valid range is |phi - phi_0| < ~ sqrt(|theta - theta_*|), so Q =
// F + (theta - theta_*)^(3/2) G, F and G analytic (the integrand vanishes linearly at n.l = 0),
// and F's nearest singular point is where W's pole x_s = -mu / (1 - mu) enters, asin(|x_s|) / 2
// beyond. Each segment between 0, theta_0 and theta_top is split at its middle and graded by
// ratio 2 from each end from that distance (from 2^-3 of the first segment at the cone), and
// the panel at each end is mapped by theta - theta_* = w u^2: (theta - theta_*)^(3/2) becomes
// smooth in u, and the cone's theta^(k + 1) dtheta ~ u^(2k + 3) du (k >= 1), whose singular part
// is left at ~ (2n)^-(4k + 8) of a panel that the grading keeps small. Panels are also no wider
// than D allows: its log changes by at most `log_span` across one (near theta = pi/2, D is a
// Gaussian of width sqrt(r): the horizon lobe at grazing view), and the panels below theta are left
// out once D(theta) is below e^-64 of its largest value (at theta_top) or the whole integrand
// below theta is below 2^-72 (Q <= 2 pi: W <= 1/4, 4 v.h <= 4), which the estimate's absolute
// 2^-60 covers: in the rows of r < 0.01 a panel is ~ 3 r tan(theta) wide, and E falls to 1e-30.
//
// The phi rule: where the whole range is valid, the level-graded rule on [0, pi] (phi_rules) at
// the level the pole's distance below x(pi) asks (level_for_distance); where n.l = 0 cuts it,
// Gauss-Legendre on [0, phi_e] graded by ratio 2 in n.l away from the pole (the preimages of x_s +
// |x_s| 2^j), which near grazing view (|x_s| ~ mu) is Ashikhmin's layer of width ~ mu at n.l = 0.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "brdfbake/physics/constants.h"
#include "integrate/fixed_math.h"
#include "integrate/gauss_legendre.h"
#include "integrate/vector_clones.h"

namespace brdfbake::sheen_half_vector {

/// Nodes of a phi rule evaluated together: a fixed block, so that the loop over it vectorises the
/// same way at every vector width and the sum over it runs in node order.
inline constexpr int phi_block = 8;

/// A phi rule on [0, pi] with its weights doubled (phi and -phi): cos(phi) and cos^2(phi / 2) per
/// node, padded to whole blocks with weight 0.
struct PhiRule {
  std::vector<double> cos, cos2_half, weight;
};

/// Deepest grading of the phi panels towards pi: nodes closer to a singular point than pi / 2^20 use it.
inline constexpr int max_phi_levels = 20;

/// phi rules graded towards pi, by level: level L has panels down to width pi / 2^L (level 0:
/// one panel, for integrands analytic at least pi / 4 away from the real axis).
inline std::vector<PhiRule> phi_rules(int n) {
  std::vector<PhiRule> rules;
  for (int level = 0; level <= max_phi_levels; ++level) {
    const Rule1D r = composite(gauss_legendre(n), graded_panels(0, pi, pi, std::ldexp(pi, -level), pi / std::min(2, level + 1)));
    PhiRule p;
    for (int i = 0; i < r.size(); ++i) {
      const double c = std::cos(r.x[i] / 2);
      p.cos.push_back(std::cos(r.x[i]));
      p.cos2_half.push_back(c * c);
      p.weight.push_back(2 * r.w[i]);
    }
    while (p.weight.size() % phi_block) p.cos.push_back(p.cos.back()), p.cos2_half.push_back(p.cos2_half.back()), p.weight.push_back(0);
    rules.push_back(std::move(p));
  }
  return rules;
}

/// The grading level whose finest panel is ~ d, for a singular point at distance d off the real
/// axis from phi = pi: ceil(log2(pi / 2d)), read off the bits (d is below ~100, pi / 2d normal):
/// x = (1 + f) 2^(E - 1023), so the ceiling is E - 1023, plus 1 unless x is a power of two. A
/// libm log2 per node was 6.5% of the l-space bake, frexp 1.5%.
inline int level_for_distance(double d) {
  const uint64_t bits = std::bit_cast<uint64_t>(pi / (2 * d + 1e-300));
  const int e = static_cast<int>(bits >> 52) - 1023 + ((bits & ((uint64_t{1} << 52) - 1)) != 0);
  return std::clamp(e, 0, max_phi_levels);
}

/// The theta-node terms of the phi integrand: x = n.l = A + B cos(phi), v.h = vh0 + vh1 cos(phi).
struct PhiTerms {
  double A, B, vh0, vh1;
};

/// sum over the nodes of weight 4 (v.h) W(x), W = x / (4 (x + mu - x mu)) (Neubelt & Pettineo
/// 2013), in fixed blocks, node order: no transcendental per node.
BRDFBAKE_VECTOR_CLONES inline double phi_sum(const double* cos_phi, const double* weight, int count, const PhiTerms& t, double mu) {
  double sum = 0;
  for (int j0 = 0; j0 < count; j0 += phi_block) {
    double term[phi_block];
    for (int j = 0; j < phi_block; ++j) {
      const double c = cos_phi[j0 + j], x = t.A + t.B * c, vh = t.vh0 + t.vh1 * c;
      term[j] = weight[j0 + j] * (4 * vh * (x / (4 * (x + mu - x * mu))));
    }
    for (int j = 0; j < phi_block; ++j) sum += term[j];
  }
  return sum;
}

/// cos of each node, branch-free (fixed_math), so that the loop vectorises.
BRDFBAKE_VECTOR_CLONES inline void cosines(const double* phi, double* out, int count) {
  for (int j = 0; j < count; ++j) out[j] = fixed::cos(phi[j]);
}

/// The per-texel quantities of E.
struct Texel {
  double mu, s, theta_v, k, norm;
  double x_singular;  ///< W's pole in n.l, -mu / (1 - mu)
};

/// Scratch for the phi rules built per theta node.
struct Scratch {
  std::vector<double> edges, phi, cos, weight;
};

/// The phi of n.l = x at a theta node: acos((x - A) / B), clamped to [0, pi].
inline double phi_of(const PhiTerms& t, double x) { return std::acos(std::clamp((x - t.A) / t.B, -1.0, 1.0)); }

/// Q(theta) at one theta node, with n nodes per phi panel; `full` the level-graded rules on [0, pi].
inline double phi_integral(const Texel& tx, const std::vector<PhiRule>& full, int n, double cos_t, double sin_t, Scratch& scratch) {
  const double cos2 = cos_t * cos_t - sin_t * sin_t, sin2 = 2 * sin_t * cos_t;
  const PhiTerms t{tx.mu * cos2, tx.s * sin2, tx.mu * cos_t, tx.s * sin_t};
  if (t.B <= 0) {  // normal view: nothing depends on phi
    return t.A > 0 ? phi_sum(full[0].cos.data(), full[0].weight.data(), static_cast<int>(full[0].weight.size()), t, tx.mu) : 0;
  }
  const double lowest = t.A - t.B, highest = t.A + t.B;  // n.l at phi = pi and 0
  if (highest <= 0) return 0;
  if (lowest >= 0) {
    // The whole range, graded towards pi where the pole is near: x(pi + i d) = A - B cosh(d)
    // reaches it at cosh(d) = 1 + gap / B.
    const double gap = lowest - tx.x_singular;
    const PhiRule& rule = full[level_for_distance(2 * std::asinh(std::sqrt(gap / (2 * t.B))))];
    return phi_sum(rule.cos.data(), rule.weight.data(), static_cast<int>(rule.weight.size()), t, tx.mu);
  }
  // [0, phi_e], phi_e where n.l = 0, graded by ratio 2 in n.l away from the pole, mapped to phi.
  std::vector<double>& edges = scratch.edges;
  edges.assign({0.0, phi_of(t, 0)});
  for (double d = -2 * tx.x_singular; tx.x_singular + d < highest; d *= 2) edges.push_back(phi_of(t, tx.x_singular + d));
  std::sort(edges.begin(), edges.end());
  const Rule1D& g = gauss_legendre(n);
  scratch.phi.clear(), scratch.weight.clear();
  for (size_t p = 0; p + 1 < edges.size(); ++p) {
    const double a = edges[p], h = edges[p + 1] - a;
    if (!(h > 0)) continue;
    for (int i = 0; i < n; ++i) scratch.phi.push_back(a + h * g.x[i]), scratch.weight.push_back(2 * h * g.w[i]);
  }
  while (scratch.phi.size() % phi_block) scratch.phi.push_back(scratch.phi.back()), scratch.weight.push_back(0);
  scratch.cos.resize(scratch.phi.size());
  cosines(scratch.phi.data(), scratch.cos.data(), static_cast<int>(scratch.phi.size()));
  return phi_sum(scratch.cos.data(), scratch.weight.data(), static_cast<int>(scratch.weight.size()), t, tx.mu);
}

/// A panel of the theta rule: [a, b], mapped by theta - a = (b - a) u^2 (towards = -1), b - theta
/// = (b - a) u^2 (+1), or not (0).
struct ThetaPanel {
  double a, b;
  int towards;
};

/// The largest log-change of D across a panel (see the header).
inline constexpr double log_span = 3;

inline constexpr double ln2 = 0.69314718055994530942;

/// The width below theta_hi over which log D = k log sin(theta) falls by log_span: the root of
/// k (cot w + w^2 / (2 sin^2)) = log_span, capped at pi / 8.
inline double panel_width(double theta_hi, double k) {
  const double sn = std::sin(theta_hi), ct = std::cos(theta_hi) / sn;
  const double w = (std::sqrt(ct * ct + 2 * log_span / (k * sn * sn)) - ct) * sn * sn;
  return std::min(w, pi / 8);
}

/// A breakpoint of the theta rule and the distance from it of the nearest singular point of Q
/// off the real axis that the panels next to it must resolve (0: none but the breakpoint's own).
struct ThetaBreak {
  double theta, scale;
};

/// The theta panels of E, from the breakpoints (ascending, 0 first, theta_top last): each segment
/// graded from both ends by ratio 2, from its ends' scales, up to panel_width, the panels at the
/// ends mapped towards them; those below where D or the whole integrand is negligible (see the
/// header) are left out. `norm` is D's normalisation.
inline std::vector<ThetaPanel> theta_panels(const std::vector<ThetaBreak>& breaks, double k, double norm) {
  std::vector<ThetaPanel> out;
  const double log_top = std::log(std::sin(breaks.back().theta));
  auto negligible = [&](double hi) {
    const double log_sin = std::log(std::sin(hi));
    // integral_0^hi D sin Q <= norm sin^(k + 1)(hi) 2 pi hi
    return k * (log_sin - log_top) < -64 || std::log(norm * 2 * pi * hi) + (k + 1) * log_sin < -72 * ln2;
  };
  for (size_t s = 1; s < breaks.size(); ++s) {
    const double a = breaks[s - 1].theta, b = breaks[s].theta, m = (a + b) / 2;
    if (!(b > a) || negligible(b)) continue;
    // From b down to the middle, then from a up to it.
    double hi = b;
    for (double w = breaks[s].scale > 0 ? breaks[s].scale : b - m; hi > m && !negligible(hi); w *= 2) {
      double step = std::min(w, panel_width(hi, k));
      if (hi - step < m + 0.25 * step) step = hi - m;
      out.push_back({hi - step, hi, hi == b ? +1 : 0});
      hi -= step;
    }
    if (hi > m) continue;  // D is negligible below
    std::vector<ThetaPanel> low;
    for (double lo = a, w = breaks[s - 1].scale > 0 ? breaks[s - 1].scale : m - a; lo < m; w *= 2) {
      double step = std::min(w, panel_width(std::min(lo + w, m), k));
      if (lo + step > m - 0.25 * step) step = m - lo;
      low.push_back({lo, lo + step, lo == a ? -1 : 0});
      lo += step;
    }
    for (const ThetaPanel& p : low) {
      if (!negligible(p.b)) out.push_back(p);
    }
  }
  return out;
}

/// E on the theta panel p with n nodes per panel (theta and phi).
inline double theta_panel_integral(const Texel& tx, const std::vector<PhiRule>& full, int n, const ThetaPanel& p, Scratch& scratch) {
  const Rule1D& g = gauss_legendre(n);
  const double h = p.b - p.a;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double u = g.x[i];
    const double theta = p.towards == 0 ? p.a + h * u : p.towards < 0 ? p.a + h * u * u : p.b - h * u * u;
    const double dtheta = p.towards == 0 ? h * g.w[i] : 2 * h * u * g.w[i];
    const double sin_t = std::sin(theta), cos_t = std::cos(theta);
    const double d_sin = tx.norm * fixed::exp(tx.k * fixed::log(sin_t)) * sin_t;
    if (d_sin == 0) continue;
    sum += dtheta * d_sin * phi_integral(tx, full, n, cos_t, sin_t, scratch);
  }
  return sum;
}

/// The panels next to the cone at theta = 0 are graded from 2^-cone_halvings of the first
/// segment: u^2 leaves u^(2k + 3), k = 1/r >= 1, whose part falls with the panel as w^(k + 2).
inline constexpr int cone_halvings = 3;

/// The breakpoints of the theta rule (see the header): 0, theta_0 = (pi/2 - theta_v) / 2 and
/// theta_top = (pi/2 + theta_v) / 2, where n.l = 0 enters the phi range at pi and leaves it at 0.
/// Q's nearest singular point beyond each of the last two is where the pole x_s enters: cos(2
/// theta +- theta_v) = x_s, asin(|x_s|) / 2 away.
inline std::vector<ThetaBreak> theta_breaks(const Texel& tx) {
  const double scale = std::asin(std::min(1.0, -tx.x_singular)) / 2;
  const double theta_0 = (pi / 2 - tx.theta_v) / 2, top = (pi / 2 + tx.theta_v) / 2;
  const double cone = std::ldexp(std::min(theta_0, top - theta_0 > 1e-14 ? theta_0 : top), -cone_halvings);
  if (top - theta_0 < 1e-14) return {{0, cone}, {top, scale}};  // normal view
  return {{0, cone}, {theta_0, scale}, {top, scale}};
}

}  // namespace brdfbake::sheen_half_vector
