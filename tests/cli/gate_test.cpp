// SPDX-License-Identifier: MIT
// The CI gate must never pass by accident (issue 11): `bake --check` compares every format a recipe
// lists, a check or diff that compares nothing is an error, the default tolerance comes from the
// golden file only, bad tolerances are usage errors, and third-party LUTs can be compared.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>

#include "io/check.h"
#include "io/data_png.h"
#include "io/exr.h"
#include "brdfbake/io/reader.h"
#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// A recipe whose one table is written in the formats that are not EXR or KTX2, and its golden copies.
class Gate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    std::ofstream(recipe()) << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\n"
                               "formats = [\"png16\", \"header\", \"inc\", \"png\"]\n";
    ASSERT_EQ(run("bake " + recipe() + " -q -o " + golden()).code, 0);
    std::ofstream(dir() / "exr.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\n";
    ASSERT_EQ(run("bake " + (dir() / "exr.toml").string() + " -q -o " + (dir() / "exr").string()).code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  // One directory per process: ctest runs the tests of this suite at once.
  static fs::path dir() { return fs::temp_directory_path() / ("brdfbake_cli_gate_" + std::to_string(getpid())); }
  static std::string recipe() { return (dir() / "r.toml").string(); }
  static std::string golden() { return (dir() / "golden").string(); }
  static std::string exr() { return (dir() / "exr" / "dfg.exr").string(); }

  /// A copy of the golden directory in which `file` has been edited by `edit`.
  static std::string edited(const std::string& name, const std::string& file, const std::function<void(std::string&)>& edit) {
    const fs::path copy = dir() / name;
    fs::remove_all(copy);
    fs::copy(golden(), copy);
    std::string bytes = read_file(copy / file);
    edit(bytes);
    std::ofstream(copy / file, std::ios::binary) << bytes;
    return copy.string();
  }
};

/// Replaces the first literal after `marker` (a float "...f" or half bits "0x....") with `literal`.
void replace_first_literal(std::string& text, const std::string& marker, const std::string& literal) {
  const size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  const size_t begin = text.find_first_of("0123456789", at + marker.size());
  const size_t end = text.find_first_of(",\n", begin);
  text.replace(begin, end - begin, literal);
}

// Regression: a recipe listing only png16, header, inc (and png) was checked against nothing: exit 0
// with no output, even against an empty directory.
TEST_F(Gate, CheckAgainstAnEmptyDirectoryFailsForEveryFormat) {
  const fs::path empty = dir() / "empty";
  fs::create_directories(empty);
  const Result r = run("bake " + recipe() + " --check " + empty.string());
  EXPECT_EQ(r.code, 1) << r.out;
  for (const char* f : {"dfg.png ", "dfg.h ", "dfg.inc ", "dfg.preview.png "}) {
    EXPECT_NE(r.out.find(std::string("only in the bake: ") + f), std::string::npos) << f << "\n" << r.out;
  }
}

TEST_F(Gate, CheckPassesOnFreshFilesOfEveryFormat) {
  const Result r = run("bake " + recipe() + " --check " + golden());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 tables compared, 0 different"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("16-bit unsigned normalised"), std::string::npos) << "the data PNG's real pixel type\n" << r.out;
  EXPECT_NE(r.out.find("tolerance from the golden file " + golden() + "/dfg.h"), std::string::npos) << r.out;
}

TEST_F(Gate, CheckFindsAnEditedDataPngByValue) {
  brdfbake::Table t = brdfbake::decode_data_png(read_file(fs::path(golden()) / "dfg.png"), "dfg.png");
  t.at(3, 2, 1) += 0.01;
  const std::string bytes = brdfbake::data_png(t);
  const Result r = run("bake " + recipe() + " --check " + edited("png16", "dfg.png", [&](std::string& b) { b = bytes; }));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("dfg.png vs the bake's dfg.png: DIFFERENT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(texel 3, 2)"), std::string::npos) << r.out;
}

