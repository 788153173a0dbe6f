// SPDX-License-Identifier: MIT
#include "io/check.h"

#include <Imath/half.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "platform/atomic_file.h"
#include "io/c_header.h"
#include "io/data_png.h"
#include "io/description.h"
#include "io/image_file.h"
#include "io/sheet.h"
#include "io/shader_code.h"
#include "platform/input_file.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/writer.h"

namespace brdfbake {

namespace {

/// The largest side a data PNG may have (a table's largest 2-D side): a hostile 2 kB PNG cannot
/// make the reader allocate more than 4096 x 4096 x 4 samples.
constexpr png_uint_32 max_png_side = 4096;
/// The most text a golden .h / .inc may hold: 4096 x 4096 x 4 float literals of ~13 characters.
constexpr uint64_t max_text_bytes = max_table_bytes / 2;

/// The names describe() gives n channels in a file: "Y" for one, else R, G, B, A.
std::vector<std::string> described_channel_names(int n) {
  if (n == 1) return {"Y"};
  const std::vector<std::string> rgba{"R", "G", "B", "A"};
  return {rgba.begin(), rgba.begin() + std::clamp(n, 0, 4)};
}

/// How many channels a self-description names (brdfbake:channel.Y, .R, .G, ...); 0 if none.
int described_channels(const Description& keys) {
  auto has = [&](const std::string& file_channel) {
    return std::any_of(keys.begin(), keys.end(), [&](const auto& kv) { return kv.first == "brdfbake:channel." + file_channel; });
  };
  if (has("Y")) return 1;
  int n = 0;
  for (const char* c : {"R", "G", "B", "A"}) n += has(c) ? 1 : 0;
  return n;
}

// ---- data PNGs -------------------------------------------------------------------------------

struct PngSource {
  const std::string& bytes;
  size_t at = 0;
  std::string error;
  static void read(png_structp png, png_bytep out, size_t n) {
    auto* s = static_cast<PngSource*>(png_get_io_ptr(png));
    if (n > s->bytes.size() - s->at) png_error(png, "the file ends early");
    std::memcpy(out, s->bytes.data() + s->at, n);
    s->at += n;
  }
  static void fail(png_structp png, png_const_charp message) {
    static_cast<PngSource*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
  }
  static void quiet(png_structp, png_const_charp) {}
};

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
};

/// The libpng calls that read the header; errors longjmp here, so nothing with a destructor lives in
/// this frame (as in data_png.cpp).
bool read_png_header(png_structp png, png_infop info, PngHeader& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_user_limits(png, max_png_side, max_png_side);
  png_read_info(png, info);
  png_get_IHDR(png, info, &h.width, &h.height, &h.bit_depth, &h.colour_type, nullptr, nullptr, nullptr);
  return true;
}

/// The libpng calls that read the rows (big-endian 16-bit samples) and the chunks after them.
bool read_png_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

/// The text chunks libpng has collected (tEXt, zTXt, iTXt), in file order.
Description png_texts(png_structp png, png_infop info) {
  png_textp text = nullptr;
  int count = 0;
  png_get_text(png, info, &text, &count);
  Description keys;
  for (int i = 0; i < count; ++i) keys.push_back({text[i].key, text[i].text ? text[i].text : ""});
  return keys;
}

/// The samples of a data PNG, `components` per pixel, as stored / 65535 (stored / 255 if 8-bit).
struct PngPixels {
  int width = 0, height = 0, components = 0, bits = 16;
  std::vector<double> values;
  Description keys;
};

PngPixels read_png_pixels(const std::string& bytes, const std::string& path) {
  PngSource source{bytes, 0, {}};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, PngSource::fail, PngSource::quiet);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ReadError(path + ": libpng could not start");
  }
  png_set_read_fn(png, &source, PngSource::read);
  PngHeader h;
  bool ok = read_png_header(png, info, h);
  const bool data = ok && (h.bit_depth == 16 || h.bit_depth == 8) &&
                    (h.colour_type == PNG_COLOR_TYPE_RGB || h.colour_type == PNG_COLOR_TYPE_RGBA);
  PngPixels p;
  std::vector<png_byte> samples;
  if (data) {
    p.width = static_cast<int>(h.width), p.height = static_cast<int>(h.height), p.bits = h.bit_depth;
    p.components = h.colour_type == PNG_COLOR_TYPE_RGBA ? 4 : 3;
    const size_t row_bytes = size_t(h.width) * p.components * (p.bits / 8);  // at most 4096 x 4 x 2: no overflow
    samples.resize(row_bytes * h.height);
    std::vector<png_bytep> rows;
    for (png_uint_32 y = 0; y < h.height; ++y) rows.push_back(samples.data() + y * row_bytes);
    ok = read_png_rows(png, info, rows.data());
    if (ok) p.keys = png_texts(png, info);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw ReadError(one_line(path + ": not a readable PNG file (" + source.error + ")"));
  if (!data) throw ReadError(path + ": not a data PNG (brdfbake's are 16-bit or 8-bit RGB or RGBA)");
  p.values.reserve(samples.size() / (p.bits / 8));
  if (p.bits == 8) {
    for (png_byte b : samples) p.values.push_back(b / 255.0);
  } else {
    for (size_t i = 0; i + 1 < samples.size(); i += 2) p.values.push_back((samples[i] << 8 | samples[i + 1]) / 65535.0);
  }
  return p;
}

