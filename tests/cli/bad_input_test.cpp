// SPDX-License-Identifier: MIT
// Bad input, end to end: every case exits 2 with one line of the right class naming the problem,
// and the output directory (holding an earlier good bake) is left exactly as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <map>
#include <regex>

#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// How a message says what kind of problem it is.
enum class Class {
  recipe,  ///< "brdfbake bake: FILE.toml:LINE: ..."
  usage,   ///< a command-line problem: "brdfbake[ VERB]: ..." naming the option
  read,    ///< "brdfbake VERB: FILE: ..." for a file that is not a readable table
  output,  ///< "brdfbake bake: cannot ..." for an output that cannot be written
  input,   ///< "brdfbake VERB: FILE: cannot read ..." for an input that is not a file to read
};

bool has_class(const std::string& line, Class c) {
  static const std::map<Class, std::regex> shape{
      {Class::recipe, std::regex("^brdfbake bake: [^ ]+\\.toml(:[0-9]+)?: .+\n$")},
      {Class::usage, std::regex("^brdfbake( [a-z]+)?: .*(-[-a-z]+|recipe|preset|argument).*\n$")},
      {Class::read, std::regex("^brdfbake (diff|inspect|preview): [^ ]+: .+\n$")},
      {Class::output, std::regex("^brdfbake bake: cannot .+\n$")},
      {Class::input, std::regex("^brdfbake [a-z]+: [^ ]+: cannot read .+\n$")}};
  return std::regex_match(line, shape.at(c));
}

struct Case {
  std::string what;
  std::string recipe;  ///< written to bad.toml when not empty
  std::string args;    ///< with {recipe}, {out}, {dir} substituted
  Class cls;
  std::string message;  ///< a part of the line, with {out} and {dir} substituted
};

const std::string table = "[[table]]\nname = \"t\"\n";

/// `unit` repeated `count` times.
std::string nested(const std::string& unit, int count) {
  std::string s;
  for (int i = 0; i < count; ++i) s += unit;
  return s;
}

