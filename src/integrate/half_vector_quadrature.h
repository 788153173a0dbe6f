// SPDX-License-Identifier: MIT
// Deterministic quadrature of reflection integrals over the half vector, for isotropic NDFs.
//
// For a view direction v at mu = n.v, the directional integrals the tables need have the form
//
//   I = integral over h with n.l > 0 of  D(h) (n.h) * K(h) dw_h,     l = 2 (v.h) h - v,
//
// where K is the table's integrand divided by the NDF: for the albedo E with F = 1,
// K = G2(v, l) (v.h) / (mu (n.h)) (reflection Jacobian dw_l = 4 (v.h) dw_h, Walter 2007 eq. 14).
//
// The variables (../shared/docs/quadrature.md):
//   1. h in polar angles (theta_h, phi) about n; phi in [0, pi] by the mirror symmetry (x2).
//   2. u = tan(theta_h), t = u / alpha, s = ln t: D (n.h) dw_h = p(s) ds dphi with the NDF's radial
//      profile p (GGX: t^2 / (pi (1 + t^2)^2)), whose peak has unit width in s for every alpha.
//   3. For each phi the valid region n.l > 0 is exactly u < u_max = T cos(phi) + sqrt(1 + T^2
//      cos^2(phi)), T = tan(theta_v), so no kink lies inside a panel. Near that edge
//      n.l = mu (u_max - u)(u + 1/u_max) cos^2(theta_h) is evaluated in this factored form, with
//      1 - u/u_max = 1 - e^{-delta} tabulated through expm1, so it is exact to the last bit.
//   4. Panels are laid out in delta = ln(u_max / u), the distance below the edge, so every node's
//      geometry is independent of alpha and is computed once per (mu, phi) and reused by every row
//      of the column: [0, W] graded geometrically (ratio 2) towards the edge down to the width
//      alpha / mu of the layer where n.l ~ alpha and G2 switches on; then panels of width W down to
//      s = -1; then a plain rule in u on [0, u_b], where the integrand is smooth and vanishes.
//      Where u_max is infinite (mu = 0) there is no edge, and above the integrand's features a
//      plain rule in 1 / u replaces the panels, up to u = infinity.
//   5. In phi, u_max(phi) has branch points at pi/2 +- i asinh(1 / T), which come close to the real
//      axis at grazing view. The substitution T cos(phi) = sinh(A cos(theta)), A = asinh(T), turns
//      u_max into e^{A cos(theta)}, an entire function, and the integral over phi into an even,
//      periodic, analytic function of theta, for which the trapezoid rule converges geometrically
//      (Trefethen & Weideman 2014, SIAM Review 56(3), sec. 3). Its nearest singularities are
//      where ln(u_max) = A cos(theta) meets those of the profile in s (GGX: poles at
//      ln(alpha) +- i pi/2), nearest at alpha = 1: Im(theta) = asinh(pi / (2 A)), which is
//      ~ pi / (2 ln(2 / mu)) as mu -> 0, so the step count grows only like ln(1 / mu);
//      Gauss-Legendre panels in phi graded towards pi/2 need 2.5 to 4 times the nodes. At
//      mu = 0 only phi < pi/2 is visible and u_max is infinite: Gauss-Legendre panels graded
//      towards pi/2, where n.l vanishes.
//   6. A profile analytic in a narrower strip (Beckmann: |Im s| < pi/4) gets narrower panels in s
//      (width W / Profile::s_divisor) and more steps in theta (Profile::phi_strip).
//
// The error estimate comes from the value rule's own nodes (one pass; a texel's nodes are
// evaluated once):
//   - in theta, the trapezoid rule of M steps nests the one of M / 2 (its even nodes, Trefethen &
//     Weideman 2014, sec. 3), whose sum is free; |Q_M - Q_{M/2}| is the error of Q_{M/2}, and
//     Q_M's is that times exp(-M d) for a singularity at distance d (the error of M steps falls
//     like exp(-2 M d)), twice that (single texels fall short of the modelled rate).
//     Where d is capped (mu -> 1) the integrand's own features set the rate, measured at no less
//     than 0.75 of the cap on the DFG table (its B channel), and at the cap itself for GGX's E
//     (Integrand::capped_rate); towards grazing view height-correlated GGX converges faster than
//     d (Integrand::grazing_rate_slope). The check rule has at least 5 steps where d is not
//     capped: with 4 it is not yet converging at its asymptotic rate (mu 0.66 to 0.78 missed by
//     up to 50x).
//   - in s, two null rules per panel, w P_{n-1} and w P_{n-2} on the n Gauss nodes (Berntsen &
//     Espelid 1991), measure the Legendre coefficients a_{n-1}, a_{n-2}; for coefficients
//     falling like rho^-k the Gauss error, set by a_{2n}, is rho^-(n + 1) a_{n-1} or
//     rho^-(n + 2) a_{n-2}, the larger: rho = 5 on panels W = 0.9 wide, below every rate
//     measured on the DFG and E tables (5.4 to 7; rho = 3 below 7 nodes), and for other widths
//     scaled with the panel's Bernstein ellipse to the power 0.7 (W = 1.2: 4.13, below the 4.5
//     measured there with 8 nodes).
//     An integrand that is smooth but not analytic on some panels (Beckmann's Smith Lambda at
//     l = n: kinds/reflection.h) has coefficients falling like exp(-c sqrt(k)), sub-geometrically;
//     it states c (Integrand::null_sqrt_rate) and the model takes a_{2n} / a_{n-1} =
//     exp(-c (sqrt(2n) - sqrt(n - 1))) (NullModel).
//     They run at the check rule's phi nodes only (half the cost), |.| taken per phi node so
//     that phi nodes do not cancel, weighted x2.
//   - the channels share the nodes: each channel's estimate is the largest quadrature error of
//     the texel's channels (B, small where mu -> 1, converges no faster than A), plus the
//     content of ungraded G2 layers and rounding.
// Measured on the default tables at every level of the ladder (tests/tables/dfg_estimate_test.cpp;
// eavg_estimate_test.cpp for E_avg over these E), every texel's estimate bounds its true error,
// and the table's largest estimate is within 10x of its largest true error (DFG 128 x 128: 2.8
// to 6.9; E 32 x 32: 3.0 to 6.9; Beckmann with its Lambda, DFG 48 x 48 and E 32 x 32: 4.0 to
// 8.7). The model holds at the ladder's orders (in double, n_s >= 7
// on panels 0.9 wide with n_phi >= 12, or 8 on panels 1.2 wide with n_phi 11 and
// n_phi_grazing_slope 0.6); at lower orders the check rule of M / 2 steps is not yet converging
// at its asymptotic rate. Each texel sums its nodes in a fixed order into `lanes` partial sums,
// so its bits do not depend on the vector width, the thread count or which texels share a
// column.
//
// Speed against accuracy: quadrature_levels() lists rules from the cheapest to the most accurate.
// The kernel is bound by the throughput of one square root and one division per node, which float
// doubles and more (twice the lanes per vector, faster units), so the cheap levels evaluate the
// integrand in float (QuadratureOrder::single_precision): nodes computed in double and rounded,
// products w f summed in double. Their rounding, a few float ulps of the value, is systematic (the
// texel's constants, pi) more than random, and goes to the error estimate.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <span>
#include <type_traits>
#include <vector>

