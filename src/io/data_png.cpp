// SPDX-License-Identifier: MIT
#include "io/data_png.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <vector>

#include "platform/atomic_file.h"
#include "io/description.h"

namespace brdfbake {

namespace {

/// The PNG's samples: 8-bit for unorm8 storage, 16-bit otherwise (unorm16, and the float
/// precisions as glTF-Sample-Viewer's 16-bit LUTs hold them).
Precision png_precision(const Table& t) { return t.storage == Precision::unorm8 ? Precision::unorm8 : Precision::unorm16; }
int bit_depth(const Table& t) { return png_precision(t) == Precision::unorm8 ? 8 : 16; }

/// The samples, big-endian as PNG stores them, row by row: round((2^bits - 1) v).
std::vector<png_byte> samples(const Table& t, int components) {
  const Precision p = png_precision(t);
  const double scale = unorm_scale(p);
  std::vector<png_byte> out;
  out.reserve(t.values.size() / t.channel_count() * components * 2);
  for (int y = 0; y < t.height(); ++y) {
    for (int x = 0; x < t.width(); ++x) {
      for (int c = 0; c < components; ++c) {
        const double v = c < t.channel_count() ? t.at(x, y, c) : 0;
        const auto s = static_cast<unsigned>(std::lround(stored_value(v, p) * scale));
        if (p == Precision::unorm16) out.push_back(static_cast<png_byte>(s >> 8));
        out.push_back(static_cast<png_byte>(s & 0xff));
      }
    }
  }
  return out;
}

void check_storable(const Table& t) {
  if (t.dimensions() > 2) throw OutputError("table '" + t.name + "': a data PNG holds 1-D and 2-D tables, not 3-D");
  if (t.channel_count() > 4) throw OutputError("table '" + t.name + "': a data PNG holds at most 4 channels");
}

/// A PNG stores [0, 1]: what the table holds beyond it (sheen albedos pass 1 at grazing view,
/// as the viewers' own 8- and 16-bit LUTs clip them) is clamped, and the file says so.
std::string clamp_note(const Table& t) {
  size_t above = 0;
  double largest = 0;
  for (double v : t.values) above += v > 1 ? 1 : 0, largest = std::max(largest, v);
  if (above == 0) return "";
  return std::to_string(above) + " values above 1 (largest " + format_number(largest) + ") stored as 1; the EXR/KTX2 hold them";
}

struct Encoder {
  std::string bytes, error;
  static void append(png_structp png, png_bytep data, size_t n) {
    static_cast<Encoder*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<const char*>(data), n);
  }
  static void fail(png_structp png, png_const_charp message) {
    static_cast<Encoder*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
  }
  static void quiet(png_structp, png_const_charp) {}
};

/// The libpng calls; errors longjmp here, so nothing with a destructor lives in this frame.
bool encode(png_structp png, png_infop info, const Table& t, int components, std::vector<png_bytep>& rows,
            std::vector<png_text>& texts) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, t.width(), t.height(), bit_depth(t), components == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_set_compression_level(png, 9);  // fixed settings, no tIME: the same table, the same bytes
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string data_png(const Table& t) {
  check_storable(t);
  const int components = t.channel_count() == 4 ? 4 : 3;
  std::vector<png_byte> pixels = samples(t, components);
  std::vector<png_bytep> rows;
  for (int y = 0; y < t.height(); ++y) rows.push_back(&pixels[size_t(y) * t.width() * components * bit_depth(t) / 8]);
  Description keys = describe(t);
  const std::string scale = format_number(unorm_scale(png_precision(t)));
  keys.push_back({"brdfbake:data_png", "linear data, " + std::to_string(bit_depth(t)) + "-bit, v = stored / " + scale +
                                           " per channel; R, G, B = the channels in order, unused = 0"});
  if (const std::string note = clamp_note(t); !note.empty()) keys.push_back({"brdfbake:clamped", note});
  std::vector<png_text> texts;
  for (auto& [k, v] : keys) {
    png_text chunk{};
    chunk.compression = PNG_ITXT_COMPRESSION_NONE;  // UTF-8 safe for any value
    chunk.key = k.data();
    chunk.text = v.data();
    texts.push_back(chunk);
  }
  Encoder out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &out, Encoder::fail, Encoder::quiet);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw OutputError("table '" + t.name + "': libpng could not start");
  }
  png_set_write_fn(png, &out, Encoder::append, nullptr);
  const bool ok = encode(png, info, t, components, rows, texts);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw OutputError("table '" + t.name + "': libpng: " + out.error);
  return out.bytes;
}

void write_data_png(const Table& t, const std::string& path) { write_text_file(path, data_png(t)); }

}  // namespace brdfbake
