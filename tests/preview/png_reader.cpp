// SPDX-License-Identifier: MIT
#include "png_reader.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>

namespace brdfbake::test {
namespace {

/// libpng's errors longjmp here: nothing in this function needs a destructor.
bool read_into(png_structp png, png_infop info, FILE* f) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

void copy_out(png_structp png, png_infop info, Png& out) {
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.bit_depth = png_get_bit_depth(png, info);
  out.color_type = png_get_color_type(png, info);
  out.srgb = png_get_valid(png, info, PNG_INFO_sRGB) != 0;
  png_bytepp rows = png_get_rows(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  for (int y = 0; y < out.height; ++y) out.rgb.insert(out.rgb.end(), rows[y], rows[y] + row_bytes);
  png_textp texts = nullptr;
  const int n = png_get_text(png, info, &texts, nullptr);
  for (int i = 0; i < n; ++i) out.text[texts[i].key] = texts[i].text;
}

}  // namespace

std::optional<Png> read_png(const std::filesystem::path& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = read_into(png, info, f);
  std::fclose(f);
  Png out;
  if (ok) copy_out(png, info, out);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace brdfbake::test