TEST_F(Gate, CheckFindsAnEditedHeaderAndIncByTheirNumbers) {
  const auto edit = [](std::string& text) { replace_first_literal(text, "data[width * height * depth * channels] = {", "0.123f"); };
  const Result h = run("bake " + recipe() + " --check " + edited("header", "dfg.h", edit));
  EXPECT_EQ(h.code, 1) << h.out;
  EXPECT_NE(h.out.find("dfg.h vs the bake's dfg.h: DIFFERENT"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("1 values beyond tolerance"), std::string::npos) << h.out;
  const Result i = run("bake " + recipe() + " --check " + edited("inc", "dfg.inc", [](std::string& t) { replace_first_literal(t, "\n", "0.123f"); }));
  EXPECT_EQ(i.code, 1) << i.out;
  EXPECT_NE(i.out.find("dfg.inc vs the bake's dfg.inc: DIFFERENT"), std::string::npos) << i.out;
  // A golden header whose data[] does not hold what its constants say is bad input.
  const Result cut = run("bake " + recipe() + " --check " + edited("cut", "dfg.h", [](std::string& t) {
                           const size_t end = t.find("};", t.find("data["));
                           t.erase(t.rfind(',', end), end - t.rfind(',', end));
                         }));
  EXPECT_EQ(cut.code, 2) << cut.out;
  EXPECT_NE(cut.out.find("data[] holds 255 values, its constants say 256"), std::string::npos) << cut.out;
}

TEST_F(Gate, CheckComparesPreviewsByteForByte) {
  const Result r = run("bake " + recipe() + " --check " + edited("preview", "dfg.preview.png", [](std::string& b) { b[b.size() / 2] ^= 1; }));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("preview bytes: golden "), std::string::npos) << r.out;
}

// Regression: --report with --check was silently ignored.
TEST_F(Gate, CheckWritesItsReportAsJson) {
  const std::string report = (dir() / "check.json").string();
  const Result r = run("bake " + recipe() + " --check " + golden() + " --report " + report);
  EXPECT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(read_file(report));
  EXPECT_TRUE(j["equal"].get<bool>());
  ASSERT_EQ(j["tables"].size(), 4u);
  EXPECT_EQ(j["tables"][0]["golden"], golden() + "/dfg.png");
  EXPECT_EQ(j["tables"][0]["channels"][0]["ulp_precision"], "16-bit unsigned normalised");
  // Never over a golden file it compares.
  const std::string before = read_file(fs::path(golden()) / "dfg.h");
  const Result over = run("bake " + recipe() + " --check " + golden() + " --report " + golden() + "/dfg.h");
  EXPECT_EQ(over.code, 2) << over.out;
  EXPECT_NE(over.out.find("is the golden file"), std::string::npos) << over.out;
  EXPECT_EQ(read_file(fs::path(golden()) / "dfg.h"), before);
}

