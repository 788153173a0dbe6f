// SPDX-License-Identifier: MIT
// Kind eavg: the cosine-weighted average albedo E_avg(alpha) = 2 integral_0^1 E(mu) mu dmu
// (Kulla & Conty 2017), by an outer Gauss-Legendre rule in mu over the quadrature's E.
#include <algorithm>
#include <cmath>

#include "kinds/reflection_mc.h"

namespace brdfbake {

namespace {

const Channel albedo{"E", "directional albedo with F = 1: integral of f_ss(v, l) n.l dl"};

/// Gauss-Legendre nodes per panel of the outer rule in mu (value, estimate).
struct OuterOrders {
  int high, low;
};

/// Matched to the half-vector rule of each level: over the 32-entry table with the default
/// inner rule, 5/3 7e-7, 6/4 1.7e-8, 7/5 4.9e-10, 8/6 1.1e-10, where the inner rule takes over.
constexpr PerLevel<OuterOrders> outer_orders{{5, 3}, {6, 4}, {6, 4}, {7, 5}, {8, 6}, {12, 10}};

/// The outer rule over mu in [0, 1] at `n` nodes per panel, panels graded towards 0 (ratio 2)
/// down to `finest`: 2 mu E(mu) has a mu^2 ln(mu) term at mu = 0 and, for small alpha, a dip of
/// E near mu ~ alpha (the horizon), so the grading reaches below the smallest alpha.
Rule1D mu_rule(int n, double finest) { return composite(gauss_legendre(n), graded_panels(0, 1, 0, finest, 0.5)); }

/// The finest outer panel for a roughness axis: a quarter of its smallest positive alpha, within
/// [2^-30, 2^-10] (2^-10 leaves 1e-15 of the ln term at alpha = 1).
double finest_mu_panel(const Axis& roughness) {
  double smallest = 1;
  for (int j = 0; j < roughness.size; ++j) {
    if (roughness.parameter_at(j) > 0) smallest = std::min(smallest, roughness.parameter_at(j));
  }
  return std::clamp(smallest / 4, 0x1p-30, 0x1p-10);
}

/// E_avg by the outer Gauss-Legendre rule in mu over the quadrature's E.
void eavg_by_quadrature(Table& t, const Job& spec, const ProgressFn& progress) {
  const Axis& roughness = t.axes[0];
  const double finest = finest_mu_panel(roughness);
  const OuterOrders& level = outer_orders[spec.level()];
  const Rule1D outer[2] = {mu_rule(level.high, finest), mu_rule(level.low, finest)};
  const HalfVectorQuadrature& rule = half_vector_rule(spec.level());
  // E at every outer node of both orders: an E table whose columns are those nodes.
  std::vector<Axis> nodes_axis{Axis{"NoV", "mu", Mapping::linear, Grid::node, 2}, roughness};
  Table e[2];
  for (int o = 0; o < 2; ++o) {
    nodes_axis[0].size = outer[o].size();
    e[o] = make_table("E", "energy", nodes_axis, {albedo});
  }
  std::vector<double> alphas;
  std::vector<int> rows;
  for (int j = 0; j < roughness.size; ++j) {
    if (roughness.parameter_at(j) > 0) alphas.push_back(roughness.parameter_at(j)), rows.push_back(j);
  }
  const int n_high = outer[0].size();
  reflection::with_integrand<reflection::Albedo>(spec.distribution, spec.masking, [&](auto f) {
    parallel_items(
        n_high + outer[1].size(),
        [&](int k) {
          const int o = k < n_high ? 0 : 1, i = k < n_high ? k : k - n_high;
          reflection::integrate_column(rule, f, e[o], i, outer[o].x[i], alphas, rows);
        },
        progress);
  });
  for (int j = 0; j < roughness.size; ++j) {
    double sum[2] = {0, 0}, inner = 0;
    for (int o = 0; o < 2; ++o) {
      for (int i = 0; i < outer[o].size(); ++i) {
        const double w = 2 * outer[o].x[i] * outer[o].w[i];
        sum[o] += w * e[o].at(i, j, 0);
        if (o == 0) inner += w * e[o].error_at(i, j, 0);
      }
    }
    t.at(j, 0, 0) = sum[0];
    t.error_at(j, 0, 0) = std::abs(sum[0] - sum[1]) + inner + 64 * 0x1p-53 * sum[0];
  }
  t.attributes.push_back({"method", "E_avg = 2 integral E(mu) mu dmu: Gauss-Legendre in mu on panels "
                                    "graded towards mu = 0 (" + std::to_string(level.high) + " and " +
                                        std::to_string(level.low) + " nodes per panel), E by " +
                                        reflection::method_description(spec.level())});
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
    // Measured on the 32-entry table with the outer orders above.
    .expected_error = {5.5e-6, 7.0e-7, 5.1e-7, 5.3e-9, 1.1e-10, 3.5e-14},
};

}  // namespace brdfbake
