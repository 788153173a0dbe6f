// SPDX-License-Identifier: MIT
// OpenEXR output and input through OpenEXRCore, the C core of the OpenEXR library (the library
// OpenImageIO uses for EXR; linking OpenImageIO would cost every run ~0.45 s of loading its ~260
// shared libraries, and OpenEXR's C++ layer ~2.6M instructions of symbol binding): half
// or float channels named as viewers expect, the table's self-description as string attributes,
// oiio:ColorSpace "Raw" (these are data, not colours; OpenImageIO reads it back), no timestamp.
#pragma once

#include <string>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Writes `t` to `path` (atomically) at its storage precision; throws OutputError if it cannot.
void write_exr(const Table& t, const std::string& path);

/// Decodes the bytes of an EXR file (its first part) into a Table (io/reader.h's read_table reads
/// the file and dispatches here); throws ReadError naming `path`. `pixels`, if given, receives how
/// the file stores its values (half if any channel is), whatever its attributes say.
Table decode_exr(const std::string& bytes, const std::string& path, Precision* pixels = nullptr);

}  // namespace brdfbake
