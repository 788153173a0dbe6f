// SPDX-License-Identifier: MIT
// The sheet (io/sheet.h): sheet_layout places everything, sheet_picture draws it on a Canvas in
// scene-linear RGB (white background, black text, the colour map's linear colours) and converts it
// with the preview's display conversion, so that with an sRGB display the colour map's colours
// come out as they are.
#include "io/sheet.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "brdfbake/errors.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/version.h"
#include "io/description.h"
#include "io/plot_order.h"
#include "platform/atomic_file.h"

namespace brdfbake {
namespace {

// Sizes in pixels. Text sizes are the font's nominal heights.
constexpr int margin = 24, title_size = 20, note_size = 13, channel_size = 16, meaning_size = 12;
constexpr int tick_size = 12, name_size = 14, slice_gap = 16, group_gap = 28, bar_width = 16, tick_length = 4;
constexpr int cap_height = 10;  // the triangle marking a clipped end of a colour bar
constexpr int max_columns = 8;  // slices of a 3-D table per row
constexpr int line_width = 2;   // a 1-D table's line plot
constexpr size_t max_pixels = size_t(1) << 26;  // 64 Mpixels: a 1 GB canvas

/// Pixels per sample: a 2-D panel's long side about 320 pixels, a 3-D slice's 160; a 1-D table
/// is a line plot 640 wide and 200 tall (its one "row" of samples that tall).
std::pair<int, int> blocks(const Table& t) {
  auto per = [](int target, int n) { return std::max(1, (target + n - 1) / n); };
  if (t.dimensions() == 1) return {per(640, t.width()), 200};
  const int s = per(t.dimensions() == 3 ? 160 : 320, std::max(t.width(), t.height()));
  return {s, s};
}

/// Fractional plot-order index of axis value v (named_value), extrapolated linearly past the ends.
double sample_position(const Axis& a, double v) {
  if (a.size < 2) return 0;
  auto value = [&](int k) { return named_value(a, plot_index(a, k)); };
  int k = 0;
  while (k < a.size - 2 && value(k + 1) < v) ++k;
  const double v0 = value(k), v1 = value(k + 1);
  return v1 != v0 ? k + (v - v0) / (v1 - v0) : k;
}

/// The axis's values at the plot's two edges (half a sample beyond the first and last centres).
ValueScale edge_range(const Axis& a) {
  if (a.size < 2) return {ScaleKind::linear, named_value(a, 0), named_value(a, 0)};
  auto value = [&](int k) { return named_value(a, plot_index(a, k)); };
  const double lo = value(0) - 0.5 * (value(1) - value(0));
  const double hi = value(a.size - 1) + 0.5 * (value(a.size - 1) - value(a.size - 2));
  // A grid of texel centres on [0, 1] reaches 0 and 1 at the edges: do not tick beyond.
  return {ScaleKind::linear, std::max(lo, std::min(0.0, value(0))), hi};
}

/// Builds the layout; each step adds to it.
struct Builder {
  const Sheet& s;
  const TextMeasure& measure;
  SheetLayout l;

  Box measured(const std::string& text, int size) const { return measure(text, size); }
  int text_width(const std::string& text, int size) const {
    const Box b = measured(text, size);
    return b.x1 - b.x0;
  }

