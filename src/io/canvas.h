// SPDX-License-Identifier: MIT
// A drawing surface for the sheet and the diff heatmap: scene-linear RGBA floats, row 0 at the
// top. Rectangles are filled here in C++; text and colour maps come from the OpenImageIO module
// (image_module/abi.h), which draws into the same memory. Colours are scene-linear so that the
// finished canvas goes through the same OpenColorIO display conversion as a preview
// (io/display_png.h): with an sRGB display a colour-map colour comes out as the colour map's own
// 8-bit value (matplotlib's viridis(0) = 68, 1, 84).
#pragma once

#include <string>
#include <vector>

#include "io/display_png.h"

namespace brdfbake {

/// A rectangle of pixels [x0, x1) x [y0, y1), y down.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  friend bool operator==(const Box&, const Box&) = default;
};

/// "x0 y0 x1 y1", for text chunks.
std::string box_text(const Box& b);

/// A scene-linear colour.
struct Rgb {
  float r = 0, g = 0, b = 0;
};

inline constexpr Rgb white{1, 1, 1}, black{0, 0, 0};

/// Colour map `name` ("viridis", "magma") at `positions` in [0, 1], scene-linear. OpenImageIO 2.4
/// gives its maps linear (its knots are matplotlib's sRGB values through the sRGB EOTF: viridis(0)
/// = 0.0580, 0.0004, 0.0887, displayed 68, 1, 84), not sRGB-encoded as image_module/abi.h's
/// comment says. `needed_for` names what needs the module, for its error.
std::vector<Rgb> colour_map(const std::string& name, const std::vector<float>& positions, const std::string& needed_for);

/// The box `text` covers at `pixel_size`, relative to its origin on the baseline (module font).
Box text_box(const std::string& text, int pixel_size);

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }

  /// Fills `b` (clipped to the canvas).
  void fill(const Box& b, Rgb c);
  /// A frame `thickness` pixels wide just inside `b`.
  void frame(const Box& b, Rgb c, int thickness = 1);
  /// Text with its origin (left end of the baseline) at (x, y); vertical: read bottom to top,
  /// running upward from (x, y), as image_module/abi.h's draw_text.
  void text(int x, int y, const std::string& text, int pixel_size, Rgb c, bool vertical = false);

  /// The pixels as RGB (alpha dropped: the background is opaque).
  RgbImage rgb() const;

 private:
  int width_, height_;
  std::vector<float> rgba_;
};

}  // namespace brdfbake
