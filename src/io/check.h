// SPDX-License-Identifier: MIT
// `bake --check DIR`: every file a recipe's table would be written as, compared with DIR's copy.
// EXR and KTX2 by value; data PNGs (png16) read back and compared by value; C headers (.h) and
// .inc files by their numbers parsed back; previews (png) and shader code (glsl, hlsl) byte for
// byte. Nothing is written.
#pragma once

#include <string>

#include "brdfbake/io/diff.h"
#include "brdfbake/io/preview.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// A data PNG (io/data_png.h) read back: v = stored / 65535 per channel (stored / 255 if 8-bit),
/// the channels and the self-description from its iTXt chunks (a PNG without them: every
/// component a channel); storage unorm16 or unorm8 by its bit depth. Throws ReadError naming
/// `path` for anything but a 16-bit or 8-bit RGB or RGBA PNG.
Table decode_data_png(const std::string& bytes, const std::string& path);

/// The table of a NAME.h (io/c_header.h) parsed back: its shape from the constants, its values
/// from `data[]` (half bits, unorm integers or float literals), the self-description from the
/// comment block. `pixels` receives what it holds. Throws ReadError naming `path`.
Table parse_c_header(const std::string& text, const std::string& path, PixelType& pixels);

/// The values of a NAME.inc (io/c_header.h) parsed back; `pixels` receives what its comment line
/// says they are (IEEE binary16 bits, unorm integers k / 65535 or k / 255, floats). Throws ReadError naming `path`.
std::vector<double> parse_c_include(const std::string& text, const std::string& path, PixelType& pixels);

/// Compares every file `spec` lists for the baked table `t` (as the writers would store it, previews
/// drawn with `preview`) with its copy in `golden_dir`; a missing copy goes to out.one_sided.
void check_table(const Table& t, const TableOutput& spec, const std::string& golden_dir, const DiffTolerance& tol,
                 const PreviewOptions& preview, PathDiff& out);

/// Throws ReadError "nothing to compare" if `d` compared no file and found none missing.
void require_comparison(const PathDiff& d, const std::string& golden_dir);

}  // namespace brdfbake