  void label(const std::string& role, const std::string& text, int size, int x, int y, bool vertical = false) {
    const Box b = measured(text, size);
    const Box box = vertical ? Box{x + b.y0, y - b.x1 + 1, x + b.y1, y - b.x0 + 1} : Box{x + b.x0, y + b.y0, x + b.x1, y + b.y1};
    l.labels.push_back({role, text, size, x, y, vertical, box});
  }
  /// Centred on x; vertically centred on y when `middle`, else y is the baseline.
  void centred(const std::string& role, const std::string& text, int size, int x, int y, bool middle = false) {
    const Box b = measured(text, size);
    label(role, text, size, x - (b.x0 + b.x1) / 2, middle ? y - (b.y0 + b.y1) / 2 : y);
  }
  void right_aligned(const std::string& role, const std::string& text, int size, int x, int y_middle) {
    const Box b = measured(text, size);
    label(role, text, size, x - b.x1, y_middle - (b.y0 + b.y1) / 2);
  }
  /// `text` cut (with "...") to fit `width` pixels: the longest prefix that fits, by bisection
  /// (each measure is a call into the module).
  std::string fitted(const std::string& text, int size, int width) const {
    if (text_width(text, size) <= width) return text;
    size_t fits = 0, too_long = text.size();
    while (too_long - fits > 1) {
      const size_t mid = (fits + too_long) / 2;
      (text_width(text.substr(0, mid) + "...", size) <= width ? fits : too_long) = mid;
    }
    return text.substr(0, fits) + "...";
  }
  void frame(const Box& b) {
    l.marks.push_back({b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y0});
    l.marks.push_back({b.x0 - 1, b.y1, b.x1 + 1, b.y1 + 1});
    l.marks.push_back({b.x0 - 1, b.y0, b.x0, b.y1});
    l.marks.push_back({b.x1, b.y0, b.x1 + 1, b.y1});
  }

  const Table& t() const { return s.table; }
  int plot_width() const { return l.block_x * t().width(); }
  int plot_height() const { return l.block_y * t().height(); }
  int slices() const { return t().depth(); }
  int columns() const { return std::min(slices(), max_columns); }
  bool line_plot() const { return t().dimensions() == 1; }
  /// The y axis's ticks: (label, pixel row) for a plot whose bottom row is `bottom`; the value
  /// axis of a line plot, else the table's y axis.
  std::vector<std::pair<std::string, int>> y_ticks(int c, const Box& plot) const;

