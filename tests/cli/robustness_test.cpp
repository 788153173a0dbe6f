// SPDX-License-Identifier: MIT
// Bad input is an error, never a crash or a hang (issue 11): recipes deeper or larger than any
// recipe, inputs that are not regular files (pipes, FIFOs, /dev/stdin, /dev/zero), SIGINT and
// SIGTERM in every command and mid-texel, hostile sizes and names in a table file, and
// tolerances no bake can meet. Each test failed on the code before the issue (crash, hang, exit
// 0 or 1): every run here has a time limit, after which the process is killed and the test fails.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <utility>
#include <vector>

#include "io/exr.h"
#include "brdfbake/io/reader.h"
#include "cli_support.h"

extern char** environ;

using namespace brdfbake::cli_test;

namespace {

/// How a limited run ended: the exit code (128 + N if signal N ended it, -1 if it outlived its
/// limit and was killed), its output, and the seconds from the signal sent to the exit.
struct Outcome {
  int code = -1;
  std::string out;
  double seconds_after_signal = -1;
};

/// Runs `script` with sh, sends `signal` (0: none) `delay` seconds after the start, and kills it
/// after `limit` seconds: a hang fails the test instead of hanging it. The script should `exec`
/// brdfbake, so that the signal reaches brdfbake itself.
Outcome run_limited(const std::string& script, double limit, int signal = 0, double delay = 0) {
  using clock = std::chrono::steady_clock;
  const std::string log = (fs::temp_directory_path() / ("brdfbake_cli_robustness_" + std::to_string(getpid()) + ".log")).string();
  const std::string wrapped = "exec >" + log + " 2>&1; " + script;
  const char* argv[] = {"sh", "-c", wrapped.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return {};
  const auto start = clock::now();
  auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  clock::time_point signalled{};
  bool sent = false, killed = false;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (signal && !sent && since(start) >= delay) kill(pid, signal), signalled = clock::now(), sent = true;
    if (!killed && since(start) > limit) kill(pid, SIGKILL), killed = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  Outcome o;
  o.code = killed ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.seconds_after_signal = sent ? since(signalled) : -1;
  o.out = read_file(log);
  fs::remove(log);
  return o;
}

std::string binary() { return BRDFBAKE_BINARY; }

/// A scratch directory with a small baked table in EXR and KTX2 (g.exr, g.ktx2).
class Robustness : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    std::ofstream(dir() / "g.toml") << "[[table]]\nname = \"g\"\nkind = \"dfg\"\nsize = [16, 8]\nformats = [\"exr\", \"ktx2\"]\n";
    ASSERT_EQ(run("bake " + (dir() / "g.toml").string() + " -q -o " + dir().string()).code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  static fs::path dir() { return fs::temp_directory_path() / ("brdfbake_cli_robustness_" + std::to_string(getpid())); }
  static std::string at(const std::string& name) { return (dir() / name).string(); }
  /// A FIFO in the scratch directory (no writer unless the test opens one).
  static std::string fifo(const std::string& name) {
    fs::remove(dir() / name);
    EXPECT_EQ(mkfifo(at(name).c_str(), 0600), 0);
    return at(name);
  }
};

void expect_one_line_exit_2(const Outcome& o, const std::string& part) {
  EXPECT_EQ(o.code, 2) << o.out;
  EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 1) << o.out;
  EXPECT_NE(o.out.find(part), std::string::npos) << "wanted: " << part << "\ngot: " << o.out;
}

// ---- recipes deeper or larger than any recipe -------------------------------------------------

TEST_F(Robustness, DeepDottedKeysAndTableHeadersAreRefusedBeforeTheParserRecursesIntoThem) {
  // Both crashed toml++ (SIGSEGV, exit 139): ~80 kB of nesting, within the old fuzzer's reach.
  std::string dotted, header = "[";
  for (int i = 0; i < 40000; ++i) dotted += "a.", header += "a.";
  dotted += "a = 1\n", header += "a]\n";
  std::ofstream(dir() / "dotted.toml") << dotted;
  std::ofstream(dir() / "header.toml") << header;
  // Within the size cap, too: the nesting cap is what refuses it (the fuzzer's seed).
  std::ofstream(dir() / "dotted_32k.toml") << dotted.substr(dotted.size() - 64002);
  for (const char* name : {"dotted.toml", "header.toml", "dotted_32k.toml"}) {
    SCOPED_TRACE(name);
    const Outcome o = run_limited("exec " + binary() + " bake " + at(name) + " -q -o " + at("out"), 30);
    const bool large = std::string(name) != "dotted_32k.toml";
    expect_one_line_exit_2(o, large ? "bytes, more than the 65536 it may hold" : ":1: keys, tables and arrays nest more than 32 levels deep");
  }
  EXPECT_FALSE(fs::exists(dir() / "out"));
}

TEST_F(Robustness, NestingInStringsCommentsAndArraysIsCountedOnlyWhereItIsNesting) {
  // Dots and brackets inside strings and comments are not nesting; arrays and inline tables are.
  std::string dots(200, '.');
  std::ofstream(dir() / "strings.toml") << "# " << dots << "\n[[table]]\nname = \"s\"\nkind = \"dfg\"\nsize = [8, 8]\n"
                                        << "formats = [\"exr\"] # [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[ " << dots << "\n"
                                        << "distribution = 'ggx' # '" << dots << "'\n";
  const Outcome ok = run_limited("exec " + binary() + " bake " + at("strings.toml") + " -q -o " + at("strings_out"), 30);
  EXPECT_EQ(ok.code, 0) << ok.out;
  std::ofstream(dir() / "arrays.toml") << "x = " << std::string(40, '[') << std::string(40, ']') << "\n";
  const Outcome deep = run_limited("exec " + binary() + " bake " + at("arrays.toml") + " -q -o " + at("arrays_out"), 30);
  expect_one_line_exit_2(deep, "arrays.toml:1: keys, tables and arrays nest more than 32 levels deep");
  // A multi-line string may end in up to five quotes ("""a""""" is a""): what follows is not hidden.
  std::string key;
  for (int i = 0; i < 40; ++i) key += "a.";
  std::ofstream(dir() / "quotes.toml") << "y = 1\nx = [\"\"\"a\"\"\"\"\", {" << key << "a = 1}]\n";
  const Outcome quotes = run_limited("exec " + binary() + " bake " + at("quotes.toml") + " -q -o " + at("arrays_out"), 30);
  expect_one_line_exit_2(quotes, "quotes.toml:2: keys, tables and arrays nest more than 32 levels deep");
}

// ---- inputs that are not regular files --------------------------------------------------------

TEST_F(Robustness, ATableFromAPipeOrStdinIsReadOnceAndCompared) {
  // Before: exit 1 "internal error" (EXR), "18446744073709551615 bytes: too large" (KTX2).
  for (const char* name : {"g.exr", "g.ktx2"}) {
    SCOPED_TRACE(name);
    const Outcome o = run_limited("cat " + at(name) + " | exec " + binary() + " inspect /dev/stdin", 30);
    EXPECT_EQ(o.code, 0) << o.out;
    EXPECT_NE(o.out.find("/dev/stdin: dfg table 'g', 16x8, 2 channels"), std::string::npos) << o.out;
    const Outcome d = run_limited("cat " + at(name) + " | exec " + binary() + " diff " + at(name) + " /dev/stdin", 30);
    EXPECT_EQ(d.code, 0) << d.out;
  }
  const Outcome zero = run_limited("exec " + binary() + " inspect /dev/zero", 30);
  expect_one_line_exit_2(zero, "/dev/zero: not an EXR or KTX2 file");
}

TEST_F(Robustness, AFifoWithoutAWriterIsAnErrorNotAHang) {
  // Before: each hung forever in open(), deaf to SIGINT and SIGTERM.
  const std::string table = fifo("fifo.exr"), recipe = fifo("fifo.toml"), config = fifo("fifo.ocio");
  fs::create_directories(dir() / "presets");
  EXPECT_EQ(mkfifo(at("presets/fifo.toml").c_str(), 0600), 0);
  const std::string out = " -q -o " + at("fifo_out");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"inspect " + table, table + ": not an EXR or KTX2 file"},
      {"diff " + at("g.exr") + " " + table, table + ": not an EXR or KTX2 file"},
      {"preview " + table + " -o " + at("p.preview.png"), table + ": not an EXR or KTX2 file"},
      {"bake " + recipe + out, recipe},
      {"bake --preset fifo" + out, "fifo.toml"},
      {"preview " + at("g.exr") + " -o " + at("p.preview.png") + " --ocio " + config,
       config + ": cannot read the colour config (from --ocio): not a regular file (a pipe)"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const Outcome o = run_limited("BRDFBAKE_PRESETS=" + at("presets") + " exec " + binary() + " " + args, 10);
    expect_one_line_exit_2(o, message);
  }
  EXPECT_FALSE(fs::exists(dir() / "fifo_out"));
  EXPECT_FALSE(fs::exists(dir() / "p.preview.png"));
}

