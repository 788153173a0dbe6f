// SPDX-License-Identifier: MIT
// Reading tables back: EXR and KTX2 files, brdfbake's own (fully self-described) or any with
// float data. Every problem is one ReadError naming the file.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "brdfbake/errors.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// A file that cannot be read as a table: missing, truncated, corrupt, not a table, NaN values.
/// The message is one line, starting with the file's path.
struct ReadError : UserError {
  using UserError::UserError;
};

/// The most a file's header may make a reader allocate (values of all channels): 4096^3 floats'
/// worth would be 256 GiB, so headers asking for more than 2 GiB are refused before allocating.
inline constexpr uint64_t max_table_bytes = uint64_t(2) << 30;

/// "exr" or "ktx2" by the file's first bytes, "" for anything else (or an unreadable file: any
/// other image is read through the OpenImageIO module).
/// It reads the file again: after read_table, take ReadFacts::format instead (a pipe reads once).
std::string file_format(const std::string& path);

/// "exr" or "ktx2" by a file's first bytes (at least 12 of them, if it has them), else "".
std::string format_of_bytes(const std::string& head);

/// What read_table found in the file itself, never taken from its attributes.
struct ReadFacts {
  std::string format;                   ///< "exr", "ktx2", else OpenImageIO's name: "png", "tiff", "hdr", "dds", ...
  Precision pixels = Precision::float32;  ///< how the values are stored: half if any channel is
  bool rgbe = false;                    ///< Radiance RGBE (pixels float32): 8-bit mantissas, one exponent per pixel
  std::string sample_type;              ///< a foreign image's own: "uint8", "uint16", "half", "float", "rgbe", ...
  bool srgb = false;                    ///< a foreign image tagged sRGB-encoded (information: never applied)
  std::string colour_space;             ///< a foreign image's colour space as OpenImageIO names it ("sRGB", "Gamma2.2", "linear", ...)
  int subimages = 1, mip_levels = 1;    ///< a foreign image's; the first of each was read
  std::vector<std::string> channel_names;  ///< the file's own channel names, in order
};

/// The generic axes of a w x h x d table ("x", "y", "z" on texel centres; 1-D if h = d = 1), as
/// the readers give a file without a self-description.
std::vector<Axis> generic_axes(int w, int h, int d);

/// Reads an EXR or KTX2 file (by its first bytes) into a Table; a file starting like another
/// image (PNG, TIFF, HDR, DDS, JPEG, BMP: io/foreign_image.h's image_signature) through the
/// OpenImageIO module, loaded only then; anything else is refused by its first bytes (without it: UserError naming
/// the file and what to install). A foreign image's channels keep the file's names (R, G, B, A);
/// its string attributes (PNG text chunks, TIFF ImageDescription written by brdfbake) are its
/// self-description. With brdfbake's attributes the
/// axes, channels, kind and the rest of the self-description come back; otherwise the axes are
/// generic ("x", "y", "z" on texel centres) and the channels keep the file's names. The file is
/// read once, whatever it is (a regular file, a pipe, /dev/stdin: io/input_file.h), at most
/// max_table_bytes + 1 MiB of it; `facts`, if given, receives what the file itself says.
Table read_table(const std::string& path, ReadFacts* facts = nullptr);

/// A foreign image held in memory (the bytes of file `path`, named in messages) read as
/// read_table reads one: through the OpenImageIO module.
Table read_image_bytes(const std::string& bytes, const std::string& path, ReadFacts* facts = nullptr);

/// Rebuilds name, kind, axes, channel meanings, storage and attributes of `t` from the key/value
/// self-description written by describe() (io/description.h); `file_channels` are the names the
/// file gave its channels. Keys it does not know stay in t.attributes.
void apply_description(Table& t, const std::vector<std::pair<std::string, std::string>>& keys,
                       const std::vector<std::string>& file_channels);

}  // namespace brdfbake
