// SPDX-License-Identifier: MIT
// Engine presets: the recipes in configs/presets/NAME.toml, found without the user copying them.
#pragma once

#include <string>
#include <vector>

namespace brdfbake {

/// Where presets are looked for, in order: $BRDFBAKE_PRESETS if set; an installed binary's
/// PREFIX/share/brdfbake/presets; the source tree's configs/presets (a build-tree binary).
/// `executable` is the running binary's path.
std::vector<std::string> preset_directories(const std::string& executable);

/// The preset names (file stems of *.toml) in the first of `dirs` that exists, sorted.
std::vector<std::string> preset_names(const std::vector<std::string>& dirs);

/// The recipe file of preset `name`; a RecipeError listing the presets if there is none.
std::string preset_path(const std::string& name, const std::vector<std::string>& dirs);

}  // namespace brdfbake
