// SPDX-License-Identifier: MIT
// Colour conversion and PNG encoding of pictures for people (io/display_png.h).
//
// Tag: an sRGB chunk (with its gAMA and cHRM fallbacks) when the colour module says the display is
// sRGB; otherwise none, and brdfbake:colour says why (colour_module/ocio_display.cpp).
#include "io/display_png.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "platform/atomic_file.h"
#include "platform/colour_module.h"
#include "platform/input_file.h"
#include "platform/install_location.h"

namespace brdfbake {
namespace {

using Problem = PictureProblem;

// ---- The colour config --------------------------------------------------------------------------

/// The project's config: the source tree's, else the installed PREFIX/share/brdfbake/ocio beside
/// PREFIX/bin/ (an installed binary whose source tree is gone).
std::string project_config() {
  if (std::filesystem::exists(BRDFBAKE_DEFAULT_OCIO)) return BRDFBAKE_DEFAULT_OCIO;
  const std::filesystem::path exe = executable_path();
  const auto installed = exe.parent_path().parent_path() / "share" / "brdfbake" / "ocio" / "config.ocio";
  return std::filesystem::exists(installed) ? installed.string() : BRDFBAKE_DEFAULT_OCIO;
}

std::string config_path(const PreviewOptions& o) {
  if (!o.config.empty()) return o.config;
  const char* env = std::getenv("OCIO");
  return env && *env ? env : project_config();
}

/// Where config_path(o) came from: the setting a user must fix.
std::string config_origin(const PreviewOptions& o) {
  if (!o.config.empty()) return "from --ocio";
  const char* env = std::getenv("OCIO");
  return env && *env ? "from $OCIO" : "the project's default";
}

// ---- PNG ----------------------------------------------------------------------------------------

void append_bytes(png_structp png, png_bytep data, size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void keep_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_warning(png_structp, png_const_charp) {}

/// tEXt for ASCII, uncompressed iTXt (UTF-8) otherwise; the strings must outlive the result.
png_text text_chunk(const std::pair<std::string, std::string>& kv) {
  const bool ascii = std::all_of(kv.second.begin(), kv.second.end(), [](unsigned char c) { return c < 0x80; });
  png_text chunk{};
  chunk.compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
  chunk.key = const_cast<char*>(kv.first.c_str());
  chunk.text = const_cast<char*>(kv.second.c_str());
  return chunk;
}

/// 8-bit RGB pixels, row by row, top row first.
struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

/// The libpng calls. libpng reports errors by longjmp to here, so this function owns nothing
/// that needs a destructor.
bool write_png(png_structp png, png_infop info, const Picture& p, std::vector<png_text>& texts,
               std::vector<png_bytep>& rows, bool srgb) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, p.width, p.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  // Fixed settings (and no tIME chunk): the same table gives the same bytes.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_set_compression_level(png, 9);
  png_set_compression_mem_level(png, 8);
  png_set_compression_window_bits(png, 15);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  return true;
}

}  // namespace

void DisplayConversion::apply(RgbImage& image) const { module->apply(cpu.get(), image.rgb.data(), image.width, image.height); }

/// Errors are about the config, not the file being written: OutputError, not PictureProblem.
DisplayConversion display_conversion(const PreviewOptions& o) {
  const std::string file = config_path(o), origin = " (" + config_origin(o) + "): ";
  require_regular_input(file, "the colour config (" + config_origin(o) + ")");  // OCIO's open would wait on a FIFO
  const brdfbake_colour_module& m = colour_module("a picture (colour config " + file + ")");
  brdfbake_colour_conversion* opened = nullptr;
  brdfbake_colour_info info{};
  int problem = 0;
  char error[512] = "";
  if (m.open(file.c_str(), o.display.c_str(), o.view.c_str(), &opened, &info, &problem, error, sizeof error) != 0) {
    if (problem == BRDFBAKE_COLOUR_UNUSABLE) throw OutputError(file + ": cannot use the colour config" + origin + "it has " + error);
    throw OutputError(file + ": cannot read the colour config" + origin + error);
  }
  DisplayConversion d;
  d.module = &m;
  d.cpu = std::shared_ptr<brdfbake_colour_conversion>(opened, m.close);
  d.srgb = info.srgb != 0;
  d.colour = info.colour;
  return d;
}

uint8_t quantised(float v) { return v > 0 ? static_cast<uint8_t>(std::lround(std::min(1.0, double(v)) * 255.0)) : 0; }

std::string display_png(const RgbImage& image, const Texts& texts, bool srgb) {
  Picture p{image.width, image.height, std::vector<uint8_t>(image.rgb.size())};
  std::transform(image.rgb.begin(), image.rgb.end(), p.rgb.begin(), quantised);
  std::string error, bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, keep_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Problem("libpng could not start");
  }
  png_set_write_fn(png, &bytes, append_bytes, nullptr);
  std::vector<png_text> chunks;
  for (const auto& kv : texts) chunks.push_back(text_chunk(kv));
  std::vector<png_bytep> rows;
  for (int y = 0; y < p.height; ++y) rows.push_back(const_cast<png_bytep>(&p.rgb[size_t(y) * p.width * 3]));
  const bool ok = write_png(png, info, p, chunks, rows, srgb);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw Problem("libpng: " + error);
  return bytes;
}

void write_picture(const std::string& path, const std::function<std::string()>& draw) {
  try {
    write_text_file(path, draw());  // bytes as they are (binary mode), through an AtomicFile
  } catch (const PictureProblem& e) {
    throw OutputError("cannot write " + path + ": " + e.what());
  }
}

}  // namespace brdfbake