  std::vector<std::string> bar_labels(int c) const;
  int y_axis_width(int c) const;
  int group_width(int c) const;
  int group(int c, int gx, int gy);  // returns the group's height
  void x_axis(const Box& plot);
  void y_axis(int c, const Box& plot, int gx);
  void bar(int c, const Box& plot);
};

/// The colour bar's tick labels, ends first: the ends with their values (<= / >= when clipped).
std::vector<std::string> Builder::bar_labels(int c) const {
  const ValueScale& v = s.scales[c];
  std::vector<std::string> labels{(v.clipped_low ? "<= " : "") + tick_label(v.lo), (v.clipped_high ? ">= " : "") + tick_label(v.hi)};
  for (double tick : ticks(v, 5)) labels.push_back(tick_label(tick));
  return labels;
}

std::vector<std::pair<std::string, int>> Builder::y_ticks(int c, const Box& plot) const {
  std::vector<std::pair<std::string, int>> out;
  if (line_plot()) {
    const ValueScale& v = s.scales[c];
    for (double tick : ticks(v, std::max(2, plot.height() / 40))) {
      out.push_back({tick_label(tick), plot.y1 - 1 - int(std::lround(v.position(tick) * (plot.height() - 1)))});
    }
    return out;
  }
  const Axis& a = t().axes[1];
  for (double v : ticks(edge_range(a), std::max(2, plot.height() / 50))) {
    const int y = plot.y1 - int(std::lround((sample_position(a, v) + 0.5) * l.block_y));
    if (y >= plot.y0 && y <= plot.y1) out.push_back({tick_label(v), std::max(y, plot.y0)});
  }
  return out;
}

int Builder::y_axis_width(int c) const {
  int widest = 0;
  for (const auto& [text, y] : y_ticks(c, {0, 0, plot_width(), plot_height()})) widest = std::max(widest, text_width(text, tick_size));
  return name_size + 8 + widest + tick_length + 6;
}

int Builder::group_width(int c) const {
  const int panels = y_axis_width(c) + columns() * plot_width() + (columns() - 1) * slice_gap;
  if (line_plot()) return panels;  // no colour bar: the value axis is the scale
  int widest = text_width(s.scales[c].name(), tick_size);
  for (const std::string& b : bar_labels(c)) widest = std::max(widest, text_width(b, tick_size));
  return panels + 20 + bar_width + tick_length + 4 + widest;
}

void Builder::x_axis(const Box& plot) {
  const Axis& a = t().axes[0];
  for (double v : ticks(edge_range(a), std::max(2, plot.width() / (slices() > 1 ? 60 : 70)))) {
    const int x = plot.x0 + int(std::lround((sample_position(a, v) + 0.5) * l.block_x));
    if (x < plot.x0 || x > plot.x1) continue;
    l.marks.push_back({std::min(x, plot.x1 - 1), plot.y1 + 1, std::min(x, plot.x1 - 1) + 1, plot.y1 + 1 + tick_length});
    centred("x_tick", tick_label(v), tick_size, x, plot.y1 + 6 + tick_size);
  }
}

void Builder::y_axis(int c, const Box& plot, int gx) {
  for (const auto& [text, y] : y_ticks(c, plot)) {
    l.marks.push_back({plot.x0 - 1 - tick_length, y, plot.x0 - 1, y + 1});
    right_aligned("y_tick", text, tick_size, plot.x0 - 3 - tick_length, y);
  }
  const Axis& a = t().axes[line_plot() ? 0 : 1];
  const std::string name = line_plot() ? t().channels[c].name + " (" + s.scales[c].name() + " scale)"
                           : named_symbol(a) == a.name ? a.name : a.name + " " + named_symbol(a);
  const Box b = measured(name, name_size);
  label("y_name", name, name_size, gx + 2 - b.y0, (plot.y0 + plot.y1) / 2 + (b.x1 - b.x0) / 2, true);
}

void Builder::bar(int c, const Box& plot) {
  const ValueScale& v = s.scales[c];
  const int x0 = plot.x1 + 20;
  SheetBar b{c, {x0, plot.y0 + cap_height + 2, x0 + bar_width, plot.y1 - cap_height - 2}, {}, {}};
  if (b.bar.height() < 8) b.bar = {x0, plot.y0, x0 + bar_width, plot.y1};  // a 1-D strip: no room for caps
  if (v.clipped_high && b.bar.y0 > plot.y0) b.clip_high = {x0, plot.y0, x0 + bar_width, b.bar.y0 - 2};
  if (v.clipped_low && b.bar.y1 < plot.y1) b.clip_low = {x0, b.bar.y1 + 2, x0 + bar_width, plot.y1};
  frame(b.bar);
  l.bars.push_back(b);
  auto y_of = [&](double value) { return b.bar.y1 - 1 - int(std::lround(v.position(value) * (b.bar.height() - 1))); };
  const std::vector<std::string> labels = bar_labels(c);
  std::vector<int> used;
  auto tick = [&](int y, const std::string& text) {
    for (int u : used) {
      if (std::abs(u - y) < tick_size + 2) return;
    }
    used.push_back(y);
    l.marks.push_back({b.bar.x1 + 1, y, b.bar.x1 + 1 + tick_length, y + 1});
    label("bar_tick", text, tick_size, b.bar.x1 + 3 + tick_length, y - (measured(text, tick_size).y0 + measured(text, tick_size).y1) / 2);
  };
  tick(b.bar.y1 - 1, labels[0]);
  if (v.hi > v.lo) tick(b.bar.y0, labels[1]);
  const std::vector<double> values = ticks(v, 5);
  for (size_t k = 0; k < values.size(); ++k) tick(y_of(values[k]), labels[k + 2]);
  label("bar_name", v.name(), tick_size, x0, plot.y1 + 6 + tick_size);
}

int Builder::group(int c, int gx, int gy) {
  const int width = group_width(c), left = gx + y_axis_width(c);
  label("channel", fitted(s.channel_titles[c], channel_size, width - (left - gx)), channel_size, left, gy + channel_size);
  label("meaning", fitted(s.channel_notes[c], meaning_size, width - (left - gx)), meaning_size, left, gy + channel_size + 18);
  const int slice_title = slices() > 1 ? 28 : 12, top = gy + channel_size + 18 + slice_title;
  const int row_pitch = plot_height() + 6 + tick_size + 8 + slice_title;
  Box plot, first_row;
  for (int k = 0; k < slices(); ++k) {
    const int x0 = left + k % columns() * (plot_width() + slice_gap), y0 = top + k / columns() * row_pitch;
    plot = {x0, y0, x0 + plot_width(), y0 + plot_height()};
    if (k < columns()) first_row = plot;
    l.panels.push_back({c, slices() > 1 ? plot_index(t().axes[2], k) : 0, plot});
    frame(plot);
    if (slices() > 1) {
      const Axis& z = t().axes[2];
      centred("slice", named_symbol(z) + " " + format_number(named_value(z, plot_index(z, k)), 4), note_size,
              (plot.x0 + plot.x1) / 2, y0 - 8);
    }
    x_axis(plot);
    if (k % columns() == 0) y_axis(c, plot, gx);
  }
  if (!line_plot()) bar(c, first_row);
  const Axis& x = t().axes[0];
  const std::string x_name = (named_symbol(x) == x.name ? x.name : x.name + " " + named_symbol(x)) + " (" + x.mapping_text() + ")";
  centred("x_name", x_name, name_size, (left + first_row.x1) / 2, plot.y1 + 12 + tick_size + name_size);
  return plot.y1 + 20 + tick_size + name_size - gy;
}

void title(Builder& b, int& y) {
  for (size_t i = 0; i < b.s.title_lines.size(); ++i) {
    const int size = i == 0 ? title_size : note_size;
    y += i == 0 ? title_size : note_size + 6;
    b.label(i == 0 ? "title" : "note", b.s.title_lines[i], size, margin, y);
  }
  y += 20;
}

void legend(Builder& b, int& y) {
  if (b.s.marked_legend.empty()) return;
  b.l.legend_swatch = {margin, y, margin + 14, y + 14};
  b.frame(b.l.legend_swatch);
  b.label("legend", b.s.marked_legend, note_size, margin + 22, y + 12);
  y += 30;
}

// ---- drawing ------------------------------------------------------------------------------------

const char* const needed_for = "the sheet format";

/// Channel c's colours: its values' positions on its scale, then the colour bar's rows (top row
/// position 1, bottom row 0, so that the bar's end pixels are the map's ends).
struct ChannelColours {
  std::vector<Rgb> values, bar;
};

ChannelColours channel_colours(const Sheet& s, int c, int bar_rows) {
  std::vector<float> positions;
  for (double v : channel_values(s.table, c)) positions.push_back(float(s.scales[c].position(v)));
  for (int k = 0; k < bar_rows; ++k) positions.push_back(bar_rows > 1 ? 1.0f - float(k) / float(bar_rows - 1) : 0.0f);
  std::vector<Rgb> all = colour_map(s.colour_map, positions, needed_for);
  return {{all.begin(), all.end() - bar_rows}, {all.end() - bar_rows, all.end()}};
}

/// A 1-D table's values as a line over its plot: between two samples' centres, each pixel column
/// filled from the line's height there to the next column's, `line_width` pixels thick.
void draw_line(Canvas& canvas, const Sheet& s, const SheetLayout& l, const SheetPanel& p) {
  const Table& t = s.table;
  const ValueScale& v = s.scales[p.channel];
  auto height_at = [&](double k) {  // the line's pixel row at fractional plot-order sample k
    const int k0 = std::clamp(int(std::floor(k)), 0, std::max(0, t.width() - 2)), k1 = std::min(k0 + 1, t.width() - 1);
    const double a = v.position(t.at(plot_index(t.axes[0], k0), 0, p.channel));
    const double b = v.position(t.at(plot_index(t.axes[0], k1), 0, p.channel));
    return p.plot.y1 - 1 - (a + (b - a) * std::clamp(k - k0, 0.0, 1.0)) * (p.plot.height() - 1);
  };
  const Rgb ink = colour_map(s.colour_map, {0.25f}, needed_for)[0];
  for (int px = p.plot.x0 + l.block_x / 2; px < p.plot.x1 - l.block_x / 2; ++px) {
    const double k = (px - p.plot.x0 - l.block_x / 2.0) / l.block_x;
    const double y0 = height_at(k), y1 = height_at(k + 1.0 / l.block_x);
    const int top = int(std::floor(std::min(y0, y1))), bottom = int(std::ceil(std::max(y0, y1)));
    canvas.fill({px, top - line_width / 2, px + 1, bottom + line_width / 2 + 1}, ink);
  }
  for (int k = 0; k < t.width() && !s.marked.empty(); ++k) {  // marked samples: a square on the line
    if (!s.marked[t.index(plot_index(t.axes[0], k), 0, 0, p.channel)]) continue;
    const int x = p.plot.x0 + k * l.block_x + l.block_x / 2, y = int(std::lround(height_at(k)));
    canvas.fill({x - 3, y - 3, x + 4, y + 4}, s.marked_colour);
  }
}

void draw_panel(Canvas& canvas, const Sheet& s, const SheetLayout& l, const SheetPanel& p, const ChannelColours& colours) {
  const Table& t = s.table;
  if (t.dimensions() == 1) return draw_line(canvas, s, l, p);
  for (int py = p.plot.y0; py < p.plot.y1; ++py) {
    const int y = t.dimensions() > 1 ? plot_index(t.axes[1], (p.plot.y1 - 1 - py) / l.block_y) : 0;
    for (int px = p.plot.x0; px < p.plot.x1; px += l.block_x) {
      const int x = plot_index(t.axes[0], (px - p.plot.x0) / l.block_x);
      const size_t value = t.index(x, y, p.slice, p.channel);
      const Rgb c = !s.marked.empty() && s.marked[value] ? s.marked_colour : colours.values[value / t.channel_count()];
      canvas.fill({px, py, px + l.block_x, py + 1}, c);
    }
  }
}

/// A triangle pointing away from the bar, filled with the clipped end's colour.
void draw_cap(Canvas& canvas, const Box& cap, Rgb c, bool up) {
  for (int k = 0; k < cap.height(); ++k) {
    const int row = up ? cap.y1 - 1 - k : cap.y0 + k, half = (cap.width() * (cap.height() - k)) / (2 * cap.height());
    const int mid = (cap.x0 + cap.x1) / 2;
    canvas.fill({mid - half, row, mid + half + (cap.width() % 2), row + 1}, c);
  }
}

void draw_bar(Canvas& canvas, const SheetBar& b, const ChannelColours& colours) {
  for (int k = 0; k < b.bar.height(); ++k) canvas.fill({b.bar.x0, b.bar.y0 + k, b.bar.x1, b.bar.y0 + k + 1}, colours.bar[k]);
  if (b.clip_high.height() > 0) draw_cap(canvas, b.clip_high, colours.bar.front(), true);
  if (b.clip_low.height() > 0) draw_cap(canvas, b.clip_low, colours.bar.back(), false);
}

RgbImage drawn(const Sheet& s, const SheetLayout& l) {
  Canvas canvas(l.width, l.height, white);
  for (int c = 0; c < s.table.channel_count(); ++c) {
    const auto bar = std::find_if(l.bars.begin(), l.bars.end(), [&](const SheetBar& b) { return b.channel == c; });
    const ChannelColours colours = channel_colours(s, c, bar == l.bars.end() ? 0 : bar->bar.height());
    for (const SheetPanel& p : l.panels) {
      if (p.channel == c) draw_panel(canvas, s, l, p, colours);
    }
    if (bar != l.bars.end()) draw_bar(canvas, *bar, colours);
  }
  for (const Box& m : l.marks) canvas.fill(m, black);
  if (l.legend_swatch.width() > 0) canvas.fill(l.legend_swatch, s.marked_colour);
  for (const SheetLabel& label : l.labels) canvas.text(label.x, label.y, label.text, label.size, black, label.vertical);
  return canvas.rgb();
}

// ---- text chunks --------------------------------------------------------------------------------

Texts layout_texts(const Sheet& s, const SheetLayout& l, const std::string& prefix) {
  const Table& t = s.table;
  const std::string key = "brdfbake:" + prefix + ".";
  Texts m{{key + "size", std::to_string(l.width) + " " + std::to_string(l.height)},
          {key + "orientation", s.orientation},
          {key + "colour_map", s.colour_map + " (OpenImageIO's, linear values shown through the display)"},
          {key + "boxes", "pixels x0 y0 x1 y1, y down, x1 and y1 exclusive; a panel's samples are blocks of " +
                              std::to_string(l.block_x) + " x " + std::to_string(l.block_y) + " pixels"}};
  for (const SheetPanel& p : l.panels) {
    const std::string slice = t.dimensions() == 3 ? "." + std::to_string(p.slice) : "";
    m.push_back({key + "channel." + t.channels[p.channel].name + ".panel" + slice, box_text(p.plot)});
  }
  for (const SheetBar& b : l.bars) {
    const ValueScale& v = s.scales[b.channel];
    m.push_back({key + "channel." + t.channels[b.channel].name + ".bar",
                 box_text(b.bar) + "; top row " + format_number(v.hi, 17) + ", bottom row " + format_number(v.lo, 17)});
  }
  for (int channel = 0; channel < t.channel_count(); ++channel) {
    const ValueScale& v = s.scales[channel];
    const std::string c = key + "channel." + t.channels[channel].name + ".";
    if (t.dimensions() == 1) m.push_back({c + "line", "the values on the vertical axis, a line plot: top row " + format_number(v.hi, 17) + ", bottom row " + format_number(v.lo, 17)});
    m.push_back({c + "range", format_number(v.lo, 17) + " " + format_number(v.hi, 17)});
    m.push_back({c + "values", format_number(v.min, 17) + " " + format_number(v.max, 17)});
    m.push_back({c + "scale", v.name() + ": " + v.text()});
  }
  if (l.legend_swatch.width() > 0) m.push_back({key + "legend", box_text(l.legend_swatch) + ": " + s.marked_legend});
  return m;
}

}  // namespace

std::string orientation_text(const Table& file) {
  const Table& t = file;
  const bool swap = drawn_transposed(t);
  const Axis& x = t.axes[swap ? 1 : 0];
  std::string s = x.name + " increasing to the right (" + file_order_text(x, file_samples(t, true), "left", "right") + ")";
  if (t.dimensions() > 1) {
    const Axis& y = t.axes[swap ? 0 : 1];
    s += "; " + y.name + " increasing upward, as in a plot (" + file_order_text(y, file_samples(t, false), "bottom", "top") + ")";
  }
  if (t.dimensions() > 2) s += "; one panel per " + t.axes[2].name + " slice, increasing to the right";
  if (swap) s += "; " + transposed_note(t);
  return s;
}

SheetLayout sheet_layout(const Sheet& s, const TextMeasure& measure) {
  // The same texts are measured many times (widths of groups, ticks): once each is enough.
  std::map<std::pair<std::string, int>, Box> measured;
  const TextMeasure once = [&](const std::string& text, int size) {
    const auto key = std::make_pair(text, size);
    const auto found = measured.find(key);
    return found != measured.end() ? found->second : measured[key] = measure(text, size);
  };
  Builder b{s, once, {}};
  std::tie(b.l.block_x, b.l.block_y) = blocks(s.table);
  int y = margin;
  title(b, y);
  // 2-D: the channels side by side; 1-D and 3-D (a row of slices each): one above the other.
  const bool side_by_side = s.table.dimensions() == 2;
  int x = margin, right = 0;
  for (int c = 0; c < s.table.channel_count(); ++c) {
    const int height = b.group(c, x, y);
    right = std::max(right, x + b.group_width(c));
    if (side_by_side) {
      x += b.group_width(c) + group_gap;
    } else {
      y += height + 16;
    }
  }
  if (side_by_side) y += b.l.panels.empty() ? 0 : b.l.panels.back().plot.y1 + 20 + tick_size + name_size - y + 16;
  legend(b, y);
  for (const SheetLabel& label : b.l.labels) right = std::max(right, label.box.x1);
  b.l.width = right + margin;
  b.l.height = y - 16 + margin;
  b.l.margins = {{0, 0, b.l.width, margin - 8}, {0, 0, margin - 4, b.l.height}, {b.l.width - margin + 4, 0, b.l.width, b.l.height},
                 {0, b.l.height - margin + 4, b.l.width, b.l.height}};
  return b.l;
}

std::string sheet_picture(const Sheet& s, const PreviewOptions& o, const Texts& texts, const std::string& prefix) {
  const DisplayConversion display = display_conversion(o);
  const SheetLayout l = sheet_layout(s, text_box);
  // The canvas holds 16 bytes a pixel: refuse a picture no one could look at before allocating it.
  if (size_t(l.width) * size_t(l.height) > max_pixels) {
    throw UserError("table '" + s.table.name + "': its " + prefix + " would be " + std::to_string(l.width) + " x " +
                    std::to_string(l.height) + " pixels, more than " + std::to_string(max_pixels >> 20) +
                    " Mpixels: drop the sheet format for a table this large");
  }
  RgbImage image = drawn(s, l);
  display.apply(image);
  Texts all = texts;
  const Texts where = layout_texts(s, l, prefix);
  all.insert(all.end(), where.begin(), where.end());
  all.push_back({"brdfbake:colour", display.colour});
  return display_png(image, all, display.srgb);
}

namespace {

std::string model_text(const Table& t) {
  std::string s;
  for (const char* key : {"distribution", "masking", "fresnel", "layout", "sheen"}) {
    const std::string v = t.attribute(key);
    if (!v.empty()) s += (s.empty() ? "" : ", ") + std::string(key) + " " + v;
  }
  return s.empty() ? "" : s + "; ";
}

std::string axis_line(const char* which, const Axis& a) {
  return std::string(which) + ": " + a.name + " (" + a.mapping_text() + ") at " + a.sampling_text();
}

}  // namespace

Sheet table_sheet(const Table& t) {
  Sheet s{upright(t), {}, "viridis", {}, {}, {}, {}, {}, {}, orientation_text(t)};
  s.title_lines.push_back(t.name + "  (" + t.kind + "): " + model_text(t) + t.shape_text() + ", " + name(t.storage) +
                          ", error estimate " + format_number(t.max_error(), 2));
  s.title_lines.push_back("As in a plot: " + s.orientation);
  const char* which[3] = {"x", "y", "z"};
  for (int a = 0; a < t.dimensions(); ++a) s.title_lines.push_back(axis_line(which[a], t.axes[a]));
  for (int c = 0; c < t.channel_count(); ++c) {
    s.scales.push_back(choose_scale(channel_values(t, c)));
    const ValueScale& v = s.scales[c];
    s.channel_titles.push_back(t.channels[c].name + "   values " + tick_label(v.min) + " to " + tick_label(v.max) + ", " +
                               v.name() + " scale");
    s.channel_notes.push_back(t.channels[c].meaning);
  }
  return s;
}

std::string sheet_png(const Table& t, const PreviewOptions& o) {
  if (t.dimensions() < 1 || t.dimensions() > 3 || t.values.empty()) throw UserError("table '" + t.name + "': a sheet needs a 1-D, 2-D or 3-D table");
  Texts texts{{"Title", "brdfbake sheet of " + t.name},
              {"Description", "A sheet of the table " + t.name + " for people, not data: one panel per channel on a "
                              "colour map with its colour bar, axes in physical coordinates, roughness upward."},
              {"Software", std::string("brdfbake ") + version},
              {"brdfbake:sheet", "a sheet, not data"}};
  const Description d = describe(t);
  texts.insert(texts.end(), d.begin(), d.end());
  return sheet_picture(table_sheet(t), o, texts, "sheet");
}

void write_sheet(const Table& t, const std::string& path, const PreviewOptions& o) {
  write_picture(path, [&] { return sheet_png(t, o); });
}

}  // namespace brdfbake
