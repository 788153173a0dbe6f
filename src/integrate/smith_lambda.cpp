// SPDX-License-Identifier: MIT
#include "integrate/smith_lambda.h"

#include <algorithm>
#include <cmath>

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
template <class Map>
void append(std::vector<LambdaNode>& out, const Rule1D& rule, const std::vector<Panel>& panels,
            double x_kink, bool kink, Map map) {
  for (size_t p = 0; p < panels.size(); ++p) {
    const double a = panels[p].a, h = panels[p].b - panels[p].a;
    for (int i = 0; i < rule.size(); ++i) {
      const double y = rule.x[i];
      const bool squeeze = kink && p == 0;
      const double offset = squeeze ? h * y * y : (a - x_kink) + h * y;  // x - x_kink
      const double dx = squeeze ? 2 * h * y * rule.w[i] : h * rule.w[i];
      const auto [tan_theta, sin_above, cos_above, dtheta_dx] = map(x_kink + offset, offset);
      out.push_back({tan_theta, sin_above, cos_above, dx * dtheta_dx});
    }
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

}  // namespace

std::vector<LambdaNode> lambda_nodes(double mu, const IsotropicNdf& ndf, int n) {
  const Rule1D& rule = gauss_legendre(n);
  const double alpha = ndf.alpha;
  const double sin_o = std::sqrt(std::max(0.0, 1 - mu * mu));
  const double theta_k = std::atan2(mu, sin_o);  // pi/2 - theta_o
  const double tan_k = mu / sin_o;
  const double t_k = tan_k / alpha, s_k = std::log(t_k);
  const double t_lo = std::exp(-3.0);
  std::vector<LambdaNode> nodes;
  const bool kink_in_t = t_k < t_lo;
  if (kink_in_t) {  // t in [t_k, e^-3]: d theta / dt = alpha cos^2
    append(nodes, rule, graded_panels(t_k, t_lo, t_k, t_k, t_lo), t_k, true,
           [&](double t, double t_minus_k) {
             const double tan_theta = alpha * t;
             return from_tangents(tan_theta, alpha * t_minus_k, tan_k, alpha / (1 + tan_theta * tan_theta));
           });
  }
  // s in [s_a, s_hi]: d theta / ds = sin cos. A Gaussian tail changes over 1 / (2 t^2) in s, and
  // ends (gaussian_tail_end) long before s_hi when t_a is large: then there is no theta range.
  const double s_a = kink_in_t ? -3.0 : s_k;
  const double t_a = std::exp(s_a);
  const double finest = ndf.gaussian_tail && t_a > 1 ? 1 / (2 * t_a * t_a) : 1.0;
  const double s_hi = std::max(s_k, 0.0) + 4, s_end = ndf.gaussian_tail ? std::min(s_hi, gaussian_tail_end(t_a)) : s_hi;
  // tan(theta) = tan_k e^(s - s_k): one expm1 gives it and its distance from tan_k.
  append(nodes, rule, graded_panels(s_a, s_end, s_a, finest, 1.0), s_k, !kink_in_t,
         [&](double, double s_minus_k) {
           const double tan_minus_tan_k = tan_k * fixed::expm1(s_minus_k), tan_theta = tan_k + tan_minus_tan_k;
           return from_tangents(tan_theta, tan_minus_tan_k, tan_k, tan_theta / (1 + tan_theta * tan_theta));
         });
  if (s_end < s_hi) return nodes;
  // theta in [theta_c, pi/2], where the integrand is smooth in theta itself.
  const double theta_c = std::atan(alpha * std::exp(s_hi));
  const double first = std::min(theta_c, pi / 2 - theta_c);
  append(nodes, rule, graded_panels(theta_c, pi / 2, theta_c, first, pi / 8), theta_k, false,
         [&](double theta, double above) {
           const fixed::SinCos t = fixed::sincos(theta), d = fixed::sincos(above);
           return Mapped{t.sin / t.cos, d.sin, d.cos, 1.0};
         });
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

}  // namespace

Estimate<1> lambda_numeric(const IsotropicNdf& ndf, double mu, LambdaOrder order) {
  Estimate<1> e;
  if (mu >= 1) return e;
  const ViewAngles view = view_angles(mu);
  const std::vector<LambdaNode> high = lambda_nodes(mu, ndf, order.n_high), low = lambda_nodes(mu, ndf, order.n_low);
  std::vector<double> term_high(high.size()), term_low(low.size());
  lambda_terms(ndf, view, high.data(), static_cast<int>(high.size()), term_high.data());
  lambda_terms(ndf, view, low.data(), static_cast<int>(low.size()), term_low.data());
  // Panel by panel (both orders lay out the same panels): the value, and the orders' difference,
  // whose sum over the panels does not cancel where the low order errs both ways.
  double sum = 0, difference = 0;
  for (size_t p = 0; p * order.n_high < high.size(); ++p) {
    double panel_high = 0, panel_low = 0;
    for (int i = 0; i < order.n_high; ++i) panel_high += term_high[p * order.n_high + i];
    for (int i = 0; i < order.n_low; ++i) panel_low += term_low[p * order.n_low + i];
    sum += panel_high, difference += std::abs(panel_high - panel_low);
  }
  e.value[0] = sum / mu;
  // Rounding: ~1e-15 of Lambda, but near normal view the angles theta_k ~ pi/2 carry more into
  // the sum (8e-12 of it at 1 - mu = 1e-6, measured against 40-digit closed forms): allow
  // 2^-52 (16 + 1 / (1 - mu)) of it. Values below 1e-18 (Beckmann's tails reach 1e-60) are
  // resolved in absolute terms only.
  e.error[0] = difference / mu + 0x1p-52 * (16 + 1 / (1 - mu)) * e.value[0] + 1e-18;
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