TEST_F(Robustness, ARecipeFromDevZeroIsRefusedAtItsCap) {
  // Before: read /dev/zero into memory until it ran out (1 GB and growing).
  // The address-space limit (4 GB) makes reading on a failure, not a slow swap; AddressSanitizer's
  // shadow memory cannot live under one, so there the message alone shows the cap.
  const std::string limit = under_asan ? "" : "ulimit -v 4000000; ";
  const Outcome o = run_limited(limit + "exec " + binary() + " bake /dev/zero -q -o " + at("zero_out"), 30);
  expect_one_line_exit_2(o, "/dev/zero: cannot read the recipe file: more than the 65536 bytes it may hold");
}

// ---- SIGINT and SIGTERM in every command ------------------------------------------------------

TEST_F(Robustness, EveryCommandWaitingOnItsInputStopsAtOnceOnSigintOrSigterm) {
  // A FIFO whose writer (this process) never writes: each command waits for its input. Before, they
  // waited on through both signals (std::signal restarts the read); now 130 / 143 at once.
  const std::string table = fifo("slow.exr");
  const int writer = open(table.c_str(), O_RDWR | O_NONBLOCK);  // holds the FIFO open, writes nothing
  ASSERT_GE(writer, 0);
  std::ofstream(dir() / "r.toml") << "[[table]]\nname = \"r\"\nkind = \"dfg\"\nsize = [8, 8]\n";
  const std::vector<std::string> commands{"inspect " + table, "diff " + at("g.exr") + " " + table,
                                          "preview " + table + " -o " + at("slow.preview.png"),
                                          "bake " + table + " -q -o " + at("slow_out")};
  for (const std::string& args : commands) {
    for (const auto& [signal, code] : std::vector<std::pair<int, int>>{{SIGTERM, 143}, {SIGINT, 130}}) {
      SCOPED_TRACE(args + " / signal " + std::to_string(signal));
      const Outcome o = run_limited("exec " + binary() + " " + args, 10, signal, 0.5);
      EXPECT_EQ(o.code, code) << o.out;
      EXPECT_LT(o.seconds_after_signal, 5.0);
    }
  }
  close(writer);
  EXPECT_FALSE(fs::exists(dir() / "slow.preview.png"));
}

