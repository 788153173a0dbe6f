// SPDX-License-Identifier: MIT
// Colour-managed previews: NAME.preview.png, a picture of a table for people, never data.
//
// Channels to RGB (1 channel: grey; 2: R, G with B = 0; 3: R, G, B), per kind:
//   dfg (scale-bias layout)  R = A, G = B, B = 0
//   dfg (filament layout)    R = B, G = E, B = 0
//   energy                   grey, R = G = B = E
//   eavg (1-D)               a grey strip, R = G = B = E_avg
//   g1                       R = Lambda, G = G1, B = 0
// Exposure: channel c is shown as (v - min_c) / (max_c - min_c), min_c and max_c taken over the
// whole table (all slices, so that slices compare), so that every channel spans the full range; a
// constant channel shows as 0. brdfbake:channel.* in the PNG states min_c and max_c.
// Colour: those values are scene-linear (the config's scene_linear role); OpenColorIO converts them
// to a display and view (empty: the config's defaults) of the config PreviewOptions::config, else
// $OCIO, else the project's configs/ocio/config.ocio (sRGB display, Standard view: the sRGB curve).
// Then 8 bits: round(255 v), v clamped to [0, 1].
// Layout: sample i of x in column i (left to right); sample j of y in row j, row 0 (the lowest
// roughness) at the top, as in the EXR files; the z slices of a 3-D table side by side, slice 0 at
// the left. Enlarged by nearest neighbour into s x s pixel blocks, s the smallest integer giving
// a short side of at least 256 pixels; a 1-D table becomes a strip 256 pixels tall and at least
// 1024 wide. The PNG text chunks (brdfbake:image.*) say all this for the file at hand.
// Tag: an sRGB chunk (with its gAMA and cHRM fallbacks) when the display is sRGB (its name says so
// and the view is not data); otherwise none, and brdfbake:colour says why.
#include "brdfbake/io/preview.h"

#include <OpenColorIO/OpenColorIO.h>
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
#include <stdexcept>
#include <utility>
#include <vector>

#include "platform/atomic_file.h"
#include "platform/input_file.h"
#include "platform/install_location.h"
#include "brdfbake/version.h"

namespace OCIO = OCIO_NAMESPACE;

namespace brdfbake {
namespace {

constexpr int min_short_side = 256;    // pixels: small tables must still be seen
constexpr int min_strip_width = 1024;  // pixels: a 1-D table is a strip at least 4:1

/// A reason the preview cannot be made; write_preview names the file in the OutputError.
struct Problem : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

int ceil_div(int a, int b) { return (a + b - 1) / b; }

// ---- values to linear RGB -------------------------------------------------------------------

struct Range {
  double min = INFINITY, max = -INFINITY;
};

std::vector<Range> channel_ranges(const Table& t) {
  std::vector<Range> ranges(t.channel_count());
  for (size_t i = 0; i < t.values.size(); ++i) {
    Range& r = ranges[i % ranges.size()];
    r.min = std::min(r.min, t.values[i]);
    r.max = std::max(r.max, t.values[i]);
  }
  return ranges;
}

double normalised(double v, const Range& r) { return r.max > r.min ? (v - r.min) / (r.max - r.min) : 0.0; }

/// Float RGB pixels, row by row, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

/// One pixel per sample, the z slices side by side: the normalised channels as linear RGB.
Image linear_image(const Table& t, const std::vector<Range>& ranges) {
  const int w = t.width(), h = t.height(), n = t.channel_count();
  Image image{w * t.depth(), h, std::vector<float>(size_t(w) * t.depth() * h * 3, 0.0f)};
  for (int z = 0; z < t.depth(); ++z) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float* pixel = &image.rgb[(size_t(y) * image.width + size_t(z) * w + x) * 3];
        for (int c = 0; c < n; ++c) pixel[c] = static_cast<float>(normalised(t.at(x, y, z, c), ranges[c]));
        if (n == 1) pixel[1] = pixel[2] = pixel[0];  // one channel: grey
      }
    }
  }
  return image;
}

// ---- OpenColorIO --------------------------------------------------------------------------------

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

/// "a, b, c" from count names got by index.
std::string joined(int count, const std::function<const char*(int)>& name_at) {
  std::string s;
  for (int i = 0; i < count; ++i) s += (i ? ", " : "") + std::string(name_at(i));
  return s;
}

std::string choose_display(const OCIO::Config& config, const std::string& asked) {
  if (asked.empty()) return config.getDefaultDisplay();
  if (config.getDisplayAllByName(asked.c_str()) < 0) {
    throw Problem("no display '" + asked + "' (displays: " +
                  joined(config.getNumDisplaysAll(), [&](int i) { return config.getDisplayAll(i); }) + ")");
  }
  return asked;
}

