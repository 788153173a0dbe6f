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

/// "exr" or "ktx2" by the file's first bytes, "" for anything else (or an unreadable file).
/// It reads the file again: after read_table, take ReadFacts::format instead (a pipe reads once).
std::string file_format(const std::string& path);

/// "exr" or "ktx2" by a file's first bytes (at least 12 of them, if it has them), else "".
std::string format_of_bytes(const std::string& head);

/// What read_table found in the file itself, never taken from its attributes.
struct ReadFacts {
  std::string format;                   ///< "exr" or "ktx2"
  Precision pixels = Precision::float32;  ///< how the values are stored: half if any channel is
};

/// Reads an EXR or KTX2 file (by its first bytes) into a Table. With brdfbake's attributes the
/// axes, channels, kind and the rest of the self-description come back; otherwise the axes are
/// generic ("x", "y", "z" on texel centres) and the channels keep the file's names. The file is
/// read once, whatever it is (a regular file, a pipe, /dev/stdin: io/input_file.h), at most
/// max_table_bytes + 1 MiB of it; `facts`, if given, receives what the file itself says.
Table read_table(const std::string& path, ReadFacts* facts = nullptr);

/// Rebuilds name, kind, axes, channel meanings, storage and attributes of `t` from the key/value
/// self-description written by describe() (io/description.h); `file_channels` are the names the
/// file gave its channels. Keys it does not know stay in t.attributes.
void apply_description(Table& t, const std::vector<std::pair<std::string, std::string>>& keys,
                       const std::vector<std::string>& file_channels);

}  // namespace brdfbake
