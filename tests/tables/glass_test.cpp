// SPDX-License-Identifier: MIT
// Rough dielectric albedo tables against the oracles, the masking-only furnace, closed forms at
// eta = 1 and alpha = 0, Monte Carlo with visible-normal sampling, and their own error estimates.
#include "kinds/glass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "../support/oracles.h"
#include "bake_support.h"
#include "integrate/sampling.h"
#include "kinds/glass_masking.h"
#include "physics/dielectric.h"
#include "io/description.h"
#include "physics/fresnel.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

const Level production = production_level;

/// The eta of an oracle row, written "eta=1.5", "eta=0.666667" or "eta=1/1.5" in its quantity.
/// 0.666667 is 1 / 1.5 printed to 6 digits: the values are for 1 / 1.5 (at 0.666667 they miss
/// by 3.5e-7), so a printed value is replaced by the reciprocal of the 2-decimal IOR it rounds.
double eta_of(const std::string& quantity) {
  const size_t at = quantity.find("eta=") + 4;
  if (quantity.compare(at, 2, "1/") == 0) return 1 / std::stod(quantity.substr(at + 2));
  const double eta = std::stod(quantity.substr(at)), ior = std::round(100 / eta) / 100;
  return eta < 1 && std::abs(1 / ior - eta) < 1e-6 ? 1 / ior : eta;
}

GlassModel model(TransmissionMasking t, Masking m = Masking::height_correlated, Distribution d = Distribution::ggx) {
  return {d, m, t, false};
}

GlassModel furnace(Distribution d = Distribution::ggx) { return {d, Masking::height_correlated, {}, true}; }

/// A glass spec on the node grid with roughness = alpha and IOR linear over [lo, hi].
Job glass_spec(std::string_view kind, std::vector<int> size, double lo, double hi) {
  Job s = test::node_spec(kind, size);
  s.ior = ior_axis(size.back(), Grid::node, Mapping::linear, lo, hi);
  return s;
}

void expect_matches(const test::Oracle& o, const Estimate<2>& e, int part) {
  SCOPED_TRACE(o.quantity + " / " + o.masking);
  EXPECT_NEAR(e.value[part], o.value, 1e-7);
  EXPECT_LT(e.error[part], 1e-8);
  EXPECT_LE(std::abs(e.value[part] - o.value), e.error[part] + o.est_error);
}

TEST(Dielectric, RefractionAndItsHalfVectorInvertEachOther) {
  // Snell's direction is a unit vector below h, and Walter's h_t (eq. 16) of (v, t) is h again;
  // the BTDF times |n.t| over the Jacobian is the h-space integrand (v.h / mu)(1 - F) G2 D.
  const dielectric::Vec v{0.6, 0, 0.8}, h{0.28, 0.3, std::sqrt(1 - 0.28 * 0.28 - 0.09)};
  for (const double eta : {1.5, 1 / 1.2}) {
    const auto t = dielectric::refract(v, h, eta);
    EXPECT_NEAR(dielectric::dot(t, t), 1, 1e-14);
    EXPECT_LT(dielectric::dot(t, h), 0);
    const double sin_i2 = 1 - std::pow(dielectric::dot(v, h), 2), sin_t2 = 1 - std::pow(dielectric::dot(t, h), 2);
    EXPECT_NEAR(sin_i2, eta * eta * sin_t2, 1e-14);  // Snell: sin_i = eta sin_t
    const auto back = dielectric::transmission_half_vector(v, t, eta);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], h[k], 1e-14);
    const double vh = dielectric::dot(v, h), th = dielectric::dot(t, h);
    const double walter = std::abs(vh) * std::abs(th) / (0.8 * std::abs(t[2])) * eta * eta * 0.9 * 0.5 * 2.0 /
                          std::pow(vh + eta * th, 2) * std::abs(t[2]);  // eq. 21 times |n.t|, 1 - F = 0.9, G2 0.5, D 2
    EXPECT_NEAR(dielectric::btdf_cosine(0.8, vh, th, eta, 0.9, 0.5, 2.0), walter, 1e-14);
    EXPECT_NEAR(dielectric::btdf_cosine(0.8, vh, th, eta, 0.9, 0.5, 2.0) / dielectric::transmission_jacobian(vh, th, eta),
                vh / 0.8 * 0.9 * 0.5 * 2.0, 1e-14);
  }
}