// ---- a bake stops within a texel --------------------------------------------------------------

TEST_F(Robustness, SigtermStopsMonteCarloAndQuadratureBakesMidItem) {
  // Before, a bake stopped only between work items (a column of texels): SIGTERM 2 s into the
  // first of these took 39 s to exit 143. The tables are the largest, at the most samples a texel
  // takes or the finest quadrature level, so that one item (a column or row) runs for seconds.
  // Columns of 4096 texels are the items of dfg, energy, g1 and diffuse, rows those of sheen.
  const std::string columns = "[[table]]\nname = \"t\"\nsize = [64, 4096]\n", rows = "[[table]]\nname = \"t\"\nsize = [4096, 64]\n";
  const std::string mc = "method = \"mc\"\nsamples = 65536\n";
  const std::vector<std::pair<std::string, std::string>> recipes{
      {"mc dfg, vndf-caps", columns + "kind = \"dfg\"\n" + mc + "sampler = \"vndf-caps\"\n"},
      {"mc energy, uniform", columns + "kind = \"energy\"\n" + mc + "sampler = \"uniform\"\n"},
      {"mc g1, ndf", columns + "kind = \"g1\"\n" + mc + "sampler = \"ndf\"\n"},
      {"mc eavg, 2^24 samples a texel", "[[table]]\nname = \"t\"\nsize = [64]\nkind = \"eavg\"\nmethod = \"mc\"\nsamples = 16777216\n"},
      {"sheen, finest level", rows + "kind = \"sheen\"\ntolerance = 1e-11\n"},  // sheen's production states 5.3e-11, finest 3.9e-13
      {"glass_eavg, one average per item", "[[table]]\nname = \"t\"\nsize = [64, 64]\nkind = \"glass_eavg\"\ntolerance = 1e-10\n"},
  };
  for (const auto& [what, recipe] : recipes) {
    SCOPED_TRACE(what);
    std::ofstream(dir() / "long.toml") << recipe;
    const Outcome o = run_limited("exec " + binary() + " bake " + at("long.toml") + " -q -o " + at("long_out"), 60, SIGTERM, 2.0);
    EXPECT_EQ(o.code, 143) << o.out;
    EXPECT_LT(o.seconds_after_signal, 5.0) << "stopped within the item";
  }
  EXPECT_FALSE(fs::exists(dir() / "long_out" / "t.exr")) << "no table of a stopped bake";
}