// ---- C headers and .inc files ------------------------------------------------------------------

/// The number after `name = ` in "inline constexpr int NAME = N;", checked to lie in 1..`most`.
int header_constant(const std::string& text, const std::string& name, int most, const std::string& path) {
  const std::string key = "inline constexpr int " + name + " = ";
  const size_t at = text.find(key);
  if (at == std::string::npos) throw ReadError(path + ": not a brdfbake C header (no constant '" + name + "')");
  const long v = std::strtol(text.c_str() + at + key.size(), nullptr, 10);
  if (v < 1 || v > most) throw ReadError(path + ": constant '" + name + "' is " + std::to_string(v) + ", not 1.." + std::to_string(most));
  return static_cast<int>(v);
}

/// The comment block's "// KEY: VALUE" lines (continued by "//     ..."), as describe() wrote them.
Description header_comments(const std::string& text) {
  Description keys;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) {
    if (line.rfind("//     ", 0) == 0 && !keys.empty()) {
      keys.back().second += "\n" + line.substr(7);
      continue;
    }
    const size_t colon = line.find(": ");
    if (line.rfind("// brdfbake:", 0) == 0 && colon != std::string::npos) keys.push_back({line.substr(3, colon - 3), line.substr(colon + 2)});
  }
  return keys;
}

/// The literal at `begin` in the writer's forms only: "0x" and hex digits for half bits (strtoul
/// alone would read "12" as 0x12), decimal integers k <= 2^bits - 1 for unorm (value k / (2^bits
/// - 1)), decimal floats otherwise (strtof alone would read "0x3c00" as 15360). `end` receives
/// where it ends (`begin` if there is none); NaN for impossible bits or integers.
double literal_value(char* begin, PixelType pixels, char** end) {
  *end = begin;
  const bool half_bits = pixels == PixelType::half, unorm = pixels == PixelType::unorm16 || pixels == PixelType::unorm8;
  if ((std::strncmp(begin, "0x", 2) == 0) != half_bits) return 0;
  if (unorm) {
    if (!std::isdigit(static_cast<unsigned char>(*begin))) return 0;
    const double scale = 1 / storage_unit(pixels, 0);
    const unsigned long k = std::strtoul(begin, end, 10);
    return k <= scale ? k / scale : NAN;
  }
  if (!half_bits) {
    const double v = std::strtof(begin, end);
    if (**end == 'f') ++*end;
    return v;
  }
  const unsigned long bits = std::strtoul(begin, end, 16);
  half h;
  h.setBits(static_cast<unsigned short>(bits));
  return bits <= 0xffff ? static_cast<float>(h) : NAN;
}

/// The comma-separated literals of `text`: "0x3c00" half bits, "65535" unorm integers, or "0.5f" floats.
std::vector<double> literal_values(const std::string& text, PixelType pixels, const std::string& path) {
  std::vector<double> values;
  std::string token;
  std::istringstream in(text);
  while (std::getline(in, token, ',')) {
    const size_t first = token.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    char* begin = token.data() + first;
    char* end = nullptr;
    const double v = literal_value(begin, pixels, &end);
    const size_t rest = std::strspn(end, " \t\r\n");
    if (end == begin || end[rest] != '\0' || !std::isfinite(v)) {
      const std::string form = pixels == PixelType::half ? "half-bits" : pixels == PixelType::float32 ? "float" : name(pixels);
      throw ReadError(one_line(path + ": value " + std::to_string(values.size()) + " is not a " + form + " literal: " + token.substr(first, 40)));
    }
    values.push_back(v);
  }
  return values;
}

/// The pixel type a header or .inc states: half bits, unorm integers with their scale, or floats.
PixelType stated_pixels(const std::string& text, bool half_bits) {
  if (half_bits) return PixelType::half;
  if (text.find("unorm_scale = 65535.0f;") != std::string::npos || text.find("value = k / 65535") != std::string::npos) {
    return PixelType::unorm16;
  }
  if (text.find("unorm_scale = 255.0f;") != std::string::npos || text.find("value = k / 255") != std::string::npos) return PixelType::unorm8;
  return PixelType::float32;
}

