// SPDX-License-Identifier: MIT
// F_avg against the oracles, the reciprocity of dielectric Fresnel and Schlick's closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/oracles.h"
#include "bake_support.h"
#include "physics/fresnel.h"

namespace brdfbake {
namespace {

/// An favg table of n entries on the node grid over IOR [lo, hi] (or F0 over [0, 1] for
/// Schlick), as the recipe fills spec.ior.
Job favg_spec(FresnelModel fresnel, int n, double lo = 0, double hi = 1, Mapping mapping = Mapping::linear) {
  Job s = test::node_spec("favg", {n});
  s.fresnel = fresnel;
  s.ior = fresnel == FresnelModel::schlick ? Axis{"F0", "F0", Mapping::linear, Grid::node, n}
                                           : ior_axis(n, Grid::node, mapping, lo, hi);
  return s;
}

/// F_avg at eta and at 1 / eta, from one two-entry table.
std::pair<double, double> favg_pair(double eta, std::optional<Level> level = {}) {
  Job s = favg_spec(FresnelModel::dielectric, 2, 1 / eta, eta);
  s.quadrature_level = level;
  const Table t = bake(s);
  return {t.at(1, 0, 0), t.at(0, 0, 0)};
}

/// The eta an oracle row names: "(eta=1.5)"; 0.666667 stands for 1 / 1.5.
double oracle_eta(const std::string& quantity) {
  const double eta = std::stod(quantity.substr(quantity.find("eta=") + 4));
  return std::abs(eta - 1 / 1.5) < 1e-6 ? 1 / 1.5 : eta;
}

TEST(Favg, DielectricOracles) {
  const auto rows = test::oracles_where("Favg_dielectric", "Fresnel");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& o : rows) {
    const double eta = oracle_eta(o.quantity);
    const double value = favg_pair(eta).first;
    EXPECT_NEAR(value, o.value, 1e-7) << o.quantity;
    EXPECT_NEAR(value, o.value, 2e-14) << o.quantity;  // what the rule reaches
  }
}

TEST(Favg, DraftEstimateCoversItsError) {
  // eta = 1 / 1.5 crosses the kink of total internal reflection: the split rule, at its cheapest.
  const double eta = 1 / 1.5, truth = test::oracles_where("Favg_dielectric = 2 Int F mu dmu (eta=0.666667)", "Fresnel")[0].value;
  Job s = favg_spec(FresnelModel::dielectric, 2, eta, 1.5);
  s.quadrature_level = Level::draft;
  const Table t = bake(s);
  EXPECT_LE(std::abs(t.at(0, 0, 0) - truth), t.error[0]);
  EXPECT_LT(t.error[0], 1e-6);
}

TEST(Favg, Reciprocity) {
  // 1 - F_avg(eta) = eta^2 (1 - F_avg(1 / eta)): energy conservation and reciprocity of the
  // interface. Computed by different rules: in mu for eta > 1, split at the TIR kink below 1.
  for (double eta : {1.0000001, 1.001, 1.05, 1.2, 1.33, 1.5, 1.8, 2.2, 2.6, 3.0}) {
    const auto [at_eta, at_inverse] = favg_pair(eta);
    EXPECT_NEAR(1 - at_eta, eta * eta * (1 - at_inverse), 1e-13) << "eta " << eta;
  }
}

TEST(Favg, DielectricTableBoundsAndAxis) {
  const Table t = bake(favg_spec(FresnelModel::dielectric, 65, 1.0 / 3, 3));
  EXPECT_EQ(t.kind, "favg");
  EXPECT_EQ(t.axes[0].name, "IOR");
  EXPECT_EQ(t.axes[0].parameter, "eta");
  EXPECT_EQ(t.width(), 65);
  EXPECT_EQ(t.attribute("fresnel"), "dielectric");
  EXPECT_NE(t.attribute("method").find("critical cosine"), std::string::npos);
  EXPECT_LT(t.max_error(), 1e-13);
  for (int i = 0; i < 65; ++i) {
    EXPECT_NEAR(t.axes[0].parameter_at(i), 1.0 / 3 + (3 - 1.0 / 3) * i / 64, 1e-15);
    EXPECT_GE(t.at(i, 0, 0), 0);
    EXPECT_LE(t.at(i, 0, 0), 1);
    // F_avg falls towards eta = 1 (where it is 0) from both sides.
    const double eta = t.axes[0].parameter_at(i);
    if (i > 0 && eta <= 1) EXPECT_LT(t.at(i, 0, 0), t.at(i - 1, 0, 0));
    if (i > 0 && t.axes[0].parameter_at(i - 1) >= 1) EXPECT_GT(t.at(i, 0, 0), t.at(i - 1, 0, 0));
  }
  // Total internal reflection: F_avg(eta < 1) >= 1 - eta^2, the share below the critical cosine.
  EXPECT_GT(t.at(0, 0, 0), 1 - 1.0 / 9);
}

TEST(Favg, F0SqrtAxis) {
  // g = sqrt((eta - 1) / (eta + 1)) over [1, 9]: g(9)^2 = 0.8, so the middle node is g^2 = 0.2,
  // eta = 1.2 / 0.8 = 1.5.
  const Table t = bake(favg_spec(FresnelModel::dielectric, 3, 1, 9, Mapping::f0_sqrt));
  EXPECT_EQ(t.axes[0].mapping, Mapping::f0_sqrt);
  EXPECT_NEAR(t.axes[0].parameter_at(1), 1.5, 1e-14);
  EXPECT_NEAR(t.at(0, 0, 0), 0, 1e-15);  // eta = 1: no interface
  EXPECT_NEAR(t.at(1, 0, 0), test::oracles_where("Favg_dielectric = 2 Int F mu dmu (eta=1.5)", "Fresnel")[0].value, 1e-13);
}

TEST(Favg, SchlickClosedFormAndOracles) {
  // F0 = i / 50: 0.04, 0.5 and 1 are nodes.
  const Table t = bake(favg_spec(FresnelModel::schlick, 51));
  EXPECT_EQ(t.axes[0].name, "F0");
  EXPECT_EQ(t.attribute("fresnel"), "schlick");
  EXPECT_LT(t.max_error(), 1e-14);
  EXPECT_LT(std::stod(t.attribute("closed_form_max_deviation")), 1e-15);
  for (int i = 0; i < 51; ++i) {
    const double f0 = i / 50.0;
    EXPECT_NEAR(t.at(i, 0, 0), (20 * f0 + 1) / 21, 1e-15) << "F0 " << f0;
    EXPECT_GE(t.at(i, 0, 0), 0);
    EXPECT_LE(t.at(i, 0, 0), 1 + 1e-15);
  }
  const auto rows = test::oracles_where("Favg Schlick", "Schlick");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& o : rows) {
    const double f0 = std::stod(o.quantity.substr(o.quantity.find("F0=") + 3));
    EXPECT_NEAR(t.at(static_cast<int>(std::lround(f0 * 50)), 0, 0), o.value, 1e-14) << o.quantity;
  }
}

TEST(Favg, FresnelFromBothCosines) {
  // At the oracle's critical cosine of eta = 1 / 1.5 the transmitted cosine is 0: F = 1, and just
  // above it F is below 1 but continuous with it (1 - F ~ sqrt(mu - mu_c)).
  const auto o = test::oracles_where("crit cos for TIR", "Fresnel");
  ASSERT_EQ(o.size(), 1u);
  const double eta = 1 / 1.5, mu_c = o[0].value;
  EXPECT_NEAR(fresnel::dielectric_from_cosines(mu_c, 0, eta), 1, 1e-15);
  const double above = fresnel::dielectric(mu_c + 1e-12, eta);
  EXPECT_LT(above, 1);
  EXPECT_GT(above, 1 - 1e-4);
  // Both forms agree away from the kink (oracle row at cos_i = 0.8).
  const double t = std::sqrt(1 - (1 - 0.64) / (eta * eta));
  EXPECT_NEAR(fresnel::dielectric_from_cosines(0.8, t, eta), 0.114141100221354, 1e-15);
}

}  // namespace
}  // namespace brdfbake
