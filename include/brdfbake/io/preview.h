// SPDX-License-Identifier: MIT
// Colour-managed previews for people: NAME.preview.png, never data.
#pragma once

#include <string>

#include "brdfbake/tables/table.h"

namespace brdfbake {

struct PreviewOptions {
  std::string config;   ///< OCIO config file; empty: $OCIO, else the project's configs/ocio/config.ocio
  std::string display;  ///< empty: the config's default display
  std::string view;     ///< empty: the display's default view
  bool normalise = true;  ///< each channel on the scale io/value_scale.h chooses (linear, log, percentile); false: values as they are, 0..1
};

/// Throws OutputError unless the colour config `options` resolves to (--ocio, else $OCIO, else the
/// project's) can be read and has the display and view asked for: checked before a bake, not after.
void check_preview_options(const PreviewOptions& options);

/// The bytes of the colour-managed preview PNG of `t` (what write_preview writes; bake --check
/// compares them). Throws OutputError for the colour config, std::runtime_error for a table
/// that has no preview.
std::string preview_png(const Table& t, const PreviewOptions& options = {});

/// Writes the colour-managed preview PNG of `t` to `path` (atomically).
void write_preview(const Table& t, const std::string& path, const PreviewOptions& options = {});

}  // namespace brdfbake
