// SPDX-License-Identifier: MIT
// Text and colour maps with OpenImageIO: ImageBufAlgo::text_size, render_text and color_map on
// buffers the caller owns (image_module/abi.h). The font is DejaVu Sans (Debian's
// fonts-dejavu-core), named so that OpenImageIO finds it among the system fonts.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <string>
#include <vector>

#include "image_module/parts.h"

namespace brdfbake::oiio {
namespace {

namespace IBA = OIIO::ImageBufAlgo;

constexpr const char* font = "DejaVuSans";

/// The caller's RGBA floats as an ImageBuf: no copy, drawn into in place.
OIIO::ImageBuf wrapped(brdfbake_canvas* canvas) {
  const OIIO::ImageSpec spec(canvas->width, canvas->height, 4, OIIO::TypeDesc::FLOAT);
  return OIIO::ImageBuf(spec, canvas->rgba);
}

/// `text` drawn on a transparent buffer just its size, origin at the text box's corner: the
/// colour and its coverage premultiplied, as render_text leaves them over transparent black.
bool text_layer(OIIO::ImageBuf& layer, const OIIO::ROI& box, const std::string& text, int pixel_size, const float rgba[4]) {
  layer.reset(OIIO::ImageSpec(box.width(), box.height(), 4, OIIO::TypeDesc::FLOAT));
  IBA::zero(layer);
  return IBA::render_text(layer, -box.xbegin, -box.ybegin, text, pixel_size, font, OIIO::cspan<float>(rgba, 4));
}

/// `layer` (premultiplied) over the canvas with its top-left pixel at (x0, y0), clipped.
void composite(brdfbake_canvas* canvas, const OIIO::ImageBuf& layer, int x0, int y0) {
  const int w = layer.spec().width, h = layer.spec().height;
  std::vector<float> pixels(size_t(w) * h * 4);
  layer.get_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, pixels.data());
  for (int y = std::max(0, -y0); y < h && y0 + y < canvas->height; ++y) {
    for (int x = std::max(0, -x0); x < w && x0 + x < canvas->width; ++x) {
      const float* src = &pixels[(size_t(y) * w + x) * 4];
      float* dst = &canvas->rgba[(size_t(y0 + y) * canvas->width + x0 + x) * 4];
      for (int c = 0; c < 4; ++c) dst[c] = src[c] + dst[c] * (1 - src[3]);
    }
  }
}

}  // namespace

int text_box(const char* text, int pixel_size, int box[4], char* error, size_t error_size) {
  const OIIO::ROI r = IBA::text_size(text, pixel_size, font);
  if (!r.defined()) return fail(std::string("cannot measure text in the font ") + font + ": " + OIIO::geterror(), error, error_size);
  box[0] = r.xbegin, box[1] = r.ybegin, box[2] = r.xend, box[3] = r.yend;
  return 0;
}

int draw_text(brdfbake_canvas* canvas, int x, int y, const char* text, int pixel_size, const float rgba[4], int vertical,
              char* error, size_t error_size) {
  if (!vertical) {
    OIIO::ImageBuf target = wrapped(canvas);
    if (IBA::render_text(target, x, y, text, pixel_size, font, OIIO::cspan<float>(rgba, 4))) return 0;
    return fail("cannot draw text: " + target.geterror(), error, error_size);
  }
  // render_text draws only horizontally: draw into a layer, turn it a quarter anticlockwise
  // (rotate270 turns clockwise by three quarters) and lay it over the canvas.
  const OIIO::ROI box = IBA::text_size(text, pixel_size, font);
  if (!box.defined()) return fail(std::string("cannot measure text in the font ") + font + ": " + OIIO::geterror(), error, error_size);
  OIIO::ImageBuf layer;
  if (!text_layer(layer, box, text, pixel_size, rgba)) return fail("cannot draw text: " + layer.geterror(), error, error_size);
  const OIIO::ImageBuf turned = IBA::rotate270(layer);
  if (turned.has_error()) return fail("cannot turn text: " + turned.geterror(), error, error_size);
  // Text point (bx, by) lands at (x + by, y - bx): the text's top-left corner (xbegin, ybegin)
  // sits at the turned layer's bottom-left, so its top-left is (x + ybegin, y - xend + 1).
  composite(canvas, turned, x + box.ybegin, y - box.xend + 1);
  return 0;
}

int colour_map(const char* name, const float* values, size_t count, float* rgb, char* error, size_t error_size) {
  if (count == 0) return 0;
  const OIIO::ImageBuf src(OIIO::ImageSpec(int(count), 1, 1, OIIO::TypeDesc::FLOAT), const_cast<float*>(values));
  const OIIO::ImageBuf mapped = IBA::color_map(src, 0, name);
  if (mapped.has_error() || mapped.nchannels() != 3) {
    return fail(std::string("no colour map '") + name + "': " + mapped.geterror(), error, error_size);
  }
  mapped.get_pixels(OIIO::ROI(0, int(count), 0, 1, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, rgb);
  return 0;
}

}  // namespace brdfbake::oiio
