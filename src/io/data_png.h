// SPDX-License-Identifier: MIT
// The table as data in a PNG, the form glTF-Sample-Viewer loads its LUTs in (lut_ggx.png,
// lut_charlie.png, lut_sheen_E.png): 16-bit RGB, value v stored as round(65535 v), decoded by the
// viewer as v = stored / 65535. Linear data, so no colour chunk at all (no sRGB, gAMA, cHRM, iCCP):
// a decoder must not apply a transfer curve. Not a preview: previews are NAME.preview.png.
#pragma once

#include <string>

#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The PNG bytes of a 1-D or 2-D table of 1 to 4 channels with values in [0, 1], 16-bit (8-bit,
/// v = stored / 255, for unorm8 storage): row 0 of the
/// table is the first (top) row of the image; 1 or 2 channels fill R (and G), B = 0; 4 channels
/// give RGBA. tEXt chunks carry the self-description (io/description.h). Deterministic: no time.
/// Throws OutputError for any other table.
std::string data_png(const Table& t);

/// Writes data_png(t) to `path` atomically.
void write_data_png(const Table& t, const std::string& path);

}  // namespace brdfbake