TEST(GlassMasking, LogGammaRatioMatchesLgamma) {
  // Stirling after a shift against glibc's lgamma, from x = 1 (the largest shift) to Lambda ~
  // 1e9 (a grazing t), up to a few ulps of the largest of the terms summed.
  for (const double x : {1.0, 1.25, 2.0, 3.7, 8.5, 40.0, 1e3, 1e6, 1e9}) {
    for (const double d : {0.0, 1e-9, 0.5, 1.0, 1.3, 7.0, 150.0, 1e4, 1e8}) {
      const double reference = std::lgamma(x) - std::lgamma(x + d);
      const double scale = std::abs(std::lgamma(x)) + std::abs(std::lgamma(x + d)) + 1;
      EXPECT_NEAR(glass_masking::log_gamma_ratio(x, d), reference, 4e-15 * scale) << "x " << x << " d " << d;
    }
  }
  // The form the Beta masking uses, e^exponent times the shifts' ratio den / num, against the
  // same lgamma, relatively, where the ratio is a normal double, on the scale of the lgammas
  // (whose rounding e^ carries): measured at most 5.8e-16 of it (x = 1, d = 1.3).
  for (const double x : {1.0, 1.25, 2.0, 3.7, 8.5, 40.0, 1e3, 1e6, 1e9}) {
    for (const double d : {0.0, 1e-9, 0.5, 1.0, 1.3, 7.0, 150.0}) {
      const double log_ratio = std::lgamma(x) - std::lgamma(x + d);
      if (log_ratio < -700) continue;
      const glass_masking::GammaRatio g = glass_masking::gamma_ratio(x, d);
      const double scale = std::abs(std::lgamma(x)) + std::abs(std::lgamma(x + d)) + 1;
      EXPECT_NEAR(std::exp(g.exponent) * g.factor / std::exp(log_ratio), 1, 4e-15 * scale) << "x " << x << " d " << d;
    }
  }
  EXPECT_EQ(glass_masking::rising_factorial_8(1), 40320);  // 8!
  EXPECT_EQ(glass_masking::rising_factorial_8(2.5), 2.5 * 3.5 * 4.5 * 5.5 * 6.5 * 7.5 * 8.5 * 9.5);
  EXPECT_EQ(glass_masking::beta_masking_given_v(std::lgamma(1e30), 1e30, 0.5), 0);  // past the ratio's range: B < 2^-88
  // B(2, 2) = 1! 1! / 3!, ln Gamma(2) = 0: within 4 ulps (measured 1.1e-16), the rounding of the
  // exp and of the shifts' ratio den / num it is multiplied by
  EXPECT_NEAR(glass_masking::beta_masking_given_v(0, 1, 1), 1.0 / 6, 4 * 0x1p-55);
  EXPECT_NEAR(glass_masking::beta_masking_given_v(std::lgamma(3.5), 2.5, 0.7), dielectric::beta_masking(2.5, 0.7), 1e-15);
}

TEST(Glass, ReflectionMatchesOracles) {
  const auto rows = test::oracles_where("E_R rough dielectric reflection", "GGX");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& o : rows) {
    const Estimate<2> e = glass_albedo(model(TransmissionMasking::height_correlated), o.mu, o.alpha, eta_of(o.quantity), production);
    expect_matches(o, e, 0);
  }
}

TEST(Glass, TransmissionMatchesOraclesForBothMaskingForms) {
  const auto rows = test::oracles_where("E_T rough dielectric transmission", "GGX");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& o : rows) {
    const bool beta = o.masking.find("Beta") != std::string::npos;
    const auto form = beta ? TransmissionMasking::height_correlated : TransmissionMasking::pbrt_cycles;
    expect_matches(o, glass_albedo(model(form), o.mu, o.alpha, eta_of(o.quantity), production), 1);
  }
}