std::string choose_view(const OCIO::Config& config, const std::string& display, const std::string& asked) {
  if (asked.empty()) return config.getDefaultView(display.c_str());
  // A display's views are its own and the shared ones it lists, active or not.
  std::vector<std::string> views;
  for (OCIO::ViewType type : {OCIO::VIEW_DISPLAY_DEFINED, OCIO::VIEW_SHARED}) {
    for (int i = 0; i < config.getNumViews(type, display.c_str()); ++i) {
      views.push_back(config.getView(type, display.c_str(), i));
    }
  }
  if (std::find(views.begin(), views.end(), asked) == views.end()) {
    throw Problem("no view '" + asked + "' for display '" + display + "' (views: " +
                  joined(static_cast<int>(views.size()), [&](int i) { return views[i].c_str(); }) + ")");
  }
  return asked;
}

/// Why the PNG is not tagged sRGB, or "" if it is. OCIO 2.1 configs say nothing of a display's
/// encoding but its name, and a data view writes the values unencoded whatever the display.
std::string untagged_reason(const OCIO::Config& config, const std::string& display, const std::string& view) {
  const OCIO::ConstColorSpaceRcPtr space =
      config.getColorSpace(config.getDisplayViewColorSpaceName(display.c_str(), view.c_str()));
  if (space && space->isData()) return "view '" + view + "' is data, not an sRGB encoding";
  std::string lower = display;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("srgb") == std::string::npos ? "display '" + display + "' is not sRGB" : "";
}

/// How the linear values reach the display.
struct DisplayConversion {
  OCIO::ConstCPUProcessorRcPtr cpu;
  bool srgb = false;   ///< tag the PNG sRGB
  std::string colour;  ///< what was done, for brdfbake:colour
};

DisplayConversion conversion_in(const OCIO::Config& config, const PreviewOptions& o, const std::string& file) {
  if (!config.hasRole(OCIO::ROLE_SCENE_LINEAR)) throw Problem("no scene_linear role");
  const std::string display = choose_display(config, o.display);
  const std::string view = choose_view(config, display, o.view);
  DisplayConversion d;
  // Lossless: no fast approximations of pow, so the pixels follow the display's curve to 8 bits.
  d.cpu = config.getProcessor(OCIO::ROLE_SCENE_LINEAR, display.c_str(), view.c_str(), OCIO::TRANSFORM_DIR_FORWARD)
              ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_LOSSLESS);
  const std::string reason = untagged_reason(config, display, view);
  d.srgb = reason.empty();
  // The file name, not its path, so that the bytes do not depend on where the config lives.
  d.colour = (*config.getName() ? "OpenColorIO config '" + std::string(config.getName()) + "'" : "unnamed OpenColorIO config") + " (" +
             std::filesystem::path(file).filename().string() + "): scene_linear to display '" + display +
             "', view '" + view + "'; " + (d.srgb ? "tagged sRGB" : "untagged: " + reason);
  return d;
}

/// Where config_path(o) came from: the setting a user must fix.
std::string config_origin(const PreviewOptions& o) {
  if (!o.config.empty()) return "from --ocio";
  const char* env = std::getenv("OCIO");
  return env && *env ? "from $OCIO" : "the project's default";
}

/// Errors are about the config, not the file being written: OutputError, not Problem.
DisplayConversion display_conversion(const PreviewOptions& o) {
  const std::string file = config_path(o), origin = " (" + config_origin(o) + "): ";
  require_regular_input(file, "the colour config (" + config_origin(o) + ")");  // OCIO's open would wait on a FIFO
  try {
    return conversion_in(*OCIO::Config::CreateFromFile(file.c_str()), o, file);
  } catch (const OCIO::Exception& e) {
    throw OutputError(file + ": cannot read the colour config" + origin + first_line(e.what()));
  } catch (const Problem& e) {
    throw OutputError(file + ": cannot use the colour config" + origin + "it has " + e.what());
  }
}

// ---- pixels -------------------------------------------------------------------------------------

struct Scale {
  int x = 1, y = 1;  ///< pixels per sample
};

Scale enlargement(const Table& t, const Image& image) {
  if (t.dimensions() == 1) return {ceil_div(min_strip_width, image.width), min_short_side};
  const int s = ceil_div(min_short_side, std::min(image.width, image.height));
  return {s, s};
}

uint8_t quantised(float v) { return v > 0 ? static_cast<uint8_t>(std::lround(std::min(1.0, double(v)) * 255.0)) : 0; }

/// 8-bit RGB pixels, row by row, top row first.
struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

Picture enlarged(const Image& image, Scale s) {
  Picture p{image.width * s.x, image.height * s.y, {}};
  p.rgb.reserve(size_t(p.width) * p.height * 3);
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const float* pixel = &image.rgb[(size_t(y / s.y) * image.width + x / s.x) * 3];
      for (int c = 0; c < 3; ++c) p.rgb.push_back(quantised(pixel[c]));
    }
  }
  return p;
}

