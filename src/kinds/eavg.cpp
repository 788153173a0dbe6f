// SPDX-License-Identifier: MIT
// Kind eavg: the cosine-weighted average albedo E_avg(alpha) = 2 integral_0^1 E(mu) mu dmu
// (Kulla & Conty 2017), by an outer Gauss-Legendre rule in mu over the quadrature's E, its
// orders sized per panel for the panel's share of E_avg and its error estimate from the panels'
// null rules (Berntsen & Espelid 1991) plus the inner estimates.
#include <algorithm>
#include <cmath>

#include "kinds/reflection_mc.h"

namespace brdfbake {

namespace {

const Channel albedo{"E", "directional albedo with F = 1: integral of f_ss(v, l) n.l dl"};

/// The outer rule in mu of a level: the most nodes per panel, and the error each panel is sized
/// for (its share of E_avg, E <= 1, times the Gauss-Legendre convergence, below this).
struct OuterOrders {
  int most;
  double panel_error;
};

/// Matched to the half-vector rule of each level: the outer error stays below the inner one.
constexpr PerLevel<OuterOrders> outer_orders{{5, 1e-7}, {6, 1e-9}, {6, 1e-9}, {7, 1e-11}, {8, 1e-12}, {12, 1e-16}};

/// Convergence rate of the outer Gauss-Legendre rule on a panel [h, 2h]: E(mu) is singular at
/// mu = 0 (G2's 1 / mu) and, for small alpha, at the branch points mu ~ +-i alpha of Lambda(mu) ~
/// sqrt(1 + alpha^2 / mu^2), all on the imaginary axis; the largest Bernstein ellipse of the
/// panel that avoids that axis, through mu = 0, has parameter rho = 3 + 2 sqrt(2). The n-point
/// error falls like rho^-2n.
const double panel_rho = 3 + 2 * std::sqrt(2.0);

/// The rate the null rules' estimate assumes (gauss_legendre.h: NullRules), below panel_rho:
/// measured against tanh-sinh on the 32-entry table at every level (tests/tables/eavg_estimate_test.cpp).
constexpr double null_rho = 5;

/// One panel of the outer rule: its nodes [begin, begin + n) and its null rules' scale.
struct OuterPanel {
  double bottom, top;  ///< its ends in mu
  int begin, n;
  double null_factor;
};

/// The outer rule over mu in [0, 1] of each row: panels graded towards 0 (ratio 2) down to the
/// row's own `finest` and a last panel [0, finest], since 2 mu E(mu) has a mu^2 ln(mu) term at
/// mu = 0 and, for small alpha, a dip of E near mu ~ alpha (the horizon). Each panel [a, b]
/// holds at most b^2 - a^2 of E_avg, so its order falls towards 0; the columns there are the
/// dearest (the inner rule's steps in theta grow like ln(1 / mu)), and only the rows of small
/// alpha go deep. The rows share the panels above their depths, and rows of one depth the last
/// panel. The null rules of each panel (gauss_legendre.h) give its error estimate.
struct OuterRule {
  std::vector<double> mu, w, null1, null2;
  std::vector<OuterPanel> panels;
  std::vector<int> node_panel;       ///< the panel of each node
  std::vector<double> depth;         ///< each row's finest panel width (0: alpha = 0, no rule)
  bool uses(int row, const OuterPanel& p) const {
    return depth[row] > 0 && (p.bottom == 0 ? p.top == depth[row] : p.bottom >= depth[row]);
  }
};

void add_outer_panel(OuterRule& r, const OuterOrders& level, Panel p) {
  const double content = p.b * p.b - p.a * p.a;
  const int wanted = static_cast<int>(std::ceil(std::log(content / level.panel_error) / (2 * std::log(panel_rho))));
  const int n = std::clamp(wanted, 3, level.most);
  const Rule1D& g = gauss_legendre(n);
  const NullRules null = null_rules(g);
  r.panels.push_back({p.a, p.b, static_cast<int>(r.w.size()), n, std::pow(null_rho, -(n + 1))});
  const double h = p.b - p.a;
  for (int i = 0; i < n; ++i) {
    r.mu.push_back(p.a + h * g.x[i]);
    r.w.push_back(h * g.w[i]);
    r.null1.push_back(h * null.null1[i]);
    r.null2.push_back(h * null.null2[i]);
    r.node_panel.push_back(static_cast<int>(r.panels.size()) - 1);
  }
}

/// A row's finest outer panel: a quarter of its alpha, within [2^-30, 2^-10] (2^-10 leaves
/// 1e-15 of the ln term at alpha = 1).
double finest_mu_panel(double alpha) { return std::clamp(alpha / 4, 0x1p-30, 0x1p-10); }

/// How near mu = 1 the top of the outer rule is graded, by ratio 2, where E(mu) is not analytic
/// there: Beckmann's Lambda holds exp(-a^2) with a^2 = mu^2 / (alpha^2 (1 - mu^2)), smooth but
/// with an essential singularity at mu = 1, so one panel [1/2, 1] converges sub-geometrically and
/// its null rules miss it (finest erred by 1.4e-9, stated 4.2e-13). Graded, each panel [1 - 2h,
/// 1 - h] is analytic within its ratio-2 Bernstein ellipse, as the panels towards 0; the last
/// holds exp(-1 / (2 h alpha^2)) < 1e-40 of the singular part at alpha <= 1. 0 (no grading)
/// for GGX, whose E is analytic at mu = 1.
double finest_top_panel(Distribution d) { return d == Distribution::beckmann ? 0x1p-12 : 0; }

OuterRule outer_rule(const OuterOrders& level, const Axis& roughness, double finest_top) {
  OuterRule r;
  double deepest = 0x1p-10;
  for (int j = 0; j < roughness.size; ++j) {
    if (roughness.parameter_at(j) > 0) deepest = std::min(deepest, finest_mu_panel(roughness.parameter_at(j)));
  }
  // The shared panels above `deepest`; each row's depth is the lowest of their ends within its
  // own finest width, and each depth gets its last panel [0, depth].
  std::vector<Panel> graded = graded_panels(0, finest_top > 0 ? 0.5 : 1, 0, deepest, 0.5);
  if (finest_top > 0) {
    for (const Panel& p : graded_panels(0.5, 1, 1, finest_top, 0.5)) graded.push_back(p);
  }
  for (int j = 0; j < roughness.size; ++j) {
    const double alpha = roughness.parameter_at(j);
    double d = 0;
    for (const Panel& p : graded) {
      if (alpha > 0 && p.b <= finest_mu_panel(alpha)) d = p.b;
    }
    r.depth.push_back(alpha > 0 ? std::max(d, deepest) : 0.0);
  }
  for (size_t k = 1; k < graded.size(); ++k) add_outer_panel(r, level, graded[k]);
  std::vector<double> depths = r.depth;
  std::sort(depths.begin(), depths.end());
  depths.erase(std::unique(depths.begin(), depths.end()), depths.end());
  for (double d : depths) {
    if (d > 0) add_outer_panel(r, level, {0, d});
  }
  return r;
}

/// E_avg of one row from E at the outer nodes: the outer rule's value, its panels' null-rule
/// estimates, the inner estimates carried through the weights, and rounding. The null rules
/// measure the Legendre coefficients of E, not of 2 mu E, whose linear part the 3-point rule's
/// second null rule (w P_1) would take for an error; on [a, b] the weight 2 mu <= 2 b scales them.
Estimate<1> outer_sum(const OuterRule& r, const Table& e, int row) {
  double value = 0, error = 0;
  for (const OuterPanel& p : r.panels) {
    if (!r.uses(row, p)) continue;
    double null1 = 0, null2 = 0;
    for (int i = p.begin; i < p.begin + p.n; ++i) {
      const double e_i = e.at(i, row, 0);
      value += r.w[i] * (2 * r.mu[i] * e_i);
      null1 += r.null1[i] * e_i;
      null2 += r.null2[i] * e_i;
      error += r.w[i] * (2 * r.mu[i] * e.error_at(i, row, 0));
    }
    error += p.null_factor * 2 * p.top * std::max(std::abs(null1), std::abs(null2));
  }
  return {{value}, {error + 64 * 0x1p-53 * value}};
}

/// E_avg by the outer Gauss-Legendre rule in mu over the quadrature's E.
void eavg_by_quadrature(Table& t, const Job& spec, const ProgressFn& progress) {
  const Axis& roughness = t.axes[0];
  // The outer orders match the inner rule's level (Beckmann's differs: reflection::rule_level).
  const Level inner = reflection::rule_level(spec);
  const OuterOrders& level = outer_orders[inner];
  const OuterRule outer = outer_rule(level, roughness, finest_top_panel(spec.distribution));
  const HalfVectorQuadrature& rule = half_vector_rule(inner);
  // E at every outer node for the rows that use it: an E table whose columns are those nodes.
  const int nodes = static_cast<int>(outer.mu.size());
  Table e = make_table("E", "energy", {Axis{"NoV", "mu", Mapping::linear, Grid::node, nodes}, roughness}, {albedo});
  std::vector<std::vector<double>> alphas(nodes);
  std::vector<std::vector<int>> rows(nodes);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < roughness.size; ++j) {
      if (outer.uses(j, outer.panels[outer.node_panel[i]])) {
        alphas[i].push_back(roughness.parameter_at(j));
        rows[i].push_back(j);
      }
    }
  }
  reflection::with_integrand<reflection::Albedo>(spec.distribution, spec.masking, [&](auto f) {
    parallel_items(
        nodes, [&](int i) { reflection::integrate_column(rule, f, e, i, outer.mu[i], alphas[i], rows[i]); },
        progress, [&](int i) { return reflection::column_cost(outer.mu[i]) * static_cast<double>(rows[i].size()); });
  });
  for (int j = 0; j < roughness.size; ++j) {
    // alpha = 0, a mirror: E = 1 at every mu.
    const Estimate<1> avg = outer.depth[j] > 0 ? outer_sum(outer, e, j) : Estimate<1>{{1.0}, {0.0}};
    t.at(j, 0, 0) = avg.value[0];
    t.error_at(j, 0, 0) = avg.error[0];
  }
  t.attributes.push_back({"method", "E_avg = 2 integral E(mu) mu dmu: Gauss-Legendre in mu on panels graded towards "
                                    "mu = 0" + std::string(finest_top_panel(spec.distribution) > 0 ? " and towards mu = 1" : "") +
                                    " (up to " + std::to_string(level.most) +
                                        " nodes per panel, fewer towards 0; error from the panels' null rules), E by " +
                                        reflection::method_description(spec)});
}

