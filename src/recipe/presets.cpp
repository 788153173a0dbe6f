// SPDX-License-Identifier: MIT
#include "brdfbake/recipe/presets.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "brdfbake/recipe/recipe.h"
#include "platform/install_location.h"

namespace brdfbake {

namespace fs = std::filesystem;

std::vector<std::string> preset_directories(const std::string& executable) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("BRDFBAKE_PRESETS"); env && *env) dirs.push_back(env);
  // An installed binary's own presets first: the source tree it was built from may have moved on.
  if (const std::string installed = installed_data_directory(executable); !installed.empty()) {
    dirs.push_back((fs::path(installed) / "presets").string());
  }
  // The source tree, known at build time: BRDFBAKE_DEFAULT_OCIO is SOURCE/configs/ocio/config.ocio.
  dirs.push_back((fs::path(BRDFBAKE_DEFAULT_OCIO).parent_path().parent_path() / "presets").string());
  return dirs;
}

namespace {

std::string first_existing(const std::vector<std::string>& dirs) {
  std::error_code ec;
  for (const std::string& d : dirs) {
    if (fs::is_directory(d, ec)) return d;
  }
  return "";
}

}  // namespace

std::vector<std::string> preset_names(const std::vector<std::string>& dirs) {
  std::vector<std::string> names;
  const std::string dir = first_existing(dirs);
  if (dir.empty()) return names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string preset_path(const std::string& name, const std::vector<std::string>& dirs) {
  const std::vector<std::string> names = preset_names(dirs);
  if (std::find(names.begin(), names.end(), name) != names.end()) {
    return (fs::path(first_existing(dirs)) / (name + ".toml")).string();
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string where;
  for (const std::string& d : dirs) where += (where.empty() ? "" : ", ") + d;
  throw RecipeError("--preset " + name + ": no such preset; " +
                    (names.empty() ? "no presets found in " + where : "the presets are " + list));
}

}  // namespace brdfbake