std::vector<Case> cases() {
  const std::string dfg = table + "kind = \"dfg\"\n";
  const std::string bake = "bake {recipe} -q -o {out}";
  std::vector<Case> c = {
      {"invalid TOML", "[[table]\nname = 1\n", bake, Class::recipe, "invalid TOML"},
      {"unknown key, near miss", table + "kind = \"dfg\"\nsize = [8, 8]\nmaskng = \"separable\"\n", bake, Class::recipe,
       "unknown key 'maskng' in table #1 (did you mean 'masking'?)"},
      {"unknown top-level key", "[outptu]\n" + dfg + "size = [8, 8]\n", bake, Class::recipe, "unknown key 'outptu'"},
      {"size of the wrong type", dfg + "size = \"big\"\n", bake, Class::recipe, "key 'size'"},
      {"size 0", dfg + "size = [0, 16]\n", bake, Class::recipe, "has 0, outside [2, 4096]"},
      {"size 100000", dfg + "size = [100000, 16]\n", bake, Class::recipe, "has 100000, outside [2, 4096]"},
      {"size 1-D for dfg", dfg + "size = [16]\n", bake, Class::recipe, "must be an array [x, y]"},
      {"negative tolerance", dfg + "size = [8, 8]\ntolerance = -1e-5\n", bake, Class::recipe, "must be a finite number > 0"},
      {"NaN tolerance", dfg + "size = [8, 8]\ntolerance = nan\n", bake, Class::recipe, "must be a finite number > 0"},
      {"infinite tolerance", dfg + "size = [8, 8]\ntolerance = inf\n", bake, Class::recipe, "must be a finite number > 0"},
      {"NaN lookup tolerance", dfg + "size = \"auto\"\nlookup_tolerance = nan\n", bake, Class::recipe, "lookup_tolerance"},
      {"unreachable lookup tolerance", dfg + "size = \"auto\"\nlookup_tolerance = 1e-30\n", bake, Class::recipe,
       "key 'lookup_tolerance' in table 't' is 1e-30, below 2e-05, which tables of 2048 texels a side meet"},
      {"lookup_min_nov above 1", dfg + "size = \"auto\"\nlookup_min_nov = 5\n", bake, Class::recipe, "must be a NoV below 1"},
      {"IOR <= 0", table + "kind = \"favg\"\nsize = [16]\nior = [0.0, 2.0]\n", bake, Class::recipe, "0 < lo < hi"},
      {"IOR NaN", table + "kind = \"favg\"\nsize = [16]\nior = [nan, 2.0]\n", bake, Class::recipe, "0 < lo < hi"},
      {"IOR reversed", table + "kind = \"favg\"\nsize = [16]\nior = [2.0, 1.5]\n", bake, Class::recipe, "0 < lo < hi"},
      {"glass IOR below 1", table + "kind = \"glass\"\nsize = [4, 4, 4]\nior = [0.5, 2.0]\n", bake, Class::recipe,
       "glass IORs are >= 1"},
      {"glass as 2-D", table + "kind = \"glass\"\nsize = [16, 16]\n", bake, Class::recipe, "[x, y, z]"},
      {"glass too large", table + "kind = \"glass\"\nsize = [300, 16, 16]\n", bake, Class::recipe, "for a 3-D table"},
      {"IOR for dfg", dfg + "size = [8, 8]\nior = [1.0, 2.0]\n", bake, Class::recipe, "applies only to kind favg, glass, glass_eavg"},
      {"unknown kind", table + "kind = \"dgf\"\nsize = [8, 8]\n", bake, Class::recipe, "is 'dgf', expected"},
      {"charlie for dfg", dfg + "size = [8, 8]\ndistribution = \"charlie\"\n", bake, Class::recipe, "a sheen NDF"},
      {"sheen with ggx", table + "kind = \"sheen\"\nsize = [8, 8]\ndistribution = \"ggx\"\n", bake, Class::recipe,
       "kind sheen uses the Charlie NDF"},
      {"duplicate names", dfg + "size = [8, 8]\n" + dfg + "size = [8, 8]\n", bake, Class::recipe, "table name 't' is used twice"},
      {"no name", "[[table]]\nkind = \"dfg\"\nsize = [8, 8]\n", bake, Class::recipe, "needs a key 'name'"},
      {"no kind", table + "size = [8, 8]\n", bake, Class::recipe, "kind"},
      {"name escapes the output directory", "[[table]]\nname = \"../escape\"\nkind = \"dfg\"\nsize = [8, 8]\n", bake,
       Class::recipe, "must be a file stem"},
      {"absolute name", "[[table]]\nname = \"/tmp/x\"\nkind = \"dfg\"\nsize = [8, 8]\n", bake, Class::recipe, "must be a file stem"},
      {"hidden name", "[[table]]\nname = \".x\"\nkind = \"dfg\"\nsize = [8, 8]\n", bake, Class::recipe, "not starting with '.'"},
      {"mc for sheen", table + "kind = \"sheen\"\nsize = [8, 8]\nmethod = \"mc\"\n", bake, Class::recipe,
       "Monte Carlo serves kinds dfg, energy, eavg and g1"},
      {"vndf for g1", table + "kind = \"g1\"\nsize = [8, 8]\nmethod = \"mc\"\nsampler = \"vndf\"\n", bake, Class::recipe,
       "samples visible normals"},
      {"ndf sampler for charlie", table + "kind = \"g1\"\nsize = [8, 8]\ndistribution = \"charlie\"\nmethod = \"mc\"\nsampler = \"ndf\"\n",
       bake, Class::recipe, "the Charlie NDF has no sampler"},
      {"samples not a multiple of replicas", dfg + "size = [8, 8]\nmethod = \"mc\"\nsamples = 1001\n", bake, Class::recipe,
       "not a multiple of replicas"},
      {"unknown format", dfg + "size = [8, 8]\nformats = [\"webp\"]\n", bake, Class::recipe, "lists 'webp'"},
      {"format twice", dfg + "size = [8, 8]\nformats = [\"exr\", \"exr\"]\n", bake, Class::recipe, "lists 'exr' twice"},
      {"lookup tolerance without auto size", dfg + "size = [8, 8]\nlookup_tolerance = 1e-3\n", bake, Class::recipe,
       "applies only to size = \"auto\""},
      {"layout for energy", table + "kind = \"energy\"\nsize = [8, 8]\nlayout = \"filament\"\n", bake, Class::recipe,
       "applies only to kind dfg"},
      {"tolerance with quadrature", dfg + "size = [8, 8]\nmethod = \"quadrature\"\ntolerance = 1e-6\n", bake, Class::recipe,
       "applies only to method = \"auto\""},
      {"auto size for glass", table + "kind = \"glass\"\nsize = \"auto\"\n", bake, Class::recipe, "size = \"auto\" serves"},
      {"precision double", dfg + "size = [8, 8]\nprecision = \"double\"\n", bake, Class::recipe, "expected half, float, unorm16 or unorm8"},
      {"empty output dir", "[output]\ndir = \"\"\n" + dfg + "size = [8, 8]\n", bake, Class::recipe, "must not be empty"},
      {"table not an array of tables", "table = 3\n", bake, Class::recipe, "must be an array of tables"},
      {"schlick favg with an IOR", table + "kind = \"favg\"\nsize = [8]\nfresnel = \"schlick\"\nior = [1.0, 2.0]\n", bake,
       Class::recipe, "tabulates over F0"},
      {"3-channel table stored as R16G16",
       table + "kind = \"glass\"\nsize = [4, 4, 4]\nformats = [\"ktx2\"]\nktx2_format = \"R16G16_SFLOAT\"\n", bake,
       Class::recipe, "is R16G16_SFLOAT: it holds 2 channels, the table has 3"},
      {"ktx2_format against precision",
       dfg + "size = [8, 8]\nformats = [\"ktx2\"]\nprecision = \"float\"\nktx2_format = \"R16G16B16A16_SFLOAT\"\n", bake,
       Class::recipe, "its components are 16-bit floats, but precision = \"float\""},
      {"ktx2_format without ktx2", dfg + "size = [8, 8]\nktx2_format = \"R32G32_SFLOAT\"\n", bake, Class::recipe,
       "but 'formats' does not list \"ktx2\""},
      {"ktx2_format unknown", dfg + "size = [8, 8]\nformats = [\"ktx2\"]\nktx2_format = \"RGB16F\"\n", bake, Class::recipe,
       "is 'RGB16F', expected"},
      // The storage keys where they cannot apply (recipe_test has the whole messages).
      {"flip_y on a 1-D table", table + "kind = \"eavg\"\nsize = [8]\nflip_y = true\n", bake, Class::recipe, "kind eavg is 1-D"},
      {"ktx2_1d on a 2-D table", dfg + "size = [8, 8]\nformats = [\"ktx2\"]\nktx2_1d = \"2d\"\n", bake, Class::recipe, "this table is 2-D"},
      {"unorm16 Lambda", table + "kind = \"g1\"\nsize = [8, 8]\nprecision = \"unorm16\"\n", bake, Class::recipe, "channel Lambda of kind g1"},
      // The command line.
      {"unknown option", "", "bake --bogus", Class::usage, "--bogus"},
      {"negative thread count", dfg + "size = [8, 8]\n", bake + " -j -3", Class::usage, "-j -3: the thread count must be 0 (all cores) or more"},
      {"missing recipe", "", "bake {dir}/none.toml -q -o {out}", Class::recipe, "cannot read the recipe file"},
      {"unknown --only", dfg + "size = [8, 8]\n", bake + " --only nope", Class::usage, "--only nope"},
      {"unknown preset", "", "bake --preset nope -q -o {out}", Class::usage, "preset"},
      {"recipe and preset", dfg + "size = [8, 8]\n", bake + " --preset ue4", Class::usage, "not both"},
      {"preview named as data", "", "preview {out}/dfg.exr -o {dir}/x.png", Class::usage, "-o"},
      {"check against a missing directory", dfg + "size = [8, 8]\n", "bake {recipe} -q --check {dir}/none", Class::usage, "--check"},
      {"empty -o", dfg + "size = [8, 8]\n", "bake {recipe} -q -o ''", Class::usage, "-o: the output directory must not be empty"},
      {"report into a missing directory", dfg + "size = [8, 8]\n", bake + " --report {dir}/none/r.json", Class::output,
       "cannot write into the directory {dir}/none: No such file or directory"},
      {"unwritable output directory", dfg + "size = [8, 8]\n", "bake {recipe} -q -o /proc/brdfbake", Class::output, "cannot"},
      // Files given to inspect, preview and diff.
      {"inspect a missing file", "", "inspect {dir}/missing.exr", Class::read, "missing.exr: cannot read the table file"},
      {"inspect a directory", "", "inspect {out}", Class::read, ""},
      {"inspect a text file", "", "inspect {dir}/text.exr", Class::read, "not an EXR or KTX2 file"},
      {"diff a truncated EXR", "", "diff {out}/dfg.exr {dir}/cut.exr", Class::read, "not a readable EXR file"},
      {"diff a truncated KTX2", "", "diff {out}/dfg.exr {dir}/cut.ktx2", Class::read, "cut.ktx2"},
      {"diff a file against a directory", "", "diff {out}/dfg.exr {out}", Class::read, "not a directory"},
      {"preview a truncated KTX2", "", "preview {dir}/cut.ktx2 -o {dir}/p.preview.png", Class::read, "cut.ktx2"},
      {"negative ulps", "", "diff {out}/dfg.exr {out}/dfg.exr --ulps -1", Class::usage, "--ulps"},
      // Issue 11: inputs that crashed or hung brdfbake (see robustness_test.cpp for the limits).
      {"32 000-deep dotted key", nested("a.", 31998) + "a = 1\n", bake, Class::recipe,
       "bad.toml:1: keys, tables and arrays nest more than 32 levels deep"},
      {"32 000-deep table header", "[" + nested("a.", 31998) + "a]\n", bake, Class::recipe, "nest more than 32 levels deep"},
      {"40 000-deep table header, 80 kB", "[" + nested("a.", 40000) + "a]\n", bake, Class::recipe,
       "bad.toml: cannot read the recipe file: 80004 bytes, more than the 65536 it may hold"},
      {"arrays nested 40 deep", "x = " + nested("[", 40) + nested("]", 40) + "\n", bake, Class::recipe, "nest more than 32"},
      {"unreachable tolerance", dfg + "size = [8, 8]\ntolerance = 1e-300\n", bake, Class::recipe,
       "key 'tolerance' in table 't' is 1e-300, below 1e-14"},
      {"unreachable tolerance for glass", table + "kind = \"glass\"\nsize = [4, 4, 4]\ntolerance = 1e-12\n", bake, Class::recipe,
       "is 1e-12, below 8.1e-10, which the finest quadrature level (finest) reaches for kind glass"},
      {"recipe from /dev/zero", "", "bake /dev/zero -q -o {out}", Class::input,
       "/dev/zero: cannot read the recipe file: more than the 65536 bytes it may hold"},
      {"recipe is a directory", "", "bake {dir} -q -o {out}", Class::input, "cannot read the recipe file: it is a directory"},
      {"recipe is a FIFO without a writer", "", "bake {dir}/fifo.toml -q -o {out}", Class::recipe, "fifo.toml"},
      {"inspect /dev/zero", "", "inspect /dev/zero", Class::read, "/dev/zero: not an EXR or KTX2 file"},
      {"inspect text on stdin", "", "inspect /dev/stdin < {dir}/text.exr", Class::read, "/dev/stdin: not an EXR or KTX2 file"},
      {"inspect a truncated KTX2 on stdin", "", "inspect /dev/stdin < {dir}/cut.ktx2", Class::read, "/dev/stdin: level 0 runs past"},
      {"inspect a FIFO without a writer", "", "inspect {dir}/fifo.exr", Class::read, "fifo.exr: not an EXR or KTX2 file"},
      {"diff against a FIFO without a writer", "", "diff {out}/dfg.exr {dir}/fifo.exr", Class::read, "fifo.exr: not an EXR"},
      {"OCIO config is a FIFO", "", "preview {out}/dfg.exr -o {dir}/p.preview.png --ocio {dir}/fifo.ocio", Class::input,
       "fifo.ocio: cannot read the colour config (from --ocio): not a regular file (a pipe)"},
      {"OCIO config is a directory", "", "preview {out}/dfg.exr -o {dir}/p.preview.png --ocio {dir}", Class::input,
       "cannot read the colour config (from --ocio): not a regular file (a directory)"},
  };
  return c;
}

