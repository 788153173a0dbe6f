// SPDX-License-Identifier: MIT
// The Monte Carlo estimators: unbiased for every sampler and point set, honest error estimates,
// and stable where methods are known to fail.
#include <gtest/gtest.h>

#include "brdfbake/integrate/parallel.h"

#include <cmath>

#include "../support/oracles.h"
#include "bake_support.h"
#include "kinds/reflection_mc.h"


namespace brdfbake {
namespace {

const Sampler samplers[] = {Sampler::uniform,   Sampler::cosine,    Sampler::ndf,
                            Sampler::vndf,      Sampler::vndf_caps, Sampler::vndf_bounded};
const PointSet point_sets[] = {PointSet::hammersley, PointSet::sobol, PointSet::prng};

McSettings settings(Sampler s, PointSet p, int samples, int replicas = 8, bool single = false) {
  McSettings mc;
  mc.sampler = s, mc.points = p, mc.samples = samples, mc.replicas = replicas, mc.single_precision = single;
  return mc;
}

/// The quadrature's (A, B) at (mu, alpha): the reference.
Estimate<2> reference(double mu, double alpha, Masking m = Masking::height_correlated) {
  Job s = test::node_spec("dfg", {2, 2}, m);
  s.method = Method::quadrature;
  Table t = make_table("ref", "dfg", {mu_axis(1, Grid::texel_center), roughness_axis(1, Grid::texel_center, Mapping::linear)},
                       {{"A", ""}, {"B", ""}});
  std::vector<double> alphas{alpha};
  std::vector<int> rows{0};
  reflection::with_integrand<reflection::ScaleBias>(Distribution::ggx, m, [&](auto f) {
    reflection::integrate_column(half_vector_rule(production_level), f, t, 0, mu, alphas, rows);
  });
  return {{t.at(0, 0, 0), t.at(0, 0, 1)}, {t.error[0], t.error[1]}};
}

TEST(MonteCarlo, EverySamplerAndPointSetIsUnbiased) {
  const double A = test::oracles_where("splitsum_A", "GGX", "smith_height_correlated")[0].value;
  const double B = test::oracles_where("splitsum_B", "GGX", "smith_height_correlated")[0].value;
  for (Sampler s : samplers) {
    for (PointSet p : point_sets) {
      for (bool single : {false, true}) {
        const auto e = reflection::monte_carlo_texel<reflection::ScaleBias>(
            settings(s, p, 1 << 16, 16, single), Distribution::ggx, Masking::height_correlated, 0.5, 0.5, 99);
        EXPECT_NEAR(e.value[0], A, 2 * e.error[0]) << name(s) << " " << name(p) << (single ? " float" : "");
        EXPECT_NEAR(e.value[1], B, 2 * e.error[1]) << name(s) << " " << name(p) << (single ? " float" : "");
        EXPECT_LT(e.error[0], 1e-2);
      }
    }
  }
}

TEST(MonteCarlo, ErrorEstimatesAreHonestOverATable) {
  // 16 x 16 DFG at texel centres, 1024 samples in 8 replicas: the true error stays below twice the
  // estimate at >= 95% of the values, for every method.
  Job spec;
  spec.kind = &kind_named("dfg");
  spec.name = "t";
  spec.size = {16, 16};
  spec.method = Method::quadrature;
  const Table ref = bake(spec);
  spec.method = Method::mc;
  for (Sampler s : samplers) {
    for (PointSet p : point_sets) {
      spec.mc = settings(s, p, 1024);
      const Table t = bake(spec);
      int honest = 0;
      for (size_t k = 0; k < t.values.size(); ++k) honest += std::abs(t.values[k] - ref.values[k]) <= 2 * t.error[k];
      EXPECT_GE(honest, 0.95 * t.values.size()) << name(s) << " " << name(p);
    }
  }
}

TEST(MonteCarlo, FailureRegionsGiveFiniteBoundedHonestResults) {
  // Grazing and normal view, near-mirror and fully rough surfaces: every method's result is finite,
  // A and B lie in [0, 1] within the estimate, and the reference is within twice the method's own
  // estimate (a 95% bound: one texel in twenty may pass it; for uniform and cosine sampling at low
  // roughness the estimate is the quantity's bound, as they cannot see the lobe).
  const double mus[] = {0.0, 1e-4, 0.5, 1.0};  // mu = 1 is v = n, where Heitz 2018's basis falls back
  const double alphas[] = {1e-4, 0.1, 1.0};
  for (Sampler s : samplers) {
    for (double mu : mus) {
      for (double alpha : alphas) {
        const Estimate<2> r = reference(mu, alpha);
        const auto e = reflection::monte_carlo_texel<reflection::ScaleBias>(
            settings(s, PointSet::sobol, 4096), Distribution::ggx, Masking::height_correlated, mu, alpha, 5);
        for (int c = 0; c < 2; ++c) {
          EXPECT_TRUE(std::isfinite(e.value[c])) << name(s) << " mu " << mu << " alpha " << alpha;
          EXPECT_GE(e.value[c], 0.0);
          EXPECT_LE(e.value[c], 1.0 + e.error[c]);
          EXPECT_LE(std::abs(e.value[c] - r.value[c]), 2 * e.error[c] + r.error[c])
              << name(s) << " mu " << mu << " alpha " << alpha << " channel " << c << ": " << e.value[c] << " +- " << e.error[c] << " vs " << r.value[c] << " +- " << r.error[c];
        }
      }
    }
  }
  // alpha = 0 is the delta limit for every method, exactly.
  const auto d = reflection::monte_carlo_texel<reflection::ScaleBias>(settings(Sampler::ndf, PointSet::sobol, 64),
                                                                      Distribution::ggx, Masking::height_correlated, 0.5, 0.0, 1);
  EXPECT_EQ(d.value[1], 0.03125);
  EXPECT_EQ(d.error[1], 0.0);
}

TEST(MonteCarlo, NdfSamplingSurvivesUToOne) {
  // cos^2 = (1 - u) / (1 + (a^2 - 1) u) stays in [0, 1] for u -> 1, where the tan^2 form overflows.
  for (double u : {1 - 1e-16, 1 - 1e-8, 0.999999}) {
    const Vec3<double> h = sample_ggx_ndf(0.5, u, 0.3);
    EXPECT_TRUE(std::isfinite(h.x) && std::isfinite(h.z));
    EXPECT_NEAR(h.dot(h), 1.0, 1e-12);
    const Vec3<float> hf = sample_ggx_ndf(0.5f, float(u), 0.3f);
    EXPECT_TRUE(std::isfinite(hf.x) && std::isfinite(hf.z) && hf.z >= 0);
  }
  const Vec3<double> b = sample_beckmann_ndf(0.5, 1 - 1e-16, 0.3);
  EXPECT_TRUE(std::isfinite(b.x) && std::isfinite(b.z));
}

TEST(MonteCarlo, FloatSamplesOverTwoToTheTwentyStayAccurate) {
  // Float arithmetic per sample, 2^20 samples: double sums keep the accumulation error away, so the
  // result is as good as its estimate (a float accumulator alone would drift by ~1e-3 here).
  const Estimate<2> r = reference(0.3, 0.2);
  const auto e = reflection::monte_carlo_texel<reflection::ScaleBias>(
      settings(Sampler::vndf_caps, PointSet::sobol, 1 << 20, 16, true), Distribution::ggx, Masking::height_correlated, 0.3, 0.2, 3);
  for (int c = 0; c < 2; ++c) {
    EXPECT_LE(std::abs(e.value[c] - r.value[c]), e.error[c] + 1e-7) << c;  // + float's own rounding
    EXPECT_LT(e.error[c], 1e-5);
  }
}

TEST(MonteCarlo, SameBitsForAnyThreadCount) {
  Job spec;
  spec.kind = &kind_named("dfg");
  spec.name = "t";
  spec.size = {8, 8};
  spec.method = Method::mc;
  spec.mc = settings(Sampler::vndf_caps, PointSet::sobol, 256);
  const Table a = bake(spec);
  Table b;
  {
    const WorkerLimit one(1);
    b = bake(spec);
  }
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.error, b.error);
}

TEST(MonteCarlo, LambdaAndEavgMatchTheirReferences) {
  Job g = test::node_spec("g1", {3, 3});  // mu, alpha in {0, 0.5, 1}
  g.method = Method::mc;
  g.mc = settings(Sampler::ndf, PointSet::sobol, 1 << 16, 16);
  const Table t = bake(g);
  const double lambda = test::oracles_where("Lambda", "GGX", "smith")[0].value;  // mu = alpha = 0.5
  EXPECT_NEAR(t.at(1, 1, 0), lambda, 2 * t.error[(1 * 3 + 1) * 2]);
  Job e = test::node_spec("eavg", {2});
  e.method = Method::mc;
  e.mc = settings(Sampler::vndf_caps, PointSet::sobol, 1 << 16, 16);
  const Table a = bake(e);
  EXPECT_NEAR(a.at(1, 0, 0), 4.0 / 3.0 * (1 - std::log(2.0)), 2 * a.error[1]);
  EXPECT_LT(a.error[1], 1e-3);
}

}  // namespace
}  // namespace brdfbake
