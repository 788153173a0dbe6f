// SPDX-License-Identifier: MIT
// How a channel's values become positions 0..1 on a colour map: linear over min..max, log over
// the decades that hold the values, or linear over the 1st..99th percentile with both ends
// clipped. Shared by the preview, the sheet and the diff heatmap, so that they agree.
#pragma once

#include <string>
#include <vector>

namespace brdfbake {

enum class ScaleKind { linear, log, percentile };

struct ValueScale {
  ScaleKind kind = ScaleKind::linear;
  double lo = 0, hi = 1;        ///< the values drawn at positions 0 and 1 (log: lo > 0)
  double min = 0, max = 0;      ///< the channel's own range, beyond which nothing lies
  bool clipped_low = false;     ///< values below lo exist and are drawn as lo
  bool clipped_high = false;    ///< values above hi exist and are drawn as hi

  /// Where v sits, in [0, 1]; a constant channel (lo = hi) at 0.
  double position(double v) const;
  /// The value at position p in [0, 1] (the inverse of position between lo and hi).
  double value_at(double p) const;
  /// "linear", "log", "percentile 1..99".
  std::string name() const;
  /// One line for a reader: "log10 from 0.001 to 62.5 (values below 0.001 drawn as 0.001)".
  std::string text() const;
};

/// min..max, linear.
ValueScale linear_scale(const std::vector<double>& values);
/// `s` drawn over lo..hi instead (linear: the values as they are for lo = 0, hi = 1).
ValueScale with_limits(ValueScale s, double lo, double hi);
/// log over [lo, hi] (lo > 0), values outside clipped.
ValueScale log_scale(const std::vector<double>& values, double lo, double hi);

/// The scale a channel's values need: linear when the middle half of the values (25th..75th
/// percentile) spans at least a tenth of min..max; else log when they are non-negative and the
/// 99th percentile is at least 100 times the 1st percentile of the positive ones (log over
/// lo..max, lo that percentile but at least max / 10^6); else the 1st..99th percentile, clipped.
ValueScale choose_scale(const std::vector<double>& values);

/// Nice tick values within [s.lo, s.hi]: about `count` round numbers (1, 2, 5 x 10^k) on a linear
/// scale, the powers of ten (and 2, 5 times them when few) on a log one; the ends included.
std::vector<double> ticks(const ValueScale& s, int count);

/// `v` short for a label: "0.25", "1e-03", "62.5".
std::string tick_label(double v);

}  // namespace brdfbake
