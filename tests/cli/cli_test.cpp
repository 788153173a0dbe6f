// SPDX-License-Identifier: MIT
// The command line as a user runs it: the default recipe, byte-identical output for any thread
// count, exit codes and messages, the report.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <vector>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace brdfbake::cli_test;

namespace {

TEST(Cli, DefaultRecipeIsByteIdenticalForOneAndTwoThreads) {
  const fs::path one = fresh_dir("j1"), two = fresh_dir("j2");
  ASSERT_EQ(run("bake " + default_recipe + " -q -j 1 -o " + one.string()).code, 0);
  ASSERT_EQ(run("bake " + default_recipe + " -q -j 2 -o " + two.string()).code, 0);
  int files = 0;
  for (const char* name : {"dfg.exr", "energy.exr", "eavg.exr", "g1.exr"}) {
    const std::string a = read_file(one / name), b = read_file(two / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == b) << name << " differs between -j 1 and -j 2";
    ++files;
  }
  EXPECT_EQ(files, 4);
  EXPECT_EQ(std::distance(fs::directory_iterator(one), fs::directory_iterator{}), 5) << "tables and manifest, no temporaries";
}

TEST(Cli, SummaryAndReport) {
  const fs::path dir = fresh_dir("report");
  const Result r = run("bake " + default_recipe + " -o " + dir.string() + " --only dfg --only eavg --report " +
                    (dir / "report.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("integration ms"), std::string::npos);
  EXPECT_NE(r.out.find("128x128"), std::string::npos);
  const auto j = nlohmann::json::parse(read_file(dir / "report.json"));
  ASSERT_EQ(j["tables"].size(), 2u);
  EXPECT_EQ(j["tables"][0]["name"], "dfg");
  EXPECT_EQ(j["tables"][0]["size"], "128x128");
  EXPECT_EQ(j["tables"][1]["size"], "32");
  EXPECT_LT(j["tables"][0]["error_estimate"].get<double>(), 1e-7);  // method = auto, float: 1e-7
  EXPECT_EQ(j["tables"][0]["method"].get<std::string>().rfind("auto:", 0), 0u);
  EXPECT_GT(j["tables"][0]["integration_ms"].get<double>(), 0.0);
  EXPECT_FALSE(fs::exists(dir / "g1.exr"));
}

TEST(Cli, QuietPrintsNothing) {
  const fs::path dir = fresh_dir("quiet");
  const Result r = run("bake " + default_recipe + " -q --only eavg -o " + dir.string());
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run("--version").out, "brdfbake 0.1.0\n");
  const Result h = run("bake --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--only"), std::string::npos);
}

TEST(Cli, ManifestHashesMatchTheFilesAndRepeat) {
  const fs::path a = fresh_dir("manifest_a"), b = fresh_dir("manifest_b");
  ASSERT_EQ(run("bake " + default_recipe + " -q -o " + a.string()).code, 0);
  ASSERT_EQ(run("bake " + default_recipe + " -q -j 1 -o " + b.string()).code, 0);
  const std::string manifest = read_file(a / "manifest.json");
  EXPECT_EQ(manifest, read_file(b / "manifest.json"));
  const auto j = nlohmann::json::parse(manifest);
  EXPECT_EQ(j["brdfbake"]["version"], "0.1.0");
  EXPECT_EQ(j["recipe"]["sha256"], shell("sha256sum " + default_recipe).out.substr(0, 64));
  ASSERT_EQ(j["tables"].size(), 4u);
  for (const auto& t : j["tables"]) {
    for (const auto& f : t["files"]) {
      const fs::path file = a / f["path"].get<std::string>();
      // coreutils' sha256sum: an implementation that shares nothing with ours
      EXPECT_EQ(f["sha256"], shell("sha256sum " + file.string()).out.substr(0, 64)) << file;
      EXPECT_EQ(f["bytes"].get<uint64_t>(), fs::file_size(file));
    }
    EXPECT_FALSE(t["recipe_entry"].get<std::string>().empty());
    EXPECT_GT(t["error_estimate"].get<double>(), 0.0);
  }
}

TEST(Cli, InspectPrintsTheSelfDescription) {
  const fs::path dir = fresh_dir("inspect");
  ASSERT_EQ(run("bake " + default_recipe + " -q --only dfg -o " + dir.string()).code, 0);
  const Result text = run("inspect " + (dir / "dfg.exr").string());
  ASSERT_EQ(text.code, 0) << text.out;
  for (const char* needle : {"dfg table 'dfg', 128x128, 2 channels, float, exr", "channel R = A (split-sum scale",
                             "axis x: NoV (mu = NoV) at texel centres (i + 0.5) / 128",
                             "axis y: roughness (alpha = r^2) at texel centres (i + 0.5) / 128", "masking: height-correlated",
                             "error_estimate: "}) {
    EXPECT_NE(text.out.find(needle), std::string::npos) << needle << "\n" << text.out;
  }
  const Result json = run("inspect --json " + (dir / "dfg.exr").string());
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["kind"], "dfg");
  EXPECT_EQ(j["channels"][1]["name"], "B");
  EXPECT_GE(j["channels"][0]["min"].get<double>(), 0.0);
  EXPECT_LE(j["channels"][0]["max"].get<double>(), 1.0);
  EXPECT_EQ(j["axes"][1]["mapping"], "alpha = r^2");
  std::ofstream(dir / "truncated.exr") << read_file(dir / "dfg.exr").substr(0, 400);
  const Result bad = run("inspect " + (dir / "truncated.exr").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out.rfind("brdfbake inspect: " + (dir / "truncated.exr").string() + ": not a readable EXR file", 0), 0u) << bad.out;
  EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1);
}

