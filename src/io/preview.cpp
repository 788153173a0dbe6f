// SPDX-License-Identifier: MIT
// Colour-managed previews: NAME.preview.png, a picture of a table for people, never data.
//
// Channels to RGB (1 channel: grey; 2: R, G with B = 0; 3: R, G, B), per kind:
//   dfg (scale-bias layout)  R = A, G = B, B = 0
//   dfg (filament layout)    R = B, G = E, B = 0
//   energy                   grey, R = G = B = E
//   eavg (1-D)               a grey strip, R = G = B = E_avg
//   g1                       R = Lambda, G = G1, B = 0
// Exposure: channel c is shown at its position on the scale io/value_scale.h chooses for its
// values over the whole table (all slices, so that slices compare): linear over min..max, log, or
// the 1st..99th percentile, so that g1's Lambda (0..62.5, most values below 1) and Filament's
// cloth channel (up to 21.8) are seen. brdfbake:channel.* in the PNG states each scale.
// Colour: those positions are scene-linear values, converted to the display by io/display_png.h.
// Layout (io/plot_order.h), as in a plot and as on the sheet: sample i of x in column i (left to
// right, increasing physical order); the y axis (roughness) increasing upward, its lowest value
// in the bottom row; the z slices of a 3-D table side by side, slice 0 (lowest z) at the left,
// separated by a white gap. A table storing roughness along x (Cycles') is drawn transposed, so
// that roughness still runs upward (brdfbake:image.transposed says so). Enlarged by nearest neighbour into s x s pixel blocks, s the smallest
// integer giving a short side of at least 256 pixels; a 1-D table becomes a strip 256 pixels tall
// and at least 1024 wide. The PNG text chunks (brdfbake:image.*) say all this for the file at hand.
#include "brdfbake/io/preview.h"

#include <algorithm>
#include <string>
#include <vector>

#include "io/display_png.h"
#include "io/plot_order.h"
#include "io/value_scale.h"
#include "platform/atomic_file.h"
#include "brdfbake/version.h"