/// E_avg by Monte Carlo in (mu, direction): mu = sqrt(u0) has pdf 2 mu, which cancels the weight.
void eavg_by_monte_carlo(Table& t, const Job& spec, const ProgressFn& progress) {
  reflection::with_arithmetic(spec.mc, [&](auto real) {
    using Real = decltype(real);
    reflection::with_masking_form<Real>(spec.distribution, spec.masking, [&](auto form) {
      using Estimator = reflection::SampleEstimator<Real, typename decltype(form)::type, reflection::Albedo>;
      parallel_items(t.width(), [&](int j) {
        const double alpha = t.axes[0].parameter_at(j);
        if (alpha == 0) return void(t.at(j, 0, 0) = 1);  // a mirror: E = 1 at every mu
        const auto e = monte_carlo<1>(spec.mc, j, [&](const std::array<double, 3>& u) {
          return Estimator(spec.mc.sampler, spec.distribution, std::sqrt(u[0]), alpha)({u[1], u[2], 0});
        }, 3);
        // The lobe is smallest at normal view.
        const double floor = coverage_floor(reflection::lobe_probability(spec.mc.sampler, 1.0, alpha), spec.mc, 1.0);
        t.at(j, 0, 0) = e.value[0], t.error_at(j, 0, 0) = std::max(e.error[0], floor);
      }, progress);
    });
  });
  t.attributes.push_back({"method", "E_avg = E over (mu, l) with mu = sqrt(u) (pdf 2 mu); " +
                                        reflection::monte_carlo_description(spec.mc)});
}

Table bake(const Job& spec, const ProgressFn& progress) {
  const Axis roughness = roughness_axis(spec.size[0], spec.grid, spec.roughness);
  Table t = make_table(spec.name, "eavg", {roughness},
                       {{"E_avg", "cosine-weighted average albedo 2 integral_0^1 E(mu) mu dmu"}});
  if (spec.method == Method::mc) {
    eavg_by_monte_carlo(t, spec, progress);
    t.method = "mc";
  } else {
    eavg_by_quadrature(t, spec, progress);
  }
  return t;
}

std::vector<std::string> channels(const Job&) { return {"E_avg"}; }

}  // namespace

extern const KindInfo eavg_kind{
    .name = "eavg",
    .dimensions = 1,
    .axes_text = "a 1-D table over roughness",
    .monte_carlo = true,
    .distributions = reflection::distributions,
    .channels = channels,
    .bake = bake,
    .model_attributes = reflection::model_attributes,
    // The max estimates measured on the 32-entry table with the outer orders above
    // (tests/tables/eavg_estimate_test.cpp).
    .expected_error = {5.5e-7, 4.8e-7, 4.8e-7, 4.4e-11, 1.7e-11, 1.7e-14},
};

}  // namespace brdfbake