TEST(Cli, ChartWritesTheCsvTheChartsAndTheSummary) {
  const fs::path dir = fresh_dir("chart");
  const Result r = run("chart --quick -q -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = read_file(dir / "tradeoff.csv");
  EXPECT_NE(csv.find("\nkind,method,parameter,time_ms,max_error,rms_error,max_estimate,time_min_ms,time_max_ms\n"), std::string::npos);
  for (const char* needle : {"dfg,quadrature,", "energy,mc vndf-caps sobol,", "g1,mc ndf sobol,", "dfg,peers: ndf hammersley float,",
                             "dfg,auto 1e-6,"}) {
    EXPECT_NE(csv.find(needle), std::string::npos) << needle;
  }
  for (const char* f : {"tradeoff.png", "tradeoff.svg", "heatmap_dfg_peers__ndf_hammersley_float.png", "heatmap_dfg_quadrature.png"}) {
    EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
  }
  EXPECT_NE(r.out.find("time (ms) to reach max error"), std::string::npos);
  EXPECT_NE(r.out.find("more accurate"), std::string::npos);
}

/// A chart's tradeoff.csv: its "# key: value" header and its rows, split at the commas.
struct ChartCsv {
  std::map<std::string, std::string> setup;
  std::vector<std::vector<std::string>> rows;  ///< rows[0]: the column names
};

ChartCsv read_chart_csv(const fs::path& path) {
  ChartCsv c;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0 && line.find(": ") != std::string::npos) {
      c.setup[line.substr(2, line.find(": ") - 2)] = line.substr(line.find(": ") + 2);
    } else if (!line.empty() && line[0] != '#') {
      std::vector<std::string> fields;
      std::istringstream f(line);
      for (std::string field; std::getline(f, field, ',');) fields.push_back(field);
      c.rows.push_back(fields);
    }
  }
  return c;
}

/// /proc/cpuinfo's first "model name", read here as the chart should have read it.
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find_first_not_of(" \t", line.find(':') + 1));
  }
  return "unknown CPU";
}

