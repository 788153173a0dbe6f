// SPDX-License-Identifier: MIT
// `bake --check DIR --update` and `bake --list-outputs` (issue 13): the update creates or replaces
// the golden files with exactly the bytes a bake writes and says how each changed; a failed check
// prints the command that updates; --list-outputs names exactly the files a bake writes.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <sstream>
#include <vector>

#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// Two tables in five files of four formats.
const char* const two_tables =
    "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nmethod = \"quadrature\"\nformats = [\"exr\", \"ktx2\", \"header\"]\n"
    "[[table]]\nname = \"eavg\"\nkind = \"eavg\"\nsize = [8]\nmethod = \"quadrature\"\nformats = [\"exr\", \"inc\"]\n";
const std::set<std::string> table_files = {"dfg.exr", "dfg.ktx2", "dfg.h", "eavg.exr", "eavg.inc"};

/// A fresh directory holding r.toml (two_tables).
fs::path scratch(const std::string& name) {
  const fs::path d = fresh_dir(name);
  fs::create_directories(d);
  std::ofstream(d / "r.toml") << two_tables;
  return d;
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// `bake R --check D --update` for the scratch directory d, golden directory d/golden.
Result update(const fs::path& d) { return run("bake " + (d / "r.toml").string() + " --check " + (d / "golden").string() + " --update"); }
Result check(const fs::path& d) { return run("bake " + (d / "r.toml").string() + " --check " + (d / "golden").string() + " -q"); }

bool says(const Result& r, const std::string& line) { return r.out.find(line) != std::string::npos; }

/// An update that succeeded and printed each of `lines` (parts of lines).
void expect_update_said(const Result& r, const std::vector<std::string>& lines) {
  EXPECT_EQ(r.code, 0) << r.out;
  for (const std::string& line : lines) EXPECT_TRUE(says(r, line)) << line << " not in:\n" << r.out;
}

TEST(BakeUpdate, CreatesTheGoldenFilesAsABakeWritesThem) {
  const fs::path d = scratch("update_create");
  const Result created = update(d);
  ASSERT_EQ(created.code, 0) << created.out;
  for (const std::string& f : table_files) EXPECT_TRUE(says(created, (d / "golden" / f).string() + ": created")) << created.out;
  EXPECT_TRUE(says(created, "wrote 5 of the 5 golden files in " + (d / "golden").string())) << created.out;
  EXPECT_EQ(files_in(d / "golden"), table_files);  // no manifest: golden files only
  ASSERT_EQ(run("bake " + (d / "r.toml").string() + " -q -o " + (d / "out").string()).code, 0);
  for (const std::string& f : table_files) EXPECT_EQ(read_file(d / "golden" / f), read_file(d / "out" / f)) << f;
  EXPECT_EQ(check(d).code, 0);
  const Result again = update(d);
  ASSERT_EQ(again.code, 0) << again.out;
  for (const std::string& f : table_files) EXPECT_TRUE(says(again, (d / "golden" / f).string() + ": unchanged")) << again.out;
  EXPECT_TRUE(says(again, "the 5 golden files already held this bake")) << again.out;
  fs::remove_all(d);
}

/// Flips bit 22 (the highest mantissa bit) of the first float of a float KTX2's level data.
void flip_first_float(const fs::path& ktx2) {
  std::string b = read_file(ktx2);
  uint64_t offset = 0;
  std::memcpy(&offset, b.data() + 80, sizeof offset);  // levelIndex[0].byteOffset (KTX 2.0, 3.9.7)
  b[offset + 2] = static_cast<char>(b[offset + 2] ^ 0x40);
  std::ofstream(ktx2, std::ios::binary) << b;
}

TEST(BakeUpdate, AFailedCheckPrintsTheCommandThatSaysWhatChanged) {
  const fs::path d = scratch("update_changed");
  ASSERT_EQ(update(d).code, 0);
  flip_first_float(d / "golden" / "dfg.ktx2");
  fs::remove(d / "golden" / "eavg.inc");
  const Result failed = check(d);
  ASSERT_EQ(failed.code, 1) << failed.out;
  const std::string intro = "make them the golden files with:\n  ";
  const size_t at = failed.out.find(intro);
  ASSERT_NE(at, std::string::npos) << failed.out;
  const std::string command = failed.out.substr(at + intro.size(), failed.out.find('\n', at + intro.size()) - at - intro.size());
  EXPECT_NE(command.find(" --check " + (d / "golden").string() + " --update"), std::string::npos) << command;
  expect_update_said(shell(command), {"golden/dfg.ktx2: updated: A: 1 value beyond tolerance, max |difference| ",
                                      "; B: within tolerance, max |difference| 0\n", "golden/eavg.inc: created",
                                      "golden/dfg.exr: unchanged", "wrote 2 of the 5 golden files"});  // run as printed
  EXPECT_EQ(check(d).code, 0);
  fs::remove_all(d);
}

TEST(BakeUpdate, ReplacesAGoldenFileThatCannotBeRead) {
  const fs::path d = scratch("update_unreadable");
  ASSERT_EQ(update(d).code, 0);
  fs::resize_file(d / "golden" / "dfg.exr", 10);
  EXPECT_EQ(check(d).code, 2);
  expect_update_said(update(d), {"golden/dfg.exr: updated: its golden copy could not be read", "golden/dfg.ktx2: unchanged"});
  EXPECT_EQ(check(d).code, 0);
  fs::remove_all(d);
}

TEST(BakeUpdate, WithoutCheckOrWithReportIsAOneLineErrorThatWritesNothing) {
  const fs::path d = scratch("update_bad");
  const std::string recipe = (d / "r.toml").string();
  const Result alone = run("bake " + recipe + " --update -o " + (d / "out").string());
  EXPECT_EQ(alone.code, 2);
  EXPECT_EQ(alone.out, "brdfbake bake: --update: needs --check DIR, the golden directory it writes\n");
  const Result report = run("bake " + recipe + " --check " + (d / "golden").string() + " --update --report " + (d / "r.json").string());
  EXPECT_EQ(report.code, 2);
  EXPECT_EQ(report.out, "brdfbake bake: --update: --report is not taken with it (the update says what it changed)\n");
  EXPECT_EQ(files_in(d), std::set<std::string>{"r.toml"});
  fs::remove_all(d);
}

/// The lines of `text`.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

/// --list-outputs for `args`, then the bake itself: the list must be exactly what it wrote into `out`.
void expect_listed_as_written(const std::string& args, const fs::path& out) {
  const Result listed = run("bake " + args + " -o " + out.string() + " --list-outputs");
  ASSERT_EQ(listed.code, 0) << listed.out;
  EXPECT_FALSE(fs::exists(out)) << "--list-outputs baked";
  std::set<std::string> names;
  for (const std::string& path : lines(listed.out)) {
    EXPECT_EQ(fs::path(path).parent_path(), out) << path;
    names.insert(fs::path(path).filename().string());
  }
  ASSERT_EQ(run("bake " + args + " -q -o " + out.string()).code, 0);
  EXPECT_EQ(names, files_in(out)) << listed.out;
}

TEST(ListOutputs, NamesExactlyTheFilesABakeWrites) {
  const fs::path d = scratch("list_outputs");
  const std::string recipe = (d / "r.toml").string();
  expect_listed_as_written(recipe, d / "all");
  expect_listed_as_written(recipe + " --only eavg", d / "eavg");
  expect_listed_as_written("--preset ue4", d / "ue4");
  std::set<std::string> all = table_files;
  all.insert("manifest.json");
  EXPECT_EQ(files_in(d / "all"), all);
  // An update writes the golden files and no manifest.
  const Result golden = run("bake " + recipe + " --check " + (d / "golden").string() + " --update --list-outputs");
  ASSERT_EQ(golden.code, 0) << golden.out;
  EXPECT_EQ(lines(golden.out).size(), table_files.size()) << golden.out;
  EXPECT_FALSE(fs::exists(d / "golden"));
  fs::remove_all(d);
}

}  // namespace