#include "integrate/estimate.h"
#include "brdfbake/integrate/level.h"
#include "integrate/gauss_legendre.h"
#include "brdfbake/physics/constants.h"

namespace brdfbake {

/// The alpha-independent geometry of one half-vector node, exact at the horizon (computed in
/// double; rounded once for the float kernel).
template <class Real>
struct BasicHalfVectorNode {
  Real u2;          ///< tan^2(theta_h)
  Real nl;          ///< n.l = 2 (v.h)(n.h) - mu >= 0
  Real vh_over_nh;  ///< (v.h) / (n.h) = sin(theta_v) cos(phi) tan(theta_h) + mu
  Real vh;          ///< v.h
};
using HalfVectorNode = BasicHalfVectorNode<double>;

/// GGX radial profile: D(h) (n.h) dw_h = p_s ds dphi = t^2 / (pi (1 + t^2)^2) ds dphi,
/// t = tan / alpha (Walter 2007 eq. 33 after the substitution), so that 2 pi integral p_s ds = 1.
struct GgxProfile {
  static double p_s(double t2) {
    const double q = 1 + t2;
    return inv_pi * t2 / (q * q);
  }
  /// Above u = e^{s_cap} (t >= u since alpha <= 1) the integral left is below 1e-17 for every
  /// integrand here: K grows at most like u / (mu Lambda_v) while p_s falls like 1 / t^2.
  static constexpr double s_cap = 38.0;
  /// p_s = 1 / (4 pi cosh^2(s)) is analytic for |Im s| < pi/2 (poles at +-i pi/2): the strip
  /// QuadratureOrder's panel width is made for, and the one that sets the phi steps.
  static constexpr int s_divisor = 1;
  static constexpr double phi_strip = pi / 2;
  /// The GGX integrands lose nothing in float but the rounding of each operation.
  static constexpr bool float_rows = true;
};

/// Beckmann radial profile: p_s = t^2 exp(-t^2) / pi (Walter 2007 eq. 25 in t = tan / alpha).
struct BeckmannProfile {
  static double p_s(double t2) { return inv_pi * t2 * std::exp(-t2); }
  static constexpr double s_cap = 2.0;  // t >= e^2: p_s < 1e-22
  /// p_s = e^{2s} exp(-e^{2s}) / pi is entire but bounded only for |Im s| < pi/4, half the GGX
  /// strip: panels half as wide. The trapezoid rule in phi converges as for a strip of about pi/6
  /// (measured; slowest at alpha ~ 1, where Smith's Lambda, which is not analytic at l = n,
  /// matters most).
  static constexpr int s_divisor = 2;
  static constexpr double phi_strip = pi / 6;
  /// The null rules' geometric rate (for masking analytic at l = n, Schlick-Smith's) is GGX's
  /// times this: at grazing view (mu ~ 0.01 to 0.03, alpha 0.6) the panels of `fine`'s rule
  /// converge 1.33x short of it (measured on the 48 x 48 DFG table).
  static constexpr double null_rho_scale = 0.93;
  /// Double only: Beckmann's Lambda, 1 - sqrt(pi) c e^{c^2} erfc(c), cancels in float (5 digits
  /// left at c = 8), and the exp per node takes most of float's speed away.
  static constexpr bool float_rows = false;
};

/// Panel layout and orders of the rule. Lower orders and coarser layouts give cheaper, less
/// accurate rules. The error estimate's model (header, "The error estimate") is validated at the
/// ladder's orders in double (at lower orders the check rule of n_phi / 2 steps is not yet
/// converging at its asymptotic rate, and the estimate may fall short) and, in float, where
/// rounding sets it. The defaults reach a true error of 7e-12 and an estimate of 3e-11 on the
/// DFG table.
struct QuadratureOrder {
  int n_s = 8;  ///< Gauss-Legendre nodes per panel in s
  /// Trapezoid intervals on theta in [0, pi] per unit of 1 / Im(theta) of the nearest
  /// singularity: the error falls like exp(-2 n_phi).
  int n_phi = 14;
  /// Intervals per unit saved per unit of A = asinh(tan(theta_v)) above 1.3 (mu < 0.6): towards
  /// grazing view the theta rule errs less at the same n_phi (on the DFG table at mu = 0.004, 28
  /// steps err by 3e-10, as 12 do at mu = 0.5, where n_phi = 12 asks for 50), so n_phi - this
  /// (A - 1.3) per unit do there. 0: n_phi everywhere.
  double n_phi_grazing_slope = 0;
  int n_grazing = 8;  ///< mu = 0 only: Gauss-Legendre nodes per graded phi panel
  int n_grazing_check = 6;  ///< mu = 0 only: the check rule's, on the same panels
  double panel_width = 0.9;  ///< W: width in s of the panels away from the edge
  double s_bottom = -1.0;    ///< the rule in u takes over below this s
  double layer_threshold = 1e-11;  ///< grade the G2 layer only if its content exceeds this
  /// Finest panel of that grading, in units of alpha / mu: GGX's G2 has its branch points at
  /// n.l ~ +-i alpha, but Schlick-Smith's G1 = x / (x (1 - k) + k) a pole at n.l = -alpha / 2.
  double layer_width = 0.5;
  /// Evaluate the integrand in float where it can be (an integrand offering `row<float>`, a
  /// profile with float_rows, and t^2 < 2^60 at every node of the texel; double elsewhere).
  bool single_precision = false;
};

/// How fast an integrand's theta rule converges, in units of the modelled strip distance d: where
/// d is capped (mu -> 1) the integrand's own features set the rate, `capped` times the cap (0.75:
/// the slowest measured on the DFG table, channel B at mu ~ 0.8); elsewhere
/// d (1 + grazing_slope max(0, A - 2.5)), A = asinh(tan(theta_v)), for an integrand measured to
/// converge faster than d towards grazing view.
struct ThetaRate {
  double capped = 0.75;
  double grazing_slope = 0;
};

/// A rule of the accuracy ladder.
struct QuadratureLevel {
  QuadratureOrder order;
  /// Its max error estimate over the 128 x 128 DFG table (height-correlated GGX, perceptual
  /// roughness, texel centres), as measured: a guide for choosing a level, not a bound for other
  /// tables, whose own estimates tell.
  double dfg_estimate;
};

/// The rule at each level of the ladder (integrate/level.h): cost falls as the estimate grows.
const PerLevel<QuadratureLevel>& quadrature_levels();

/// The half-vector rule of a level, built at its first use and shared by every table and thread
/// (its node tables are built per panel width at their own first use).
class HalfVectorQuadrature;
namespace half_vector_detail {
template <int N, int L>
struct BlockSums;
template <int N, int L>
struct NullSums;
}
const HalfVectorQuadrature& half_vector_rule(Level level);

/// An integrand provides `static constexpr int channels`, a `Profile` type (GgxProfile or
/// BeckmannProfile: p_s, s_cap, s_divisor, phi_strip, float_rows) and `row(mu, alpha)`, returning
/// a per-texel functor that maps a HalfVectorNode and t^2 = tan^2(theta_h) / alpha^2 to its N
/// channel values of p_s(t^2) K(h), the integrand per ds dphi (computing both factors together
/// saves a division per node). For the float kernel it may also provide `row<float>(mu, alpha)`,
/// the same functor on BasicHalfVectorNode<float> and float t^2, returning floats.
class HalfVectorQuadrature {
 public:
  explicit HalfVectorQuadrature(QuadratureOrder order = {});

