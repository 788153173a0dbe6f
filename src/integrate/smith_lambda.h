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
// the first panel is mapped by theta - theta_k ~ y^2, which makes the integrand analytic in y.
// The variable follows the NDF's width, as in the half-vector quadrature: t = tan(theta) / alpha
// below t = e^-3, s = ln t up to s = max(s_k, 0) + 4, then theta itself up to pi/2, where the
// integrand is smooth in theta. Panels are graded geometrically (ratio 2) away from the kink,
// down to the distance of the mirror singularity at theta = -theta_k. A Gaussian tail (Beckmann)
// ends the rule where D has fallen by e^-45 from the start of the s range.
//
// Each node carries the sine and cosine of theta - theta_k, algebraic from the tangents in the t
// and s ranges; A + B follows by angle addition, so a node costs one expm1 (or one sincos in the
// theta range), one atan and, for Beckmann, one exp, all from integrate/fixed_math.h in loops that
// vectorise. Two Gauss-Legendre orders on the same panels give the value and its error estimate.
#pragma once

#include <functional>
#include <vector>

#include "integrate/gauss_legendre.h"
#include "integrate/estimate.h"
#include "brdfbake/integrate/level.h"

namespace brdfbake {

/// Nodes per panel for the value (high) and the error estimate (low).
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

/// Nodes of the rule of `n` points per panel for the Lambda integral at mu in (0, 1).
std::vector<LambdaNode> lambda_nodes(double mu, const IsotropicNdf& ndf, int n);

/// Lambda(mu) of `ndf` and its error estimate. Lambda(1) = 0; at mu = 0 Lambda is infinite and
/// the caller must not ask.
Estimate<1> lambda_numeric(const IsotropicNdf& ndf, double mu, LambdaOrder order = {});

/// mu Lambda(mu) of the Charlie sheen NDF of roughness r (physics/charlie.h), which has no closed
/// form, by Gauss-Legendre panels graded towards its horizon lobe at the two orders of `order`.
Estimate<1> charlie_mu_lambda(double mu, double r, const LambdaOrder& order);

/// The orders of the numeric Lambda at each level (max estimate over the 64 x 64 GGX g1 table:
/// 8/5 7.5e-6, 10/7 5.2e-8, 12/9 3.3e-10, 16/12 3.9e-11, 24/20 3.2e-13).
inline constexpr PerLevel<LambdaOrder> lambda_orders{{8, 5}, {10, 7}, {10, 7}, {12, 9}, {16, 12}, {24, 20}};

}  // namespace brdfbake