TEST(Glass, MaskingOnlyFurnaceOracles) {
  for (const auto& o : test::oracles_where("masking-only dielectric furnace", "GGX")) {
    SCOPED_TRACE(o.quantity);
    const Estimate<2> e = glass_albedo(furnace(), o.mu, o.alpha, eta_of(o.quantity), production);
    const bool r_part = o.quantity.find("R part") != std::string::npos;
    EXPECT_NEAR(r_part ? e.value[0] : e.value[0] + e.value[1], o.value, 1e-7);
  }
}

TEST(Glass, MaskingOnlyFurnaceIsOneEverywhere) {
  // R + T = 1 exactly with G1(v) alone and o over the whole sphere (Heitz 2014's constraint),
  // eta < 1 with total internal reflection included (mu = 0.3 < c_crit = 0.745 at eta = 1/1.5).
  for (const Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    for (const double eta : {1.5, 1.0, 1 / 1.5, 1 / 2.4, 3.0}) {
      for (const double mu : {0.0, 0.05, 0.3, 0.7, 1.0}) {
        for (const double alpha : {0.01, 0.2, 0.6, 1.0}) {
          SCOPED_TRACE(std::string(name(d)) + " mu " + std::to_string(mu) + " alpha " + std::to_string(alpha) + " eta " + std::to_string(eta));
          const Estimate<2> e = glass_albedo(furnace(d), mu, alpha, eta, production);
          EXPECT_NEAR(e.value[0] + e.value[1], 1.0, 2e-9);
          EXPECT_LT(e.error[0] + e.error[1], 1e-7);  // the kink of F at c_crit costs most
        }
      }
    }
  }
}

/// E_R and E_T by visible-normal sampling (Heitz 2018; Beckmann: NDF sampling), with the
/// standard error of the mean: an estimator that shares nothing with the quadrature's
/// coordinates or edges. Directions are built as vectors and refracted by Snell's law.
struct McResult {
  double value[2], sigma[2];
};
McResult monte_carlo(const GlassModel& m, double mu, double alpha, double eta, int n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3<double> v{std::sqrt(1 - mu * mu), 0, mu};
  const double lambda_v = Lambda(m.distribution, mu, alpha);
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  for (int i = 0; i < n; ++i) {
    const bool ggx = m.distribution == Distribution::ggx;
    const Vec3<double> h = ggx ? sample_ggx_vndf(v, alpha, u(rng), u(rng)) : sample_beckmann_ndf(alpha, u(rng), u(rng));
    const double vh = v.dot(h);
    // weight of the sample: (integrand F G2 D vh / mu) / pdf
    const double w_pdf = ggx ? (1 + lambda_v) : vh / (mu * h.z);
    double x[2] = {0, 0};
    if (vh > 0) {
      const double f = fresnel::dielectric(vh, eta);
      const Vec3<double> l = reflect(v, h);
      if (l.z > 0) {
        const double g2 = m.masking == Masking::separable ? G1(m.distribution, mu, alpha) * G1(m.distribution, l.z, alpha)
                                                           : 1 / (1 + lambda_v + Lambda(m.distribution, l.z, alpha));
        x[0] = f * g2 * w_pdf;
      }
      if (dielectric::cos2_transmitted(vh, eta) > 0) {
        const auto t = dielectric::refract({v.x, v.y, v.z}, {h.x, h.y, h.z}, eta);
        if (t[2] < 0) {
          const double lt = Lambda(m.distribution, -t[2], alpha);
          const double g2 = m.transmission == TransmissionMasking::pbrt_cycles ? dielectric::reflection_form_masking(lambda_v, lt)
                            : m.transmission == TransmissionMasking::separable ? dielectric::separable_masking(lambda_v, lt)
                                                                               : dielectric::beta_masking(lambda_v, lt);
          x[1] = (1 - f) * g2 * w_pdf;
        }
      }
    }
    for (int c = 0; c < 2; ++c) sum[c] += x[c], sum2[c] += x[c] * x[c];
  }
  McResult r;
  for (int c = 0; c < 2; ++c) {
    r.value[c] = sum[c] / n;
    r.sigma[c] = std::sqrt(std::max(0.0, sum2[c] / n - r.value[c] * r.value[c]) / n);
  }
  return r;
}

