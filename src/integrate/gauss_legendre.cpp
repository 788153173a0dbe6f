// SPDX-License-Identifier: MIT
#include "integrate/gauss_legendre.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "brdfbake/physics/constants.h"

namespace brdfbake {

namespace {

Rule1D compute_gauss_legendre(int n) {
  Rule1D r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < n; ++i) {
    // Tricomi's initial guess for the i-th root of P_n on [-1, 1], then Newton to convergence.
    // The test |dz| < 1e-17 is rarely met in double: the iterates end in a cycle of two values a
    // rounding apart, and the loop ran all 100 iterations for most roots (a fifth of a small
    // bake's start-up). Once z repeats the value of two iterations before, the 100th iterate is
    // known by parity: the same bits, without the iterations.
    double z = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0, before_last = NAN, last = z;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-17) break;
      if (z == before_last) {  // z_{iter+1} == z_{iter-1}: z_100 is one of the two
        if ((100 - (iter + 1)) % 2 != 0) z = last;
        break;
      }
      before_last = last, last = z;
    }
    // Recompute the derivative at the converged root for the weight 2 / ((1 - z^2) P_n'(z)^2).
    double p0 = 1, p1 = z;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n == 1 ? 1 : n * (z * p1 - p0) / (z * z - 1);
    // Map [-1, 1] to [0, 1]; the guess order gives descending z, so store from the far end.
    r.x[n - 1 - i] = (1 + z) / 2;
    r.w[n - 1 - i] = 1 / ((1 - z * z) * dp * dp);
  }
  return r;
}

}  // namespace

const Rule1D& gauss_legendre(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: n must be >= 1");
  static std::mutex lock;
  static std::map<int, Rule1D> rules;  // node addresses stay valid as the map grows
  std::lock_guard<std::mutex> guard(lock);
  auto it = rules.find(n);
  if (it == rules.end()) it = rules.emplace(n, compute_gauss_legendre(n)).first;
  return it->second;
}

double legendre(int k, double x) {
  if (k < 0) return 0;
  double p0 = 1, p1 = x;
  if (k == 0) return p0;
  for (int j = 1; j < k; ++j) {
    const double p2 = ((2 * j + 1) * x * p1 - j * p0) / (j + 1);
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

const LegendreAtNodes& legendre_at_nodes(int n) {
  const Rule1D& rule = gauss_legendre(n);
  static std::mutex lock;
  static std::map<int, LegendreAtNodes> cache;  // node addresses stay valid as the map grows
  std::lock_guard<std::mutex> guard(lock);
  auto it = cache.find(n);
  if (it == cache.end()) {
    LegendreAtNodes p;
    for (int i = 0; i < n; ++i) {
      const double x = 2 * rule.x[i] - 1;
      p.p1.push_back(legendre(n - 1, x));
      p.p2.push_back(legendre(n - 2, x));
    }
    it = cache.emplace(n, std::move(p)).first;
  }
  return it->second;
}

NullRules null_rules(const Rule1D& rule) {
  const int n = rule.size();
  const LegendreAtNodes& p = legendre_at_nodes(n);
  NullRules r;
  for (int i = 0; i < n; ++i) {
    r.null1.push_back(rule.w[i] * p.p1[i]);
    r.null2.push_back(rule.w[i] * p.p2[i]);
  }
  return r;
}

Rule1D composite(const Rule1D& rule, const std::vector<Panel>& panels) {
  Rule1D out;
  for (const Panel& p : panels) {
    const double h = p.b - p.a;
    for (int i = 0; i < rule.size(); ++i) {
      out.x.push_back(p.a + h * rule.x[i]);
      out.w.push_back(h * rule.w[i]);
    }
  }
  return out;
}

std::vector<Panel> graded_panels(double a, double b, double focus, double finest, double widest) {
  std::vector<Panel> panels;
  const bool at_a = focus == a;
  double done = 0, width = finest;
  const double length = b - a;
  while (done < length) {
    double w = std::min({width, widest, length - done});
    if (length - done - w < 0.25 * w) w = length - done;  // no sliver at the far end
    const double lo = done, hi = done + w;
    panels.push_back(at_a ? Panel{a + lo, a + hi} : Panel{b - hi, b - lo});
    done = hi;
    width = done;  // the next panel is as wide as all before it: ratio-2 grading
  }
  if (!at_a) std::reverse(panels.begin(), panels.end());
  return panels;
}

}  // namespace brdfbake
