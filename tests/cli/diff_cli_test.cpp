// SPDX-License-Identifier: MIT
// `brdfbake diff` and `bake --check` as a CI job runs them: exit codes 0 / 1 / 2, the report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "io/exr.h"
#include "brdfbake/io/reader.h"
#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// A directory with the default recipe's tables baked as EXR and as KTX2.
class DiffCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    std::ofstream(recipe()) << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [32, 16]\nprecision = \"half\"\n"
                               "formats = [\"exr\", \"ktx2\"]\n";
    ASSERT_EQ(run("bake " + recipe() + " -q -o " + golden()).code, 0);
  }
  // One directory per process: ctest runs the tests of this suite at once.
  static fs::path dir() { return fs::temp_directory_path() / ("brdfbake_cli_diff_" + std::to_string(getpid())); }
  static std::string recipe() { return (dir() / "r.toml").string(); }
  static std::string golden() { return (dir() / "golden").string(); }
  static std::string golden(const std::string& f) { return (dir() / "golden" / f).string(); }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
};

TEST_F(DiffCli, IdenticalAndExrAgainstKtx2AreEqual) {
  EXPECT_EQ(run("diff " + golden("dfg.exr") + " " + golden("dfg.exr")).code, 0);
  const Result r = run("diff " + golden("dfg.exr") + " " + golden("dfg.ktx2") + " --ulps 0");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("equal within tolerance"), std::string::npos) << r.out;
  EXPECT_EQ(run("diff " + golden() + " " + golden()).code, 0);
}

TEST_F(DiffCli, OneUlpChangedPassesWithUlps1AndFailsWithUlps0) {
  brdfbake::Table t = brdfbake::read_table(golden("dfg.exr"));
  const double v = t.at(7, 2, 0);
  brdfbake::Table changed = t;
  changed.at(7, 2, 0) = v + std::ldexp(1.0, std::ilogb(v) - 10);  // one half ULP at v's binade
  const std::string path = (dir() / "changed.exr").string();
  brdfbake::write_exr(changed, path);
  EXPECT_EQ(run("diff " + golden("dfg.exr") + " " + path + " --ulps 1").code, 0);
  const Result r = run("diff " + golden("dfg.exr") + " " + path + " --ulps 0");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("1 values beyond tolerance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NoV 0.234375, roughness 0.15625 (texel 7, 2)"), std::string::npos) << r.out;
  const Result j = run("diff " + golden("dfg.exr") + " " + path + " --ulps 0 --json");
  const auto report = nlohmann::json::parse(j.out);
  EXPECT_FALSE(report["equal"].get<bool>());
  EXPECT_EQ(report["tables"][0]["channels"][0]["worst"]["x"], 7);
  EXPECT_EQ(report["tables"][0]["channels"][0]["max_ulps"], 1);
  const std::string heatmap = (dir() / "heat.png").string();
  EXPECT_EQ(run("diff " + golden("dfg.exr") + " " + path + " --ulps 0 --heatmap " + heatmap).code, 1);
  EXPECT_EQ(read_file(heatmap).substr(1, 3), "PNG");
}

TEST_F(DiffCli, SizeMismatchFailsNamingIt) {
  const fs::path other = dir() / "other";
  std::ofstream(dir() / "r2.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [32, 8]\nprecision = \"half\"\n";
  ASSERT_EQ(run("bake " + (dir() / "r2.toml").string() + " -q -o " + other.string()).code, 0);
  const Result r = run("diff " + golden("dfg.exr") + " " + (other / "dfg.exr").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("axis y size: golden 16, new 8"), std::string::npos) << r.out;
}

TEST_F(DiffCli, BadInputExitsTwoWithOneLine) {
  const std::string bytes = read_file(golden("dfg.exr"));
  std::ofstream(dir() / "cut.exr", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  std::ofstream(dir() / "text.ktx2") << "hello\n";
  brdfbake::Table nan = brdfbake::read_table(golden("dfg.exr"));
  nan.values[3] = NAN;
  brdfbake::write_exr(nan, (dir() / "nan.exr").string());
  for (const char* bad : {"cut.exr", "text.ktx2", "nan.exr", "missing.exr"}) {
    const Result r = run("diff " + golden("dfg.exr") + " " + (dir() / bad).string());
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(bad), std::string::npos) << r.out;
  }
}

TEST_F(DiffCli, CheckPassesOnFreshTablesAndFailsAfterAGoldenEdit) {
  const Result ok = run("bake " + recipe() + " --check " + golden());
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("2 tables compared, 0 different"), std::string::npos) << ok.out;
  const fs::path edited = dir() / "edited";
  fs::create_directories(edited);
  brdfbake::Table t = brdfbake::read_table(golden("dfg.exr"));
  t.at(0, 0, 1) += 0.01;
  brdfbake::write_exr(t, (edited / "dfg.exr").string());
  fs::copy_file(golden("dfg.ktx2"), edited / "dfg.ktx2");
  const Result bad = run("bake " + recipe() + " --check " + edited.string());
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find("DIFFERENT"), std::string::npos) << bad.out;
  fs::remove(edited / "dfg.ktx2");
  const Result missing = run("bake " + recipe() + " --check " + edited.string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("only in the bake: dfg.ktx2"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(dir() / "out")) << "--check writes nothing";
}

}  // namespace
