// SPDX-License-Identifier: MIT
// Writes the 18 sample tables (sample_tables.h), and two padded as ktx2_format pads them, as
// DIR/NAME.ktx2 with brdfbake's KTX2 writer, and DIR/expected.json with what each should hold,
// for check_ktx2.mjs to compare with what ktx-parse reads. The expectations are the table's: its
// shape, precision, values and describe() entries; the KTX facts (formats, DFD, orientation) are
// the node script's own.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/description.h"
#include "io/ktx2.h"
#include "brdfbake/version.h"
#include "sample_tables.h"

int main(int argc, char** argv) {
  using namespace brdfbake;
  if (argc != 2) {
    std::cerr << "usage: ktx2_samples DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  nlohmann::ordered_json expected{{"version", version}, {"samples", nlohmann::json::array()}};
  // The 18 layouts, then two as a recipe's ktx2_format pads them (1 channel in 2, 2 in 4).
  std::vector<std::pair<ktx_test::Sample, int>> samples;
  for (const ktx_test::Sample& s : ktx_test::all_samples()) samples.push_back({s, 0});
  samples.push_back({{1, Precision::half, 2}, 2});
  samples.push_back({{2, Precision::float32, 3}, 4});
  for (const auto& [s, components] : samples) {
    Table t = ktx_test::sample_table(s);
    t.ktx2_components = components;
    const std::string file = s.name() + (components ? "_in_" + std::to_string(components) : "") + ".ktx2";
    write_ktx2(t, (dir / file).string());
    nlohmann::ordered_json description;
    for (const auto& [key, value] : describe(t)) description[key] = value;
    std::vector<int> size;
    for (const Axis& a : t.axes) size.push_back(a.size);
    const int stored = components ? components : t.channel_count() == 3 ? 4 : t.channel_count();
    expected["samples"].push_back({{"file", file},
                                   {"channels", t.channel_count()},
                                   {"components", stored},
                                   {"precision", name(t.storage)},
                                   {"size", size},
                                   {"values", t.values},
                                   {"description", description}});
  }
  std::ofstream(dir / "expected.json") << expected.dump(1) << "\n";
  std::cout << "wrote " << expected["samples"].size() << " KTX2 files and expected.json to " << dir.string() << "\n";
  return 0;
}
