// SPDX-License-Identifier: MIT
// A long bake stopped by SIGTERM, SIGINT or SIGKILL: every table file is the previous complete
// version or absent, never partial; SIGTERM/SIGINT stop within a second with 143/130 and leave no
// temporary; after SIGKILL a hidden, recognisable temporary may remain, and the next bake removes it.
// A signal during the commit still exits 130/143, with every file the new one; each file is synced
// before its rename and the directory after the renames.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <regex>
#include <set>

#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// The tables' size: under AddressSanitizer (scripts/sanitize) a bake is ~5x slower and one of
/// 1/7 the texels is still long enough for every signal to land mid-bake.
constexpr int size = under_asan ? 192 : 512;

class Interrupt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    std::ofstream r(recipe());
    for (int i = 0; i < 6; ++i) {  // ~0.3 s each on 2 cores: the signal lands mid-bake
      r << "[[table]]\nname = \"t" << i << "\"\nkind = \"dfg\"\nsize = [" << size << ", " << size << "]\nmethod = \"quadrature\"\n"
        << "formats = [\"exr\", \"ktx2\"]\n";
    }
    r.close();
    ASSERT_EQ(run("bake " + recipe() + " -q -o " + complete().string()).code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  // One directory per process: ctest runs the two tests at once, each with its own suite set-up.
  static fs::path dir() { return fs::temp_directory_path() / ("brdfbake_cli_interrupt_" + std::to_string(getpid())); }
  static std::string recipe() { return (dir() / "long.toml").string(); }
  static fs::path complete() { return dir() / "complete"; }

  /// Bakes into `out` (a copy of the complete bake), sends `signal` after `delay` seconds; returns
  /// "EXIT SECONDS_FROM_SIGNAL_TO_EXIT".
  static std::string interrupted_bake(const fs::path& out, const std::string& signal, double delay) {
    fs::remove_all(out);
    fs::copy(complete(), out);
    const std::string script = std::string(BRDFBAKE_BINARY) + " bake " + recipe() + " -q -o " + out.string() +
                               " & pid=$!; sleep " + std::to_string(delay) + "; kill -" + signal +
                               " $pid; t0=$(date +%s.%N); wait $pid; code=$?; t1=$(date +%s.%N); "
                               "echo $code $(awk \"BEGIN { print $t1 - $t0 }\")";
    const std::string printed = shell("sh -c '" + script + "'").out;  // brdfbake's message, then ours
    const size_t last = printed.find_last_of('\n', printed.size() - 2);
    return last == std::string::npos ? printed : printed.substr(last + 1);
  }

  /// Every table file in `out` equals the complete bake's or is absent; returns the temporaries.
  /// (After a bake with --only the manifest lists that table alone: `fresh_manifest` skips it.)
  static std::vector<std::string> check_files(const fs::path& out, bool fresh_manifest = false) {
    std::vector<std::string> temporaries;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      if (name.find(".brdfbake-tmp") != std::string::npos) {
        temporaries.push_back(name);
        continue;
      }
      if (fresh_manifest && name == "manifest.json") continue;
      EXPECT_TRUE(read_file(e.path()) == read_file(complete() / name)) << name << " is not the complete version";
    }
    return temporaries;
  }
};

TEST_F(Interrupt, SigtermAndSigintStopWithinASecondLeavingNothingPartial) {
  for (const auto& [signal, code] : std::map<std::string, int>{{"TERM", 143}, {"INT", 130}}) {
    SCOPED_TRACE(signal);
    const fs::path out = dir() / ("out_" + signal);
    std::istringstream result(interrupted_bake(out, signal, 0.6));
    int exit_code = -1;
    double seconds = -1;
    result >> exit_code >> seconds;
    EXPECT_EQ(exit_code, code);
    EXPECT_GE(seconds, 0.0);
    EXPECT_LT(seconds, 1.0) << "stopped within a second of the signal";
    EXPECT_TRUE(check_files(out).empty()) << "no temporary remains";
  }
}

TEST_F(Interrupt, SigkillLeavesOnlyAHiddenTemporaryThatTheNextBakeRemoves) {
  const fs::path out = dir() / "out_KILL";
  std::string result;
  std::vector<std::string> temporaries;
  // Kill at several moments; a temporary is seen when the kill lands inside a write.
  for (double delay : {0.4, 0.7, 1.0, 1.3}) {
    result = interrupted_bake(out, "KILL", delay);
    EXPECT_EQ(result.substr(0, 3), "137") << result;
    const auto t = check_files(out);
    for (const std::string& name : t) EXPECT_EQ(name[0], '.') << "temporaries are hidden: " << name;
    if (!t.empty()) temporaries = t;
    if (!temporaries.empty()) break;
  }
  // Plant one if no kill landed inside a write, as a killed writer leaves it.
  if (temporaries.empty()) std::ofstream(out / ".t0.brdfbake-tmp.0123456789abcdef.exr") << "partial";
  ASSERT_EQ(run("bake " + recipe() + " -q -o " + out.string() + " --only t0").code, 0);
  EXPECT_TRUE(check_files(out, true).empty()) << "the next bake removed the temporaries";
}