// ---- metadata -----------------------------------------------------------------------------------

using Texts = std::vector<std::pair<std::string, std::string>>;

/// "pixel columns 2i to 2i + 1" for `what` = "columns", sample index `i`, block size `s`.
std::string block_text(const std::string& what, const std::string& i, int s) {
  const std::string first = (s > 1 ? std::to_string(s) : "") + i;
  return "pixel " + what + " " + first + (s > 1 ? " to " + first + " + " + std::to_string(s - 1) : "");
}

std::string axis_text(const std::string& key, const Axis& a) {
  return key + " axis " + a.name + " (" + a.mapping_text() + ") at " + a.sampling_text();
}

Texts layout_texts(const Table& t, Scale s) {
  const std::string per_slice = t.dimensions() == 3 ? " of its slice" : "";
  Texts m{{"brdfbake:image.left_to_right",
           axis_text("x", t.axes[0]) + ": sample i in " + block_text("columns", "i", s.x) + per_slice}};
  m.push_back({"brdfbake:image.top_to_bottom",
               t.dimensions() == 1 ? "nothing: a 1-D table, every row the same"
                                   : axis_text("y", t.axes[1]) + ": sample i in " + block_text("rows", "i", s.y) +
                                         "; row 0 (the lowest " + t.axes[1].name + ") at the top, as in the EXR files"});
  if (t.dimensions() == 3) {
    m.push_back({"brdfbake:image.slices", axis_text("z", t.axes[2]) + ": the slices side by side, slice i in " +
                                              block_text("columns", "i", s.x * t.width()) + ", slice 0 (the lowest " +
                                              t.axes[2].name + ") at the left"});
  }
  m.push_back({"brdfbake:image.scale", "nearest neighbour: each sample is a block of " + std::to_string(s.x) +
                                           " x " + std::to_string(s.y) + " pixels"});
  return m;
}

std::string channel_text(const Channel& c, const Range& r) {
  if (!(r.max > r.min)) return c.name + ", constant " + format_number(r.min) + ", shown as 0";
  return c.name + ", shown as (v - min) / (max - min) with min = " + format_number(r.min) +
         ", max = " + format_number(r.max);
}

Texts channel_texts(const Table& t, const std::vector<Range>& ranges) {
  if (t.channel_count() == 1) return {{"brdfbake:channel.grey", "R = G = B = " + channel_text(t.channels[0], ranges[0])}};
  Texts m;
  for (int c = 0; c < t.channel_count(); ++c) {
    m.push_back({std::string("brdfbake:channel.") + "RGB"[c], channel_text(t.channels[c], ranges[c])});
  }
  if (t.channel_count() == 2) m.push_back({"brdfbake:channel.B", "0 (the table has 2 channels)"});
  return m;
}

Texts metadata(const Table& t, const std::vector<Range>& ranges, Scale s, const std::string& colour) {
  Texts m{{"Title", "brdfbake preview of " + t.name},
          {"Description", "A picture of the table " + t.name + " for people, not data: each channel normalised to "
                          "its own range, colour-managed for a display and rounded to 8 bits. Read the values "
                          "from the table's EXR, KTX2 or header file."},
          {"Software", std::string("brdfbake ") + version},
          {"brdfbake:preview", "a preview, not data"},
          {"brdfbake:table", t.name},
          {"brdfbake:kind", t.kind}};
  const Texts layout = layout_texts(t, s), channels = channel_texts(t, ranges);
  m.insert(m.end(), layout.begin(), layout.end());
  m.insert(m.end(), channels.begin(), channels.end());
  m.push_back({"brdfbake:colour", colour});
  return m;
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

std::string encode_png(const Picture& p, const Texts& texts, bool srgb) {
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
  const std::vector<Range> ranges =
      options.normalise ? channel_ranges(t) : std::vector<Range>(t.channel_count(), Range{0.0, 1.0});
  Image image = linear_image(t, ranges);
  OCIO::PackedImageDesc pixels(image.rgb.data(), image.width, image.height, 3);
  display.cpu->apply(pixels);
  const Scale scale = enlargement(t, image);
  return encode_png(enlarged(image, scale), metadata(t, ranges, scale, display.colour), display.srgb);
}

void write_preview(const Table& t, const std::string& path, const PreviewOptions& options) {
  try {
    // write_text_file writes bytes as they are (binary mode), through an AtomicFile.
    write_text_file(path, preview_png(t, options));
  } catch (const Problem& e) {
    throw OutputError("cannot write " + path + ": " + e.what());
  }
}

}  // namespace brdfbake