std::string substituted(std::string s, const std::map<std::string, std::string>& vars) {
  for (const auto& [k, v] : vars) {
    for (size_t at; (at = s.find(k)) != std::string::npos;) s.replace(at, k.size(), v);
  }
  return s;
}

/// Every file under `dir` with its bytes: what "unchanged" means.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_file(e.path());
  }
  return files;
}

TEST(BadInput, EachExitsTwoWithOneLineOfItsClassAndLeavesTheOutputAlone) {
  const fs::path dir = fresh_dir("bad_input"), out = dir / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "good.toml") << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [16, 8]\nformats = [\"exr\", \"ktx2\"]\n";
  ASSERT_EQ(run("bake " + (dir / "good.toml").string() + " -q -o " + out.string()).code, 0);
  const std::string exr = read_file(out / "dfg.exr"), ktx2 = read_file(out / "dfg.ktx2");
  std::ofstream(dir / "cut.exr", std::ios::binary) << exr.substr(0, exr.size() / 2);
  std::ofstream(dir / "cut.ktx2", std::ios::binary) << ktx2.substr(0, ktx2.size() - 7);
  std::ofstream(dir / "text.exr") << "just text\n";
  for (const char* fifo : {"fifo.toml", "fifo.exr", "fifo.ocio"}) ASSERT_EQ(mkfifo((dir / fifo).c_str(), 0600), 0);
  const auto before = snapshot(out);
  const std::map<std::string, std::string> vars{
      {"{recipe}", (dir / "bad.toml").string()}, {"{out}", out.string()}, {"{dir}", dir.string()}};
  const std::vector<Case> all = cases();
  EXPECT_GE(all.size(), 40u);
  for (const Case& c : all) {
    SCOPED_TRACE(c.what);
    if (!c.recipe.empty()) std::ofstream(dir / "bad.toml") << c.recipe;
    const Result r = run(substituted(c.args, vars));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_TRUE(has_class(r.out, c.cls)) << r.out;
    const std::string message = substituted(c.message, vars);
    EXPECT_NE(r.out.find(message), std::string::npos) << "wanted: " << message << "\ngot: " << r.out;
    EXPECT_TRUE(snapshot(out) == before) << "the output directory changed";
  }
}

}  // namespace

