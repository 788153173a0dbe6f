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
enum class Precision {
  half,     ///< IEEE binary16
  float32,  ///< IEEE binary32
  unorm16,  ///< 16-bit unsigned normalised: k / 65535 (UE4's G16R16 PreIntegratedGF)
  unorm8,   ///< 8-bit unsigned normalised: k / 255 (low-end targets' R8G8)
};

/// Whether `p` stores k / (2^bits - 1) for integers k: values in [0, 1] only.
inline bool is_unorm(Precision p) { return p == Precision::unorm16 || p == Precision::unorm8; }
/// The largest integer of a unorm precision (65535, 255); 0 for the float ones.
inline double unorm_scale(Precision p) { return p == Precision::unorm16 ? 65535 : p == Precision::unorm8 ? 255 : 0; }

/// `v` as a file stores it at precision `p`: rounded to the nearest float, or to the nearest half
/// (through float, as the writers convert), or to the nearest k / 65535 or k / 255 (v clamped to
/// [0, 1] first: unorm_clamp_note says which values that moves), and back.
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
  /// A 1-D table's KTX2 is an N x 1 2-D texture (pixelHeight 1; ktx2_1d = "2d": WebGL has no
  /// 1-D textures) instead of a 1-D one (pixelHeight 0).
  bool ktx2_2d = false;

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
  double error_at(int x, int y, int c) const { return error[index(x, y, 0, c)]; }

  /// The largest error estimate of channel c, or of any channel for c = -1.
  double max_error(int c = -1) const;
  /// The value of attribute `key`, or "" if absent.
  std::string attribute(const std::string& key) const;
  /// Texel number `texel` (values[texel * channels]) as its coordinates "x[, y[, z]]".
  std::string texel_label(size_t texel) const;
  /// Its size per axis, "128x128" (size_text).
  std::string shape_text(std::string_view separator = "x") const;
};

/// unorm storage holds [0, 1]. A value outside it by no more than its error estimate (integration
/// noise about a bound of 0 or 1) is stored as 0 or 1: the note says how many and the largest
/// excess ("" if none, or if `t` is not stored as unorm). A value outside it by more is refused:
/// UserError naming the table, the channel, the texel and the precision.
std::string unorm_clamp_note(const Table& t);

/// For a 2-D or 3-D table: the value index in `t` of each value of `t` transposed (x and y
/// swapped in every slice), in the transposed table's order.
std::vector<size_t> transposed_order(const Table& t);

/// `t` with x and y swapped in every slice: axes, values and estimates (a 1-D table: itself).
Table transposed(const Table& t);

/// A table of the given shape filled with zeros.
Table make_table(std::string name, std::string kind, std::vector<Axis> axes,
                 std::vector<Channel> channels);

}  // namespace brdfbake
