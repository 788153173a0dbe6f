// SPDX-License-Identifier: MIT
#include "kinds/reflection_mc.h"

namespace brdfbake::reflection {

Level rule_level(const Job& spec) {
  if (spec.distribution != Distribution::beckmann) return spec.level();
  switch (spec.level()) {
    case Level::draft:
    case Level::coarse: return Level::fine;
    case Level::medium:
    case Level::fine: return Level::medium;
    default: return spec.level();
  }
}

const PerLevel<double>& beckmann_expected_error() {
  // Measured with height-correlated masking, the rules of fine, medium, production and finest:
  // est 1.91e-9, 4.23e-10, 6.61e-11, 1.43e-12 (true errors 3.3e-10, 8.1e-11, 1.2e-11, 3.8e-13),
  // stated 1.1x above; separable masking's run up to 1.3x higher (48 x 48), where auto climbs
  // on the table's own estimate.
  static const PerLevel<double> e{2.1e-9, 2.1e-9, 4.7e-10, 4.7e-10, 7.3e-11, 1.6e-12};
  return e;
}

const PerLevel<double>* model_expected_error(const Job& spec) {
  return spec.distribution == Distribution::beckmann ? &beckmann_expected_error() : nullptr;
}

std::string method_description(const Job& spec) {
  const Level level = spec.level();
  const HalfVectorQuadrature& rule = half_vector_rule(rule_level(spec));
  const QuadratureOrder& o = rule.order();
  std::string null_model;
  with_integrand<Albedo>(spec.distribution, spec.masking, [&](auto integrand) {
    using Integrand = decltype(integrand);
    if constexpr (Integrand::null_sqrt_rate > 0) {
      // Sub-geometric convergence in s (Integrand::null_sqrt_rate).
      null_model = "exp(-c (sqrt(2n) - sqrt(n - 1))), c = " + format_number(Integrand::null_sqrt_rate, 3) +
                   " on panels 0.45 wide, n = " + std::to_string(o.n_s);
    } else {
      null_model = format_number(rule.null_rho(), 3) + "^-" + std::to_string(o.n_s + 1);
    }
  });
  return "deterministic quadrature over the half vector in double precision: Gauss-Legendre "
         "panels in s = ln(tan(theta_h) / alpha) ending at the n.l = 0 edge and graded towards it, "
         "times a trapezoid rule in phi_h after T cos(phi) = sinh(asinh(T) cos(theta)); " +
         std::to_string(o.n_s) + " nodes per panel " + format_number(o.panel_width, 3) + " wide and " + std::to_string(o.n_phi) +
         " steps per unit strip, error estimate from the same nodes = |value - the trapezoid rule "
         "of half the steps| x twice its modelled convergence ratio + the panels' null rules x " +
         null_model + " + bounds for skipped layers + rounding (level " + name(level) +
         (rule_level(spec) == level ? "" : ", the rule of level " + name(rule_level(spec))) + ")";
}

std::string monte_carlo_description(const McSettings& mc) {
  return "Monte Carlo: sampler " + std::string(name(mc.sampler)) + ", point set " +
         std::string(name(mc.points)) + ", " + std::to_string(mc.samples) + " samples per texel in " +
         std::to_string(mc.replicas) + " independent randomisations (seed " + std::to_string(mc.seed) +
         "), " + (mc.single_precision ? "float" : "double") +
         " arithmetic per sample, double sums; error estimate = t(0.975, replicas - 1) x the "
         "standard error of the replica means";
}

void describe_method(Table& t, const Job& spec) {
  const bool mc = spec.method == Method::mc;
  t.method = mc ? "mc" : "quadrature";
  t.attributes.push_back({"method", mc ? monte_carlo_description(spec.mc) : method_description(spec)});
}

Attributes model_attributes(const Job& job) {
  return {{"distribution", std::string(name(job.distribution))}, {"masking", std::string(name(job.masking))}};
}

}  // namespace brdfbake::reflection

namespace brdfbake {

const PerLevel<double>& dfg_expected_error() {
  static const PerLevel<double> e = per_level([](Level l) { return quadrature_levels()[l].dfg_estimate; });
  return e;
}

}  // namespace brdfbake
