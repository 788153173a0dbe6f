// SPDX-License-Identifier: MIT
#include "io/manifest.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/description.h"
#include "platform/atomic_file.h"
#include "io/sha256.h"
#include "brdfbake/version.h"

namespace brdfbake {

namespace {

using json = nlohmann::ordered_json;

json axis_json(const Axis& a) {
  return {{"name", a.name}, {"parameter", a.parameter}, {"mapping", a.mapping_text()},
          {"grid", name(a.grid)}, {"size", a.size}, {"sampling", a.sampling_text()}};
}

json table_json(const ManifestTable& m, const std::string& output_dir) {
  const Table& t = *m.table;
  json j;
  j["name"] = t.name;
  j["kind"] = t.kind;
  json dims = json::array();
  for (const Axis& a : t.axes) dims.push_back(a.size);
  j["dimensions"] = dims;
  j["storage"] = name(t.storage);
  const std::vector<std::string> file_names = file_channel_names(t.channel_count());
  j["channels"] = json::array();
  for (int c = 0; c < t.channel_count(); ++c) {
    j["channels"].push_back({{"file", file_names[c]}, {"name", t.channels[c].name}, {"meaning", t.channels[c].meaning}});
  }
  j["axes"] = json::array();
  for (const Axis& a : t.axes) j["axes"].push_back(axis_json(a));
  j["method"] = t.method;
  j["method_detail"] = t.attribute("method");
  j["error_estimate"] = t.max_error();
  j["files"] = json::array();
  for (size_t f = 0; f < m.files.size(); ++f) {
    uint64_t bytes = 0;
    const std::string hash = sha256_file(current_location(m.files[f]), &bytes);  // a bake renames its files at the end
    j["files"].push_back({{"path", std::filesystem::relative(m.files[f], output_dir).generic_string()},
                          {"format", name(m.spec->formats[f])}, {"sha256", hash}, {"bytes", bytes}});
  }
  j["recipe_entry"] = m.spec->recipe_entry;
  return j;
}

}  // namespace

std::string manifest_json(const RecipeSource& recipe, const std::string& output_dir, const std::vector<ManifestTable>& tables) {
  json j;
  j["brdfbake"] = {{"version", version}};
  if (!recipe.preset.empty()) j["recipe"]["preset"] = recipe.preset;
  else if (recipe.installed) j["recipe"]["installed"] = std::filesystem::path(recipe.file).filename().string();
  else j["recipe"]["path"] = recipe.file;
  j["recipe"]["sha256"] = sha256_file(recipe.file);
  j["tables"] = json::array();
  for (const ManifestTable& m : tables) j["tables"].push_back(table_json(m, output_dir));
  return j.dump(2) + "\n";
}

}  // namespace brdfbake
