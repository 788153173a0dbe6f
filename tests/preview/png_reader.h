// SPDX-License-Identifier: MIT
// PNGs for people (previews, sheets, heatmaps) read back with libpng, without transformations.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace brdfbake::test {

using Rgb = std::array<int, 3>;

/// A PNG as libpng reads it, without transformations.
struct Png {
  int width = 0, height = 0, bit_depth = 0, color_type = -1;
  bool srgb = false;
  std::vector<uint8_t> rgb;
  std::map<std::string, std::string> text;
  Rgb at(int x, int y) const {
    const size_t i = (size_t(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// The 8-bit RGB PNG at `path`, or nothing if libpng cannot read it.
std::optional<Png> read_png(const std::filesystem::path& path);

}  // namespace brdfbake::test
