// SPDX-License-Identifier: MIT
// Kind g1: the Smith Lambda(mu, alpha) and G1 = 1 / (1 + Lambda) of any isotropic microfacet
// profile (Heitz 2014, "Understanding the Masking-Shadowing Function"), by numeric integration.

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "platform/cancel.h"
#include "integrate/smith_lambda.h"
#include "physics/charlie.h"
#include "brdfbake/physics/microfacet.h"
#include "kinds/reflection_mc.h"

namespace brdfbake {

namespace {

/// GGX or Beckmann as the numeric Lambda sees it (Charlie has its own rule, charlie_mu_lambda).
IsotropicNdf ndf_of(Distribution d, double alpha) {
  if (d == Distribution::ggx) return {[alpha](double t2) { return ggx::D_tan2(t2, alpha); }, alpha, false, IsotropicNdf::Shape::ggx};
  return {[alpha](double t2) { return beckmann::D_tan2(t2, alpha); }, alpha, true, IsotropicNdf::Shape::beckmann};
}

/// Nodes per panel of the GGX or Beckmann rule at the spec's level.
int panel_nodes(const Job& spec) {
  return (spec.distribution == Distribution::beckmann ? lambda_panel_nodes_beckmann : lambda_panel_nodes_ggx)[spec.level()];
}

/// How the table's error estimate is made, for its method attribute.
std::string estimate_description(const Job& spec) {
  if (spec.distribution == Distribution::charlie) {
    const LambdaOrder& o = lambda_orders[spec.level()];
    return "error estimate = |" + std::to_string(o.n_high) + " - " + std::to_string(o.n_low) + " nodes per panel|";
  }
  return std::to_string(panel_nodes(spec)) + " nodes per panel, error estimate from their null rules of degree n - 1 "
         "and n - 2 and each panel's Bernstein ellipse (one pass)";
}

/// D(m) for the Monte Carlo samples: Charlie from cos_m (its width alpha = r), else reflection's.
template <class Real>
Real ndf_value(Distribution d, const Vec3<Real>& m, Real alpha) {
  if (d == Distribution::charlie) return Real(charlie::D(double(m.z), double(alpha)));
  return reflection::ndf_at(d, m, alpha);
}

/// One Monte Carlo sample of Lambda(mu) = (1/mu) integral <-o.m>_+ D(m) dm (Heitz 2014 eq. 22):
/// m uniform (pdf 1 / (2 pi)), cosine (n.m / pi) or from the NDF (D n.m), divided by its pdf.
template <class Real>
struct LambdaSample {
  static constexpr int N = 1;
  Sampler sampler;
  Distribution distribution;
  Real mu, alpha;
  Vec3<Real> o;
  LambdaSample(Sampler s, Distribution d, double mu_o, double a)
      : sampler(s), distribution(d), mu(Real(mu_o)), alpha(Real(a)), o{Real(std::sqrt(sin2_of(mu_o))), 0, Real(mu_o)} {}
  std::array<double, 1> operator()(const std::array<double, 3>& u) const {
    const Real u1 = Real(u[0]), u2 = Real(u[1]);
    Vec3<Real> m{};
    Real over_pdf = 0;  // D(m) / pdf(m)
    if (sampler == Sampler::ndf) {
      m = distribution == Distribution::ggx ? sample_ggx_ndf(alpha, u1, u2) : sample_beckmann_ndf(alpha, u1, u2);
      over_pdf = m.z > 0 ? 1 / m.z : 0;
    } else if (sampler == Sampler::cosine) {
      m = sample_cosine_hemisphere(u1, u2);
      over_pdf = m.z > 0 ? ndf_value(distribution, m, alpha) * two_pi<Real> / 2 / m.z : 0;
    } else {
      m = sample_uniform_hemisphere(u1, u2);
      over_pdf = ndf_value(distribution, m, alpha) * two_pi<Real>;
    }
    return {double(std::max(Real(0), -o.dot(m)) * over_pdf / mu)};
  }
};

/// The largest finite value the table's storage holds: where Lambda is infinite (mu = 0).
double largest_stored(Precision p) {
  return p == Precision::half ? 65504.0 : std::numeric_limits<float>::max();
}

/// Lambda at (mu, alpha) by the spec's method. Uniform and cosine samples of m reach the NDF's
/// lobe of radius alpha around n with probability alpha^2 / 2 and alpha^2 (Charlie's band of
/// width sqrt(r) at the horizon: sqrt(r) and r); below the coverage threshold the estimate is
/// raised to Lambda's own size, alpha / mu (Charlie: 1 / mu), as it cannot be trusted. There is
/// no sampler of the Charlie NDF: sampler = "ndf" with it is refused.
Estimate<1> lambda_estimate(const Job& spec, double mu, double alpha, uint64_t texel) {
  if (spec.method != Method::mc && spec.distribution == Distribution::charlie) {
    Estimate<1> e = charlie_mu_lambda(mu, alpha, lambda_orders[spec.level()]);
    e.value[0] /= mu, e.error[0] /= mu;
    return e;
  }
  if (spec.method != Method::mc) {
    return lambda_numeric(ndf_of(spec.distribution, alpha), mu, {panel_nodes(spec), 0});
  }
  const McSettings& mc = spec.mc;
  const bool charlie = spec.distribution == Distribution::charlie;
  if (charlie && mc.sampler == Sampler::ndf) {
    throw std::invalid_argument("table '" + spec.name + "': sampler \"ndf\" has no Charlie NDF sampler; with "
                                "distribution = \"charlie\" use sampler \"uniform\" or \"cosine\"");
  }
  Estimate<1> e = mc.single_precision ? monte_carlo<1>(mc, texel, LambdaSample<float>(mc.sampler, spec.distribution, mu, alpha))
                                      : monte_carlo<1>(mc, texel, LambdaSample<double>(mc.sampler, spec.distribution, mu, alpha));
  const double width = charlie ? std::sqrt(alpha) : alpha * alpha;  // the lobe's solid angle, roughly
  const double lobe = mc.sampler == Sampler::uniform ? width / 2 : mc.sampler == Sampler::cosine ? width * (charlie ? width : 1) : 1.0;
  e.error[0] = std::max(e.error[0], coverage_floor(lobe, mc, (charlie ? 1.0 : alpha) / mu));
  return e;
}

Table bake(const Job& spec, const ProgressFn& progress) {
  Table t = make_table(
      spec.name, "g1",
      {job_mu_axis(spec), job_roughness_axis(spec, spec.size[1])},
      {{"Lambda", "Smith Lambda(mu) = (1/mu) integral <-v.m>_+ D(m) dm (projected-area constraint)"},
       {"G1", "Smith masking G1 = 1 / (1 + Lambda)"}});
  std::mutex lock;
  const bool closed_form = spec.distribution != Distribution::charlie;
  double deviation = 0;  // max |numeric - closed form| / (1 + Lambda), over the table
  bool clamped = false;
  parallel_items(
      t.width(),
      [&](int i) {
        const double mu = t.axes[0].parameter_at(i);
        double dev = 0;
        for (int j = 0; j < t.height(); ++j) {
          throw_if_stopped();  // per texel: a column of 4096 can take seconds
          const double alpha = t.axes[1].parameter_at(j);
          double lambda = 0, err = 0;
          if (mu == 0 && alpha > 0) {
            lambda = HUGE_VAL;  // every facet is back-facing at grazing view
          } else if (alpha > 0) {  // alpha = 0 is a flat surface: Lambda = 0
            const Estimate<1> e = lambda_estimate(spec, mu, alpha, static_cast<uint64_t>(j) * t.width() + i);
            lambda = e.value[0], err = e.error[0];
            if (closed_form) dev = std::max(dev, std::abs(lambda - Lambda(spec.distribution, mu, alpha)) / (1 + lambda));
          }
          const double g1 = std::isinf(lambda) ? 0.0 : 1 / (1 + lambda);
          t.at(i, j, 0) = std::min(lambda, largest_stored(spec.precision));
          t.error_at(i, j, 0) = err;
          t.at(i, j, 1) = g1;
          t.error_at(i, j, 1) = err * g1 * g1;
        }
        std::lock_guard<std::mutex> guard(lock);
        deviation = std::max(deviation, dev);
        clamped = clamped || (mu == 0 && t.height() > 0);
      },
      progress);
  if (spec.method == Method::mc) {
    t.method = "mc";
    t.attributes.push_back({"method", "Lambda = (1/mu) integral <-v.m>_+ D(m) dm by " +
                                          reflection::monte_carlo_description(spec.mc)});
  } else {
    const std::string panels = closed_form ? "panels graded from the kink at theta_m = pi/2 - theta_v"
                                           : "in y with theta_m = theta_k + (pi/2 - theta_k) y^2 from the kink "
                                             "theta_k = pi/2 - theta_v, panels graded towards the horizon (Charlie)";
    t.attributes.push_back({"method", "Lambda by Gauss-Legendre over theta_m of D(m) times the closed-form "
                                      "phi integral of <-v.m>_+, " + panels + "; " + estimate_description(spec) + " (level " +
                                      name(spec.level()) + ")"});
  }
  if (closed_form) {
    t.attributes.push_back({"closed_form_max_deviation", format_number(deviation, 3)});
  } else {
    t.attributes.push_back({"closed_form", "none: the Charlie NDF has no closed-form Smith Lambda (Estevez & Kulla "
                                           "2017 fit one, which is not it); the numeric value is the only one"});
  }
  if (clamped) {
    t.attributes.push_back({"lambda_at_mu0", "+inf, stored as the largest finite value"});
    t.warnings.push_back("Lambda is infinite at mu = 0: stored as the largest finite " +
                         name(spec.precision) + " value");
  }
  return t;
}

std::vector<std::string> channels(const Job&) { return {"Lambda", "G1"}; }

/// G1 is at most 1; Lambda has no bound.
double upper_bound(const Job&, const std::string& channel) { return channel == "G1" ? 1.0 : INFINITY; }

Attributes model_attributes(const Job& job) { return {{"distribution", std::string(name(job.distribution))}}; }

constexpr Distribution distributions[] = {Distribution::ggx, Distribution::beckmann, Distribution::charlie};

}  // namespace

extern const KindInfo g1_kind{
    .name = "g1",
    .monte_carlo = true,
    .auto_size = true,
    .engine_layout = true,
    .distributions = distributions,
    .channels = channels,
    .bake = bake,
    .upper_bound = upper_bound,
    .model_attributes = model_attributes,
    // Max estimate over the 64 x 64 GGX table with integrate/smith_lambda.h's lambda_panel_nodes_ggx.
    .expected_error = {6.7e-9, 1.1e-10, 2.5e-12, 1e-13, 1e-13, 1e-13},
    .mc_needs_back_facing_normals = true,
};

}  // namespace brdfbake