TEST(Glass, AgreesWithMonteCarlo) {
  struct Point {
    GlassModel m;
    double mu, alpha, eta;
  };
  const Point points[] = {
      {model(TransmissionMasking::height_correlated), 0.8, 0.15, 1.5},
      {model(TransmissionMasking::pbrt_cycles), 0.2, 0.7, 1.33},
      {model(TransmissionMasking::separable), 0.4, 0.5, 1.6},
      {model(TransmissionMasking::height_correlated), 0.3, 0.4, 1 / 1.5},  // inside TIR at h = n
      {model(TransmissionMasking::pbrt_cycles, Masking::separable), 0.9, 0.25, 1 / 1.33},
      {model(TransmissionMasking::separable, Masking::separable), 0.35, 0.6, 1 / 1.4},
      {model(TransmissionMasking::height_correlated, Masking::height_correlated, Distribution::beckmann), 0.6, 0.3, 1.8},
  };
  for (const Point& p : points) {
    SCOPED_TRACE("mu " + std::to_string(p.mu) + " alpha " + std::to_string(p.alpha) + " eta " + std::to_string(p.eta));
    const Estimate<2> q = glass_albedo(p.m, p.mu, p.alpha, p.eta, production);
    const McResult mc = monte_carlo(p.m, p.mu, p.alpha, p.eta, 400000);
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(q.value[c], mc.value[c], 4.5 * mc.sigma[c] + q.error[c]);
      EXPECT_LT(mc.sigma[c], 2e-3);  // the comparison is tight enough to mean something
    }
  }
}

TEST(Glass, IndexMatchedInterfaceOnlyLosesToMasking) {
  // eta = 1: F = 0 and t = -v, so E_R = 0 and E_T = integral G2(v, -v) D (v.h)^+ / mu dh =
  // (1 + Lambda) G2(Lambda, Lambda) by the projected-area constraint (Heitz 2014 eq. 7), for each
  // microfacet form; with the smooth-interface rule, 1.
  for (const Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    for (const double mu : {0.1, 0.5, 0.95}) {
      for (const double alpha : {0.05, 0.5, 1.0}) {
        const double l = Lambda(d, mu, alpha);
        const Estimate<2> beta = glass_albedo(model(TransmissionMasking::height_correlated, {}, d), mu, alpha, 1.0, production);
        const Estimate<2> pbrt = glass_albedo(model(TransmissionMasking::pbrt_cycles, {}, d), mu, alpha, 1.0, production);
        const Estimate<2> separable = glass_albedo(model(TransmissionMasking::separable, {}, d), mu, alpha, 1.0, production);
        EXPECT_LT(beta.value[0], 1e-25);
        EXPECT_NEAR(beta.value[1], (1 + l) * dielectric::beta_masking(l, l), 1e-9);
        EXPECT_NEAR(pbrt.value[1], (1 + l) / (1 + 2 * l), 1e-9);
        EXPECT_NEAR(separable.value[1], 1 / (1 + l), 1e-9);  // (1 + l) G1 G1
        // Cycles' rule: within 1e-4 of eta = 1 the refraction is a smooth interface's, and at
        // eta = 1 (F = 0, t = -v) all of the light passes: the visible normals integrate to 1.
        GlassModel smooth = model(TransmissionMasking::pbrt_cycles, {}, d);
        smooth.smooth_refraction_within = 1e-4;
        const Estimate<2> passes = glass_albedo(smooth, mu, alpha, 1.0, production);
        EXPECT_LT(passes.value[0], 1e-25);
        EXPECT_NEAR(passes.value[1], 1.0, 1e-9);
      }
    }
  }
}

