// SPDX-License-Identifier: MIT
// NAME.sheet.png: a table drawn for people to read, with text and colour maps by the OpenImageIO
// module (platform/image_module.h). One panel per channel (a 3-D table: one labelled slice per z
// sample, sharing the channel's colour bar), axes with names, ranges and ticks in physical
// coordinates, a colour bar per channel with its scale (io/value_scale.h) and clipped ends marked,
// roughness increasing upward as in a plot (io/plot_order.h). The diff heatmap
// (io/diff_heatmap.cpp) is drawn by the same code from its own Sheet.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "brdfbake/io/preview.h"
#include "brdfbake/tables/table.h"
#include "io/canvas.h"
#include "io/value_scale.h"

namespace brdfbake {

/// What a sheet shows: the values (a table: axes, channels, values), how each channel is scaled
/// and coloured, and the words around it.
struct Sheet {
  Table table;
  std::vector<ValueScale> scales;        ///< one per channel
  std::string colour_map = "viridis";
  std::vector<std::string> title_lines;  ///< the first drawn larger
  std::vector<std::string> channel_titles, channel_notes;  ///< one each per channel
  std::vector<bool> marked;              ///< per value: drawn in marked_colour (empty: none)
  Rgb marked_colour{0, 1, 1};
  std::string marked_legend;             ///< the legend entry for marked values
  std::string orientation;               ///< orientation_text() of the table as its file stores it
};

/// The sheet of a table: its channels on the scales choose_scale picks, viridis, the table's
/// name, kind, model, size, precision and error estimate in the title.
Sheet table_sheet(const Table& t);

/// A text drawn on the sheet: `text` at `size` pixels with its origin (left end of the baseline)
/// at (x, y); `box` the pixels it covers; vertical: reads bottom to top.
struct SheetLabel {
  std::string role;  ///< "title", "note", "channel", "meaning", "slice", "x_tick", "y_tick", "x_name",
                     ///< "y_name", "bar_tick", "bar_name", "legend"
  std::string text;
  int size = 12, x = 0, y = 0;
  bool vertical = false;
  Box box;
};

struct SheetPanel {
  int channel = 0, slice = 0;
  Box plot;  ///< the samples, each a block of block_x x block_y pixels, in plot order
};

struct SheetBar {
  int channel = 0;
  Box bar;                 ///< top row: position 1 (scale.hi), bottom row: position 0 (scale.lo)
  Box clip_low, clip_high; ///< triangles marking clipped ends (empty boxes: not clipped)
};

struct SheetLayout {
  int width = 0, height = 0;
  int block_x = 1, block_y = 1;
  std::vector<SheetPanel> panels;
  std::vector<SheetBar> bars;
  std::vector<SheetLabel> labels;
  std::vector<Box> marks;    ///< black: frames and tick marks
  Box legend_swatch;         ///< the marked colour's legend swatch (empty: none)
  std::vector<Box> margins;  ///< left empty: the sheet's border
};

/// The box `text` covers at `size`, relative to its origin (text_box, or a test's stand-in).
using TextMeasure = std::function<Box(const std::string& text, int size)>;

/// Where everything goes: a pure function of the sheet and the font's measures.
SheetLayout sheet_layout(const Sheet& s, const TextMeasure& measure);

/// "NoV increasing to the right (file column 0 = NoV 0.0039, drawn at the left); roughness
/// increasing upward, as in a plot (file row 0 = r 0.0039, drawn at the bottom)".
std::string orientation_text(const Table& file);

/// The PNG bytes of a sheet drawn as `layout` places it, through the display of `o`, with
/// `texts` first among its text chunks and then brdfbake:<prefix>.* saying what is where.
std::string sheet_picture(const Sheet& s, const PreviewOptions& o, const Texts& texts, const std::string& prefix);

/// The sheet's PNG bytes.
std::string sheet_png(const Table& t, const PreviewOptions& o);

/// Writes sheet_png(t, o) to `path` atomically.
void write_sheet(const Table& t, const std::string& path, const PreviewOptions& o);

}  // namespace brdfbake
