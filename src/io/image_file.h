// SPDX-License-Identifier: MIT
// Tables as TIFF and Radiance HDR files, encoded by the OpenImageIO module (platform/image_module.h).
#pragma once

#include <string>

#include "brdfbake/io/diff.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Writes `t` as format `f` (tiff or hdr) to `path` atomically.
void write_image_file(const Table& t, Format f, const std::string& path);

/// The golden file `path` (format f: tiff or hdr) against `t`, as --check compares them.
TableDiff check_image_file(const Table& t, Format f, const std::string& path, const DiffTolerance& tol);

}  // namespace brdfbake
