// SPDX-License-Identifier: MIT
// diff --heatmap FILE: |new - golden| drawn as a sheet (io/sheet.h): one panel per channel titled
// with the channel and its tolerance, the differences on a log colour bar (magma, so that a
// heatmap is not taken for a table's sheet, which is viridis) reaching up to the tolerance, the
// values beyond every tolerance in cyan (not in magma) with a legend entry, roughness upward.
#include <algorithm>
#include <string>

#include "brdfbake/errors.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/version.h"
#include "io/plot_order.h"
#include "io/sheet.h"
#include "platform/atomic_file.h"

namespace brdfbake {
namespace {

constexpr double decades_below_tolerance = 3;  // the bar reaches down to tolerance / 1000
constexpr double decades_without_tolerance = 4;

/// The log scale of one channel's differences: up to the tolerance (beyond it they are marked),
/// or up to the largest difference when there is no tolerance.
ValueScale difference_scale(const std::vector<double>& differences, double tolerance) {
  const double largest = *std::max_element(differences.begin(), differences.end());
  const double hi = tolerance > 0 ? tolerance : largest > 0 ? largest : 1;
  const double decades = tolerance > 0 ? decades_below_tolerance : decades_without_tolerance;
  return log_scale(differences, hi * std::pow(10.0, -decades), hi);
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
  s.marked_colour = {0, 1, 1};
  size_t beyond = 0;
  for (int c = 0; c < s.table.channel_count(); ++c) {
    const ChannelDiff& ch = d.channels[c];
    s.scales.push_back(difference_scale(channel_values(s.table, c), ch.abs_tolerance));
    beyond += count_beyond(d, c);
    s.channel_titles.push_back(ch.name + "   tolerance " + tolerance_text(ch));
    s.channel_notes.push_back("|new - golden|: max " + format_number(ch.max_abs, 3) + ", " +
                              std::to_string(count_beyond(d, c)) + " beyond tolerance; log colour bar");
    s.table.channels[c].meaning = "|new - golden| of " + ch.name;
  }
  s.marked_legend = "beyond tolerance (" + std::to_string(beyond) + " values)";
  s.title_lines = {"Difference of " + d.shape.name + ": |new - golden| per channel",
                   "golden " + d.golden + ";  new " + d.candidate, "As in a plot: " + orientation_text(d.shape)};
  return s;
}

Texts heatmap_texts(const TableDiff& d) {
  Texts m{{"Title", "brdfbake diff heatmap of " + d.shape.name},
          {"Description", "|new - golden| per channel on a log colour bar up to the tolerance; values beyond "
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
  try {
    write_text_file(path, sheet_picture(heatmap_sheet(d), PreviewOptions{}, heatmap_texts(d), "heatmap"));
  } catch (const PictureProblem& e) {
    throw OutputError("cannot write " + path + ": " + e.what());
  }
}

}  // namespace brdfbake