  /// Integrates one column: out[j] for mu and alphas[j] (each alpha in (0, 1]).
  template <class Integrand, int N = Integrand::channels>
  void integrate_column(double mu, std::span<const double> alphas, const Integrand& integrand,
                        std::span<Estimate<N>> out) const;

  const QuadratureOrder& order() const { return order_; }
  /// The rate the null rules in s assume (header, "The error estimate").
  double null_rho() const { return null_rho_; }

  /// How a panel's null rules, which measure the Legendre coefficients a_{n-1} and a_{n-2} of
  /// the integrand on it, become the error of its n-point Gauss-Legendre rule (set by a_{2n}):
  /// factor * max(|a_{n-1}|, |a_{n-2}| / step) (header, "The error estimate").
  struct NullModel {
    double factor;
    double step;
  };
  /// The model for an integrand's panels (their width panel_width / Profile::s_divisor).
  template <class Integrand>
  NullModel null_model() const;

  /// Profiles may ask for panels in s up to this many times narrower than panel_width.
  static constexpr int max_divisor = 2;

  /// A texel's partial sums, in double, one per lane of a block of nodes and channel; a block is
  /// one 512-bit vector of the kernel's arithmetic: 8 doubles or 16 floats.
  template <class Real>
  static constexpr int lanes = 64 / sizeof(Real);
  static constexpr int max_lanes = lanes<float>;
  template <int N, int L>
  using Lanes = std::array<std::array<double, L>, N>;

