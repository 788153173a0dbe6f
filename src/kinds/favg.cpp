// SPDX-License-Identifier: MIT
// Kind favg: the cosine-weighted average Fresnel reflectance F_avg = 2 integral F(mu) mu dmu
// (Kulla & Conty 2017) over an IOR (exact dielectric) or over F0 (Schlick).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "integrate/gauss_legendre.h"
#include "physics/fresnel.h"
#include "brdfbake/tables/kind.h"
#include "integrate/estimate.h"
#include "kinds/expected_error.h"
#include "kinds/ior_keys.h"

namespace brdfbake {

namespace {

const Channel favg_channel{"F_avg", "cosine-weighted average Fresnel reflectance 2 integral_0^1 F(mu) mu dmu "
                                    "(Kulla & Conty 2017)"};

/// Gauss-Legendre at `n` nodes per panel on [0, 1], panels graded towards 0 from 2^-30 (ratio 2).
/// Near eta = 1 the integrand has branch points at distance sqrt(|eta^2 - 1|) from 0 (cos_t =
/// sqrt(mu^2 + eta^2 - 1) / eta in mu for eta > 1, mu = sqrt(mu_c^2 + eta^2 t^2) in t for eta < 1):
/// the graded panels keep them as far from every panel as it is wide, so the rule converges
/// geometrically for every eta (the first panel, [0, 2^-30], weighs at most 2^-60 in any case).
Rule1D favg_rule(int n) { return composite(gauss_legendre(n), graded_panels(0, 1, 0, 0x1p-30, 0.25)); }

/// Gauss-Legendre nodes per panel at each ladder level: the value's, then two lower orders for the
/// error estimate (integrate/estimate.h: geometric_error); E_avg's outer orders (eavg.cpp) plus
/// two, as F_avg's integrand is cheap and the production level then reaches ~1e-14 next to
/// eta = 1, where the branch points come closest.
constexpr PerLevel<std::array<int, 3>> favg_orders{{7, 6, 5}, {8, 7, 6}, {8, 7, 6}, {9, 8, 7}, {10, 9, 8}, {14, 13, 12}};

/// Rounding of a sum of O(1) terms: near eta = 1 F is a small difference of such terms.
double rounding(double value) { return 16 * 0x1p-53 * std::max(value, 1.0); }

template <class F>
double rule_sum(const Rule1D& rule, F f) {
  double sum = 0;
  for (int i = 0; i < rule.size(); ++i) sum += rule.w[i] * f(rule.x[i]);
  return sum;
}

/// F_avg of the exact dielectric Fresnel. eta >= 1: in mu. eta < 1: F = 1 below the critical
/// cosine mu_c (total internal reflection) contributes mu_c^2 exactly; above it the variable is
/// the transmitted cosine t, mu^2 = mu_c^2 + eta^2 t^2 and mu dmu = eta^2 t dt, which removes the
/// sqrt(mu - mu_c) of F at the kink (the rule is split exactly there).
double favg_dielectric(const Rule1D& rule, double eta) {
  if (eta >= 1) return 2 * rule_sum(rule, [eta](double mu) { return fresnel::dielectric(mu, eta) * mu; });
  const double mu_c2 = (1 - eta) * (1 + eta), eta2 = eta * eta;
  return mu_c2 + 2 * rule_sum(rule, [&](double t) {
           return fresnel::dielectric_from_cosines(std::sqrt(mu_c2 + eta2 * t * t), t, eta) * eta2 * t;
         });
}

/// F_avg of Schlick's F0 + (1 - F0)(1 - mu)^5 (closed form (20 F0 + 1) / 21, Kulla & Conty 2017).
double favg_schlick(const Rule1D& rule, double f0) {
  return 2 * rule_sum(rule, [f0](double mu) { return fresnel::schlick(f0, 1, mu) * mu; });
}

/// The table's axis: spec.ior as the recipe fills it (IOR, or F0 over [0, 1] for Schlick).
Axis favg_axis(const Job& spec) {
  Axis a = spec.ior;
  if (spec.fresnel == FresnelModel::schlick && a.parameter != "F0") a = Axis{"F0", "F0", Mapping::linear, spec.grid, 0};
  a.size = spec.size[0];
  return a;
}

std::string method_text(const Job& spec) {
  const std::array<int, 3>& orders = favg_orders[spec.level()];
  const std::string rule = "Gauss-Legendre on panels graded towards 0 from 2^-30, " + std::to_string(orders[0]) +
                           " nodes per panel; error estimate from the geometric convergence of the differences to " +
                           std::to_string(orders[1]) + " and " + std::to_string(orders[2]) +
                           " nodes, + 16 ulp of max(F_avg, 1) (level " + name(spec.level()) + ")";
  if (spec.fresnel == FresnelModel::schlick) return "F_avg = 2 integral_0^1 F mu dmu, F Schlick's, in mu by " + rule;
  return "F_avg = 2 integral_0^1 F mu dmu, F exact unpolarised dielectric Fresnel: for eta >= 1 in mu; for eta < 1 "
         "split at the critical cosine mu_c, F = 1 below it (mu_c^2 exactly), above it in t = cos_t (mu dmu = "
         "eta^2 t dt); by " + rule;
}

Table bake(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(spec.name, "favg", {favg_axis(spec)}, {favg_channel});
  const std::array<int, 3>& orders = favg_orders[spec.level()];
  const std::array<Rule1D, 3> rules{favg_rule(orders[0]), favg_rule(orders[1]), favg_rule(orders[2])};
  const bool schlick = spec.fresnel == FresnelModel::schlick;
  const auto favg = [schlick](const Rule1D& rule, double p) {
    return schlick ? favg_schlick(rule, p) : favg_dielectric(rule, p);
  };
  double deviation = 0;  // Schlick: max |quadrature - closed form|
  for (int i = 0; i < t.width(); ++i) {
    const double p = t.axes[0].parameter_at(i);
    const std::array<double, 3> q{favg(rules[0], p), favg(rules[1], p), favg(rules[2], p)};
    const double value = q[0];
    t.at(i, 0, 0) = value;
    t.error_at(i, 0, 0) = geometric_error(std::abs(q[0] - q[1]), std::abs(q[1] - q[2]), rounding(value)) + rounding(value);
    if (schlick) deviation = std::max(deviation, std::abs(value - (20 * p + 1) / 21));
    if (progress) progress((i + 1.0) / t.width());
  }
  t.attributes.push_back({"method", method_text(spec)});
  if (schlick) t.attributes.push_back({"closed_form_max_deviation", format_number(deviation, 3)});
  return t;
}

/// fresnel, and the axis: an IOR range (dielectric, default [1/3, 3]) or F0 over [0, 1] (Schlick).
void read_options(KeySource& keys, Job& job) {
  job.fresnel = keys.choice("fresnel", fresnel_model_names, FresnelModel::dielectric);
  if (job.fresnel == FresnelModel::schlick) {
    for (const char* key : {"ior", "ior_mapping"}) {
      if (keys.has(key)) keys.fail(key, keys.key_in(key) + ": fresnel = \"schlick\" tabulates over F0 in [0, 1], not over an IOR");
    }
    job.ior = Axis{"F0", "F0", Mapping::linear, job.grid, 0};
  }
  if (job.fresnel == FresnelModel::dielectric) job.ior.lo = 1.0 / 3, job.ior.hi = 3;
  read_ior_axis(keys, job, false);
}

std::vector<std::string> channels(const Job&) { return {"F_avg"}; }

Attributes model_attributes(const Job& job) { return {{"fresnel", name(job.fresnel)}}; }

/// The distribution key is accepted (a combined table's channels share it) and not used.
constexpr Distribution distributions[] = {Distribution::ggx, Distribution::beckmann};

}  // namespace

extern const KindInfo favg_kind{
    .name = "favg",
    .dimensions = 1,
    .axes_text = "a 1-D table over IOR or F0",
    .distributions = distributions,
    .read_options = read_options,
    .channels = channels,
    .bake = bake,
    .model_attributes = model_attributes,
    .expected_error = dfg_expected_error(),
};

}  // namespace brdfbake
