// SPDX-License-Identifier: MIT
#include "io/value_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brdfbake/util/text.h"

namespace brdfbake {
namespace {

constexpr double low_percentile = 0.01, high_percentile = 0.99;
constexpr double middle_fraction = 0.1;  // the middle half must span this much of min..max for a linear scale
constexpr double log_decades = 2;      // the bulk spanning this many decades asks for a log scale
constexpr double log_floor = 1e-6;     // a log scale shows at most 6 decades below the maximum

/// The p-quantile (nearest rank) of `v`, which it reorders.
double quantile(std::vector<double>& v, double p) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::floor(p * double(v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

}  // namespace

ValueScale with_limits(ValueScale s, double lo, double hi);

namespace {

ValueScale with_range(const std::vector<double>& values, ScaleKind kind, double lo, double hi) {
  ValueScale s{kind, lo, hi, INFINITY, -INFINITY};
  for (double v : values) s.min = std::min(s.min, v), s.max = std::max(s.max, v);
  return with_limits(s, lo, hi);
}

std::vector<double> finite(const std::vector<double>& values) {
  std::vector<double> f;
  for (double v : values) {
    if (std::isfinite(v)) f.push_back(v);
  }
  return f;
}

}  // namespace

double ValueScale::position(double v) const {
  if (!(hi > lo)) return 0;
  const double p = kind == ScaleKind::log ? std::log(std::max(v, lo) / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
  return std::clamp(p, 0.0, 1.0);
}

double ValueScale::value_at(double p) const {
  return kind == ScaleKind::log ? lo * std::pow(hi / lo, p) : lo + (hi - lo) * p;
}

std::string ValueScale::name() const {
  switch (kind) {
    case ScaleKind::log: return "log";
    case ScaleKind::percentile: return "percentile 1..99";
    case ScaleKind::linear: break;
  }
  return "linear";
}

std::string ValueScale::text() const {
  if (!(hi > lo)) return "constant " + format_number(lo);
  std::string s = (kind == ScaleKind::log ? "log10 from " : "linear from ") + format_number(lo) + " to " + format_number(hi);
  if (kind == ScaleKind::percentile) s += " (the 1st to 99th percentile)";
  if (clipped_low) s += "; values below " + format_number(lo) + " (down to " + format_number(min) + ") drawn as " + format_number(lo);
  if (clipped_high) s += "; values above " + format_number(hi) + " (up to " + format_number(max) + ") drawn as " + format_number(hi);
  return s;
}

ValueScale linear_scale(const std::vector<double>& values) {
  const std::vector<double> f = finite(values);
  if (f.empty()) return {};
  const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
  return with_range(f, ScaleKind::linear, *lo, *hi);
}

ValueScale with_limits(ValueScale s, double lo, double hi) {
  s.lo = lo, s.hi = hi;
  s.clipped_low = s.min < lo;
  s.clipped_high = s.max > hi;
  return s;
}

ValueScale log_scale(const std::vector<double>& values, double lo, double hi) {
  return with_range(finite(values), ScaleKind::log, lo, hi);
}

ValueScale choose_scale(const std::vector<double>& values) {
  std::vector<double> f = finite(values);
  const ValueScale linear = linear_scale(f);
  if (f.empty() || !(linear.hi > linear.lo)) return linear;
  const double p_lo = quantile(f, low_percentile), p_hi = quantile(f, high_percentile);
  const double q1 = quantile(f, 0.25), q3 = quantile(f, 0.75);
  if (q3 - q1 >= middle_fraction * (linear.hi - linear.lo)) return linear;
  if (linear.lo >= 0) {
    std::vector<double> positive;
    for (double v : f) {
      if (v > 0) positive.push_back(v);
    }
    const double lo = std::max(quantile(positive, low_percentile), linear.hi * log_floor);
    if (p_hi >= std::pow(10.0, log_decades) * lo) return log_scale(f, lo, linear.hi);
  }
  return with_range(f, ScaleKind::percentile, p_lo, p_hi);
}

std::vector<double> ticks(const ValueScale& s, int count) {
  if (!(s.hi > s.lo)) return {s.lo};
  std::vector<double> t;
  if (s.kind == ScaleKind::log) {
    const double decades = std::log10(s.hi / s.lo);
    for (int e = int(std::ceil(std::log10(s.lo) - 1e-9)); e <= int(std::floor(std::log10(s.hi) + 1e-9)); ++e) {
      for (double m : decades < 2.5 ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, e);
        if (v >= s.lo * (1 - 1e-9) && v <= s.hi * (1 + 1e-9)) t.push_back(v);
      }
    }
  } else {
    const double raw = (s.hi - s.lo) / std::max(1, count), magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = magnitude * (raw / magnitude < 1.5 ? 1 : raw / magnitude < 3.5 ? 2 : raw / magnitude < 7.5 ? 5 : 10);
    // Multiples k * step, not repeated sums, so that 0 and the round values come out exactly.
    for (long k = long(std::ceil(s.lo / step - 1e-9)); k * step <= s.hi + step * 1e-9; ++k) t.push_back(double(k) * step);
  }
  return t;
}

std::string tick_label(double v) {
  if (v == 0) return "0";
  char text[32];
  const double a = std::abs(v);
  if (a >= 1e4 || a < 1e-3) {
    std::snprintf(text, sizeof text, "%.0e", v);
  } else {
    std::snprintf(text, sizeof text, "%.4g", v);
  }
  return text;
}

}  // namespace brdfbake
