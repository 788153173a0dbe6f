// SPDX-License-Identifier: MIT
// The integrands' masking forms, rewritten for one division per node, against the plain
// physics: G2(v, l) / mu_v from physics/microfacet.h.
#include "kinds/reflection.h"

#include <gtest/gtest.h>

#include <random>

namespace brdfbake {
namespace {

template <class Form>
void expect_form_matches(Distribution d, Masking m) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const double mu_v = unit(rng), mu_l = 1e-6 + unit(rng), alpha = 1e-4 + unit(rng) * (1 - 1e-4);
    const double plain = G2(d, m, mu_v, std::min(mu_l, 1.0), alpha) / mu_v;
    const reflection::Fraction<> f = Form(mu_v, alpha)(std::min(mu_l, 1.0));
    EXPECT_NEAR(f.num / f.den, plain, 1e-12 * plain) << name(m) << " mu_v " << mu_v << " mu_l " << mu_l;
  }
}

TEST(Reflection, MaskingFormsEqualTheirDefinitions) {
  expect_form_matches<reflection::GgxHeightCorrelated<>>(Distribution::ggx, Masking::height_correlated);
  expect_form_matches<reflection::GgxSeparable<>>(Distribution::ggx, Masking::separable);
  expect_form_matches<reflection::SchlickK<>>(Distribution::ggx, Masking::schlick_k);
  expect_form_matches<reflection::BeckmannHeightCorrelated<>>(Distribution::beckmann, Masking::height_correlated);
  expect_form_matches<reflection::BeckmannSeparable<>>(Distribution::beckmann, Masking::separable);
}

TEST(Reflection, MaskingFormsAreFiniteAtGrazingView) {
  // At mu_v = 0 the forms keep G2 / mu_v finite through mu Lambda: the height-correlated GGX form
  // is 2 / alpha there (mu Lambda(0) = alpha / 2).
  const reflection::Fraction<> f = reflection::GgxHeightCorrelated(0.0, 0.3)(0.4);
  EXPECT_NEAR(f.num / f.den, 2 / 0.3, 1e-15);
  const reflection::Fraction<> s = reflection::SchlickK(0.0, 0.3)(0.4);
  EXPECT_NEAR(s.num / s.den, G1_schlick_k(0.4, 0.3) / 0.15, 1e-15);
}

}  // namespace
}  // namespace brdfbake
