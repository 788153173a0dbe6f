// SPDX-License-Identifier: MIT
// Writes the 36 sample tables (sample_tables.h), two padded as ktx2_format pads them, two 1-D
// ones stored N x 1 (ktx2_1d = "2d") and the ue4 preset's PreIntegratedGF (G16R16 UNORM, as UE4
// stores it), as DIR/NAME.ktx2 with brdfbake's KTX2 writer, and DIR/expected.json with what each
// should hold, for check_ktx2.mjs to compare with what ktx-parse reads. The expectations are the
// table's: its shape, precision, stored values and describe() entries; the KTX facts (formats,
// DFD, orientation) are the node script's own.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/description.h"
#include "io/ktx2.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/version.h"
#include "sample_tables.h"

namespace {

/// What check_ktx2.mjs compares a file with: the table's shape, storage and stored values, and
/// the self-description.
nlohmann::ordered_json expectation(const brdfbake::Table& t, const std::string& file) {
  using namespace brdfbake;
  nlohmann::ordered_json description;
  for (const auto& [key, value] : describe(t)) description[key] = value;
  std::vector<int> size;
  for (const Axis& a : t.axes) size.push_back(a.size);
  std::vector<double> stored;
  for (double v : t.values) stored.push_back(stored_value(v, t.storage));
  const int components = t.ktx2_components ? t.ktx2_components : t.channel_count() == 3 ? 4 : t.channel_count();
  return {{"file", file},       {"channels", t.channel_count()}, {"components", components}, {"precision", name(t.storage)},
          {"size", size},       {"ktx2_1d", t.ktx2_2d ? "2d" : "1d"}, {"values", stored}, {"description", description}};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace brdfbake;
  if (argc != 2) {
    std::cerr << "usage: ktx2_samples DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  nlohmann::ordered_json expected{{"version", version}, {"samples", nlohmann::json::array()}};
  // The 36 layouts, two as a recipe's ktx2_format pads them (1 channel in 2, 2 in 4), two 1-D
  // tables as ktx2_1d = "2d" stores them.
  struct Layout {
    ktx_test::Sample sample;
    int components = 0;
    bool two_d = false;
  };
  std::vector<Layout> samples;
  for (const ktx_test::Sample& s : ktx_test::all_samples()) samples.push_back({s});
  samples.push_back({{1, Precision::half, 2}, 2});
  samples.push_back({{2, Precision::float32, 3}, 4});
  samples.push_back({{2, Precision::half, 1}, 0, true});
  samples.push_back({{1, Precision::unorm8, 1}, 0, true});
  for (const Layout& l : samples) {
    Table t = ktx_test::sample_table(l.sample);
    t.ktx2_components = l.components;
    t.ktx2_2d = l.two_d;
    const std::string file = l.sample.name() + (l.components ? "_in_" + std::to_string(l.components) : "") + (l.two_d ? "_as_2d" : "") + ".ktx2";
    write_ktx2(t, (dir / file).string());
    expected["samples"].push_back(expectation(t, file));
  }
  // The ue4 preset, baked as `brdfbake bake --preset ue4` bakes it.
  const Recipe ue4 = load_recipe(BRDFBAKE_SOURCE_DIR "/configs/presets/ue4.toml");
  const Table gf = bake(ue4.tables.at(0));
  write_ktx2(gf, (dir / "PreIntegratedGF.ktx2").string());
  expected["samples"].push_back(expectation(gf, "PreIntegratedGF.ktx2"));
  std::ofstream(dir / "expected.json") << expected.dump(1) << "\n";
  std::cout << "wrote " << expected["samples"].size() << " KTX2 files and expected.json to " << dir.string() << "\n";
  return 0;
}
