// SPDX-License-Identifier: MIT
// The in-memory table every writer sees: values, axes, channel meanings and error report.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "brdfbake/tables/axis.h"
#include "brdfbake/util/text.h"

namespace brdfbake {

/// Storage precision of a table's values in files.
enum class Precision { half, float32 };

/// `v` as a file stores it at precision `p`: rounded to the nearest float, or to the nearest half
/// (through float, as the writers convert), and back.
double stored_value(double v, Precision p);

/// One channel of a table, in the order a shader reads them (.r, .g, ...).
struct Channel {
  std::string name;     ///< short symbol: "A", "B", "E", "E_avg", "Lambda", "G1"
  std::string meaning;  ///< what it is, for the file's self-description
};

/// A baked table. Axis 0 is x (fastest), axis 1 is y, axis 2 is z; a 1-D table has one axis, a
/// 3-D table three. Values are stored row by row (row 0 = the lowest y), slice by slice (slice 0 =
/// the lowest z), channels interleaved: values[(((z * height) + y) * width + x) * channels + c].
struct Table {
  std::string name;
  std::string kind;
  std::vector<Axis> axes;
  std::vector<Channel> channels;
  std::vector<double> values;
  std::vector<double> error;  ///< the integrator's estimate for each value (same layout)
  /// Self-description beyond axes and channels (distribution, masking, method, ...), in order.
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string method = "quadrature";  ///< short name of the integration method
  double integration_ms = 0;
  std::vector<std::string> warnings;  ///< clamps and other departures the user must hear of
  double lookup_error = -1;  ///< size = "auto": the measured bilinear lookup error (-1: not measured)
  Precision storage = Precision::float32;  ///< how the writers store the values
  /// KTX2 components per texel (1, 2 or 4; the ones past the channels hold 0); 0: the channels,
  /// 3 padded to 4 (the recipe's ktx2_format)
  int ktx2_components = 0;

  int width() const { return axes.empty() ? 0 : axes[0].size; }
  int height() const { return axes.size() > 1 ? axes[1].size : 1; }
  int depth() const { return axes.size() > 2 ? axes[2].size : 1; }
  int dimensions() const { return static_cast<int>(axes.size()); }
  int channel_count() const { return static_cast<int>(channels.size()); }
  size_t index(int x, int y, int z, int c) const {
    return ((static_cast<size_t>(z) * height() + y) * width() + x) * channel_count() + c;
  }
  double& at(int x, int y, int c) { return values[index(x, y, 0, c)]; }
  double at(int x, int y, int c) const { return values[index(x, y, 0, c)]; }
  double& at(int x, int y, int z, int c) { return values[index(x, y, z, c)]; }
  double at(int x, int y, int z, int c) const { return values[index(x, y, z, c)]; }
  double& error_at(int x, int y, int c) { return error[index(x, y, 0, c)]; }

  /// The largest error estimate of channel c, or of any channel for c = -1.
  double max_error(int c = -1) const;
  /// The value of attribute `key`, or "" if absent.
  std::string attribute(const std::string& key) const;
  /// Texel number `texel` (values[texel * channels]) as its coordinates "x[, y[, z]]".
  std::string texel_label(size_t texel) const;
};

/// A table of the given shape filled with zeros.
Table make_table(std::string name, std::string kind, std::vector<Axis> axes,
                 std::vector<Channel> channels);

}  // namespace brdfbake