TEST(Cli, ChartCsvStatesItsSetupAndIsInCostOrderWithMediansInTheirRange) {
  const fs::path dir = fresh_dir("chart_setup");
  const Result r = run("chart --quick -q --no-plot -j 1 --repeats 3 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  ChartCsv c = read_chart_csv(dir / "tradeoff.csv");
  EXPECT_EQ(c.setup["machine"], cpu_model());
  EXPECT_EQ(c.setup["cpus"], std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " logical");
  EXPECT_EQ(c.setup["threads"], "1");
  EXPECT_EQ(c.setup["quick"], "yes");
  EXPECT_EQ(c.setup["repeats"], "3");
  EXPECT_EQ(c.setup["tables"], "dfg 32x32, energy 16x16, g1 16x16");
  ASSERT_GT(c.rows.size(), 60u);
  const std::vector<std::string> columns{"kind", "method", "parameter", "time_ms", "max_error", "rms_error", "max_estimate",
                                         "time_min_ms", "time_max_ms"};
  ASSERT_EQ(c.rows[0], columns);
  std::set<std::pair<std::string, std::string>> finished;  // each method's points are together
  for (size_t i = 1; i < c.rows.size(); ++i) {
    const auto& row = c.rows[i];
    ASSERT_EQ(row.size(), columns.size()) << i;
    const double median = std::stod(row[3]), lo = std::stod(row[7]), hi = std::stod(row[8]);
    EXPECT_LE(lo, median) << row[0] << " " << row[1] << " " << row[2];
    EXPECT_LE(median, hi) << row[0] << " " << row[1] << " " << row[2];
    const bool same_method = i > 1 && c.rows[i - 1][0] == row[0] && c.rows[i - 1][1] == row[1];
    if (same_method) {
      EXPECT_LE(std::stod(c.rows[i - 1][3]), median) << row[0] << " " << row[1] << ": not in cost order at " << row[2];
    } else {
      EXPECT_TRUE(finished.insert({row[0], row[1]}).second) << row[0] << " " << row[1] << " is split";
    }
  }
  EXPECT_EQ(finished.size(), 27u);  // 10 dfg methods and auto, 10 energy, 6 g1
  // The summary on stdout: its table in aligned columns (every line as long, numbers right-aligned).
  const size_t table = r.out.find("kind ");
  ASSERT_NE(table, std::string::npos) << r.out;
  std::istringstream summary(r.out.substr(table, r.out.find("\n\n", table) - table));
  std::set<size_t> lengths;
  int lines = 0;
  for (std::string line; std::getline(summary, line); ++lines) lengths.insert(line.size());
  EXPECT_EQ(lines, 28);  // the column names and one line per method
  EXPECT_EQ(lengths.size(), 1u) << r.out;
  EXPECT_EQ(r.out.rfind("machine: " + cpu_model() + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) +
                            " logical CPUs; threads: 1; --quick; time: the median of 3 bakes\n", 0), 0u) << r.out;
}

TEST(Cli, ChartErrorsAndHeatmapsAreTheSameBytesInEveryRunAndForAnyThreadCount) {
  const fs::path one = fresh_dir("chart_j1"), two = fresh_dir("chart_j2");
  ASSERT_EQ(run("chart --quick -q --no-plot --repeats 1 -j 1 -o " + one.string()).code, 0);
  ASSERT_EQ(run("chart --quick -q --no-plot --repeats 1 -j 2 -o " + two.string()).code, 0);
  // The rows' order follows the measured times; each point's error columns do not.
  auto errors = [](const fs::path& dir) {
    std::map<std::string, std::string> e;
    const ChartCsv c = read_chart_csv(dir / "tradeoff.csv");
    for (size_t i = 1; i < c.rows.size(); ++i) e[c.rows[i][0] + "," + c.rows[i][1] + "," + c.rows[i][2]] = c.rows[i][4] + "," + c.rows[i][5] + "," + c.rows[i][6];
    return e;
  };
  const auto a = errors(one);
  EXPECT_GT(a.size(), 60u);
  EXPECT_TRUE(a == errors(two));
  int maps = 0;
  for (const auto& f : fs::directory_iterator(one)) {
    if (f.path().extension() != ".csv" || f.path().filename() == "tradeoff.csv") continue;
    ++maps;
    EXPECT_TRUE(read_file(f.path()) == read_file(two / f.path().filename())) << f.path().filename() << " differs";
  }
  EXPECT_EQ(maps, 26);  // per kind, every method but auto
}

TEST(Cli, BadInputExitsTwoWithOneLine) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << "[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [0, 16]\n";
  const struct {
    std::string args, message;
  } cases[] = {
      {"bake " + (dir / "bad.toml").string(),
       "brdfbake bake: " + (dir / "bad.toml").string() + ":4: key 'size' in table 'a' has 0, outside [2, 4096]\n"},
      {"bake " + (dir / "missing.toml").string(),
       "brdfbake bake: " + (dir / "missing.toml").string() + ": cannot read the recipe file\n"},
      {"bake " + default_recipe + " --only nope -o " + dir.string(),
       "brdfbake bake: --only nope: no table of that name in " + default_recipe + "\n"},
      {"bake " + default_recipe + " -o /proc/brdfbake", ""},
      {"bake --bogus", "brdfbake: The following argument was not expected: --bogus (see brdfbake --help)\n"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    if (!c.message.empty()) {
      EXPECT_EQ(r.out, c.message);
    }
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1) << "no output written";
}

