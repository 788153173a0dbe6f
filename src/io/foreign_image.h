// SPDX-License-Identifier: MIT
// The C++ side of the OpenImageIO module's decode and encode (image_module/abi.h): bytes in, an
// image with what the file itself says about it out; an image in, a file's bytes out. The module
// is loaded by the first call (platform/image_module.h), never before.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace brdfbake {

/// A decoded image: its samples as floats (row 0 = the file's first row, channels interleaved)
/// and its facts as the file states them.
struct ForeignImage {
  int width = 0, height = 0, depth = 0, channels = 0;
  std::string format;       ///< OpenImageIO's format name: "png", "tiff", "hdr", "dds", ...
  std::string sample_type;  ///< "uint8", "uint16", "half", "float", "rgbe", ...
  bool srgb = false;        ///< tagged sRGB-encoded (information: never applied)
  int subimages = 1, mip_levels = 1;  ///< the first of each was read
  std::vector<std::string> channel_names;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< string attributes, file order
  std::vector<float> pixels;
};

/// "png", "tiff", "hdr", "dds", "jpeg" or "bmp" by a file's first bytes (at least 10 of them,
/// if it has them), else "": only a file that starts like an image is handed to the module.
std::string image_signature(const std::string& head);

/// Decodes `bytes` (the file `path`, for messages and the reader's choice by extension). A header
/// stating more than max_table_bytes of floats is refused before anything is allocated. Throws
/// ReadError "PATH: ..." (one line), or the module's UserError naming PATH when it is missing.
ForeignImage decode_foreign_image(const std::string& bytes, const std::string& path);

/// A self-description (key/value pairs, io/description.h) as one text for a file that has one
/// text field for it (TIFF's ImageDescription): a JSON object of strings, in order.
std::string description_text(const std::vector<std::pair<std::string, std::string>>& keys);

/// `attributes` with any value that is a description_text() of "brdfbake:" keys replaced by
/// those keys in its place; everything else as it is.
std::vector<std::pair<std::string, std::string>> expand_description(const std::vector<std::pair<std::string, std::string>>& attributes);

/// What encode_image writes: format "png", "tiff" or "hdr"; sample type "uint8", "uint16",
/// "half" or "float" (HDR: RGBE whatever is asked).
struct ImageRequest {
  std::string format, sample_type;
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  ///< width * height * channels, row 0 first, interleaved
  bool srgb = false;
  std::vector<std::pair<std::string, std::string>> attributes;
};

/// The file's bytes; `what` names the output in errors ("table 'dfg'"): OutputError.
std::string encode_image(const ImageRequest& r, const std::string& what);

}  // namespace brdfbake
