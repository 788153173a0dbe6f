// SPDX-License-Identifier: MIT
// Nothing outside the output directory, nothing half-replaced (issue 11): planted links, outputs that
// are one file, a directory another bake holds, a sweep that removes only its own temporaries,
// preconditions found before baking, an output directory removed mid-bake and a full stdout. Every
// refused bake is one line, exit 2, with the directory exactly as it was (snapshot() before and after).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <functional>
#include <map>

#include "cli_support.h"
#include "platform/atomic_file.h"

using namespace brdfbake::cli_test;

namespace {

/// A small, quick table: 8x8 dfg in every format that holds it.
const std::string small_table = "[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [8, 8]\n";

/// What a file holds, short enough to print when a comparison fails.
std::string digest(const std::string& bytes) {
  return std::to_string(bytes.size()) + " bytes, hash " + std::to_string(std::hash<std::string>{}(bytes));
}

/// What a directory holds: per entry a digest of its bytes, or "-> TARGET" for a link.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    s[e.path().filename().string()] = e.is_symlink() ? "-> " + fs::read_symlink(e.path()).string() : digest(read_file(e.path()));
  }
  return s;
}

/// Exactly one line, ending in a newline.
bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("output_safety_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Writes `text` as a recipe file; returns its path.
  std::string recipe(const std::string& text, const std::string& name = "r.toml") {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(OutputSafety, ALinkPlantedAtTheTemporaryNameOfTheBakesPidIsNeverFollowed) {
  // The bake's temporaries were ".t.brdfbake-tmp.PID.exr": exec keeps the shell's PID, so the link
  // below sits exactly where the original code opened (and followed) its temporary.
  const fs::path out = dir_ / "out", victim = dir_ / "victim";
  fs::create_directories(out);
  std::ofstream(victim) << "outside the output directory";
  const std::string r = recipe(small_table + "formats = [\"exr\", \"ktx2\", \"header\"]\n");
  const std::string script = "for e in exr ktx2 h; do ln -s " + victim.string() + " " + out.string() +
                             "/.t.brdfbake-tmp.$$.$e; done; exec " + BRDFBAKE_BINARY + " bake " + r + " -q -o " + out.string();
  const Result result = shell("sh -c '" + script + "'");
  EXPECT_EQ(result.code, 0) << result.out;
  EXPECT_EQ(read_file(victim), "outside the output directory") << "a write went through a planted link";
  for (const char* name : {"t.exr", "t.ktx2", "t.h", "manifest.json"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / name))) << name << " is not a regular file";
  }
  EXPECT_EQ(read_file(out / "t.exr").substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "an EXR file";
}

TEST_F(OutputSafety, ATargetThatIsALinkIsRefusedWithNothingChanged) {
  const fs::path out = dir_ / "out", victim = dir_ / "victim";
  fs::create_directories(out);
  std::ofstream(victim) << "outside the output directory";
  fs::create_symlink(victim, out / "t.exr");
  const auto before = snapshot(out);
  const Result result = run("bake " + recipe(small_table) + " -q -o " + out.string());
  EXPECT_EQ(result.code, 2) << result.out;
  EXPECT_TRUE(one_line(result.out)) << result.out;
  EXPECT_NE(result.out.find("t.exr: it is a symbolic link"), std::string::npos) << result.out;
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(read_file(victim), "outside the output directory");
}

TEST_F(OutputSafety, AReportOnAFileTheBakeWritesIsRefusedBeforeBaking) {
  const fs::path out = dir_ / "out";
  const std::string r = recipe(small_table + "formats = [\"exr\", \"png16\"]\n");
  ASSERT_EQ(run("bake " + r + " -q -o " + out.string()).code, 0);
  const auto before = snapshot(out);
  fs::create_directories(dir_ / "elsewhere");
  for (const fs::path& report : {out / "manifest.json", out / "t.exr", dir_ / "elsewhere" / ".." / "out" / "t.png"}) {
    SCOPED_TRACE(report.string());
    const Result result = run("bake " + r + " -q -o " + out.string() + " --report " + report.string());
    EXPECT_EQ(result.code, 2) << result.out;
    EXPECT_TRUE(one_line(result.out)) << result.out;
    EXPECT_NE(result.out.find("and --report would both write " + report.string()), std::string::npos) << result.out;
    EXPECT_EQ(snapshot(out), before) << "nothing changed";
  }
}

TEST_F(OutputSafety, TwoTablesWhoseFilesAreOneFileAreRefusedBeforeBaking) {
  // NAME.preview.png (png, a preview) of table "a" is the data PNG (png16) of table "a.preview".
  const std::string r = recipe("[[table]]\nname = \"a\"\nkind = \"energy\"\nsize = [8, 8]\nformats = [\"png\"]\n"
                               "[[table]]\nname = \"a.preview\"\nkind = \"energy\"\nsize = [8, 8]\nformats = [\"png16\"]\n");
  const fs::path out = dir_ / "out";
  const Result result = run("bake " + r + " -q -o " + out.string());
  EXPECT_EQ(result.code, 2) << result.out;
  EXPECT_TRUE(one_line(result.out)) << result.out;
  EXPECT_NE(result.out.find("table 'a' (png) and table 'a.preview' (png16) would both write " + (out / "a.preview.png").string()),
            std::string::npos)
      << result.out;
  EXPECT_FALSE(fs::exists(out)) << "nothing created";
}

/// Holds an exclusive flock on `dir` while alive, as a bake writing into it does.
class HeldLock {
 public:
  explicit HeldLock(const fs::path& dir) : fd_(open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    EXPECT_EQ(flock(fd_, LOCK_EX | LOCK_NB), 0);
  }
  ~HeldLock() { close(fd_); }

 private:
  int fd_;
};

TEST_F(OutputSafety, ASecondBakeIntoADirectoryABakeHoldsFailsAtOnceTouchingNothing) {
  const fs::path out = dir_ / "out";
  const std::string r = recipe(small_table);
  ASSERT_EQ(run("bake " + r + " -q -o " + out.string()).code, 0);
  // The live bake's temporaries: one as brdfbake names them, one as the original code did, named by a
  // PID that does not exist here (a bake in another PID namespace, a container sharing the directory).
  std::ofstream(out / ".t.brdfbake-tmp.0123456789abcdef.exr") << "being written";
  std::ofstream(out / ".u.brdfbake-tmp.4194304.exr") << "being written elsewhere";
  const auto before = snapshot(out);
  {
    HeldLock live(out);
    const Result result = run("bake " + r + " -q -o " + out.string());
    EXPECT_EQ(result.code, 2) << result.out;
    EXPECT_TRUE(one_line(result.out)) << result.out;
    EXPECT_NE(result.out.find("another bake is writing into it"), std::string::npos) << result.out;
    EXPECT_EQ(snapshot(out), before) << "nothing changed, no temporary swept";
  }
  const Result after = run("bake " + r + " -q -o " + out.string());
  EXPECT_EQ(after.code, 0) << after.out;
  EXPECT_FALSE(fs::exists(out / ".t.brdfbake-tmp.0123456789abcdef.exr")) << "with the lock its own, a bake sweeps a dead one's temporary";
}

TEST_F(OutputSafety, TheSweepRemovesOnlyItsExactTemporaryPattern) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  const std::vector<std::string> kept{".notes.brdfbake-tmpl", "t.brdfbake-tmp.0123456789abcdef.exr", ".t.brdfbake-tmp.0123.exr",
                                      ".t.brdfbake-tmp.0123456789ABCDEF.exr", ".t.brdfbake-tmp.0123456789abcdef0.exr",
                                      ".t.brdfbake-tmp.exr.bak"};
  for (const std::string& name : kept) std::ofstream(out / name) << "not brdfbake's";
  const std::vector<std::string> swept{".t.brdfbake-tmp.0123456789abcdef.exr", ".x.preview.brdfbake-tmp.fedcba9876543210.png",
                                       ".probe.brdfbake-tmp.00000000deadbeef"};
  for (const std::string& name : swept) std::ofstream(out / name) << "left by a killed bake";
  const Result result = run("bake " + recipe(small_table) + " -q -o " + out.string());
  EXPECT_EQ(result.code, 0) << result.out;
  for (const std::string& name : kept) EXPECT_TRUE(fs::exists(out / name)) << name << " was removed";
  for (const std::string& name : swept) EXPECT_FALSE(fs::exists(out / name)) << name << " remains";
}