// ---- hostile sizes and names in a table file --------------------------------------------------

TEST_F(Robustness, AHostileAxisSizeCannotOverflowIntoAStackOfSlices) {
  // axis.z.size 4 and axis.y.size 2^62 + 2: the signed product 4 * y wrapped to the 8 rows, and
  // the 16x8 table was read as 16x2x4 (undefined behaviour, found by reading stacked_slices).
  brdfbake::Table t = brdfbake::read_table(at("g.exr"));
  t.attributes.push_back({"axis.y.size", "4611686018427387906"});
  t.attributes.push_back({"axis.z.size", "4"});
  brdfbake::write_exr(t, at("hostile_size.exr"));
  const Outcome o = run_limited("exec " + binary() + " inspect " + at("hostile_size.exr"), 30);
  EXPECT_EQ(o.code, 0) << o.out;
  EXPECT_NE(o.out.find("dfg table 'g', 16x8, 2 channels"), std::string::npos) << o.out;
}

TEST_F(Robustness, InspectEscapesControlCharactersAndSurvivesInvalidUtf8) {
  // Before: the terminal received ESC sequences from the file's names raw, and --json exited 1
  // ("internal error": invalid UTF-8) on a byte that is not UTF-8.
  brdfbake::Table t = brdfbake::read_table(at("g.exr"));
  t.channels[0].name = "A\x1b[2J\x1b]0;pwned\x07";
  t.channels[1].meaning = "bias \xff\xfe";
  t.attributes.push_back({"note\x1b[31m", "red\rline"});
  brdfbake::write_exr(t, at("hostile_names.exr"));
  const Outcome text = run_limited("exec " + binary() + " inspect " + at("hostile_names.exr"), 30);
  EXPECT_EQ(text.code, 0) << text.out;
  for (char c : text.out) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "raw control character " << int(c);
  EXPECT_NE(text.out.find("A\\x1b[2J\\x1b]0;pwned\\x07"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("note\\x1b[31m: red\\x0dline"), std::string::npos) << text.out;
  const Outcome json = run_limited("exec " + binary() + " inspect --json " + at("hostile_names.exr"), 30);
  EXPECT_EQ(json.code, 0) << json.out;
  EXPECT_NE(json.out.find("\"A\\u001b[2J\\u001b]0;pwned\\u0007\""), std::string::npos) << json.out;
}

// ---- tolerances no bake can meet --------------------------------------------------------------

TEST_F(Robustness, AnUnreachableToleranceIsRefusedLikeAnUnreachableLookupTolerance) {
  // Before: tolerance = 1e-300 baked at the finest level, warned, and exited 0.
  std::ofstream(dir() / "tiny.toml") << "[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [8, 8]\ntolerance = 1e-300\n";
  const Outcome o = run_limited("exec " + binary() + " bake " + at("tiny.toml") + " -q -o " + at("tiny_out"), 30);
  expect_one_line_exit_2(o, "tiny.toml:5: key 'tolerance' in table 't' is 1e-300, below 1e-14, which the finest quadrature "
                            "level (finest) reaches for kind dfg: no bake would meet it");
  EXPECT_FALSE(fs::exists(dir() / "tiny_out"));
  // At the floor it bakes.
  std::ofstream(dir() / "floor.toml") << "[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [8, 8]\ntolerance = 1e-14\n";
  EXPECT_EQ(run_limited("exec " + binary() + " bake " + at("floor.toml") + " -q -o " + at("floor_out"), 60).code, 0);
}

}  // namespace
