// SPDX-License-Identifier: MIT
// A long bake stopped by SIGTERM, SIGINT or SIGKILL: every table file is the previous complete
// version or absent, never partial; SIGTERM/SIGINT stop within a second with 143/130 and leave no
// temporary; after SIGKILL a hidden, recognisable temporary may remain, and the next bake removes it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>

#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// The process id of a process that has ended.
std::string ended_pid() {
  const std::string printed = shell("sh -c 'echo $$'").out;
  return printed.substr(0, printed.find('\n'));
}

/// The tables' size: under AddressSanitizer (scripts/sanitize) a bake is ~5x slower and one of
/// 1/7 the texels is still long enough for every signal to land mid-bake.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BRDFBAKE_TEST_ASAN 1  // clang's spelling; GCC defines __SANITIZE_ADDRESS__
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(BRDFBAKE_TEST_ASAN)
constexpr int size = 192;
#else
constexpr int size = 512;
#endif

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
  // Plant one if no kill landed inside a write, as a killed writer leaves it (named with the
  // process id of a process that has ended).
  if (temporaries.empty()) std::ofstream(out / (".t0.brdfbake-tmp." + ended_pid() + ".exr")) << "partial";
  ASSERT_EQ(run("bake " + recipe() + " -q -o " + out.string() + " --only t0").code, 0);
  EXPECT_TRUE(check_files(out, true).empty()) << "the next bake removed the temporaries";
}

TEST(TemporarySweep, SparesTheTemporariesOfABakeStillRunning) {
  const fs::path dir = fresh_dir("sweep_" + std::to_string(getpid())), out = dir / "out";
  fs::create_directories(out);
  const std::string recipe = (dir / "small.toml").string();
  std::ofstream(recipe) << "[[table]]\nname = \"t0\"\nkind = \"dfg\"\nsize = [8, 8]\n";
  // This test's own process plays the live bake writing into the same directory.
  const std::string live = ".t1.brdfbake-tmp." + std::to_string(getpid()) + ".exr";
  const std::string dead = ".t2.brdfbake-tmp." + ended_pid() + ".exr", unnumbered = ".t3.brdfbake-tmp.exr";
  std::ofstream(out / live) << "being written";
  std::ofstream(out / dead) << "left by a killed bake";
  std::ofstream(out / unnumbered) << "left by a killed bake of brdfbake 0.1.0 before temporaries carried process ids";
  ASSERT_EQ(run("bake " + recipe + " -q -o " + out.string()).code, 0);
  EXPECT_TRUE(fs::exists(out / live)) << "a live bake's temporary was removed";
  EXPECT_FALSE(fs::exists(out / dead)) << "a dead bake's temporary remains";
  EXPECT_FALSE(fs::exists(out / unnumbered)) << "an unnumbered temporary remains";
  fs::remove_all(dir);
}

}  // namespace
