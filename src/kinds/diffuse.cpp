// SPDX-License-Identifier: MIT
// Kind diffuse: the pre-integrated renormalised Disney diffuse albedo (Burley 2012; Lagarde & de
// Rousiers 2014, "Moving Frostbite to PBR", listing 1), Frostbite's third DFG channel.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "platform/cancel.h"
#include "integrate/gauss_legendre.h"
#include "brdfbake/physics/constants.h"
#include "physics/disney.h"
#include "brdfbake/tables/kind.h"
#include "integrate/estimate.h"
#include "kinds/expected_error.h"

namespace brdfbake {

namespace {

const Channel diffuse_channel{
    "Fd", "pre-integrated renormalised Disney diffuse: integral of Fd(v, l) n.l dl over the hemisphere, "
          "Fd = Fr_DisneyDiffuse / pi (Lagarde & de Rousiers 2014, listing 1) with linearRoughness = "
          "sqrt(alpha) = r, as in Frostbite's DFG bake; 20/21 (1 - (1 - NoV)^5) at r = 0"};

/// Gauss-Legendre nodes in mu_l and in phi_l of one order of the rule.
struct DiffuseOrder {
  int n_mu, n_phi;
};

/// The orders at each ladder level: the value's, then two coarser ones for the error estimate
/// (integrate/estimate.h: geometric_error). After the phi sum of a rule symmetric about pi/2 the
/// integrand is a polynomial of degree 8 in mu_l (F_D90 is linear in l.v = mu_l mu_v + sin_l
/// sin_v cos(phi)), which 5 nodes integrate exactly; the phi rule is what converges (cos^2 phi on
/// [0, pi]), so the orders grow mostly in phi, and the two coarser orders, exact in mu_l, differ
/// only in phi.
constexpr PerLevel<std::array<DiffuseOrder, 3>> diffuse_orders{
    {{{5, 5}, {5, 4}, {5, 3}}},  {{{6, 6}, {5, 5}, {5, 4}}},   {{{6, 6}, {5, 5}, {5, 4}}},
    {{{6, 7}, {5, 6}, {5, 5}}},  {{{7, 9}, {6, 8}, {6, 7}}},   {{{8, 12}, {6, 10}, {6, 8}}}};

/// Rounding of a sum of O(1) terms (the Schlick factors), whatever the value's size.
double rounding(double value) { return 16 * 0x1p-53 * std::max(value, 1.0); }

/// One light direction of the rule: n.l, sin(theta_l), cos(phi_l) and the weight of Fr there.
struct LightNode {
  double mu, sin, cos_phi, weight;
};

/// The nodes of the product rule for integral Fd (n.l) dl = (2 / pi) integral_0^1 dmu_l
/// integral_0^pi dphi_l Fr mu_l (the integrand is even in phi_l about the plane of n and v):
/// Gauss-Legendre in mu_l on [0, 1] and in phi_l on [0, pi], weight 2 w_mu w_phi mu_l.
std::vector<LightNode> light_nodes(DiffuseOrder o) {
  const Rule1D& mu = gauss_legendre(o.n_mu);
  const Rule1D& phi = gauss_legendre(o.n_phi);
  std::vector<LightNode> nodes;
  for (int i = 0; i < mu.size(); ++i) {
    for (int k = 0; k < phi.size(); ++k) {
      nodes.push_back({mu.x[i], std::sqrt(sin2_of(mu.x[i])), std::cos(pi * phi.x[k]), 2 * mu.w[i] * phi.w[k] * mu.x[i]});
    }
  }
  return nodes;
}

/// integral Fd(v, l) n.l dl over the rule's nodes, for n.v = mu_v and linearRoughness r.
double diffuse_albedo(const std::vector<LightNode>& nodes, double mu_v, double r) {
  const double sin_v = std::sqrt(sin2_of(mu_v));
  double sum = 0;
  for (const LightNode& l : nodes) {
    const double l_dot_v = l.mu * mu_v + l.sin * sin_v * l.cos_phi;
    sum += l.weight * disney::renormalized_diffuse(mu_v, l.mu, std::sqrt(disney::cos2_theta_d(l_dot_v)), r);
  }
  return sum;
}

std::string method_text(const std::string& level, const std::array<DiffuseOrder, 3>& o) {
  const auto nodes = [](DiffuseOrder d) { return std::to_string(d.n_mu) + " x " + std::to_string(d.n_phi); };
  return "Fd = integral Fr_DisneyDiffuse / pi (n.l) dl by Gauss-Legendre in (mu_l, phi_l), phi_l on [0, pi] by "
         "mirror symmetry, double precision, " + nodes(o[0]) + " nodes; error estimate from the geometric "
         "convergence of the differences to " + nodes(o[1]) + " and " + nodes(o[2]) +
         " nodes, + 16 ulp of max(Fd, 1) (level " + level + ")";
}

Table bake(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "diffuse",
                       {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1])},
                       {diffuse_channel});
  const std::string level = name(spec.level());
  const std::array<DiffuseOrder, 3>& orders = diffuse_orders[spec.level()];
  const std::array<std::vector<LightNode>, 3> rules{light_nodes(orders[0]), light_nodes(orders[1]), light_nodes(orders[2])};
  parallel_items(
      t.width(),
      [&](int i) {
        const double mu_v = t.axes[0].parameter_at(i);
        for (int j = 0; j < t.height(); ++j) {
          throw_if_stopped();  // per texel: a column of 4096 can take seconds
          const double r = std::sqrt(t.axes[1].parameter_at(j));  // linearRoughness = sqrt(alpha)
          std::array<double, 3> q;
          for (int o = 0; o < 3; ++o) q[o] = diffuse_albedo(rules[o], mu_v, r);
          t.at(i, j, 0) = q[0];
          t.error_at(i, j, 0) = geometric_error(std::abs(q[0] - q[1]), std::abs(q[1] - q[2]), rounding(q[0])) + rounding(q[0]);
        }
      },
      progress);
  t.attributes.push_back({"method", method_text(level, orders)});
  return t;
}

std::vector<std::string> channels(const Job&) { return {"Fd"}; }

/// The renormalised Disney diffuse peaks at 1.024 (r = 1, grazing view): 1.1 catches a broken
/// integrand without flagging the model.
double upper_bound(const Job&, const std::string&) { return 1.1; }

/// The distribution key is accepted (a combined table's channels share it) and not used.
constexpr Distribution distributions[] = {Distribution::ggx, Distribution::beckmann};

}  // namespace

extern const KindInfo diffuse_kind{
    .name = "diffuse",
    .engine_layout = true,
    .distributions = distributions,
    .channels = channels,
    .bake = bake,
    .upper_bound = upper_bound,
    .expected_error = dfg_expected_error(),
};

}  // namespace brdfbake
