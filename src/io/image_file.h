// SPDX-License-Identifier: MIT
// Tables as TIFF and Radiance HDR files, encoded by the OpenImageIO module (platform/image_module.h).
//
// TIFF keeps the table's precision (float32 -> float, half -> half, unorm16 -> uint16, unorm8 ->
// uint8) and channels as they are, and its self-description (io/description.h) as a JSON object
// in ImageDescription, which the reader expands again. HDR is RGB RGBE: one channel is grey (R = G
// = B), two are R, G with B = 0; four channels and negative values cannot be stored (refused).
// Both hold 1-D and 2-D tables only.
#pragma once

#include <string>

#include "brdfbake/io/diff.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Why `t` cannot be stored as format f (tiff or hdr), "" if it can: a 3-D table, more channels
/// than RGB (hdr), a negative value (hdr). The recipe refuses what it can know before baking.
std::string image_file_problem(const Table& t, Format f);

/// The bytes of `t` as format f (tiff or hdr); OutputError for image_file_problem().
std::string image_file_bytes(const Table& t, Format f);

/// Writes `t` as format `f` (tiff or hdr) to `path` atomically.
void write_image_file(const Table& t, Format f, const std::string& path);

/// The golden file `path` (format f: tiff or hdr) against `t`, as --check compares them: both
/// decoded by the same reader; the tolerance from the golden's own description (none: rounding
/// only), the rounding from the golden's real pixel type.
TableDiff check_image_file(const Table& t, Format f, const std::string& path, const DiffTolerance& tol);

}  // namespace brdfbake
