// SPDX-License-Identifier: MIT
#include "integrate/smith_lambda.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <mutex>
#include <stdexcept>

#include "integrate/fixed_math.h"
#include "integrate/vector_clones.h"
#include "brdfbake/physics/ggx.h"
#include "integrate/gauss_legendre.h"
#include "physics/charlie.h"
#include "brdfbake/physics/constants.h"

namespace brdfbake {

namespace {

/// x - atan(x), x >= 0, without cancellation: its Taylor series x^3/3 - x^5/5 + ... for x < 0.1
/// (terms to x^17; the first omitted one is below 1e-16 of the sum there), else with fixed_math's
/// atan. Both are computed and one selected: no branch in the vectorised loop.
double x_minus_atan(double x) {
  const double x2 = x * x;
  double term = x * x2, sum = 0;
  for (int k = 1; k <= 8; ++k) {
    sum += (k % 2 ? 1.0 : -1.0) * term / (2 * k + 1);
    term *= x2;
  }
  return x < 0.1 ? sum : x - fixed::atan(x);
}

/// Appends the nodes of `rule` on `panels` of a variable x, mapped to theta by `map(x, x_minus_kink)`
/// which returns {tan(theta), sin and cos of theta - theta_k, d theta / dx}. If `kink`, the first
/// panel is substituted x = a + (b - a) y^2, dx = 2 (b - a) y dy, to remove the (x - a)^{3/2} behaviour.
/// The Bernstein ellipse parameter of a point w of the plane about [-1, 1]: the ellipse through
/// w with foci +-1 has semi-major axis (|w - 1| + |w + 1|) / 2 = (rho + 1 / rho) / 2 (Trefethen
/// 2013, "Approximation Theory and Approximation Practice", ch. 8).
double bernstein_rho(std::complex<double> w) {
  const double e = 0.5 * (std::sqrt(std::norm(w - 1.0)) + std::sqrt(std::norm(w + 1.0)));
  return e + std::sqrt(std::max(0.0, e * e - 1));
}

/// The same for a singularity at z of a panel [a, b], in its own variable or, squeezed, in y with
/// x = a + (b - a) y^2 (both roots y = +-sqrt((z - a) / (b - a)), mapped to w = 2 y - 1).
double panel_rho(std::complex<double> z, double a, double b, bool squeeze) {
  if (!squeeze) return bernstein_rho((2.0 * z - a - b) / (b - a));
  const std::complex<double> y = std::sqrt((z - a) / (b - a));
  return std::min(bernstein_rho(2.0 * y - 1.0), bernstein_rho(-2.0 * y - 1.0));
}

/// A few singularities of the integrand in a panel's variable. They come in conjugate pairs
/// (the integrand is real), which have the same Bernstein parameter: one of each is listed.
struct Singularities {
  std::array<std::complex<double>, 6> z;
  int count = 0;
  void add(double re, double im) { z[count++] = {re, im}; }
};

template <class Map, class Singular>
void append(std::vector<LambdaNode>& out, const Rule1D& rule, const std::vector<Panel>& panels,
            double x_kink, bool kink, Map map, Singular singular, std::vector<double>* rho) {
  const size_t first = out.size();
  for (size_t p = 0; p < panels.size(); ++p) {
    const double a = panels[p].a, h = panels[p].b - panels[p].a;
    const bool squeeze = kink && p == 0;
    if (rho) {
      double r = squeeze ? INFINITY : panel_rho(x_kink, a, a + h, false);  // the kink's branch point
      const Singularities z = singular(panels[p]);
      for (int k = 0; k < z.count; ++k) r = std::min(r, panel_rho(z.z[k], a, a + h, squeeze));
      rho->push_back(r);
    }
    for (int i = 0; i < rule.size(); ++i) {  // x - x_kink and dx, kept in tan_theta and weight
      const double y = rule.x[i];
      const double offset = squeeze ? h * y * y : (a - x_kink) + h * y;
      out.push_back({offset, 0, 0, squeeze ? 2 * h * y * rule.w[i] : h * rule.w[i]});
    }
  }
  // The map, in a loop of its own over the range's nodes: no calls or branches, so it vectorises.
  for (size_t i = first; i < out.size(); ++i) {
    const double offset = out[i].tan_theta;
    const auto [tan_theta, sin_above, cos_above, dtheta_dx] = map(x_kink + offset, offset);
    out[i] = {tan_theta, sin_above, cos_above, out[i].weight * dtheta_dx};
  }
}

struct Mapped {
  double tan_theta, sin_above, cos_above, dtheta_dx;
};

/// theta - theta_k = atan(u), u = (tan(theta) - tan(theta_k)) / (1 + tan(theta) tan(theta_k)),
/// as its sine and cosine: algebraic, no atan and no cancellation.
Mapped from_tangents(double tan_theta, double tan_minus_tan_k, double tan_k, double dtheta_dx) {
  const double u = tan_minus_tan_k / (1 + tan_theta * tan_k), c = 1 / std::sqrt(1 + u * u);
  return {tan_theta, u * c, c, dtheta_dx};
}

/// Where a Gaussian tail (Beckmann) has fallen by e^-45 from t_a: t^2 = t_a^2 + 45, as ln t.
/// Beyond it D is below 2^-64 of its value at t_a, and the rule stops there.
double gaussian_tail_end(double t_a) { return std::log(t_a) + 0.5 * std::log1p(45 / (t_a * t_a)); }

/// Panels on [s_a, s_end]: `finest` wide at s_a (twice if `kink`: the squeezed first panel and the
/// next, so that the kink is a panel's width from the second), then growing by 2 up to 1/2. Under
/// a Gaussian tail also no wider than t^2 rising by 4 plus half its rise from s_a (1 in the kink's
/// panel): D ~ exp(-t^2) changes over 1 / (2 t^2) in s, and has fallen by e^-(rise) already.
std::vector<Panel> s_panels(double s_a, double s_end, double finest, bool kink, bool gaussian_tail) {
  std::vector<Panel> panels;
  for (double s = s_a, w = finest; s < s_end;) {
    double width = std::min(w, 0.5);
    // The rise of t^2 = e^(2s) a panel may span: 1 at the kink, else 4 plus half of its rise so
    // far (D has fallen by e^-(that rise): the panels of the far tail carry little).
    const double rise = kink && panels.empty() ? 1.0 : 4.0 + 0.5 * (std::exp(2 * s) - std::exp(2 * s_a));
    if (gaussian_tail) width = std::min(width, 0.5 * std::log1p(rise * std::exp(-2 * s)));
    const double b = s_end - s < 1.5 * width ? s_end : s + width;
    panels.push_back({s, b});
    s = b;
    if (!kink || panels.size() > 1) w *= 2;
  }
  return panels;
}

/// The kink panel [t_k, 2 t_k] (squeezed), then panels graded from it up to t_lo.
std::vector<Panel> t_panels(double t_k, double t_lo) {
  std::vector<Panel> panels{{t_k, 2 * t_k}};
  if (t_lo > 2 * t_k) {
    const std::vector<Panel> rest = graded_panels(2 * t_k, t_lo, 2 * t_k, t_k, t_lo);
    panels.insert(panels.end(), rest.begin(), rest.end());
  }
  return panels;
}

}  // namespace

std::vector<LambdaNode> lambda_nodes(double mu, const IsotropicNdf& ndf, int n, std::vector<double>* rho) {
  const bool ggx_poles = !ndf.gaussian_tail;  // D's poles at t = +-i (also assumed for other NDFs)
  // exp(-c x) on [-1, 1] has Chebyshev coefficients ~ (c / 2)^k / k!: from a_{n-1} to a_{2n} they
  // fall by (c / 2)^(n + 1) (n - 1)! / (2n)!, as for a Bernstein parameter (2 / c) factorial_rate.
  double log_factorials = 0;
  for (int k = n; rho && ndf.gaussian_tail && k <= 2 * n; ++k) log_factorials += std::log(k);
  const double factorial_rate = std::exp(log_factorials / (n + 1));
  const Rule1D& rule = gauss_legendre(n);
  const double alpha = ndf.alpha, log_alpha = std::log(alpha);
  const double sin_o = std::sqrt(std::max(0.0, 1 - mu * mu));
  const double theta_k = std::atan2(mu, sin_o);  // pi/2 - theta_o
  const double tan_k = mu / sin_o;
  const double t_k = tan_k / alpha, s_k = std::log(t_k);
  // The t range ends at e^-3, or at 2 t_k if that is further: the s range then starts at least
  // ln 2 above the kink, and its first panel is no wider than that distance.
  const double t_lo = std::max(std::exp(-3.0), 2 * t_k);
  std::vector<LambdaNode> nodes;
  nodes.reserve(32 * n);  // ~12 panels; more for small alpha (the s range is longer)
  if (rho) rho->reserve(32);
  const bool kink_in_t = t_k < std::exp(-3.0);
  if (kink_in_t) {  // t in [t_k, t_lo]: d theta / dt = alpha cos^2
    append(nodes, rule, t_panels(t_k, t_lo), t_k, true,
           [&](double t, double t_minus_k) {
             const double tan_theta = alpha * t;
             return from_tangents(tan_theta, alpha * t_minus_k, tan_k, alpha / (1 + tan_theta * tan_theta));
           },
           [&](const Panel&) {  // the mirror of the kink, cos(theta) = 0, GGX's poles
             Singularities z;
             z.add(-t_k, 0), z.add(0, 1 / alpha);
             if (ggx_poles) z.add(0, 1);
             return z;
           }, rho);
  }
  // s in [s_a, s_hi]: d theta / ds = sin cos. A Gaussian tail changes over 1 / (2 t^2) in s, and
  // ends (gaussian_tail_end) long before s_hi when t_a is large: then there is no theta range.
  // Panels are graded from s_a down to the kink's distance below it, so that the kink's branch
  // point is at least a panel's width from every panel.
  const double s_a = kink_in_t ? std::log(t_lo) : s_k;
  const double t_a = std::exp(s_a);
  const double finest = kink_in_t ? std::min(0.5, s_a - s_k) : 0.125;
  const double s_hi = std::max(s_k, 0.0) + 4, s_end = ndf.gaussian_tail ? std::min(s_hi, gaussian_tail_end(t_a)) : s_hi;
  // tan(theta) = tan_k e^(s - s_k): one expm1 gives it and its distance from tan_k.
  append(nodes, rule, s_panels(s_a, s_end, finest, !kink_in_t, ndf.gaussian_tail), s_k, !kink_in_t,
         [&](double, double s_minus_k) {
           const double tan_minus_tan_k = tan_k * fixed::expm1(s_minus_k), tan_theta = tan_k + tan_minus_tan_k;
           return from_tangents(tan_theta, tan_minus_tan_k, tan_k, tan_theta / (1 + tan_theta * tan_theta));
         },
         [&](const Panel& panel) {  // the mirror of the kink, cos(theta) = 0, GGX's poles
           Singularities z;
           z.add(s_k, pi), z.add(-log_alpha, pi / 2);
           if (ggx_poles) z.add(0, pi / 2);
           if (ndf.gaussian_tail) {
             // exp(-t^2) as exp(-c x) on the panel's [-1, 1], c = half the rise of t^2 over it,
             // placed on the real axis at the Bernstein parameter r of its coefficients' fall:
             // w = (r + 1 / r) / 2. (Valid from n = 10: at n = 6 it falls up to 30x short.)
             const double c = 0.5 * (std::exp(2 * panel.b) - std::exp(2 * panel.a)), r = 2 / c * factorial_rate;
             z.add(0.5 * (panel.a + panel.b) + 0.25 * (panel.b - panel.a) * (r + 1 / r), 0);
           }
           return z;
         }, rho);
  if (s_end < s_hi) return nodes;
  // theta in [theta_c, pi/2], where the integrand is smooth in theta itself.
  const double theta_c = std::atan(alpha * std::exp(s_hi));
  const double first = std::min(theta_c, pi / 2 - theta_c);
  append(nodes, rule, graded_panels(theta_c, pi / 2, theta_c, first, pi / 8), theta_k, false,
         [&](double theta, double above) {
           const fixed::SinCos t = fixed::sincos(theta), d = fixed::sincos(above);
           return Mapped{t.sin / t.cos, d.sin, d.cos, 1.0};
         },
         [&](const Panel&) {  // the mirror of the kink, GGX's poles at tan(theta) = +-i alpha
           const double a = std::atanh(std::min(alpha, 0.999));
           Singularities z;
           z.add(-theta_k, 0);
           if (ggx_poles) z.add(0, a), z.add(pi, a);
           return z;
         }, rho);
  return nodes;
}

namespace {

/// What the phi integral needs of the view: mu, whether theta_o < pi/4, sin(2 theta_o), and
/// cos(2 theta_o) (near normal view) or cos(2 theta_k) (otherwise), each without cancellation.
struct ViewAngles {
  double mu;
  bool near_normal;
  double sin_2o, cos_2;
};

ViewAngles view_angles(double mu) {
  const double sin_o = std::sqrt(sin2_of(mu)), sin_2o = 2 * mu * sin_o;
  const bool near_normal = sin_o < mu;  // theta_o < pi/4
  return {mu, near_normal, sin_2o, near_normal ? 1 - 2 * sin_o * sin_o : 1 - 2 * mu * mu};
}

/// g(theta_m) / 2 = sqrt(A^2 - B^2) - B acos(B / A) written without cancellation, from
/// A - B = sin(theta_m - theta_k) and A + B = cos(theta_m - theta_o).
double lambda_phi_integral(const ViewAngles& v, const LambdaNode& node) {
  // A + B = cos(theta - theta_o) = sin(theta + theta_k) = sin(2 theta_o - (theta - theta_k)), by
  // angle addition from theta - theta_k: near normal view (theta_o < pi/4) the last form, whose
  // two terms are at most 3x their difference, else the middle one, whose terms are both >= 0.
  const double a_plus_b = v.near_normal ? v.sin_2o * node.cos_above - v.cos_2 * node.sin_above
                                        : node.sin_above * v.cos_2 + node.cos_above * v.sin_2o;
  const double a_minus_b = node.sin_above;
  const double r = std::sqrt(std::max(0.0, a_minus_b * a_plus_b));  // sqrt(A^2 - B^2)
  const double b = v.mu / std::sqrt(1 + node.tan_theta * node.tan_theta);  // cos_o cos_theta > 0
  return b * x_minus_atan(r / b);  // r - b atan(r / b) = r - b acos(b / a)
}

/// beckmann::D_tan2 with fixed_math's exp, for the vectorised loop.
double beckmann_D_tan2(double tan2, double alpha) {
  const double cos2 = 1 / (1 + tan2), a2 = alpha * alpha;
  return fixed::exp(-tan2 / a2) / (pi * a2 * cos2 * cos2);
}

/// The integrand of mu Lambda at each node, times its weight, into `out`: one loop per shape of
/// D, each of them vectorised (no calls, no branches) but for the general one.
BRDFBAKE_VECTOR_CLONES void lambda_terms(const IsotropicNdf& ndf, const ViewAngles& view, const LambdaNode* nodes, int count,
                                         double* out) {
  auto geometry = [&](const LambdaNode& node) {
    const double tan2 = node.tan_theta * node.tan_theta;
    return node.weight * 2 * lambda_phi_integral(view, node) * node.tan_theta / std::sqrt(1 + tan2);
  };
  const double alpha = ndf.alpha;
  if (ndf.shape == IsotropicNdf::Shape::ggx) {
    for (int i = 0; i < count; ++i) out[i] = geometry(nodes[i]) * ggx::D_tan2(nodes[i].tan_theta * nodes[i].tan_theta, alpha);
  } else if (ndf.shape == IsotropicNdf::Shape::beckmann) {
    for (int i = 0; i < count; ++i) out[i] = geometry(nodes[i]) * beckmann_D_tan2(nodes[i].tan_theta * nodes[i].tan_theta, alpha);
  } else {
    for (int i = 0; i < count; ++i) out[i] = geometry(nodes[i]) * ndf.D(nodes[i].tan_theta * nodes[i].tan_theta);
  }
}

/// The null rules P_{n-1} and P_{n-2} (Legendre polynomials on the panel) at the n Gauss nodes
/// (gauss_legendre.h's legendre_at_nodes): sum_i w_i f_i P_k(x_i) measures f's Legendre
/// coefficient a_k, exactly for polynomials of degree up to 2n - 1 - k (Berntsen & Espelid 1991).
/// The terms summed carry the weights w_i already.
const LegendreAtNodes& lambda_null_rules(int n) {
  if (n < 3) throw std::invalid_argument("lambda_numeric: the null-rule estimate needs at least 3 nodes per panel");
  return legendre_at_nodes(n);
}

/// |null rule| rho^-(n + 1) bounds a panel's Gauss error to within a factor: measured, true /
/// estimate with the factor 1 reaches 1.22 (GGX, n = 5..12) on the default 64 x 64 table and 1.8
/// on a 70 x 70 grid of mu and alpha from 1e-6 to 1; Beckmann (n = 10..16) 1.3 on the table
/// against its closed form in long double (at n = 9 up to 3.2: its ladder starts at 10).
constexpr double null_rule_safety = 2;
/// No panel's rate is taken above this: beyond it the null rules are at rounding anyway.
constexpr double rho_cap = 16;

/// Panel by panel: the value, and the error of the n-point rule from its own nodes: the null
/// rules' measure of a_{n-1} and a_{n-2} times rho^-(n + 1) (the coefficients falling like
/// rho^-k up to a_{2n}, which sets the Gauss error), rho the panel's own Bernstein parameter.
void sum_with_null_rules(const std::vector<double>& terms, const std::vector<double>& rho, int n, double& sum, double& error) {
  const LegendreAtNodes& null = lambda_null_rules(n);
  for (size_t p = 0; p < rho.size(); ++p) {
    double panel = 0, null1 = 0, null2 = 0;
    for (int i = 0; i < n; ++i) {
      const double t = terms[p * n + i];
      panel += t, null1 += t * null.p1[i], null2 += t * null.p2[i];
    }
    sum += panel;
    error += null_rule_safety * std::max(std::abs(null1), std::abs(null2)) * std::pow(std::min(rho[p], rho_cap), -(n + 1));
  }
}

/// Panel by panel (both orders lay out the same panels): the value, and the orders' difference,
/// whose sum over the panels does not cancel where the low order errs both ways.
void sum_with_two_orders(const std::vector<double>& high, const std::vector<double>& low, const LambdaOrder& order,
                         double& sum, double& error) {
  for (size_t p = 0; p * order.n_high < high.size(); ++p) {
    double panel_high = 0, panel_low = 0;
    for (int i = 0; i < order.n_high; ++i) panel_high += high[p * order.n_high + i];
    for (int i = 0; i < order.n_low; ++i) panel_low += low[p * order.n_low + i];
    sum += panel_high, error += std::abs(panel_high - panel_low);
  }
}

/// The integrand times its weight at every node of the n-point rule, and each panel's rate.
std::vector<double> lambda_terms(const IsotropicNdf& ndf, const ViewAngles& view, int n, std::vector<double>* rho) {
  const std::vector<LambdaNode> nodes = lambda_nodes(view.mu, ndf, n, rho);
  std::vector<double> terms(nodes.size());
  lambda_terms(ndf, view, nodes.data(), static_cast<int>(nodes.size()), terms.data());
  return terms;
}

}  // namespace

Estimate<1> lambda_numeric(const IsotropicNdf& ndf, double mu, LambdaOrder order) {
  Estimate<1> e;
  if (mu >= 1) return e;
  const ViewAngles view = view_angles(mu);
  double sum = 0, difference = 0;
  if (order.n_low == 0) {
    std::vector<double> rho;
    const std::vector<double> terms = lambda_terms(ndf, view, order.n_high, &rho);
    sum_with_null_rules(terms, rho, order.n_high, sum, difference);
  } else {
    sum_with_two_orders(lambda_terms(ndf, view, order.n_high, nullptr), lambda_terms(ndf, view, order.n_low, nullptr), order,
                        sum, difference);
  }
  e.value[0] = sum / mu;
  // Rounding: ~1e-16 of Lambda, but near normal view the angles theta_k ~ pi/2 carry more into
  // the sum (8e-12 of it at 1 - mu = 1e-6, measured against 40-digit closed forms): allow
  // 2^-52 (6 + 1 / (1 - mu)) of it (measured on the 64 x 64 tables: up to 0.55 of that). Values
  // below 1e-18 (Beckmann's tails reach 1e-60) are resolved in absolute terms only.
  e.error[0] = difference / mu + 0x1p-52 * (6 + 1 / (1 - mu)) * e.value[0] + 1e-18;
  return e;
}

Estimate<1> charlie_mu_lambda(double mu, double r, const LambdaOrder& order) {
  Estimate<1> e;
  if (mu >= 1) return e;
  const double sin_o = std::sqrt(sin2_of(mu)), theta_k = std::atan2(mu, sin_o), span = pi / 2 - theta_k;
  // D's horizon lobe has width ~ 1 / sqrt(k) in theta, 1 / (2 sqrt(k) span) in y near y = 1.
  const double finest = std::clamp(0.25 * std::sqrt(r) / span, 0x1p-12, 0.5);
  const std::vector<Panel> panels = graded_panels(0, 1, 1, finest, 0.5);
  const int n[2] = {order.n_high, order.n_low};
  double sum[2] = {0, 0};
  for (int o = 0; o < 2; ++o) {
    const Rule1D rule = composite(gauss_legendre(n[o]), panels);
    for (int i = 0; i < rule.size(); ++i) {
      const double y = rule.x[i], above = span * y * y;  // theta - theta_k
      const double sin_t = std::sin(theta_k + above), cos_t = std::cos(theta_k + above);
      // A - B = sin(theta - theta_k) and A + B = cos(theta - theta_o) (see smith_lambda.h).
      const double a_minus_b = std::sin(above), a_plus_b = cos_t * mu + sin_t * sin_o;
      const double root = std::sqrt(std::max(0.0, a_minus_b * a_plus_b)), b = mu * cos_t;
      const double g = 2 * (root - b * std::atan2(root, b));
      sum[o] += rule.w[i] * 2 * span * y * charlie::D_sin2(sin_t * sin_t, r) * g * sin_t;
    }
  }
  e.value[0] = sum[0];
  e.error[0] = std::abs(sum[0] - sum[1]) + 32 * 0x1p-53 * sum[0];
  return e;
}

}  // namespace brdfbake
