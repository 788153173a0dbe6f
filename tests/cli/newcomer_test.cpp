// SPDX-License-Identifier: MIT
// What a newcomer meets first (issue 11, "No shell, anywhere" and "The CLI a newcomer meets"):
// options that mean what the README says, messages that name the problem, a summary and a
// manifest that say where things went and what was baked, no shell between brdfbake and a path.
#include <gtest/gtest.h>

#include "cli_support.h"

#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

using namespace brdfbake::cli_test;

namespace {

/// A scratch directory of this process, created.
fs::path scratch(const std::string& name) {
  const fs::path d = fresh_dir("newcomer_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

/// Writes `text` to dir/name and returns the path.
std::string write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// ---- No shell, anywhere --------------------------------------------------------------------------

TEST(NoShell, ChartPassesTheOutputPathToTheScriptAsOneArgument) {
  const fs::path dir = scratch("chart_injection");
  // A stand-in for scripts/chart.py that records the directory it was given.
  const std::string script = write(dir, "draw.py", "import sys\nopen(sys.argv[1] + '/drawn', 'w').write(sys.argv[1])\n");
  const std::string hostile = "x'; touch INJECTED; echo '";
  const Result r = shell("cd " + dir.string() + " && BRDFBAKE_CHART_SCRIPT=" + script + " " + BRDFBAKE_BINARY +
                         " chart --quick -q -o \"" + hostile + "\"");
  EXPECT_FALSE(fs::exists(dir / "INJECTED")) << "the output path ran as a shell command";
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(read_file(dir / hostile / "drawn"), hostile) << "the script got the path, whole, as its argument";
  EXPECT_TRUE(fs::exists(dir / hostile / "tradeoff.csv"));
}

TEST(NoShell, AFailingChartScriptIsOneLineNamingIt) {
  const fs::path dir = scratch("chart_fails");
  const std::string script = write(dir, "draw.py", "import sys\nsys.exit(3)\n");
  // stderr only (the summary goes to stdout before the chart is drawn)
  const Result r = shell("{ BRDFBAKE_CHART_SCRIPT=" + script + " " + BRDFBAKE_BINARY + " chart --quick -q -o " + (dir / "c").string() +
                         " 2>&1 > /dev/null; }");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("drawing the chart failed (/usr/bin/python3 exited with 3)"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
}

TEST(NoShell, NoSourceFileCallsSystemOrPopen) {
  int files = 0;
  const std::regex shell_call(R"(\b(std::)?(system|popen)\s*\()");
  for (const auto& e : fs::recursive_directory_iterator(fs::path(BRDFBAKE_SOURCE_DIR) / "src")) {
    if (!e.is_regular_file()) continue;
    ++files;
    EXPECT_FALSE(std::regex_search(read_file(e.path()), shell_call)) << e.path() << " starts a shell";
  }
  EXPECT_GT(files, 30);
}

// ---- The CLI a newcomer meets --------------------------------------------------------------------

TEST(Newcomer, OnlyTakesOneNamePerFlagSoTheRecipeFollowsIt) {
  const fs::path dir = scratch("only");
  const Result r = run("bake --only eavg " + default_recipe + " -q -o " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "eavg.exr"));
  EXPECT_FALSE(fs::exists(dir / "out" / "dfg.exr"));
  const Result two = run("bake --only eavg --only energy " + default_recipe + " -q -o " + (dir / "two").string());
  ASSERT_EQ(two.code, 0) << two.out;
  EXPECT_TRUE(fs::exists(dir / "two" / "eavg.exr"));
  EXPECT_TRUE(fs::exists(dir / "two" / "energy.exr"));
  EXPECT_FALSE(fs::exists(dir / "two" / "g1.exr"));
}

TEST(Newcomer, AnUnknownCommandIsNamedWithTheClosestOne) {
  const Result r = run("bakee configs/default.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out.rfind("brdfbake: unknown command 'bakee'; did you mean 'bake'?", 0), 0u) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
  EXPECT_NE(run("inspcet x.exr").out.find("did you mean 'inspect'?"), std::string::npos);
  const Result far = run("frobnicate");
  EXPECT_EQ(far.code, 2);
  EXPECT_EQ(far.out.find("did you mean"), std::string::npos) << far.out;
  EXPECT_NE(far.out.find("unknown command 'frobnicate'"), std::string::npos) << far.out;
}

TEST(Newcomer, ThreadsZeroIsAllCoresAndNegativeIsRefused) {
  const fs::path dir = scratch("threads");
  EXPECT_EQ(run("bake " + default_recipe + " --only eavg -q -j 0 -o " + dir.string()).code, 0);
  const Result r = run("bake " + default_recipe + " --only eavg -q -j -1 -o " + (dir / "neg").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "brdfbake bake: -j -1: the thread count must be 0 (all cores) or more\n");
  EXPECT_FALSE(fs::exists(dir / "neg"));
  EXPECT_NE(run("bake --help").out.find("0, the default: all cores"), std::string::npos);
}

TEST(Newcomer, TheSummaryAndReportGiveEveryAxisAndWhereTheFilesWent) {
  const fs::path dir = scratch("summary");
  const std::string recipe = write(dir, "glass.toml",
                                   "[[table]]\nname = \"g\"\nkind = \"glass\"\nsize = [4, 4, 2]\nior = [1.1, 1.5]\n"
                                   "tolerance = 1e-3\n");
  const Result r = run("bake " + recipe + " -o " + (dir / "out").string() + " --report " + (dir / "report.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(" 4x4x2 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 1 table and manifest.json to " + (dir / "out").string() + "/\n"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(j["tables"][0]["size"], "4x4x2");
}

TEST(Newcomer, ThePresetManifestNamesThePresetNotWhereItLives) {
  const fs::path dir = scratch("preset_manifest");
  // The same presets in another place (another checkout): the manifest must not change.
  fs::copy(fs::path(BRDFBAKE_SOURCE_DIR) / "configs" / "presets", dir / "elsewhere");
  ASSERT_EQ(run("bake --preset ue4 -q -o " + (dir / "a").string()).code, 0);
  const Result b = shell("BRDFBAKE_PRESETS=" + (dir / "elsewhere").string() + " " + BRDFBAKE_BINARY + " bake --preset ue4 -q -o " +
                         (dir / "b").string());
  ASSERT_EQ(b.code, 0) << b.out;
  const std::string manifest = read_file(dir / "a" / "manifest.json");
  EXPECT_EQ(manifest, read_file(dir / "b" / "manifest.json"));
  const auto j = nlohmann::json::parse(manifest);
  EXPECT_EQ(j["recipe"].value("preset", ""), "ue4");
  EXPECT_FALSE(j["recipe"].contains("path"));
  EXPECT_EQ(j["recipe"].value("sha256", ""), shell("sha256sum " + std::string(BRDFBAKE_SOURCE_DIR) + "/configs/presets/ue4.toml").out.substr(0, 64));
  EXPECT_EQ(manifest.find(BRDFBAKE_SOURCE_DIR), std::string::npos) << "an absolute path in\n" << manifest;
}

TEST(Newcomer, TheManifestKeepsARelativeRecipePathRelative) {
  const fs::path dir = scratch("relative_manifest");
  const Result r = shell(std::string("cd ") + BRDFBAKE_SOURCE_DIR + " && " + BRDFBAKE_BINARY + " bake configs/default.toml --only eavg -q -o " +
                         (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(read_file(dir / "out" / "manifest.json"));
  EXPECT_EQ(j["recipe"].value("path", ""), "configs/default.toml");
}

TEST(Newcomer, SizeAutoSaysWhatItMeasuredAtEachSizeAndWhatItChose) {
  const fs::path dir = scratch("auto_notes");
  const std::string recipe = write(dir, "auto.toml",
                                   "[[table]]\nname = \"e\"\nkind = \"energy\"\nsize = \"auto\"\nprecision = \"float\"\n"
                                   "lookup_tolerance = 1e-2\n");
  const Result r = run("bake " + recipe + " -o " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  // One note per size tried, in order, each with its measured error, the last one chosen.
  const std::regex note(R"(brdfbake bake: table 'e': size = auto: (\d+)x\d+ float: lookup error ([0-9.e+-]+) (<=|>) 0.01)"
                        R"((: chosen|; falling like 1/N\^2, about \d+x\d+ meets it; next (\d+)x\d+)\n)");
  std::vector<int> sizes;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), note); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    sizes.push_back(std::stoi(m[1]));
    const double error = std::stod(m[2]);
    if (m[3] == ">") {
      EXPECT_GT(error, 1e-2);
      EXPECT_EQ(std::stoi(m[5]), 2 * sizes.back());
    } else {
      EXPECT_LE(error, 1e-2);
      EXPECT_EQ(m[4], ": chosen");
    }
  }
  ASSERT_GE(sizes.size(), 2u) << r.out;
  EXPECT_EQ(sizes.front(), 4);
  for (size_t i = 1; i < sizes.size(); ++i) EXPECT_EQ(sizes[i], 2 * sizes[i - 1]);
  // The notes come before the summary, and the chosen size is the one the file holds.
  EXPECT_LT(r.out.find(": chosen\n"), r.out.find("integration ms")) << r.out;
  const auto info = nlohmann::json::parse(run("inspect --json " + (dir / "out" / "e.exr").string()).out);
  EXPECT_EQ(info["dimensions"][0], sizes.back());
}

TEST(Newcomer, TheProgressLineSaysWritingAfterTheLastTexel) {
  if (std::system("command -v script > /dev/null") != 0) GTEST_SKIP() << "no script(1) to give brdfbake a terminal";
  const fs::path dir = scratch("progress");
  // A Monte Carlo bake of ~3 s on one thread: the line appears after a second.
  const std::string recipe = write(dir, "mc.toml",
                                   "[[table]]\nname = \"slow\"\nkind = \"dfg\"\nsize = [32, 32]\nmethod = \"mc\"\n"
                                   "sampler = \"uniform\"\nsamples = 16384\n");
  const Result r = shell("script -qec '" + std::string(BRDFBAKE_BINARY) + " bake " + recipe + " -j 1 -o " + (dir / "out").string() +
                         "' /dev/null");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\rbrdfbake: slow  100\.0%  \d+ s, writing)"))) << r.out;
  EXPECT_FALSE(std::regex_search(r.out, std::regex(R"(100\.0%[^\r\n]*to go)"))) << "no ETA once done:\n" << r.out;
}

TEST(Newcomer, AStoppedBakeSaysWhatItKept) {
  const fs::path dir = scratch("stopped");
  std::string tables;
  for (int i = 0; i < 4; ++i) {  // ~1 s each on 2 cores: the signal lands mid-bake
    tables += "[[table]]\nname = \"t" + std::to_string(i) + "\"\nkind = \"dfg\"\nsize = [1024, 1024]\nmethod = \"quadrature\"\n";
  }
  const std::string recipe = write(dir, "long.toml", tables);
  const Result r = shell("{ " + std::string(BRDFBAKE_BINARY) + " bake " + recipe + " -o " + (dir / "out").string() +
                         " & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo exit $?; }");
  EXPECT_NE(r.out.find("exit 143\n"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("brdfbake bake: stopped while baking table 't[0-3]'; nothing of this bake was "
                                                   "written, the output directory is as it was\n")))
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "t0.exr"));
}

TEST(Newcomer, ChartHelpShowsNoPlotAsTheReadmeDoes) {
  const Result r = run("chart --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--no-plot"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("{false}"), std::string::npos) << r.out;
  const Result bad = run("chart --plot --quick -q -o " + scratch("plot").string());  // bounded, should it run
  EXPECT_EQ(bad.code, 2) << bad.out;
}

TEST(Newcomer, PresetListIsTwoAlignedColumns) {
  const Result r = run("bake --preset list");
  ASSERT_EQ(r.code, 0) << r.out;
  std::set<size_t> columns;
  std::istringstream in(r.out);
  int count = 0;
  for (std::string line; std::getline(in, line); ++count) {
    const size_t gap = line.find("  ");
    ASSERT_NE(gap, std::string::npos) << line;
    columns.insert(line.find_first_not_of(' ', gap));
  }
  EXPECT_EQ(count, 7);
  EXPECT_EQ(columns.size(), 1u) << "the descriptions start in one column:\n" << r.out;
}

TEST(Newcomer, AnUnnamedColourConfigIsCalledUnnamed) {
  const fs::path dir = scratch("unnamed_ocio");
  std::string config = read_file(fs::path(BRDFBAKE_SOURCE_DIR) / "configs" / "ocio" / "config.ocio");
  config = std::regex_replace(config, std::regex("\nname: brdfbake\n"), "\n");
  ASSERT_EQ(config.find("\nname:"), std::string::npos);
  const std::string unnamed = write(dir, "unnamed.ocio", config);
  ASSERT_EQ(run("bake " + default_recipe + " --only eavg -q -o " + dir.string()).code, 0);
  const Result r = run("preview " + (dir / "eavg.exr").string() + " --ocio " + unnamed);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string png = read_file(dir / "eavg.preview.png");
  EXPECT_NE(png.find("unnamed OpenColorIO config (unnamed.ocio)"), std::string::npos);
  EXPECT_EQ(png.find("config ''"), std::string::npos);
}

TEST(Newcomer, SetupBakeBuildsOnlyTheToolAndShowsProgress) {
  const fs::path dir = scratch("setup");
  fs::create_directories(dir / "scripts");
  fs::create_directories(dir / "stub");
  fs::copy_file(fs::path(BRDFBAKE_SOURCE_DIR) / "scripts" / "setup", dir / "scripts" / "setup");
  // A cmake that records how it was called and builds a stand-in brdfbake, as make would report it.
  write(dir / "stub", "cmake",
        "#!/bin/sh\necho \"$*\" >> " + (dir / "calls").string() +
            "\ncase \"$*\" in *--build*) echo '[ 42%] Building CXX object x.o'; mkdir -p build;"
            " printf '#!/bin/sh\\necho baked \"$@\"\\n' > build/brdfbake; chmod +x build/brdfbake;; esac\n");
  fs::permissions(dir / "stub" / "cmake", fs::perms::owner_all);
  const Result r = shell("cd " + dir.string() + " && PATH=" + (dir / "stub").string() + ":$PATH scripts/setup bake");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string calls = read_file(dir / "calls");
  EXPECT_NE(calls.find("-DBUILD_TESTING=OFF -DBRDFBAKE_BENCH=OFF"), std::string::npos) << calls;
  EXPECT_NE(calls.find("--build build -j"), std::string::npos) << calls;
  EXPECT_NE(calls.find("--target brdfbake"), std::string::npos) << "only the tool:\n" << calls;
  EXPECT_NE(r.out.find("[ 42%] Building CXX object x.o"), std::string::npos) << "the build's progress:\n" << r.out;
  EXPECT_NE(r.out.find("baked bake configs/default.toml"), std::string::npos) << r.out;
}

TEST(Newcomer, TheLicenceTheHeadersNameIsThere) {
  const std::string licence = read_file(fs::path(BRDFBAKE_SOURCE_DIR) / "LICENSE");
  EXPECT_EQ(licence.rfind("MIT License\n\nCopyright (c) the brdfbake authors\n", 0), 0u) << licence.substr(0, 80);
  EXPECT_NE(licence.find("THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND"), std::string::npos);
  // Every SPDX header names that licence.
  const std::regex spdx(R"(SPDX-License-Identifier: (\S+))");
  int headers = 0;
  for (const char* part : {"src", "include", "tests", "scripts"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(BRDFBAKE_SOURCE_DIR) / part)) {
      if (!e.is_regular_file()) continue;
      const std::string text = read_file(e.path()).substr(0, 400);
      std::smatch m;
      if (!std::regex_search(text, m, spdx)) continue;
      ++headers;
      EXPECT_EQ(m[1], "MIT") << e.path();
    }
  }
  EXPECT_GT(headers, 100);
}

}  // namespace
