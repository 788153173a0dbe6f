// SPDX-License-Identifier: MIT
// diff --heatmap FILE: |new - golden| drawn as a sheet (io/sheet.h): one panel per channel titled
// with the channel and its tolerance, the differences on a log colour bar (magma, so that a
// heatmap is not taken for a table's sheet, which is viridis) reaching up to the largest difference
// within tolerance (3 decades), the
// values beyond every tolerance in cyan (not in magma) with a legend entry, roughness upward.
#include <algorithm>
#include <cmath>
#include <string>

#include "brdfbake/errors.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/version.h"
#include "io/plot_order.h"
#include "io/sheet.h"
#include "platform/atomic_file.h"

namespace brdfbake {
namespace {

constexpr double decades_below_tolerance = 3;  // the bar spans 3 decades below its top
constexpr double decades_without_tolerance = 4;

/// The log scale of channel c's differences: up to the largest difference within tolerance (at
/// least the absolute tolerance: a default tolerance adds storage rounding per value), those
/// beyond it being marked; without a tolerance up to the largest difference.
ValueScale difference_scale(const TableDiff& d, int c) {
  const size_t n = d.channels.size();
  double accepted = std::max(0.0, d.channels[c].abs_tolerance), largest = 0;
  for (size_t i = size_t(c); i < d.difference.size(); i += n) {
    largest = std::max(largest, d.difference[i]);
    if (!d.beyond[i]) accepted = std::max(accepted, d.difference[i]);
  }
  const bool tolerance = d.channels[c].abs_tolerance >= 0;
  const double hi = tolerance && accepted > 0 ? accepted : largest > 0 ? largest : 1;
  const double decades = tolerance ? decades_below_tolerance : decades_without_tolerance;
  std::vector<double> values;
  for (size_t i = size_t(c); i < d.difference.size(); i += n) values.push_back(d.difference[i]);
  return log_scale(values, hi * std::pow(10.0, -decades), hi);
}

size_t count_beyond(const TableDiff& d, int c) {
  size_t n = 0;
  for (size_t i = size_t(c); i < d.beyond.size(); i += d.channels.size()) n += d.beyond[i];
  return n;
}

std::string tolerance_text(const ChannelDiff& c) {
  return c.abs_tolerance >= 0 ? format_number(c.abs_tolerance, 3) + (c.rounding ? " + storage rounding" : "") : "none";
}

Sheet heatmap_sheet(const TableDiff& d) {
  Sheet s;
  s.table = d.shape;
  s.table.values = d.difference;
  s.colour_map = "magma";
  s.marked = d.beyond;
  if (drawn_transposed(d.shape)) {  // roughness upward, as on the sheet
    const std::vector<size_t> order = transposed_order(s.table);
    for (size_t i = 0; i < order.size(); ++i) s.marked[i] = d.beyond[order[i]];
    s.table = transposed(s.table);
  }
  s.marked_colour = {0, 1, 1};
  size_t beyond = 0;
  for (int c = 0; c < s.table.channel_count(); ++c) {
    const ChannelDiff& ch = d.channels[c];
    s.scales.push_back(difference_scale(d, c));
    beyond += count_beyond(d, c);
    s.channel_titles.push_back(ch.name + "   tolerance " + tolerance_text(ch));
    s.channel_notes.push_back("|new - golden|: max " + format_number(ch.max_abs, 3) + ", " +
                              std::to_string(count_beyond(d, c)) + " beyond tolerance; log colour bar");
    s.table.channels[c].meaning = "|new - golden| of " + ch.name;
  }
  s.orientation = orientation_text(d.shape);
  s.marked_legend = "beyond tolerance (" + std::to_string(beyond) + " values)";
  s.title_lines = {"Difference of " + d.shape.name + ": |new - golden| per channel",
                   "golden " + d.golden + ";  new " + d.candidate, "As in a plot: " + s.orientation};
  return s;
}

Texts heatmap_texts(const TableDiff& d) {
  Texts m{{"Title", "brdfbake diff heatmap of " + d.shape.name},
          {"Description", "|new - golden| per channel on a log colour bar up to the largest difference within tolerance; values beyond "
                          "tolerance in cyan. A picture for people, not data."},
          {"Software", std::string("brdfbake ") + version},
          {"brdfbake:heatmap", "|new - golden| of the table " + d.shape.name + ", one panel per channel"},
          {"brdfbake:heatmap.golden", d.golden},
          {"brdfbake:heatmap.new", d.candidate}};
  for (size_t c = 0; c < d.channels.size(); ++c) {
    const std::string key = "brdfbake:heatmap.channel." + d.channels[c].name + ".";
    m.push_back({key + "tolerance", tolerance_text(d.channels[c])});
    m.push_back({key + "max", format_number(d.channels[c].max_abs, 17)});
    m.push_back({key + "beyond", std::to_string(count_beyond(d, int(c)))});
  }
  return m;
}

}  // namespace

void write_diff_heatmap(const TableDiff& d, const std::string& path) {
  write_picture(path, [&] { return sheet_picture(heatmap_sheet(d), PreviewOptions{}, heatmap_texts(d), "heatmap"); });
}

}  // namespace brdfbake