 private:
  /// A phi node of the column: where the valid region ends and what it weighs.
  struct PhiNode {
    double weight;     ///< quadrature weight in phi, times 2 for the symmetry
    /// Which of the texel's two partial sums its nodes go to: 0 for the nodes of the check rule
    /// (every other step), 1 for the others; at mu = 0, 0 for the value rule, 1 for the check rule.
    int half;
    double sin_cos;    ///< sin(theta_v) cos(phi)
    double m_u;        ///< mu * u_max(phi), finite at mu = 0
    double inv_u_max;  ///< 1 / u_max(phi), 0 at mu = 0
    double u_top;      ///< top of the s range: u_max, or e^{s_cap} if u_max is larger
    double omb_top;    ///< 1 - u_top / u_max
    double ln_u_top;   ///< ln(u_top)
    bool open;         ///< u_max infinite (mu = 0): no edge, the integrand decays like 1 / u
  };
  /// The phi nodes at mu, into `nodes` (its storage reused), with their weights in the value
  /// rule and in the embedded check rules. Returns the modelled convergence factor of the value
  /// rule against its check rule, error(value) / error(check) = exp(-M d) for the trapezoid rule
  /// of M steps and strip distance d; 0 where the rules do not nest (mu = 0: the check rule is
  /// a second Gauss-Legendre rule, whose difference estimates its own error, and is not scaled).
  /// Where d is capped, the rate is `rate.capped` times the cap.
  double phi_nodes(double mu, double s_cap, double phi_strip, ThetaRate rate,
                   std::vector<PhiNode>& nodes) const;

  /// Node offsets below the top, shared by every column: u = u_top * e, 1 - u / u_max =
  /// omb_top + (1 - omb_top) * m, with e = exp(-delta), m = -expm1(-delta) (or, in the rule in u
  /// at the bottom, e = exp(-delta_b) y and m = 1 - e). Panels of n nodes, in storage order:
  ///   first[L], L = 0 .. max_levels: the panel [0, W 2^-L] at the edge;
  ///   the run graded[max_levels - 1], ..., graded[0], bulk[0], bulk[1], ..., where graded[k] is
  ///   [W 2^-(k+1), W 2^-k] and bulk[m] is [W (m + 1), W (m + 2)]: a texel graded to level L
  ///   with P W-wide panels uses one contiguous stretch of it;
  ///   bottom[K], K = 0 .. max_panels: the rule in u on [0, u_top exp(-(K + 1) W)];
  ///   top[K], K = 0 .. max_panels: where u_max is infinite, the rule in 1 / u on
  ///   [u_top exp(-(K + 1) W), infinity) (m unused);
  ///   `max_lanes` weight-0 copies of the last node.
  /// Besides the Gauss-Legendre weights w, each node holds its weights in two null rules of its
  /// panel, null1 = w P_{n-1} and null2 = w P_{n-2} (Legendre polynomials on the panel): they
  /// integrate polynomials of degree n - 3 and n - 4 exactly to 0 and measure the Legendre
  /// coefficients a_{n-1}, a_{n-2} of the integrand on the panel (Berntsen & Espelid 1991).
  struct NodeTable {
    std::vector<double> w, null1, null2, e, m;
    int n = 0;
    int first = 0, run = 0, bottom = 0, top = 0;
  };
  /// The table of one panel width W.
  struct SRules {
    double width = 0;
    int max_panels = 0;
    NodeTable table;
  };
  static SRules s_rules(double width, const QuadratureOrder& order);
  /// The table of width W / divisor, built at its first use, once for all threads: a bake builds
  /// only the widths its profiles ask for (each table is ~1M instructions to build).
  const SRules& s_rules_for(int divisor) const;
  /// The nodes' geometry at one phi node in the kernel's arithmetic (structure of arrays, same
  /// indices as NodeTable; `w` includes the phi weight). Each filled stretch runs `max_lanes`
  /// nodes past what any texel uses, so that a block's last lanes always read finite values.
  template <class Real>
  struct NodeArrays {
    std::vector<Real> w, null1, null2, u2, nl, vh_over_nh, vh;
  };
  void build_nodes(double mu, const PhiNode& p, const NodeTable& t, int levels, int panels,
                   int tops, NodeArrays<double>& nodes) const;
  void build_nodes(double mu, const PhiNode& p, const NodeTable& t, int levels, int panels,
                   int tops, NodeArrays<float>& nodes) const;