namespace {

/// An output directory holding a complete earlier bake of two tables, and a recipe that would
/// replace every file in it (other sizes): what a failed bake must leave exactly as it was.
struct EarlierBake {
  fs::path dir, out;
  std::string recipe;
  std::map<std::string, std::string> before;

  explicit EarlierBake(const std::string& name) : dir(fresh_dir(name + std::to_string(getpid()))), out(dir / "out") {
    fs::create_directories(dir);
    write_recipe(8);
    EXPECT_EQ(run("bake " + recipe + " -q -o " + out.string()).code, 0);
    write_recipe(64);  // the bake under test: every file differs from the earlier one
    before = snapshot(out);
  }
  ~EarlierBake() { fs::remove_all(dir); }

  void write_recipe(int size) {
    recipe = (dir / "two.toml").string();
    std::ofstream r(recipe);
    for (const char* name : {"first", "second"}) {
      r << "[[table]]\nname = \"" << name << "\"\nkind = \"dfg\"\nsize = [" << size << ", " << size
        << "]\nprecision = \"float\"\nformats = [\"exr\", \"ktx2\", \"header\"]\n";
    }
  }

  /// The failed bake's one line, after checking its exit code and that nothing changed.
  std::string failed_bake(const std::string& shell_prefix) const {
    const Result r = shell(shell_prefix + std::string(BRDFBAKE_BINARY) + " bake " + recipe + " -q -o " + out.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_TRUE(has_class(r.out, Class::output)) << r.out;
    EXPECT_TRUE(snapshot(out) == before) << "an earlier output changed, or a temporary remains";
    return r.out;
  }
};

TEST(BadInput, AReadOnlyExistingFileIsRefusedBeforeBakingAndNothingIsReplaced) {
  const EarlierBake e("read_only");
  fs::permissions(e.out / "second.h", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const std::string line = e.failed_bake("");
  EXPECT_NE(line.find("cannot replace " + (e.out / "second.h").string() + ": the file is read-only"), std::string::npos) << line;
  EXPECT_EQ(line.find("ms"), std::string::npos) << "refused before baking: no summary";
}

TEST(BadInput, AFullDiskLeavesEveryEarlierOutputAsItWas) {
  const EarlierBake e("full_disk");
  // A file-size limit fails write() as a full disk does (EFBIG for ENOSPC): the first table's EXR
  // and KTX2 (< 40 KiB) are written, its C header is not; none of them may appear.
  const std::string line = e.failed_bake("ulimit -f 40; ");
  EXPECT_NE(line.find("cannot write " + e.out.string()), std::string::npos) << line;
  EXPECT_NE(line.find("File too large"), std::string::npos) << line;
}

TEST(BadInput, ADirectoryWhereAFileWouldGoIsRefused) {
  EarlierBake e("directory_target");
  fs::remove(e.out / "first.ktx2");
  fs::create_directory(e.out / "first.ktx2");
  e.before = snapshot(e.out);
  const std::string line = e.failed_bake("");
  EXPECT_NE(line.find("cannot replace " + (e.out / "first.ktx2").string() + ": not a regular file"), std::string::npos) << line;
}

}  // namespace
