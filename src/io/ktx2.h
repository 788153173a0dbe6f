// SPDX-License-Identifier: MIT
// KTX 2.0 output and input, uncompressed float and UNORM formats, one mip level (../shared/docs/ktx2.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The bytes of `t` as a KTX 2.0 file: 1-D, 2-D or 3-D; 1, 2 or 4 channels (3 padded to 4);
/// R16/R16G16/R16G16B16A16 _SFLOAT for half storage, R32/R32G32/R32G32B32A32 _SFLOAT for float,
/// R16/R16G16/R16G16B16A16 _UNORM for unorm16, R8/R8G8/R8G8B8A8 _UNORM for unorm8. A 1-D table
/// with t.ktx2_2d is written N x 1 (pixelHeight 1).
std::vector<uint8_t> encode_ktx2(const Table& t);

/// A format the writer stores: its Vulkan name without "VK_FORMAT_" (the recipe's ktx2_format),
/// its components per texel and their precision.
struct Ktx2Format {
  std::string name;
  int components;
  Precision precision;
};

/// Every format encode_ktx2 can write.
std::vector<Ktx2Format> ktx2_formats();

/// Writes encode_ktx2(t) to `path` atomically; throws OutputError if it cannot.
void write_ktx2(const Table& t, const std::string& path);

/// Parses KTX 2.0 bytes (any format ktx2_formats() lists, one level) into a Table;
/// throws ReadError naming `path` on anything malformed, before allocating what it asks for.
/// `pixels`, if given, receives how the file stores its values (by vkFormat, not by attributes).
Table decode_ktx2(const std::vector<uint8_t>& bytes, const std::string& path, Precision* pixels = nullptr);

}  // namespace brdfbake
