// SPDX-License-Identifier: MIT
#include "integrate/smith_lambda.h"

#include <algorithm>
#include <cmath>

#include "integrate/gauss_legendre.h"
#include "physics/charlie.h"
#include "brdfbake/physics/constants.h"

namespace brdfbake {

namespace {

/// x - atan(x) without cancellation: its Taylor series x^3/3 - x^5/5 + ... for |x| < 0.1 (terms
/// to x^17; the first omitted one is below 1e-16 of the sum there).
double x_minus_atan(double x) {
  if (std::abs(x) >= 0.1) return x - std::atan(x);
  const double x2 = x * x;
  double term = x * x2, sum = 0;
  for (int k = 1; k <= 8; ++k) {
    sum += (k % 2 ? 1.0 : -1.0) * term / (2 * k + 1);
    term *= x2;
  }
  return sum;
}

/// Appends the nodes of `rule` on `panels` of a variable x, mapped to theta by `map(x, x_minus_kink)`
/// which returns {theta, theta - theta_k, d theta / dx}. If `kink`, the first panel is
/// substituted x = a + (b - a) y^2, dx = 2 (b - a) y dy, to remove the (x - a)^{3/2} behaviour.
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
      const auto [tan_theta, above, dtheta_dx] = map(x_kink + offset, offset);
      out.push_back({tan_theta, above, dx * dtheta_dx});
    }
  }
}

struct Mapped {
  double tan_theta, above_kink, dtheta_dx;
};

}  // namespace

std::vector<LambdaNode> lambda_nodes(double mu, const IsotropicNdf& ndf, int n) {
  const Rule1D& rule = gauss_legendre(n);
  const double alpha = ndf.alpha;
  const double sin_o = std::sqrt(std::max(0.0, 1 - mu * mu));
  const double theta_k = std::atan2(mu, sin_o);  // pi/2 - theta_o
  const double tan_k = mu / sin_o;
  const double t_k = tan_k / alpha, s_k = std::log(t_k);
  const double t_lo = std::exp(-3.0);
  const double s_hi = std::max(s_k, 0.0) + 4;
  // theta - theta_k from tan(theta) - tan(theta_k), without cancellation.
  auto above_kink = [&](double tan_theta, double tan_minus_tan_k) {
    return std::atan(tan_minus_tan_k / (1 + tan_theta * tan_k));
  };
  std::vector<LambdaNode> nodes;
  const bool kink_in_t = t_k < t_lo;
  if (kink_in_t) {  // t in [t_k, e^-3]: d theta / dt = alpha cos^2
    append(nodes, rule, graded_panels(t_k, t_lo, t_k, t_k, t_lo), t_k, true,
           [&](double t, double t_minus_k) {
             const double tan_theta = alpha * t;
             return Mapped{tan_theta, above_kink(tan_theta, alpha * t_minus_k),
                           alpha / (1 + tan_theta * tan_theta)};
           });
  }
  // s in [s_a, s_hi]: d theta / ds = sin cos. A Gaussian tail changes over 1 / (2 t^2) in s.
  const double s_a = kink_in_t ? -3.0 : s_k;
  const double t_a = std::exp(s_a);
  const double finest = ndf.gaussian_tail && t_a > 1 ? 1 / (2 * t_a * t_a) : 1.0;
  append(nodes, rule, graded_panels(s_a, s_hi, s_a, finest, 1.0), s_k, !kink_in_t,
         [&](double s, double s_minus_k) {
           const double tan_theta = alpha * std::exp(s);
           return Mapped{tan_theta, above_kink(tan_theta, alpha * t_k * std::expm1(s_minus_k)),
                         tan_theta / (1 + tan_theta * tan_theta)};
         });
  // theta in [theta_c, pi/2], where the integrand is smooth in theta itself.
  const double theta_c = std::atan(alpha * std::exp(s_hi));
  const double first = std::min(theta_c, pi / 2 - theta_c);
  append(nodes, rule, graded_panels(theta_c, pi / 2, theta_c, first, pi / 8), theta_k, false,
         [&](double theta, double above) { return Mapped{std::tan(theta), above, 1.0}; });
  return nodes;
}

double lambda_phi_integral(double mu, const LambdaNode& node) {
  const double sin_o = std::sqrt(sin2_of(mu));
  const double theta_o = std::atan2(sin_o, mu), theta_k = std::atan2(mu, sin_o);
  // A + B = cos(theta - theta_o) = sin(theta + theta_k) = sin(theta_o + (pi/2 - theta)): take the
  // smaller argument, so that it stays accurate both at grazing view and at normal view.
  const double theta = std::atan(node.tan_theta), complement = std::atan(1 / node.tan_theta);
  const double a_plus_b = std::sin(std::min(theta + theta_k, theta_o + complement));
  const double a_minus_b = std::sin(node.above_kink);
  const double r = std::sqrt(std::max(0.0, a_minus_b * a_plus_b));  // sqrt(A^2 - B^2)
  const double b = mu / std::sqrt(1 + node.tan_theta * node.tan_theta);  // cos_o cos_theta
  if (b <= 0) return r;
  return b * x_minus_atan(r / b);  // r - b atan(r / b) = r - b acos(b / a)
}

Estimate<1> lambda_numeric(const IsotropicNdf& ndf, double mu, LambdaOrder order) {
  Estimate<1> e;
  if (mu >= 1) return e;
  double sum[2] = {0, 0};
  const int n[2] = {order.n_high, order.n_low};
  for (int o = 0; o < 2; ++o) {
    for (const LambdaNode& node : lambda_nodes(mu, ndf, n[o])) {
      const double tan2 = node.tan_theta * node.tan_theta;
      const double sin_theta = node.tan_theta / std::sqrt(1 + tan2);
      sum[o] += node.weight * ndf.D(tan2) * 2 * lambda_phi_integral(mu, node) * sin_theta;
    }
  }
  e.value[0] = sum[0] / mu;
  // Rounding: ~1e-15 of Lambda, but near normal view the angles theta_k ~ pi/2 carry more into
  // the sum (8e-12 of it at 1 - mu = 1e-6, measured against 40-digit closed forms): allow
  // 2^-52 (16 + 1 / (1 - mu)) of it. Values below 1e-18 (Beckmann's tails reach 1e-60) are
  // resolved in absolute terms only.
  e.error[0] = std::abs(sum[0] - sum[1]) / mu + 0x1p-52 * (16 + 1 / (1 - mu)) * e.value[0] + 1e-18;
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