/// The value of `key` in the table's self-description ("" if absent).
std::string describe_value(const Table& t, const std::string& key) {
  for (const auto& [k, v] : describe(t)) {
    if (k == key) return v;
  }
  return "";
}

/// The glass spec of a one-table recipe with the given extra keys.
Job recipe_glass(const std::string& keys) {
  return std::get<Job>(parse_recipe("[[table]]\nname = \"g\"\nkind = \"glass\"\nsize = [2, 2, 2]\n" + keys, "glass.toml").tables.at(0));
}

TEST(GlassRecipe, TransmissionMaskingFormsAreWhatTheirNamesSay) {
  // Issue 11's point, NoV 0.125, alpha 0.766 (r = 0.875), IOR 1.25: the stored E_T of "uncorrelated" was
  // 0.7034, the form 1 / (1 + Lambda_v + Lambda_t), while its name said G1 G1 (0.4486). Each
  // name, from the recipe, against the Monte Carlo estimator above with that name's G2.
  struct Form {
    std::string name;
    TransmissionMasking form;
    double e_t;
    std::string formula;
  };
  const Form forms[] = {{"height-correlated", TransmissionMasking::height_correlated, 0.2072, "B(1 + Lambda(v), 1 + Lambda(t))"},
                        {"separable", TransmissionMasking::separable, 0.4486, "G1(v) G1(t)"},
                        {"pbrt-cycles", TransmissionMasking::pbrt_cycles, 0.7034, "1 / (1 + Lambda(v) + Lambda(t))"}};
  const double mu = 0.125, alpha = 0.875 * 0.875, ior = 1.25;
  for (const Form& f : forms) {
    SCOPED_TRACE(f.name);
    const Job spec = recipe_glass("transmission_masking = \"" + f.name + "\"\n");
    ASSERT_EQ(spec.transmission, f.form);
    EXPECT_EQ(name(spec.transmission), f.name);
    const Estimate<2> e = glass_albedo(glass_model(spec), mu, alpha, glass_eta(spec, ior), production);
    EXPECT_NEAR(e.value[1], f.e_t, 5e-5);
    const McResult mc = monte_carlo(glass_model(spec), mu, alpha, ior, 400000);
    EXPECT_NEAR(e.value[1], mc.value[1], 4.5 * mc.sigma[1] + e.error[1]);
    // The file says the form in words, not only by name.
    Job cheap = spec;
    cheap.method = Method::quadrature;
    cheap.quadrature_level = Level::draft;
    const Table t = bake(cheap);
    EXPECT_EQ(t.attribute("transmission_masking"), f.name);
    EXPECT_NE(t.attribute("transmission_masking.form").find(f.formula), std::string::npos) << t.attribute("transmission_masking.form");
  }
  // The old name is refused, naming the new ones, rather than kept with its wrong meaning.
  try {
    recipe_glass("transmission_masking = \"uncorrelated\"\n");
    ADD_FAILURE() << "\"uncorrelated\" was accepted";
  } catch (const RecipeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("glass.toml:5: key 'transmission_masking'"), std::string::npos) << what;
    for (const char* n : {"\"pbrt-cycles\"", "\"separable\"", "height-correlated"}) EXPECT_NE(what.find(n), std::string::npos) << what;
  }
}

TEST(GlassRecipe, SmoothRefractionWithinIsABandAroundEtaOne) {
  EXPECT_EQ(recipe_glass("smooth_refraction_within = 1e-4\n").smooth_refraction_within, 1e-4);
  EXPECT_EQ(recipe_glass("").smooth_refraction_within, 0.0);
  for (const char* bad : {"-1e-4", "1.0", "nan", "\"1e-4\""}) {
    try {
      recipe_glass("smooth_refraction_within = " + std::string(bad) + "\n");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const RecipeError& e) {
      EXPECT_NE(std::string(e.what()).find("glass.toml:5: key 'smooth_refraction_within' in table 'g' must be a number in [0, 1)"),
                std::string::npos) << e.what();
    }
  }
}

