// SPDX-License-Identifier: MIT
// The sheen albedo E(mu, r) integrated from the vectors, for the tests and the kernel benchmark:
// tanh-sinh (tests/support/tanh_sinh.h) over (mu_l, phi_l), D(h) from h = (v + l) / |v + l|, the
// viewer's V as glTF-Sample-Viewer writes it. It shares with the baker only charlie.h's D and
// fit and the Charlie Lambda (smith_lambda.h, checked against the oracles and the closed form
// at r = 1/2 in the tests).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "integrate/smith_lambda.h"
#include "physics/charlie.h"
#include "brdfbake/tables/job.h"
#include "tanh_sinh.h"

namespace brdfbake::test {

/// The table's Charlie Lambda (checked against the oracles, the closed form at r = 1/2 and the
/// generic rule in G1Table.CharlieIsTheNumericLambda): fast enough for the 2-D references.
inline double lambda_fast(double mu, double r) { return charlie_mu_lambda(mu, r, {12, 9}).value[0] / mu; }

/// D(h) at l = (mu_l, phi) from the vectors: h = (v + l) / |v + l|.
inline double D_between(double mu, double mu_l, double phi, double r) {
  const double s = std::sqrt(1 - mu * mu), s_l = std::sqrt(1 - mu_l * mu_l);
  const double hx = s + s_l * std::cos(phi), hy = s_l * std::sin(phi), hz = mu + mu_l;
  return charlie::D(hz / std::sqrt(hx * hx + hy * hy + hz * hz), r);
}

/// glTF-Sample-Viewer's V_Sheen (source/Renderer/shaders/brdf.glsl), in double, with alphaG = r:
/// clamp(1 / ((1 + lambdaSheen(NdotV) + lambdaSheen(NdotL)) (4 NdotV NdotL)), 0, 1).
inline double v_sheen_viewer(double mu, double mu_l, double r) {
  const double v = 1 / ((1 + charlie::Lambda_fit(mu, r) + charlie::Lambda_fit(mu_l, r)) * (4 * mu * mu_l));
  return std::clamp(v, 0.0, 1.0);
}

/// f / D times n.l for the visibility; `lv` = Lambda(v). `clamp`: the viewer's V (gltf_fit).
inline double visibility_weight(SheenVisibility vis, double mu, double mu_l, double r, double lv, bool clamp = true) {
  if (vis == SheenVisibility::ashikhmin) return mu_l / (4 * (mu_l + mu - mu_l * mu));
  if (vis == SheenVisibility::gltf_fit && clamp) return v_sheen_viewer(mu, mu_l, r) * mu_l;
  const double ll = vis == SheenVisibility::smith ? lambda_fast(mu_l, r) : charlie::Lambda_fit(mu_l, r);
  return 1 / ((1 + lv + ll) * 4 * mu);
}

/// The n.l in (0, 1) where the viewer's unclamped V crosses 1, the kinks of its clamped integrand
/// (breakpoints of the reference's rule): scanned from 2^-40 to 1 in steps of 2^(1/256) (the fit's
/// finite Lambda(0) puts one near n.l ~ 1e-8, and at some views a pair 20% apart, near n.l ~
/// 8e-5 at mu = 0.28, r = 0.71) and in 4096 equal steps, and bisected.
inline std::vector<double> viewer_clamp_edges(double mu, double r) {
  auto excess = [&](double x) { return (1 + charlie::Lambda_fit(mu, r) + charlie::Lambda_fit(x, r)) * 4 * mu * x - 1; };
  std::vector<double> scan;
  for (int i = 0; i < 40 * 256; ++i) scan.push_back(std::exp2(-40 + i / 256.0));
  for (int i = 1; i <= 4096; ++i) scan.push_back(i / 4096.0);
  std::sort(scan.begin(), scan.end());
  std::vector<double> edges;
  for (size_t i = 0; i + 1 < scan.size(); ++i) {
    double a = scan[i], b = scan[i + 1];
    const bool below = excess(a) < 0;
    if (below == (excess(b) < 0)) continue;
    for (int k = 0; k < 200 && b - a > 1e-16 * b; ++k) ((excess((a + b) / 2) < 0) == below ? a : b) = (a + b) / 2;
    edges.push_back((a + b) / 2);
  }
  return edges;
}

/// E by tanh-sinh in mu_l (breakpoints at 0.5, at mu, refined towards both, and where the viewer's
/// V reaches 1) and in phi (refined towards pi, where h passes the normal when mu_l = mu).
inline double reference_E(SheenVisibility vis, double mu, double r, bool clamp = true) {
  const double lv = vis == SheenVisibility::smith ? lambda_fast(mu, r) : charlie::Lambda_fit(mu, r);
  std::vector<double> at{0.0, mu, 0.5, 1.0};
  if (vis == SheenVisibility::gltf_fit && clamp) {
    for (double x : viewer_clamp_edges(mu, r)) at.push_back(x);
  }
  std::sort(at.begin(), at.end());
  const auto mu_breaks = breakpoints(0, 1, at, 1e-3);
  const auto phi_breaks = breakpoints(0, pi, {pi}, 1e-4);
  return integrate(
      [&](double mu_l) {
        const double w = visibility_weight(vis, mu, mu_l, r, lv, clamp);
        return 2 * w * integrate([&](double phi) { return D_between(mu, mu_l, phi, r); }, phi_breaks, 3);
      },
      mu_breaks, 3);
}

}  // namespace brdfbake::test
