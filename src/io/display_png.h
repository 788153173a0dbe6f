// SPDX-License-Identifier: MIT
// Pictures for people, shared by the preview, the sheet and the diff heatmap: scene-linear RGB
// through an OpenColorIO display and view, then an 8-bit PNG with an sRGB chunk (when the display
// is sRGB) and text chunks, written with fixed settings so that the same picture gives the same
// bytes. The colour config is PreviewOptions::config, else $OCIO, else the project's
// configs/ocio/config.ocio (sRGB display, Standard view: the sRGB curve). OpenColorIO itself is in
// a module (colour_module/abi.h), loaded by the first picture.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <functional>

#include "brdfbake/io/preview.h"
#include "colour_module/abi.h"

namespace brdfbake {

/// A reason a picture cannot be made; its writer names the file in the OutputError.
struct PictureProblem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Float RGB pixels, row by row, top row first.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

/// A PNG's text chunks, in order.
using Texts = std::vector<std::pair<std::string, std::string>>;

/// How scene-linear values reach the display.
struct DisplayConversion {
  std::shared_ptr<brdfbake_colour_conversion> cpu;  ///< the module's, closed by the module
  const brdfbake_colour_module* module = nullptr;
  bool srgb = false;   ///< tag the PNG sRGB
  std::string colour;  ///< what was done, for brdfbake:colour

  /// Converts `image` (scene-linear) to display values, in place.
  void apply(RgbImage& image) const;
};

/// The conversion PreviewOptions ask for. Errors are about the config: OutputError naming it.
DisplayConversion display_conversion(const PreviewOptions& o);

/// Display value v as 8 bits: round(255 v), v clamped to [0, 1].
uint8_t quantised(float v);

/// The 8-bit RGB PNG of display values `image`; throws PictureProblem if libpng fails.
std::string display_png(const RgbImage& image, const Texts& texts, bool srgb);

/// Writes the picture `draw()` makes to `path` atomically; a PictureProblem becomes the
/// OutputError "cannot write PATH: ...".
void write_picture(const std::string& path, const std::function<std::string()>& draw);

}  // namespace brdfbake
