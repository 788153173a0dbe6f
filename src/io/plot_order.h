// SPDX-License-Identifier: MIT
// Where the pictures for people (preview, sheet, diff heatmap) put a table's samples: as in a plot,
// each axis in increasing physical order, x to the right and y (roughness, usually) upward,
// whatever order the file stores them in (Axis::flipped stores an axis in reverse).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "brdfbake/tables/table.h"
#include "brdfbake/util/text.h"

namespace brdfbake {

/// Whether pictures draw `t` transposed: it stores roughness along x and another axis along y
/// (Cycles' tables), and every picture puts roughness upward.
inline bool drawn_transposed(const Table& t) {
  return t.dimensions() >= 2 && t.axes[0].name == "roughness" && t.axes[1].name != "roughness";
}

/// The table as pictures draw it: transposed when drawn_transposed(t), else itself.
inline Table upright(const Table& t) { return drawn_transposed(t) ? transposed(t) : t; }

/// What the file `t` calls the samples along the axis a picture draws across (`across` = true:
/// left to right) or upward: "column" or "row", swapped when the picture is transposed.
inline std::string file_samples(const Table& t, bool across) { return across != drawn_transposed(t) ? "column" : "row"; }

/// The note a transposed picture carries ("" for any other).
inline std::string transposed_note(const Table& t) {
  return drawn_transposed(t) ? "drawn transposed: the file stores roughness along x (its columns) and " + t.axes[1].name +
                                   " along y (its rows)"
                             : "";
}

/// Whether stored sample 0 holds the largest parameter (a flipped axis).
inline bool decreasing(const Axis& a) { return a.size > 1 && a.parameter_at(a.size - 1) < a.parameter_at(0); }

/// The place of stored sample i counted in increasing physical order (0: the smallest parameter).
inline int plot_index(const Axis& a, int i) { return decreasing(a) ? a.size - 1 - i : i; }

/// The axis's own coordinate at stored sample i, as users know it: r for a squared roughness axis
/// (alpha = r^2), else the parameter itself (NoV, alpha, IOR).
inline double named_value(const Axis& a, int i) {
  const double p = a.parameter_at(i);
  return a.mapping == Mapping::squared ? std::sqrt(std::max(p, 0.0)) : p;
}

/// The symbol of named_value: "r" for a squared roughness axis, else the axis's name.
inline std::string named_symbol(const Axis& a) { return a.mapping == Mapping::squared && a.name == "roughness" ? "r" : a.name; }

/// Channel c's values over the whole table (all slices).
inline std::vector<double> channel_values(const Table& t, int c) {
  std::vector<double> v;
  v.reserve(t.values.size() / t.channels.size());
  for (size_t i = size_t(c); i < t.values.size(); i += t.channels.size()) v.push_back(t.values[i]);
  return v;
}

/// "file row 0 = r 0.0039, drawn at the bottom" for the y axis (`what`: "row", "column", "slice";
/// `where`: where the smallest parameter is drawn, "bottom", "left").
inline std::string file_order_text(const Axis& a, const std::string& what, const std::string& low_end,
                                   const std::string& high_end) {
  return "file " + what + " 0 = " + named_symbol(a) + " " + format_number(named_value(a, 0), 4) + ", drawn at the " +
         (decreasing(a) ? high_end : low_end);
}

}  // namespace brdfbake