TEST_F(OutputSafety, AColourConfigThatCannotServeIsFoundBeforeBakingAndSaysWhereItCameFrom) {
  const std::string r = recipe(small_table + "formats = [\"exr\", \"png\"]\n");
  const fs::path out = dir_ / "out", missing = dir_ / "missing.ocio";
  // Without $OCIO but where a case sets it, whatever the environment running the tests holds.
  const std::string bake = std::string(BRDFBAKE_BINARY) + " bake " + r + " -q -o " + out.string(), unset = "env -u OCIO ";
  const std::map<std::string, std::string> cases{
      {unset + bake + " --ocio " + missing.string(), missing.string() + ": cannot read the colour config (from --ocio): "},
      {"env OCIO=" + missing.string() + " " + bake, missing.string() + ": cannot read the colour config (from $OCIO): "},
      {unset + bake + " --display sRBG", "(the project's default): it has no display 'sRBG' (displays: sRGB)"},
      {unset + bake + " --view Standrad", "it has no view 'Standrad' for display 'sRGB'"}};
  for (const auto& [command, message] : cases) {
    SCOPED_TRACE(command);
    const Result result = shell(command);
    EXPECT_EQ(result.code, 2) << result.out;
    EXPECT_TRUE(one_line(result.out)) << result.out;
    EXPECT_NE(result.out.find(message), std::string::npos) << result.out;
    EXPECT_EQ(result.out.find("cannot write"), std::string::npos) << result.out;
    EXPECT_FALSE(fs::exists(out)) << "found before anything was created";
  }
}