/// Runs brdfbake `args` with tests/cli/syscall_shim.cpp preloaded and the variables `env` (NAME=VALUE ...).
Result run_with_shim(const std::string& env, const std::string& args) {
  // AddressSanitizer (scripts/sanitize) wants its runtime first in the library list; the shim is first.
  return shell(std::string("env LD_PRELOAD=") + BRDFBAKE_SYSCALL_SHIM +
               " ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0\" " + env + " " + BRDFBAKE_BINARY + " " + args);
}

/// A recipe of one 2-D table `size` a side in every format that holds it.
std::string every_format(int size) {
  return "[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [" + std::to_string(size) + ", " + std::to_string(size) +
         "]\nformats = [\"exr\", \"ktx2\", \"header\", \"inc\", \"png16\", \"png\"]\n";
}

TEST(Commit, ASignalDuringTheCommitStopsWith130Or143AndEveryFileIsTheNewOne) {
  const fs::path dir = fresh_dir("commit_signal_" + std::to_string(getpid())), reference = dir / "reference";
  fs::create_directories(dir);
  const std::string old_recipe = (dir / "old.toml").string(), recipe = (dir / "new.toml").string();
  std::ofstream(old_recipe) << every_format(8);
  std::ofstream(recipe) << every_format(16);
  ASSERT_EQ(run("bake " + recipe + " -q -o " + reference.string()).code, 0);
  for (const auto& [signal, code] : std::map<int, int>{{SIGTERM, 143}, {SIGINT, 130}}) {
    SCOPED_TRACE(signal);
    const fs::path out = dir / ("out_" + std::to_string(signal));
    ASSERT_EQ(run("bake " + old_recipe + " -q -o " + out.string()).code, 0);
    // The shim raises the signal at the commit's first rename: every time, inside the commit.
    const Result result = run_with_shim("BRDFBAKE_SHIM_SIGNAL=" + std::to_string(signal), "bake " + recipe + " -q -o " + out.string());
    EXPECT_EQ(result.code, code) << result.out;
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find("brdfbake-tmp"), std::string::npos) << "a temporary remains: " << name;
      EXPECT_TRUE(read_file(e.path()) == read_file(reference / name)) << name << " is not the new version";
      ++files;
    }
    EXPECT_EQ(files, 7u) << "six table files and the manifest";
  }
  fs::remove_all(dir);
}

TEST(Commit, ARenameThatFailsHalfWayPutsEveryEarlierFileBack) {
  const fs::path dir = fresh_dir("commit_fail_" + std::to_string(getpid())), out = dir / "out";
  fs::create_directories(dir);
  const std::string old_recipe = (dir / "old.toml").string(), recipe = (dir / "new.toml").string();
  std::ofstream(old_recipe) << every_format(8);
  // A second table: its files are new ones (absent before), which the undo must remove.
  std::ofstream(recipe) << every_format(16) << "[[table]]\nname = \"u\"\nkind = \"energy\"\nsize = [8, 8]\n";
  ASSERT_EQ(run("bake " + old_recipe + " -q -o " + out.string()).code, 0);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out)) before[e.path().filename().string()] = read_file(e.path());
  for (int failing : {1, 4, 8}) {  // the first, one in the middle, the last (the manifest)
    SCOPED_TRACE(failing);
    const Result result = run_with_shim("BRDFBAKE_SHIM_FAIL_RENAME=" + std::to_string(failing), "bake " + recipe + " -q -o " + out.string());
    EXPECT_EQ(result.code, 2) << result.out;
    EXPECT_NE(result.out.find("Input/output error"), std::string::npos) << result.out;
    std::map<std::string, std::string> after;
    for (const auto& e : fs::directory_iterator(out)) after[e.path().filename().string()] = read_file(e.path());
    EXPECT_TRUE(after == before) << "the directory is not wholly the old one";
  }
  fs::remove_all(dir);
}

TEST(Commit, EveryFileReachesTheDiskBeforeItsNameAndTheDirectoryAfterTheRenames) {
  const fs::path dir = fresh_dir("commit_sync_" + std::to_string(getpid()));
  fs::create_directories(dir / "out");
  const fs::path out = fs::canonical(dir / "out"), log = dir / "syscalls.log";  // the shim logs resolved paths
  const std::string recipe = (dir / "r.toml").string();
  std::ofstream(recipe) << every_format(8);
  const Result result = run_with_shim("BRDFBAKE_SHIM_LOG=" + log.string(), "bake " + recipe + " -q -o " + out.string());
  ASSERT_EQ(result.code, 0) << result.out;
  std::istringstream lines(read_file(log));
  std::set<std::string> synced;
  size_t renames = 0;
  bool directory_synced_after = false;
  const std::regex temporary(R"(\.(t|t\.preview|manifest)\.brdfbake-tmp\.[0-9a-f]{16}(\.[a-z0-9]+)?)");
  for (std::string verb, from, to; lines >> verb >> from;) {
    if (verb == "fsync") {
      synced.insert(from);
      directory_synced_after = directory_synced_after || (renames > 0 && from == out.string());
      continue;
    }
    lines >> to;
    ++renames;
    directory_synced_after = false;
    EXPECT_TRUE(std::regex_match(fs::path(from).filename().string(), temporary)) << from << ": not an unpredictable name";
    EXPECT_TRUE(synced.count(from)) << from << " was renamed to " << to << " before it was synced";
  }
  EXPECT_EQ(renames, 7u) << "six table files and the manifest";
  EXPECT_TRUE(directory_synced_after) << "the directory was not synced after the last rename";
  fs::remove_all(dir);
}

}  // namespace