// Regression: `--abs-tol nan` was accepted, `-1` and `inf` printed CLI11's 309-digit bound.
TEST_F(Gate, BadTolerancesAreShortUsageErrors) {
  const std::string a = exr(), b = exr();
  for (const char* bad : {"--abs-tol nan", "--abs-tol -1", "--abs-tol inf", "--rel-tol nan", "--rel-tol -0.5", "--ulps -1",
                          "--abs-tol 1e400"}) {
    for (const std::string& verb : {"diff " + a + " " + b, "bake " + recipe() + " --check " + golden()}) {
      const Result r = run(verb + " " + bad);
      EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
      EXPECT_LT(r.out.size(), 140u) << r.out;
      EXPECT_NE(r.out.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << r.out;
    }
  }
}

// Regression: two directories with nothing comparable exited 0.
TEST_F(Gate, DiffOfDirectoriesWithoutTablesIsAnError) {
  const fs::path a = dir() / "a", b = dir() / "b";
  fs::create_directories(a), fs::create_directories(b);
  std::ofstream(a / "notes.txt") << "x\n";
  const Result r = run("diff " + a.string() + " " + b.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("nothing to compare"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

// Regression: the worst texel was the first one beyond tolerance (a 1e300 seed swallowed the excess).
TEST_F(Gate, DiffNamesTheTexelOfTheLargestExcess) {
  brdfbake::Table t = brdfbake::read_table(exr());
  t.at(1, 0, 0) += 2e-3, t.at(9, 5, 0) += 5e-2, t.at(12, 6, 0) += 1e-2;
  const std::string changed = (dir() / "worst.exr").string();
  brdfbake::write_exr(t, changed);
  const Result r = run("diff " + exr() + " " + changed + " --abs-tol 1e-3");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("3 values beyond tolerance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(texel 9, 5): golden"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(run("diff " + exr() + " " + changed + " --abs-tol 1e-3 --json").out);
  EXPECT_EQ(j["tables"][0]["channels"][0]["worst"]["x"], 9);
  EXPECT_EQ(j["tables"][0]["channels"][0]["worst"]["y"], 5);
}

// Regression: an all-0.5 candidate claiming brdfbake:error_estimate = 1e30 passed against the real
// table (the tolerance was the larger of the two files' estimates).
TEST_F(Gate, CandidateCannotSetItsOwnTolerance) {
  const fs::path d = dir() / "liar";
  fs::create_directories(d);
  std::ofstream(d / "r.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\n";
  ASSERT_EQ(run("bake " + (d / "r.toml").string() + " -q -o " + d.string()).code, 0);
  brdfbake::Table liar = brdfbake::read_table((d / "dfg.exr").string());
  std::fill(liar.values.begin(), liar.values.end(), 0.5);
  std::fill(liar.error.begin(), liar.error.end(), 1e30);
  brdfbake::write_exr(liar, (d / "liar.exr").string());
  const Result r = run("diff " + (d / "dfg.exr").string() + " " + (d / "liar.exr").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT (tolerance from the golden file " + (d / "dfg.exr").string() + ")"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(run("diff " + (d / "dfg.exr").string() + " " + (d / "liar.exr").string() + " --json").out);
  EXPECT_LT(j["tables"][0]["channels"][0]["abs_tolerance"].get<double>(), 1e-6);
  // A noisy 16-sample Monte Carlo bake against the quadrature golden, through bake --check.
  std::ofstream(d / "mc.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"mc\"\nsamples = 16\n"
                                  "replicas = 4\n";
  const Result mc = run("bake " + (d / "mc.toml").string() + " --check " + d.string());
  EXPECT_EQ(mc.code, 1) << mc.out;
}

/// A float EXR with channels R, G and no attributes at all, as another tool writes a LUT.
void write_foreign_exr(const brdfbake::Table& t, const std::string& path) {
  const Imath::Box2i window({0, 0}, {t.width() - 1, t.height() - 1});
  Imf::Header header(window, window);
  const int n = t.channel_count();
  const char* names[2] = {"R", "G"};
  for (int c = 0; c < n; ++c) header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
  std::vector<float> values(t.values.begin(), t.values.end());
  Imf::FrameBuffer frame;
  for (int c = 0; c < n; ++c) {
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() + c), sizeof(float) * n,
                                      sizeof(float) * n * t.width()));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(t.height());
}

// Regression: a third-party LUT (no brdfbake attributes) could not be compared; the structure
// check did not name model differences.
TEST_F(Gate, IgnoreMetadataComparesAThirdPartyLut) {
  const fs::path d = dir() / "foreign";
  fs::create_directories(d);
  std::ofstream(d / "r.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\n"
                                 "[[table]]\nname = \"sep\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\n"
                                 "masking = \"separable\"\n";
  ASSERT_EQ(run("bake " + (d / "r.toml").string() + " -q -o " + d.string()).code, 0);
  const std::string ours = (d / "dfg.exr").string(), theirs = (d / "lut.exr").string();
  write_foreign_exr(brdfbake::read_table(ours), theirs);
  const Result plain = run("diff " + ours + " " + theirs);
  EXPECT_EQ(plain.code, 1) << plain.out;
  EXPECT_NE(plain.out.find("different tables"), std::string::npos) << plain.out;
  const Result by_position = run("diff " + ours + " " + theirs + " --ignore-metadata --ulps 0");
  EXPECT_EQ(by_position.code, 0) << by_position.out;
  EXPECT_NE(by_position.out.find("equal within tolerance"), std::string::npos) << by_position.out;
  const Result model = run("diff " + ours + " " + (d / "sep.exr").string());
  EXPECT_EQ(model.code, 1) << model.out;
  EXPECT_NE(model.out.find("masking: golden height-correlated, new separable"), std::string::npos) << model.out;
}

}  // namespace