  /// Which segments one texel uses at one phi node.
  struct Layout {
    int levels = 0;      ///< grading depth of [0, W] towards the edge (0: one panel)
    int top = -1;        ///< top[top] instead of the panel at the edge, or -1
    int panels = 0;      ///< W-wide panels below the edge (from bulk[top] on with a top rule)
    double skipped = 0;  ///< bound on the content of an ungraded G2 layer (goes to the error)
  };
  /// The per-row part of the layout, computed once per column.
  struct RowScale {
    double alpha;
    double ln_alpha;
    int levels;  ///< grading depth if the layer is graded: ceil(log2(W mu / alpha)), or 0
  };
  RowScale row_scale(double mu, double alpha, const SRules& s) const;
  template <class Profile>
  Layout layout(double mu, const RowScale& r, const PhiNode& p, const SRules& s) const;

  /// Whether texel (mu, alpha) may use the float kernel: every node's t^2 below 2^60, so that
  /// (1 + t^2)^2 stays finite in float.
  static bool float_safe(double mu, double alpha, double s_cap);
  /// integrate_rows' working arrays, one set per thread and instantiation (thread_local), kept
  /// from column to column: a column allocates nothing once the first has sized them (a 1024^2
  /// table otherwise spends a third of its time in page faults on freshly allocated arrays).
  template <class Real, class Row, int N>
  struct RowsScratch {
    std::vector<Row> row;
    std::vector<Real> inv_a2;
    std::vector<RowScale> scale;
    std::vector<half_vector_detail::BlockSums<N, lanes<Real>>> acc;
    std::vector<double> skipped;
    std::vector<Layout> lay;
    std::vector<PhiNode> phi;
    NodeArrays<Real> nodes;
  };
  /// Adds |null rule| at one phi node to a texel's sums (no cancellation between phi nodes).
  template <int N, int L>
  static void add_null_rules(const half_vector_detail::NullSums<N, L>& null,
                             half_vector_detail::BlockSums<N, L>& sums);
  /// A texel's value and error estimate from its partial sums.
  template <class Real, int N, int L>
  Estimate<N> texel_estimate(const half_vector_detail::BlockSums<N, L>& acc, double skipped,
                             double theta_ratio, const NullModel& null) const;
  /// integrate_column with the integrand evaluated in Real.
  template <class Real, class Integrand, int N>
  void integrate_rows(double mu, std::span<const double> alphas, const Integrand& integrand,
                      std::span<Estimate<N>> out) const;