TEST(GlassTable, LeavingIorAxisSaysTheRelativeEtaIsItsReciprocal) {
  // side = "leave" integrates eta = 1 / IOR: the axis must not call the IOR "eta".
  for (const GlassSide side : {GlassSide::enter, GlassSide::leave}) {
    Job s = glass_spec("glass", {2, 2, 2}, 1.0, 3.0);
    s.side = side;
    s.quadrature_level = Level::draft;
    const Table t = bake(s);
    const Axis& z = t.axes[2];
    const std::string text = describe_value(t, "brdfbake:axis.z");
    if (side == GlassSide::enter) {
      EXPECT_EQ(z.parameter, "eta");  // eta = IOR
      EXPECT_EQ(text.find("1 / IOR"), std::string::npos) << text;
    } else {
      EXPECT_EQ(z.parameter, "IOR");
      EXPECT_NE(text.find("relative eta = 1 / IOR"), std::string::npos) << text;
      EXPECT_NE(text.find("IOR = 1 + (3 - 1) x"), std::string::npos) << text;
      EXPECT_EQ(text.find("eta = 1 + "), std::string::npos) << text;
      // and the values are eta = 1 / 3's: total internal reflection above the critical angle
      const double f = fresnel::dielectric(1.0, 1 / 3.0);
      EXPECT_NEAR(t.at(1, 0, 1, 0), f, 1e-15);  // mu = 1, alpha = 0, IOR 3
    }
  }
}

TEST(Glass, SmoothLimit) {
  // alpha = 0 is exact (F(mu), 1 - F(mu)); a small alpha approaches it.
  for (const double eta : {1.5, 1 / 1.5}) {
    for (const double mu : {0.2, 0.6, 0.9}) {
      const double f = fresnel::dielectric(mu, eta);
      const Estimate<2> e0 = glass_albedo(model(TransmissionMasking::height_correlated), mu, 0.0, eta, production);
      EXPECT_EQ(e0.value[0], f);
      EXPECT_EQ(e0.value[1], 1 - f);
      const Estimate<2> e = glass_albedo(model(TransmissionMasking::height_correlated), mu, 1e-3, eta, production);
      EXPECT_NEAR(e.value[0], f, 1e-4);
      EXPECT_NEAR(e.value[1], 1 - f, 1e-4);
      EXPECT_LT(e.error[0] + e.error[1], 1e-8);
    }
  }
}

TEST(GlassTable, BoundsAndEdges) {
  // mu = 0 ... 1, alpha = 0 ... 1 and IOR = 1 ... 2 on the node grid, both sides, both NDFs.
  for (const Distribution d : {Distribution::ggx, Distribution::beckmann}) {
    for (const GlassSide side : {GlassSide::enter, GlassSide::leave}) {
      Job s = glass_spec("glass", {5, 5, 3}, 1.0, 2.0);
      s.distribution = d;
      s.side = side;
      const Table t = bake(s);  // bake() rejects NaN, infinity and negative values
      ASSERT_EQ(t.channel_count(), 3);
      for (int z = 0; z < 3; ++z) {
        for (int y = 0; y < 5; ++y) {
          for (int x = 0; x < 5; ++x) {
            EXPECT_LE(t.at(x, y, z, 2), 1 + 1e-12);
            EXPECT_NEAR(t.at(x, y, z, 2), t.at(x, y, z, 0) + t.at(x, y, z, 1), 1e-15);
            if (z == 0) {
              // IOR = 1: nothing reflects. F(c, 1) is rounding, but not ~1e-32: cos_t = sqrt(1 - (1 - c^2))
              // keeps 1 - c^2's rounding, so that F ~ 1e-17 at the outer nodes nearest c = 0 (production's
              // reflection, at 11 nodes per panel, sums 1.8e-19 at NoV = 0).
              EXPECT_LT(t.at(x, y, z, 0), 1e-18) << x << " " << y;
            }
          }
        }
      }
      EXPECT_LT(t.max_error(), 5e-8);
      EXPECT_NEAR(t.at(4, 0, 2, 0), fresnel::f0_from_ior(2.0), 1e-16);  // alpha = 0, mu = 1
    }
  }
}

