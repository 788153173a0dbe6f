// SPDX-License-Identifier: MIT
#include "kinds/reflection_mc.h"

namespace brdfbake::reflection {

std::string method_description(const Job& spec) {
  const Level level = spec.level();
  const HalfVectorQuadrature& rule = half_vector_rule(level);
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
         null_model + " + bounds for skipped layers + rounding (level " + name(level) + ")";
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
