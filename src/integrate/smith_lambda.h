// SPDX-License-Identifier: MIT
// Smith Lambda of any isotropic NDF, computed from the projected-area constraint.
//
// Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2),
// eq. 22 and section 5: for a normalised NDF, the Smith masking function G1 = 1 / (1 + Lambda)
// satisfies the projected-area constraint if and only if
//
//   Lambda(o) = (1 / mu_o) integral over the hemisphere of <-o.m>_+ D(m) dm,
//
// the projected area of the back-facing microfacets. The phi integral has a closed form
// (../shared/docs/math.md, section 1): with A = sin(theta_o) sin(theta_m), B = cos(theta_o) cos(theta_m),
//
//   g(theta_m) = 2 (sqrt(A^2 - B^2) - B acos(B / A))  for A > B, else 0,
//   Lambda = (1 / mu) integral_{theta_k}^{pi/2} D(theta_m) g(theta_m) sin(theta_m) d theta_m,
//
// with the kink theta_k = pi/2 - theta_o where A = B. Near the kink g ~ (theta - theta_k)^{3/2};
// the kink's panel is mapped by theta - theta_k ~ y^2, which makes the integrand analytic in y.
// The variable follows the NDF's width, as in the half-vector quadrature: t = tan(theta) / alpha
// below t = e^-3 (or 2 t_k), s = ln t up to s = max(s_k, 0) + 4, then theta itself up to pi/2,
// where the integrand is smooth in theta. In t the kink's panel is [t_k, 2 t_k], as wide as its
// distance to the mirror singularity at theta = -theta_k; in s it is 1/8 wide. The panels after
// it are graded geometrically (ratio 2, the first as wide as the kink's), so that the kink is
// at least a panel's width away from each (Bernstein parameter >= 5.8), up to 1/2 in s (GGX's
// poles at s = +-i pi/2). A Gaussian tail (Beckmann) also keeps every panel to a rise of t^2 by
// 4 (1 for the kink's), and ends the rule where D has fallen by e^-45 from the start of the s range.
//
// Each node carries the sine and cosine of theta - theta_k, algebraic from the tangents in the t
// and s ranges; A + B follows by angle addition, so a node costs one expm1 (or one sincos in the
// theta range), one atan and, for Beckmann, one exp, all from integrate/fixed_math.h in loops that
// vectorise.
//
// The error estimate comes from the value rule's own nodes, panel by panel (one pass): two null
// rules, w P_{n-1} and w P_{n-2} on the n Gauss nodes (Berntsen & Espelid 1991), measure the
// Legendre coefficients a_{n-1} and a_{n-2}; the Gauss error is set by a_{2n}, which for
// coefficients falling like rho^-k is rho^-(n + 1) times them. Each panel's rho is its own: the
// Bernstein ellipse parameter (Trefethen 2013, ATAP ch. 8) of the integrand's nearest known
// singularity in the panel's variable (the kink's branch point, its mirror, cos(theta) = 0, GGX's
// poles; in y for the squeezed panel), and for Beckmann's exp(-t^2), entire, the rate at which its
// coefficients fall between a_n and a_2n. Rounding is added. Measured on the default 64 x 64
// tables at every level (bench/g1_bench.cpp): every texel bounded, the max estimate 1.7 to 4.8
// times the max true error. The two-order estimate (|n_high - n_low| per panel), which bounds any
// NDF but loosely, remains for the Charlie NDF and any other.
#pragma once

#include <functional>
#include <vector>

#include "integrate/gauss_legendre.h"
#include "integrate/estimate.h"
#include "brdfbake/integrate/level.h"

namespace brdfbake {

/// Nodes per panel for the value (high) and the error estimate (low). n_low = 0: the estimate
/// comes from the n_high-point rule's own nodes (null rules and each panel's Bernstein ellipse).
struct LambdaOrder {
  int n_high = 16;
  int n_low = 12;
};

/// An isotropic NDF as the Lambda integrator sees it: D as a function of tan^2(theta_m) (exact
/// near theta_m = 0, where cos_m cannot resolve sin^2), its width alpha (the scale of
/// tan(theta_m)), and whether its tail falls like a Gaussian in t = tan / alpha (Beckmann), over
/// a length 1 / (2t), rather than like a power of t (GGX).
struct IsotropicNdf {
  std::function<double(double tan2)> D;
  double alpha;
  bool gaussian_tail;
  /// D's closed form, when it is GGX's or Beckmann's: then it is inlined into a vectorised loop
  /// (Beckmann's with fixed_math's exp) instead of called through D.
  enum class Shape { other, ggx, beckmann } shape = Shape::other;
};

/// One node of the Lambda integral: tan(theta_m), the sine and cosine of theta_m - theta_k
/// (exact), and the weight of the node in d theta_m.
struct LambdaNode {
  double tan_theta;
  double sin_above, cos_above;
  double weight;
};

/// Nodes of the rule of `n` points per panel for the Lambda integral at mu in (0, 1), panel by
/// panel; with `rho`, each panel's Bernstein ellipse parameter (the nearest singularity of the
/// integrand in its variable, in y for the squeezed panel; Beckmann's Gaussian as the rate of its
/// coefficients' fall between the n-th and the 2n-th) is appended to it.
std::vector<LambdaNode> lambda_nodes(double mu, const IsotropicNdf& ndf, int n, std::vector<double>* rho = nullptr);

/// Lambda(mu) of `ndf` and its error estimate. Lambda(1) = 0; at mu = 0 Lambda is infinite and
/// the caller must not ask. The embedded estimate (n_low = 0) is calibrated for GGX at n >= 5 and
/// Beckmann at n >= 10 (lambda_panel_nodes_*); the two-order one bounds any NDF, loosely.
Estimate<1> lambda_numeric(const IsotropicNdf& ndf, double mu, LambdaOrder order = {});

/// mu Lambda(mu) of the Charlie sheen NDF of roughness r (physics/charlie.h), which has no closed
/// form, by Gauss-Legendre panels graded towards its horizon lobe at the two orders of `order`.
Estimate<1> charlie_mu_lambda(double mu, double r, const LambdaOrder& order);

/// The orders of Charlie's Lambda (charlie_mu_lambda) at each level, which sheen shares.
inline constexpr PerLevel<LambdaOrder> lambda_orders{{8, 5}, {10, 7}, {10, 7}, {12, 9}, {16, 12}, {24, 20}};

/// Nodes per panel of the GGX and Beckmann Lambda at each level, with the embedded estimate (max
/// estimate over the 64 x 64 GGX table: 6.6e-9, 1.0e-10, 2.4e-12, then the rounding, 1e-13).
/// Beckmann's starts at 10, where its estimate bounds every texel of the 64 x 64 table against
/// the closed form in long double (at 9 it misses 98 texels by up to 1.6x, at errors ~1e-14; its
/// error at 10, 1.4e-14, is already the rounding's).
inline constexpr PerLevel<int> lambda_panel_nodes_ggx{5, 6, 7, 8, 10, 12};
inline constexpr PerLevel<int> lambda_panel_nodes_beckmann{10, 11, 12, 13, 14, 16};

}  // namespace brdfbake