// ---- the comparisons ---------------------------------------------------------------------------

/// A comparison of golden file `path` with the bake's rendition of it.
TableDiff named(TableDiff d, const std::string& path) {
  d.golden = path;
  d.candidate = "the bake's " + std::filesystem::path(path).filename().string();
  return d;
}

/// EXR or KTX2: the table as the writers store it against the file's values.
TableDiff check_table_file(const Table& t, const std::string& path, const DiffTolerance& tol) {
  ReadFacts facts;  // the golden's real pixel type, not its attribute
  const Table golden = read_table(path, &facts);
  return diff_tables(golden, as_stored(t), tol, pixel_type(facts.pixels), pixel_type(t.storage));
}

TableDiff check_data_png(const Table& t, const std::string& path, const DiffTolerance& tol) {
  const Table golden = decode_data_png(read_input(path, max_table_bytes, "the golden file"), path);
  const Table candidate = decode_data_png(data_png(t), path);
  return diff_tables(golden, candidate, tol, pixel_type(golden.storage), pixel_type(candidate.storage));
}

TableDiff check_header(const Table& t, const std::string& path, const DiffTolerance& tol) {
  PixelType golden_pixels{}, new_pixels{};
  const Table golden = parse_c_header(read_input(path, max_text_bytes, "the golden file"), path, golden_pixels);
  const Table candidate = parse_c_header(c_header(t), path, new_pixels);
  return diff_tables(golden, candidate, tol, golden_pixels, new_pixels);
}

/// An .inc holds only values: both sides take the bake's shape, and the golden states no error
/// estimate (its tolerance is one unit of storage rounding).
TableDiff check_include(const Table& t, const std::string& path, const DiffTolerance& tol) {
  PixelType golden_pixels{}, new_pixels{};
  Table golden = t, candidate = t;
  golden.values = parse_c_include(read_input(path, max_text_bytes, "the golden file"), path, golden_pixels);
  candidate.values = parse_c_include(c_include(t), path, new_pixels);
  std::fill(golden.error.begin(), golden.error.end(), 0.0);
  if (golden.values.size() != candidate.values.size()) {
    TableDiff d;
    d.shape = t;
    d.mismatches.push_back("value count: golden " + std::to_string(golden.values.size()) + ", new " +
                           std::to_string(candidate.values.size()));
    return d;
  }
  return diff_tables(golden, candidate, tol, golden_pixels, new_pixels);
}

/// The first byte at which a and b differ (the shorter one's length if one is a prefix of the other).
size_t first_difference(const std::string& a, const std::string& b) {
  return static_cast<size_t>(std::mismatch(a.begin(), a.begin() + std::min(a.size(), b.size()), b.begin()).first - a.begin());
}

/// The golden bytes of `path` against `made`, the bake's (`what`: "preview", "shader code").
TableDiff same_bytes(const Table& t, const std::string& path, const std::string& made, const std::string& what) {
  const std::string golden = read_input(path, max_table_bytes, "the golden file");
  TableDiff d;
  d.shape = t;
  if (golden != made) {
    d.mismatches.push_back(what + " bytes: golden " + std::to_string(golden.size()) + ", new " + std::to_string(made.size()) +
                           ", first difference at byte " + std::to_string(first_difference(golden, made)));
  }
  return d;
}

/// A preview is a picture, not data: the bytes must be the same.
TableDiff check_preview(const Table& t, const std::string& path, const PreviewOptions& preview) {
  std::string drawn;
  try {
    drawn = preview_png(t, preview);
  } catch (const OutputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw OutputError("table '" + t.name + "': cannot draw its preview: " + e.what());
  }
  return same_bytes(t, path, drawn, "preview");
}

/// Golden file `path` of format `f` against the bake's rendition of `t` in that format.
TableDiff check_format(Format f, const Table& t, const std::string& path, const DiffTolerance& tol, const PreviewOptions& preview) {
  switch (f) {
    case Format::exr:
    case Format::ktx2: return check_table_file(t, path, tol);
    case Format::png16: return check_data_png(t, path, tol);
    case Format::header: return check_header(t, path, tol);
    case Format::inc: return check_include(t, path, tol);
    // Generated code is text a shader compiles: the bytes must be the same (the version line too:
    // another version may write other code).
    case Format::glsl: return same_bytes(t, path, shader_code(t, ShaderDialect::glsl), "shader code");
    case Format::hlsl: return same_bytes(t, path, shader_code(t, ShaderDialect::hlsl), "shader code");
    case Format::tiff:
    case Format::hdr: return check_image_file(t, f, path, tol);
    case Format::sheet: return same_bytes(t, path, sheet_png(t, preview), "sheet");
    case Format::png: break;
  }
  return check_preview(t, path, preview);
}

}  // namespace