TEST_F(OutputSafety, ANameTooLongForTheDirectoryIsFoundBeforeBaking) {
  // 250 characters: "NAME.exr" fits in 255 bytes, its temporary does not; 253: "NAME.ktx2" itself does not
  // (and ENAMETOOLONG is no "absent file").
  for (const auto& [length, format] : std::map<size_t, std::string>{{250, "exr"}, {253, "ktx2"}}) {
    SCOPED_TRACE(length);
    const std::string name(length, 'n');
    const std::string r = recipe("[[table]]\nname = \"" + name + "\"\nkind = \"dfg\"\nsize = [8, 8]\nformats = [\"" + format + "\"]\n");
    const fs::path out = dir_ / "out";
    const Result result = run("bake " + r + " -q -o " + out.string());
    EXPECT_EQ(result.code, 2) << result.out;
    EXPECT_TRUE(one_line(result.out)) << result.out;
    EXPECT_NE(result.out.find(name + "." + format + ": the name is too long"), std::string::npos) << result.out;
    EXPECT_FALSE(fs::exists(out)) << "found before anything was created";
  }
}

TEST_F(OutputSafety, TheOutputDirectoryRemovedMidBakeIsOneLineExit2AndNotCreatedAgain) {
  std::string text;
  for (int i = 0; i < 8; ++i) text += "[[table]]\nname = \"t" + std::to_string(i) + "\"\nkind = \"dfg\"\nsize = [384, 384]\nmethod = \"quadrature\"\n";
  const std::string r = recipe(text);
  const fs::path out = dir_ / "out";
  // Removed once the bake is under way (its first table written); rm is repeated in case the bake
  // creates a temporary between rm's unlinks and its rmdir.
  const std::string script = std::string(BRDFBAKE_BINARY) + " bake " + r + " -q -o " + out.string() + " & pid=$!; " +
                             "while [ ! -e " + out.string() + "/manifest.json ] && ! ls -a " + out.string() +
                             " 2>/dev/null | grep -q t0.brdfbake-tmp; do sleep 0.05; done; " +
                             "while [ -e " + out.string() + " ]; do rm -rf " + out.string() + " 2>/dev/null; done; wait $pid";
  const Result result = shell("sh -c '" + script + "'");
  EXPECT_EQ(result.code, 2) << result.out;
  EXPECT_TRUE(one_line(result.out)) << result.out;
  EXPECT_NE(result.out.find("no longer exists"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("internal error"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(out)) << "the directory was created again";
}

TEST_F(OutputSafety, ASummaryThatStdoutCannotTakeIsExit2WithNothingChanged) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("bake " + recipe(small_table) + " -q -o " + out.string()).code, 0);
  const auto before = snapshot(out);
  const std::string larger = recipe("[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [16, 16]\n", "larger.toml");
  // The subshell sends stdout alone to /dev/full; stderr reaches the test.
  const Result result = shell("(" + std::string(BRDFBAKE_BINARY) + " bake " + larger + " -o " + out.string() + " > /dev/full)");
  EXPECT_EQ(result.code, 2) << result.out;
  EXPECT_TRUE(one_line(result.out)) << result.out;
  EXPECT_NE(result.out.find("cannot write the summary to standard output: No space left on device"), std::string::npos) << result.out;
  EXPECT_EQ(snapshot(out), before) << "the summary is written before the commit";
}

// The names a stale-temporary sweep may remove: exactly what temporary_path() makes, nothing near it.
TEST(TemporaryNames, MatchExactlyThePatternTheWriterMakes) {
  using brdfbake::is_temporary_name;
  for (const char* yes : {".dfg.brdfbake-tmp.0123456789abcdef.exr", ".dfg.brdfbake-tmp.0123456789abcdef",
                          ".a.brdfbake-tmp.x.brdfbake-tmp.ffffffffffffffff.h", "..brdfbake-tmp.0000000000000000.ktx2"}) {
    EXPECT_TRUE(is_temporary_name(yes)) << yes;
  }
  for (const char* no : {"dfg.brdfbake-tmp.0123456789abcdef.exr", ".dfg.brdfbake-tmp.0123456789ABCDEF.exr",
                         ".dfg.brdfbake-tmp.0123456789abcde.exr", ".dfg.brdfbake-tmp.0123456789abcdef0.exr",
                         ".dfg.brdfbake-tmp.0123456789abcdef.tar.gz", ".brdfbake-tmp.0123456789abcdef.exr", ".dfg.exr", ""}) {
    EXPECT_FALSE(is_temporary_name(no)) << no;
  }
}

}  // namespace