TEST(Cli, PresetBakesAnEnginePresetWithoutCopyingIt) {
  const fs::path dir = fresh_dir("preset_ue4");
  const Result r = run("bake --preset ue4 -q -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "PreIntegratedGF.exr"));
  EXPECT_TRUE(fs::exists(dir / "PreIntegratedGF.ktx2"));
  const auto manifest = nlohmann::json::parse(read_file(dir / "manifest.json"));
  EXPECT_EQ(manifest["recipe"].value("preset", ""), "ue4");  // by name, not where this checkout keeps it
  const Result info = run("inspect " + (dir / "PreIntegratedGF.exr").string());
  EXPECT_EQ(info.code, 0) << info.out;
  EXPECT_NE(info.out.find("schlick-k"), std::string::npos) << info.out;
}

TEST(Cli, PresetListNamesEveryPresetWithWhatItIsFor) {
  const Result r = run("bake --preset list");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* name : {"cycles", "filament", "filament_mobile", "frostbite", "gltf", "materialx", "ue4"}) {
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + name + "  "), std::string::npos) << name << " in\n" << r.out;
  }
  EXPECT_NE(r.out.find("UE4: the split-sum"), std::string::npos) << r.out;
}

TEST(Cli, UnknownPresetIsOneLineListingTheNames) {
  const Result r = run("bake --preset unreal");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "brdfbake bake: --preset unreal: no such preset; the presets are cycles, filament, filament_mobile, "
                   "frostbite, gltf, materialx, ue4\n");
}

TEST(Cli, PresetAndRecipeTogetherAreRefused) {
  const Result r = run("bake " + default_recipe + " --preset ue4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("give a recipe or --preset, not both"), std::string::npos) << r.out;
}

TEST(Cli, DataPngIsUntaggedSixteenBitAndNeverAPreview) {
  const fs::path dir = fresh_dir("png16");
  fs::create_directories(dir);
  {
    std::ofstream(dir / "r.toml") << "[[table]]\nname = \"lut\"\nkind = \"dfg\"\nsize = [8, 4]\nformats = [\"png16\", \"png\", \"exr\"]\n";
  }
  ASSERT_EQ(run("bake " + (dir / "r.toml").string() + " -q -o " + (dir / "a").string()).code, 0);
  ASSERT_EQ(run("bake " + (dir / "r.toml").string() + " -q -j 1 -o " + (dir / "b").string()).code, 0);
  const std::string png = read_file(dir / "a" / "lut.png");
  EXPECT_EQ(png, read_file(dir / "b" / "lut.png")) << "deterministic bytes";
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(static_cast<int>(png[24]), 16) << "bit depth";
  EXPECT_EQ(static_cast<int>(png[25]), 2) << "colour type RGB";
  for (const char* chunk : {"sRGB", "gAMA", "iCCP", "cHRM", "tIME"}) EXPECT_EQ(png.find(chunk), std::string::npos) << chunk;
  const std::string preview = read_file(dir / "a" / "lut.preview.png");
  EXPECT_NE(preview, png);
  EXPECT_EQ(static_cast<int>(preview[24]), 8) << "the preview stays an 8-bit picture";
  EXPECT_NE(run("preview " + (dir / "a" / "lut.exr").string() + " -o " + (dir / "x.png").string()).code, 0);
}

}  // namespace

namespace {

TEST(Cli, Ktx2FormatStoresTheTableInMoreComponentsThatDiffAndInspectSeeThrough) {
  const fs::path dir = fresh_dir("ktx2_format_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string table = "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nprecision = \"half\"\nformats = [\"ktx2\"]\n";
  std::ofstream(dir / "rg.toml") << table;
  std::ofstream(dir / "rgba.toml") << table << "ktx2_format = \"R16G16B16A16_SFLOAT\"\n";
  for (const char* r : {"rg", "rgba"}) {
    ASSERT_EQ(run("bake " + (dir / (std::string(r) + ".toml")).string() + " -q -o " + (dir / r).string()).code, 0);
  }
  const std::string rgba = read_file(dir / "rgba" / "dfg.ktx2"), rg = read_file(dir / "rg" / "dfg.ktx2");
  uint32_t vk_format = 0;
  std::memcpy(&vk_format, rgba.data() + 12, 4);
  EXPECT_EQ(vk_format, 97u) << "VK_FORMAT_R16G16B16A16_SFLOAT";
  std::memcpy(&vk_format, rg.data() + 12, 4);
  EXPECT_EQ(vk_format, 83u) << "VK_FORMAT_R16G16_SFLOAT";
  const Result inspect = run("inspect " + (dir / "rgba" / "dfg.ktx2").string());
  EXPECT_NE(inspect.out.find("16x8, 2 channels, half, ktx2 in 4 components (ktx2_format)"), std::string::npos) << inspect.out;
  const Result diff = run("diff " + (dir / "rg" / "dfg.ktx2").string() + " " + (dir / "rgba" / "dfg.ktx2").string() + " --ulps 0");
  EXPECT_EQ(diff.code, 0) << "the same channels, bit for bit: " << diff.out;
  fs::remove_all(dir);
}

}  // namespace