TEST(GlassTable, ErrorEstimatesAreHonest) {
  // The cheapest level's values against the finest: the estimate must cover the difference.
  Job s = glass_spec("glass", {6, 5, 3}, 1.2, 2.5);
  s.roughness = Mapping::squared;
  s.grid = Grid::texel_center;
  s.ior.grid = Grid::texel_center;
  for (const GlassSide side : {GlassSide::enter, GlassSide::leave}) {
    s.side = side;
    s.quadrature_level = Level::draft;
    const Table cheap = bake(s);
    s.quadrature_level = Level::finest;
    const Table fine = bake(s);
    EXPECT_GT(cheap.max_error(), 1e-9);  // the cheap level is measurably worse
    for (size_t i = 0; i < cheap.values.size(); ++i) {
      EXPECT_LE(std::abs(cheap.values[i] - fine.values[i]), cheap.error[i] + fine.error[i])
          << "texel " << i / 3 % 6 << ", " << i / 18 % 5 << ", " << i / 90 << " channel " << i % 3 << " side " << int(side);
    }
  }
}

TEST(GlassTable, AutoMeetsTheTolerance) {
  Job s = glass_spec("glass", {4, 4, 2}, 1.1, 2.0);
  s.method = Method::automatic;
  s.tolerance = 1e-7;
  const Table t = bake(s);
  EXPECT_LE(t.max_error(), 1e-7);
  EXPECT_EQ(t.method.rfind("auto:", 0), 0u);
}

/// 2 integral E mu dmu by composite Simpson over every `step`-th mu node of a node-grid table.
double simpson(const Table& e, int step, int y, int z, int c) {
  const int n = (e.width() - 1) / step;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double mu = double(i) / n, w = (i == 0 || i == n) ? 1 : i % 2 ? 4 : 2;
    sum += w * 2 * mu * e.at(i * step, y, z, c);
  }
  return sum / (3.0 * n);
}

TEST(GlassEavg, EqualsAnOuterIntegrationOfTheGlassTable) {
  // Simpson over the mu nodes of a fine glass table; its own error is measured by halving the
  // step (E has a mu ln mu term at mu = 0, and the Beta form of E_T a 1 / ln(1 / mu) one, which
  // halving does not measure well: at least 1e-7).
  const int n = 129;
  {  // leaving (eta < 1): the harder side, with the kink at c_crit
    const GlassSide side = GlassSide::leave;
    Job g = glass_spec("glass", {n, 2, 2}, 1.33, 1.6);
    g.side = side;
    Job a = glass_spec("glass_eavg", {2, 2}, 1.33, 1.6);
    a.side = side;
    // Both at level "fine" (error ~1e-8, well below Simpson's ~1e-6): half the cost of the
    // production level, and still a table off by more than Simpson's error fails.
    g.quadrature_level = a.quadrature_level = Level::fine;
    const Table e = bake(g), avg = bake(a);
    for (int z = 0; z < 2; ++z) {
      for (int y = 1; y < 2; ++y) {  // alpha = 1 (alpha = 0: F(mu) has its kink at c_crit; cost keeps it to one)
        for (int c = 0; c < 3; ++c) {
          const double fine = simpson(e, 1, y, z, c), coarse = simpson(e, 2, y, z, c);
          EXPECT_NEAR(avg.at(y, z, c), fine, std::max(2 * std::abs(fine - coarse), 1e-7))
              << "alpha row " << y << " IOR " << z << " channel " << c << " Simpson step change " << fine - coarse;
        }
      }
    }
    EXPECT_LT(avg.max_error(), 5e-7);
  }
}

}  // namespace
}  // namespace brdfbake
