// SPDX-License-Identifier: MIT
// out/manifest.json: what a bake wrote, hashed, for build systems and golden checks. No times,
// no absolute paths: the same recipe gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// One table of a bake and the files written for it (paths as written).
struct ManifestTable {
  const Table* table;
  const TableOutput* spec;
  std::vector<std::string> files;  ///< in the order of spec->formats
};

/// The recipe of a bake as the manifest names it: by what the user said, never by where this
/// machine keeps it, so that the same bake gives the same bytes in any checkout or prefix.
struct RecipeSource {
  std::string file;         ///< the file read (hashed)
  std::string preset;       ///< --preset NAME: recorded as "preset": NAME
  bool installed = false;   ///< the installed PREFIX/share/brdfbake/default.toml: "installed": its file name
};                          ///< otherwise: "path": `file` as given (relative when it was)

/// The manifest JSON: brdfbake's version, the recipe (as named and its SHA-256) and per table its
/// files (relative to `output_dir`, with format, SHA-256 and size), dimensions, channels, axes,
/// method, error estimate and recipe entry.
std::string manifest_json(const RecipeSource& recipe, const std::string& output_dir, const std::vector<ManifestTable>& tables);

}  // namespace brdfbake