namespace brdfbake {
namespace {

constexpr int min_short_side = 256;    // pixels: small tables must still be seen
constexpr int min_strip_width = 1024;  // pixels: a 1-D table is a strip at least 4:1

using Problem = PictureProblem;

int ceil_div(int a, int b) { return (a + b - 1) / b; }

/// Each channel's scale: the shared choice (value_scale.h), or 0..1 as the values are.
std::vector<ValueScale> channel_scales(const Table& t, bool normalise) {
  std::vector<ValueScale> scales;
  for (int c = 0; c < t.channel_count(); ++c) {
    const std::vector<double> v = channel_values(t, c);
    scales.push_back(normalise ? choose_scale(v) : with_limits(linear_scale(v), 0, 1));
  }
  return scales;
}

// ---- pixels -------------------------------------------------------------------------------------

struct Scale {
  int x = 1, y = 1;  ///< pixels per sample
  int gap = 0;       ///< pixel columns between two slices of a 3-D table
};

Scale enlargement(const Table& t) {
  if (t.dimensions() == 1) return {ceil_div(min_strip_width, t.width()), min_short_side};
  const int s = ceil_div(min_short_side, std::min(t.width() * t.depth(), t.height()));
  return {s, s, t.dimensions() == 3 ? std::max(4, s * t.width() / 16) : 0};
}

/// The picture in scene-linear RGB, enlarged: each sample a block, in plot order (plot_order.h),
/// the gaps between slices white.
RgbImage linear_picture(const Table& t, const std::vector<ValueScale>& scales, Scale s) {
  const int slice_width = s.x * t.width(), pitch = slice_width + s.gap, n = t.channel_count();
  RgbImage image{pitch * t.depth() - s.gap, s.y * t.height(), {}};
  image.rgb.assign(size_t(image.width) * image.height * 3, 1.0f);
  for (int py = 0; py < image.height; ++py) {
    const int y = t.dimensions() > 1 ? plot_index(t.axes[1], t.height() - 1 - py / s.y) : 0;
    for (int px = 0; px < image.width; ++px) {
      if (px % pitch >= slice_width) continue;  // the gap
      const int z = px / pitch, x = plot_index(t.axes[0], px % pitch / s.x);
      float* pixel = &image.rgb[(size_t(py) * image.width + px) * 3];
      for (int c = 0; c < 3; ++c) pixel[c] = 0;
      for (int c = 0; c < n; ++c) pixel[c] = static_cast<float>(scales[c].position(t.at(x, y, z, c)));
      if (n == 1) pixel[1] = pixel[2] = pixel[0];  // one channel: grey
    }
  }
  return image;
}

// ---- metadata -----------------------------------------------------------------------------------

/// "pixel columns 2i to 2i + 1" for `what` = "columns", sample index `i`, block size `s`.
std::string block_text(const std::string& what, const std::string& i, int s) {
  const std::string first = (s > 1 ? std::to_string(s) : "") + i;
  return "pixel " + what + " " + first + (s > 1 ? " to " + first + " + " + std::to_string(s - 1) : "");
}

std::string axis_text(const std::string& key, const Axis& a) {
  return key + " axis " + a.name + " (" + a.mapping_text() + ") at " + a.sampling_text();
}

Texts layout_texts(const Table& file, const Table& t, Scale s) {
  const std::string per_slice = t.dimensions() == 3 ? " of its slice" : "";
  const Axis& x = t.axes[0];
  Texts m{{"brdfbake:image.left_to_right", axis_text("x", x) + ": the i-th lowest " + x.name + " in " +
                                               block_text("columns", "i", s.x) + per_slice + "; " +
                                               file_order_text(x, file_samples(file, true), "left", "right")}};
  m.push_back({"brdfbake:image.bottom_to_top",
               t.dimensions() == 1 ? "nothing: a 1-D table, every row the same"
                                   : axis_text("y", t.axes[1]) + ": increasing upward, as in a plot: the i-th lowest " +
                                         t.axes[1].name + " in " + block_text("rows", "i", s.y) +
                                         " counted from the bottom; " +
                                         file_order_text(t.axes[1], file_samples(file, false), "bottom", "top")});
  if (drawn_transposed(file)) m.push_back({"brdfbake:image.transposed", transposed_note(file)});
  if (t.dimensions() == 3) {
    const Axis& z = t.axes[2];
    m.push_back({"brdfbake:image.slices",
                 axis_text("z", z) + ": the slices side by side, the i-th lowest " + z.name + " from pixel column " +
                     std::to_string(s.x * t.width() + s.gap) + "i, each " + std::to_string(s.x * t.width()) +
                     " wide, with white gaps of " + std::to_string(s.gap) + " columns between them; " +
                     file_order_text(z, "slice", "left", "right")});
  }
  m.push_back({"brdfbake:image.scale", "nearest neighbour: each sample is a block of " + std::to_string(s.x) +
                                           " x " + std::to_string(s.y) + " pixels"});
  return m;
}

std::string channel_text(const Channel& c, const ValueScale& s) {
  return c.name + ", drawn as its position 0..1 on a " + s.name() + " scale: " + s.text();
}

Texts channel_texts(const Table& t, const std::vector<ValueScale>& scales) {
  if (t.channel_count() == 1) return {{"brdfbake:channel.grey", "R = G = B = " + channel_text(t.channels[0], scales[0])}};
  Texts m;
  for (int c = 0; c < t.channel_count(); ++c) {
    m.push_back({std::string("brdfbake:channel.") + "RGB"[c], channel_text(t.channels[c], scales[c])});
  }
  if (t.channel_count() == 2) m.push_back({"brdfbake:channel.B", "0 (the table has 2 channels)"});
  return m;
}

Texts metadata(const Table& file, const Table& t, const std::vector<ValueScale>& scales, Scale s, const std::string& colour) {
  Texts m{{"Title", "brdfbake preview of " + t.name},
          {"Description", "A picture of the table " + t.name + " for people, not data: each channel on its own scale "
                          "(linear, log or percentile), colour-managed for a display and rounded to 8 bits. Read the values "
                          "from the table's EXR, KTX2 or header file."},
          {"Software", std::string("brdfbake ") + version},
          {"brdfbake:preview", "a preview, not data"},
          {"brdfbake:table", t.name},
          {"brdfbake:kind", t.kind}};
  const Texts layout = layout_texts(file, t, s), channels = channel_texts(t, scales);
  m.insert(m.end(), layout.begin(), layout.end());
  m.insert(m.end(), channels.begin(), channels.end());
  m.push_back({"brdfbake:colour", colour});
  return m;
}

void check_shape(const Table& t) {
  if (t.dimensions() < 1 || t.dimensions() > 3 || t.values.empty()) throw Problem("not a 1-D, 2-D or 3-D table");
  if (t.channel_count() < 1 || t.channel_count() > 3) {
    throw Problem("a preview shows 1 to 3 channels, the table has " + std::to_string(t.channel_count()));
  }
}

}  // namespace

void check_preview_options(const PreviewOptions& options) { display_conversion(options); }

std::string preview_png(const Table& t, const PreviewOptions& options) {
  check_shape(t);
  const DisplayConversion display = display_conversion(options);
  const Table drawn = upright(t);  // roughness upward (plot_order.h)
  const std::vector<ValueScale> scales = channel_scales(drawn, options.normalise);
  const Scale scale = enlargement(drawn);
  RgbImage image = linear_picture(drawn, scales, scale);
  display.apply(image);
  return display_png(image, metadata(t, drawn, scales, scale, display.colour), display.srgb);
}

void write_preview(const Table& t, const std::string& path, const PreviewOptions& options) {
  write_picture(path, [&] { return preview_png(t, options); });
}

}  // namespace brdfbake