  QuadratureOrder order_;
  /// rho and rho^-(n + 1) for the n-point rule in s (header, "The error estimate").
  double null_rho_ = 0, null_factor_ = 0;
  struct LazySRules {
    std::once_flag built;
    SRules rules;
  };
  mutable std::array<LazySRules, max_divisor> s_rules_;  ///< widths W, W / 2, ...
  std::array<Rule1D, 2> grazing_rule_;
  static constexpr int max_levels = 40;
};

// ---------------------------------------------------------------------------------------------
// Implementation of the templates.

template <class Profile>
HalfVectorQuadrature::Layout HalfVectorQuadrature::layout(double mu, const RowScale& r,
                                                          const PhiNode& p,
                                                          const SRules& s) const {
  const double W = s.width;
  Layout l;
  // The G2 layer below the edge is alpha / mu wide in s. Left ungraded it costs about its own
  // content, p_s * K * width with K <= (u + 1) / mu: grade only where that could be seen, and
  // count it in the error estimate where it is not.
  if (r.levels > 0 && p.omb_top == 0) {
    const double t2 = (p.u_top / r.alpha) * (p.u_top / r.alpha);
    const double content = Profile::p_s(t2) * (p.u_top + 1) / mu * (r.alpha / mu);
    if (content > order_.layer_threshold) {
      l.levels = r.levels;
    } else {
      l.skipped = content;
    }
  }
  // W-wide panels until s <= min(s_bottom, s_top - 2): the rule in u then sees a smooth integrand.
  const double s_top = p.ln_u_top - r.ln_alpha;
  const double depth = std::max(s_top - order_.s_bottom, 2.0) - W;
  l.panels = std::clamp(static_cast<int>(std::ceil(depth / W)), 0, s.max_panels);
  // Without an edge the integrand is analytic in 1 / u above its features: the profile's peak at
  // u ~ alpha, K's at u ~ 1 and, since n.l ~ 2 cos(phi) / u there, the layer n.l ~ alpha of
  // masking terms in n.l at u ~ 2 / alpha. One rule in 1 / u, from u_1 = 2 e^4 / alpha to
  // infinity, replaces the W-wide panels above u_1.
  if (p.open) {
    const double ln_u1 = 4 + std::log(2.0) - r.ln_alpha;
    l.top = std::min(static_cast<int>(std::floor((p.ln_u_top - ln_u1) / W)) - 1, l.panels - 1);
  }
  return l;
}

namespace half_vector_detail {

/// Whether an integrand offers the float kernel its functor.
template <class Integrand>
concept FloatRows = Integrand::Profile::float_rows && requires(const Integrand& f) {
  f.template row<float>(0.5, 0.5);
};

/// The theta rule's convergence rate as the integrand states it (measured on its tables), or the
/// defaults (ThetaRate): Integrand::capped_rate, Integrand::grazing_rate_slope.
template <class Integrand>
constexpr ThetaRate theta_rate() {
  ThetaRate r;
  if constexpr (requires { Integrand::capped_rate; }) r.capped = Integrand::capped_rate;
  if constexpr (requires { Integrand::grazing_rate_slope; }) r.grazing_slope = Integrand::grazing_rate_slope;
  return r;
}

/// The rate c of an integrand whose Legendre coefficients on a panel fall like exp(-c sqrt(k)),
/// as it states it (Integrand::null_sqrt_rate), or 0: they fall geometrically.
template <class Integrand>
constexpr double null_sqrt_rate() {
  if constexpr (requires { Integrand::null_sqrt_rate; }) return Integrand::null_sqrt_rate;
  return 0;
}

/// The per-texel functor of an integrand in the arithmetic Real.
template <class Real, class Integrand>
auto row_in(const Integrand& f, double mu, double alpha) {
  if constexpr (std::is_same_v<Real, double>) {
    return f.row(mu, alpha);
  } else {
    return f.template row<Real>(mu, alpha);
  }
}

/// The two null rules in s at one phi node.
template <int N, int L>
struct NullSums {
  HalfVectorQuadrature::Lanes<N, L> null1{}, null2{};
};

/// A texel's partial sums: the nodes of the check rule in theta and the others (value[0],
/// value[1]), and the sum over the check rule's phi nodes of |null rule| at each.
template <int N, int L>
struct BlockSums {
  std::array<HalfVectorQuadrature::Lanes<N, L>, 2> value{};
  std::array<double, N> null1{}, null2{};
};

/// Adds w * f over the block of L nodes from `b` to a texel's partial sums value[half] (lane l
/// into lane l) and, with `null`, null1 * f and null2 * f to the null rules'; with `partial`,
/// only the first `live` nodes count (the others, valid nodes past the texel's end, get weight
/// 0). Plain loads and a fixed-size lane loop: the compiler maps the lanes onto whatever vectors
/// the target has, with the same IEEE operations in every lane.
template <int N, int L, bool partial, bool null, class Real, class Row>
inline void add_block(const auto& nodes, int b, int live, const Row& row, Real inv_a2,
                      HalfVectorQuadrature::Lanes<N, L>& value, NullSums<N, L>& acc) {
  for (int l = 0; l < L; ++l) {
    const Real u2 = nodes.u2[b + l];
    // Loads first, then the select: the loads are valid past `live` (padding), and a select of
    // loaded values vectorises where a conditional load does not.
    const bool on = !partial || l < live;
    const Real w_l = nodes.w[b + l];
    const Real w = on ? w_l : Real(0);
    const std::array<Real, N> f = row(
        BasicHalfVectorNode<Real>{u2, nodes.nl[b + l], nodes.vh_over_nh[b + l], nodes.vh[b + l]},
        u2 * inv_a2);
    for (int c = 0; c < N; ++c) value[c][l] += double(w * f[c]);
    if constexpr (null) {
      const Real n1_l = nodes.null1[b + l], n2_l = nodes.null2[b + l];
      const Real n1 = on ? n1_l : Real(0);
      const Real n2 = on ? n2_l : Real(0);
      for (int c = 0; c < N; ++c) {
        acc.null1[c][l] += double(n1 * f[c]);
        acc.null2[c][l] += double(n2 * f[c]);
      }
    }
  }
}

/// Adds the nodes [begin, end) at a phi node of partial sum `half` to a texel's partial sums
/// (and, at half 0 in double, to the phi node's null rules).
template <int N, int L, class Real, class Row>
inline void accumulate(const auto& nodes, int begin, int end, int half, const Row& row,
                       Real inv_a2, BlockSums<N, L>& sums, NullSums<N, L>& acc) {
  auto& value = sums.value[half];
  int b = begin;
  // The float kernel's estimate is its rounding term, ~10x the null rules' share there: it skips
  // them (texels that fall back to double keep them).
  if (half == 0 && !std::is_same_v<Real, float>) {
    for (; b + L <= end; b += L) add_block<N, L, false, true>(nodes, b, L, row, inv_a2, value, acc);
    if (b < end) add_block<N, L, true, true>(nodes, b, end - b, row, inv_a2, value, acc);
  } else {
    for (; b + L <= end; b += L) add_block<N, L, false, false>(nodes, b, L, row, inv_a2, value, acc);
    if (b < end) add_block<N, L, true, false>(nodes, b, end - b, row, inv_a2, value, acc);
  }
}

/// The sum of a[begin, begin + n), n a power of 2, pairwise in a fixed order.
template <int begin, int n, std::size_t L>
inline double lane_sum(const std::array<double, L>& a) {
  if constexpr (n == 1) {
    return a[begin];
  } else {
    return lane_sum<begin, n / 2>(a) + lane_sum<begin + n / 2, n / 2>(a);
  }
}

}  // namespace half_vector_detail

template <class Integrand, int N>
void HalfVectorQuadrature::integrate_column(double mu, std::span<const double> alphas,
                                            const Integrand& integrand,
                                            std::span<Estimate<N>> out) const {
  if constexpr (half_vector_detail::FloatRows<Integrand>) {
    if (order_.single_precision) {
      // Each texel in float if it can be, in double otherwise: two groups of rows (their arrays
      // kept per thread, as integrate_rows' are).
      struct Groups {
        std::vector<double> alphas[2];
        std::vector<int> rows[2];
        std::vector<Estimate<N>> out;
      };
      thread_local Groups groups;
      auto& group_alphas = groups.alphas;
      auto& group_rows = groups.rows;
      for (int g = 0; g < 2; ++g) group_alphas[g].clear(), group_rows[g].clear();
      for (int j = 0; j < static_cast<int>(alphas.size()); ++j) {
        const int g = float_safe(mu, alphas[j], Integrand::Profile::s_cap) ? 0 : 1;
        group_alphas[g].push_back(alphas[j]);
        group_rows[g].push_back(j);
      }
      for (int g = 0; g < 2; ++g) {
        if (group_rows[g].empty()) continue;
        std::vector<Estimate<N>>& group_out = groups.out;
        group_out.assign(group_rows[g].size(), {});
        if (g == 0) {
          integrate_rows<float>(mu, group_alphas[g], integrand, std::span(group_out));
        } else {
          integrate_rows<double>(mu, group_alphas[g], integrand, std::span(group_out));
        }
        for (size_t k = 0; k < group_out.size(); ++k) out[group_rows[g][k]] = group_out[k];
      }
      return;
    }
  }
  integrate_rows<double>(mu, alphas, integrand, out);
}

template <class Real, class Integrand, int N>
void HalfVectorQuadrature::integrate_rows(double mu, std::span<const double> alphas,
                                          const Integrand& integrand,
                                          std::span<Estimate<N>> out) const {
  using Profile = typename Integrand::Profile;
  static_assert(Profile::s_divisor >= 1 && Profile::s_divisor <= max_divisor);
  constexpr int L = lanes<Real>;
  const SRules& s = s_rules_for(Profile::s_divisor);
  using Row = decltype(half_vector_detail::row_in<Real>(integrand, mu, 1.0));
  using half_vector_detail::accumulate;
  const int rows = static_cast<int>(alphas.size());
  thread_local RowsScratch<Real, Row, N> scratch;
  auto& [row, inv_a2, scale, acc, skipped, lay, phi, nodes] = scratch;
  row.clear();
  scale.clear();
  inv_a2.resize(rows);
  for (int j = 0; j < rows; ++j) {
    row.push_back(half_vector_detail::row_in<Real>(integrand, mu, alphas[j]));
    inv_a2[j] = static_cast<Real>(1 / (alphas[j] * alphas[j]));
    scale.push_back(row_scale(mu, alphas[j], s));
  }
  acc.assign(rows, {});
  skipped.assign(rows, 0.0);
  lay.resize(rows);
  const NodeTable& t = s.table;
  const double theta_ratio =
      phi_nodes(mu, Profile::s_cap, Profile::phi_strip, half_vector_detail::theta_rate<Integrand>(), phi);
  for (const PhiNode& p : phi) {
    int most_levels = 0, most_panels = 0, most_tops = 0;
    for (int j = 0; j < rows; ++j) {
      lay[j] = layout<Profile>(mu, scale[j], p, s);
      most_levels = std::max(most_levels, lay[j].levels);
      most_panels = std::max(most_panels, lay[j].panels);
      most_tops = std::max(most_tops, lay[j].top + 1);
      if (theta_ratio > 0 || p.half == 0) skipped[j] += p.weight * lay[j].skipped;
    }
    build_nodes(mu, p, t, most_levels, most_panels, most_tops, nodes);
    // Each texel on its own: its panel at the edge (or top rule), its stretch of the run, its
    // bottom rule.
    for (int j = 0; j < rows; ++j) {
      const int lev = lay[j].levels, P = lay[j].panels, K = lay[j].top;
      const int head = K >= 0 ? t.top + K * t.n : t.first + lev * t.n;
      const int tail = t.bottom + P * t.n;
      const int run = t.run + (K >= 0 ? max_levels + K : max_levels - lev) * t.n;
      half_vector_detail::NullSums<N, L> null;
      accumulate<N, L>(nodes, head, head + t.n, p.half, row[j], inv_a2[j], acc[j], null);
      accumulate<N, L>(nodes, run, t.run + (max_levels + P) * t.n, p.half, row[j], inv_a2[j],
                       acc[j], null);
      accumulate<N, L>(nodes, tail, tail + t.n, p.half, row[j], inv_a2[j], acc[j], null);
      if (p.half == 0) add_null_rules(null, acc[j]);
    }
  }
  const NullModel null = null_model<Integrand>();
  for (int j = 0; j < rows; ++j) out[j] = texel_estimate<Real>(acc[j], skipped[j], theta_ratio, null);
}

template <class Integrand>
HalfVectorQuadrature::NullModel HalfVectorQuadrature::null_model() const {
  constexpr double c = half_vector_detail::null_sqrt_rate<Integrand>();
  if constexpr (c > 0) {
    // Coefficients falling like exp(-c' sqrt(k)): a_{2n} / a_{n-1} = exp(-c' (sqrt(2n) -
    // sqrt(n - 1))) and a_{2n} / a_{n-2} that over exp(c' (sqrt(n - 1) - sqrt(n - 2))), with c'
    // the integrand's rate on panels 0.45 wide scaled to this width's (W / 0.45)^-0.3 (measured:
    // wider panels converge more slowly).
    const double W = order_.panel_width / Integrand::Profile::s_divisor;
    const double rate = c * std::pow(W / 0.45, -0.3);
    const double n = order_.n_s;
    return {std::exp(-rate * (std::sqrt(2 * n) - std::sqrt(n - 1))),
            std::exp(rate * (std::sqrt(n - 1) - std::sqrt(n - 2)))};
  } else if constexpr (requires { Integrand::Profile::null_rho_scale; }) {
    const double rho = null_rho_ * Integrand::Profile::null_rho_scale;
    return {std::pow(rho, -(order_.n_s + 1)), rho};
  } else {
    return {null_factor_, null_rho_};  // geometric: rho^-(n + 1) and rho
  }
}

template <int N, int L>
void HalfVectorQuadrature::add_null_rules(const half_vector_detail::NullSums<N, L>& null,
                                          half_vector_detail::BlockSums<N, L>& sums) {
  using half_vector_detail::lane_sum;
  for (int c = 0; c < N; ++c) {
    sums.null1[c] += std::abs(lane_sum<0, L>(null.null1[c]));
    sums.null2[c] += std::abs(lane_sum<0, L>(null.null2[c]));
  }
}

template <class Real, int N, int L>
Estimate<N> HalfVectorQuadrature::texel_estimate(const half_vector_detail::BlockSums<N, L>& acc,
                                                 double skipped, double theta_ratio,
                                                 const NullModel& null) const {
  using half_vector_detail::lane_sum;
  // The value and the check rule's: where the rules nest (mu > 0), the check rule is the even
  // nodes at twice the weight, the value all of them; at mu = 0 they are apart. The null rules
  // run over the check rule's nodes only (half the cost; twice the weight).
  const bool nested = theta_ratio > 0;
  std::array<double, N> value, check, null1, null2;
  for (int c = 0; c < N; ++c) {
    const double even = lane_sum<0, L>(acc.value[0][c]), odd = lane_sum<0, L>(acc.value[1][c]);
    value[c] = nested ? even + odd : even;
    check[c] = nested ? 2 * even : odd;
    null1[c] = (nested ? 2 : 1) * acc.null1[c];
    null2[c] = (nested ? 2 : 1) * acc.null2[c];
  }
  // The quadrature error of the texel (header, "The error estimate"): the largest over its
  // channels, which share the nodes (a small channel, such as B at mu -> 1, converges no faster
  // than the integrand it is part of, whatever its own size).
  double quadrature = 0, largest = 0;
  for (int c = 0; c < N; ++c) {
    const double difference = std::abs(value[c] - check[c]);
    const double theta = nested ? difference * theta_ratio : difference;
    const double s = null.factor * std::max(null1[c], null2[c] / null.step);
    quadrature = std::max(quadrature, theta + s);
    largest = std::max(largest, std::abs(value[c]));
  }
  // Rounding: in double 64 ulp of the value; in float, where the rounding of the texel's
  // constants biases every node alike, 8 ulp of the largest channel (measured: within 3.2 ulp
  // of the double kernel's value on the DFG and E tables).
  Estimate<N> e;
  for (int c = 0; c < N; ++c) {
    const double rounding =
        std::is_same_v<Real, float> ? 8 * 0x1p-24 * largest : 64 * 0x1p-53 * std::abs(value[c]);
    e.value[c] = value[c];
    e.error[c] = quadrature + skipped + rounding;
  }
  return e;
}

}  // namespace brdfbake