Table decode_data_png(const std::string& bytes, const std::string& path) {
  const PngPixels p = read_png_pixels(bytes, path);
  const int described = described_channels(p.keys);
  const int n = described > 0 ? described : p.components;
  if (n > p.components) throw ReadError(path + ": its description names " + std::to_string(n) + " channels, the PNG holds " + std::to_string(p.components));
  Table t;
  t.axes = generic_axes(p.width, p.height, 1);
  const std::vector<std::string> names = described_channel_names(n);
  for (const std::string& c : names) t.channels.push_back({c, ""});
  for (size_t i = 0; i < p.values.size(); ++i) {
    if (int(i % p.components) < n) t.values.push_back(p.values[i]);
  }
  t.error.assign(t.values.size(), 0.0);
  apply_description(t, p.keys, names);
  t.storage = p.bits == 8 ? Precision::unorm8 : Precision::unorm16;  // what the file holds, whatever it says
  return t;
}

Table parse_c_header(const std::string& text, const std::string& path, PixelType& pixels) {
  const int w = header_constant(text, "width", 65536, path), h = header_constant(text, "height", 65536, path);
  const int d = header_constant(text, "depth", 65536, path), n = header_constant(text, "channels", 4, path);
  const size_t open = text.find("data[width * height * depth * channels] = {");
  const size_t close = open == std::string::npos ? open : text.find("};", open);
  if (close == std::string::npos) throw ReadError(path + ": not a brdfbake C header (no data[] array)");
  const size_t first = text.find('{', open) + 1;
  pixels = stated_pixels(text.substr(0, open), text.find("inline constexpr bool half_bits = true;") != std::string::npos);
  Table t;
  t.axes = generic_axes(w, h, d);
  const std::vector<std::string> names = described_channel_names(n);
  for (const std::string& c : names) t.channels.push_back({c, ""});
  t.values = literal_values(text.substr(first, close - first), pixels, path);
  // Each constant is at most 65536 (channels 4): the product fits in 64 bits.
  const uint64_t expected = uint64_t(w) * uint64_t(h) * uint64_t(d) * uint64_t(n);
  if (t.values.size() != expected) {
    throw ReadError(path + ": data[] holds " + std::to_string(t.values.size()) + " values, its constants say " + std::to_string(expected));
  }
  t.error.assign(t.values.size(), 0.0);
  apply_description(t, header_comments(text), names);
  return t;
}

std::vector<double> parse_c_include(const std::string& text, const std::string& path, PixelType& pixels) {
  const size_t newline = text.find('\n');
  if (text.rfind("// ", 0) != 0 || newline == std::string::npos) throw ReadError(path + ": not a brdfbake .inc file (no comment line)");
  const std::string comment = text.substr(0, newline);
  pixels = stated_pixels(comment, comment.find("IEEE binary16 bits") != std::string::npos);
  return literal_values(text.substr(newline + 1), pixels, path);
}

void check_table(const Table& t, const TableOutput& spec, const std::string& golden_dir, const DiffTolerance& tol,
                 const PreviewOptions& preview, PathDiff& out) {
  for (Format f : spec.formats) {
    const std::string path = output_path(spec, f, golden_dir);
    if (!std::filesystem::exists(path)) {
      out.one_sided.push_back("only in the bake: " + spec.name + extension(f) + " (no " + path + ")");
      continue;
    }
    out.tables.push_back(named(check_format(f, t, path, tol, preview), path));
  }
}

std::string change_summary(const TableDiff& d) {
  if (!d.mismatches.empty()) return d.mismatches.front();
  std::string s;
  char max[32];
  for (const ChannelDiff& c : d.channels) {
    std::snprintf(max, sizeof max, "%.2g", c.max_abs);
    const std::string beyond = c.exceeding == 1 ? "1 value beyond tolerance" : std::to_string(c.exceeding) + " values beyond tolerance";
    s += (s.empty() ? "" : "; ") + c.name + ": " + (c.exceeding ? beyond : "within tolerance") + ", max |difference| " + max;
  }
  return s.empty() ? "no values compared" : s;
}

void require_comparison(const PathDiff& d, const std::string& golden_dir) {
  if (d.tables.empty() && d.one_sided.empty()) throw ReadError(golden_dir + ": nothing to compare");
}

}  // namespace brdfbake
