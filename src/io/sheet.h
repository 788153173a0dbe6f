// SPDX-License-Identifier: MIT
// NAME.sheet.png: a table drawn for people to read (panels, axes, colour bars), with text and
// colour maps by the OpenImageIO module (platform/image_module.h).
#pragma once

#include <string>

#include "brdfbake/io/preview.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The sheet's PNG bytes.
std::string sheet_png(const Table& t, const PreviewOptions& o);

/// Writes sheet_png(t, o) to `path` atomically.
void write_sheet(const Table& t, const std::string& path, const PreviewOptions& o);

}  // namespace brdfbake
