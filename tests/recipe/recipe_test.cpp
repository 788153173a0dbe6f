// SPDX-License-Identifier: MIT
// Recipes: the schema's names and defaults, and one-line errors that name the file, line and key.
#include "brdfbake/recipe/recipe.h"

#include <gtest/gtest.h>

namespace brdfbake {
namespace {

const char* minimal = R"([[table]]
name = "dfg"
kind = "dfg"
size = [16, 8]
)";

/// Table i of r, a single-kind one.
const Job& job(const Recipe& r, size_t i) { return std::get<Job>(r.tables.at(i)); }

TEST(Recipe, DefaultsAreTheDocumentedOnes) {
  const Recipe r = parse_recipe(minimal, "r.toml");
  EXPECT_EQ(r.output_dir, "out");
  ASSERT_EQ(r.tables.size(), 1u);
  const Job& s = job(r, 0);
  EXPECT_EQ(s.size, (std::vector<int>{16, 8}));
  EXPECT_EQ(s.distribution, Distribution::ggx);
  EXPECT_EQ(s.masking, Masking::height_correlated);
  EXPECT_EQ(s.roughness, Mapping::squared);
  EXPECT_EQ(s.grid, Grid::texel_center);
  EXPECT_EQ(s.layout, DfgLayout::scale_bias);
  EXPECT_EQ(s.precision, Precision::float32);
  EXPECT_EQ(s.formats, std::vector<Format>{Format::exr});
  EXPECT_NE(s.recipe_entry.find("size = [ 16, 8 ]"), std::string::npos);
}

TEST(Recipe, ReadsEveryKey) {
  const Recipe r = parse_recipe(R"([output]
dir = "tables"
[[table]]
name = "lut"
kind = "dfg"
size = [32, 16]
distribution = "beckmann"
masking = "schlick-k"
roughness_axis = "alpha"
grid = "node"
layout = "filament"
precision = "half"
formats = ["exr"]
[[table]]
name = "eavg"
kind = "eavg"
size = [32]
)",
                                "r.toml");
  EXPECT_EQ(r.output_dir, "tables");
  const Job& s = job(r, 0);
  EXPECT_EQ(s.distribution, Distribution::beckmann);
  EXPECT_EQ(s.masking, Masking::schlick_k);
  EXPECT_EQ(s.roughness, Mapping::linear);
  EXPECT_EQ(s.grid, Grid::node);
  EXPECT_EQ(s.layout, DfgLayout::filament);
  EXPECT_EQ(s.precision, Precision::half);
  EXPECT_EQ(job(r, 1).kind->name, "eavg");
  EXPECT_EQ(job(r, 1).size, std::vector<int>{32});
}

/// The message parse_recipe(text) throws.
std::string error_of(const std::string& text) {
  try {
    parse_recipe(text, "bad.toml");
  } catch (const RecipeError& e) {
    return e.what();
  }
  return "(no error)";
}

struct BadRecipe {
  const char* text;
  const char* message;  ///< the whole message expected
};

class RecipeErrors : public ::testing::TestWithParam<BadRecipe> {};

TEST_P(RecipeErrors, NameTheProblemAndTheLine) {
  const std::string got = error_of(GetParam().text);
  EXPECT_EQ(got, GetParam().message);
  EXPECT_EQ(got.find('\n'), std::string::npos) << "one line";
}

INSTANTIATE_TEST_SUITE_P(
    Recipe, RecipeErrors,
    ::testing::Values(
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nsise = 3\n",
                  "bad.toml:5: unknown key 'sise' in table #1 (did you mean 'size'?)"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfgg\"\nsize = [16, 16]\n",
                  "bad.toml:3: key 'kind' in table 'a' is 'dfgg', expected dfg, energy, eavg, g1, sheen, diffuse, favg, glass or glass_eavg"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [1, 16]\n",
                  "bad.toml:4: key 'size' in table 'a' has 1, outside [2, 4096]"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 4097]\n",
                  "bad.toml:4: key 'size' in table 'a' has 4097, outside [2, 4096]"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = 16\n",
                  "bad.toml:4: key 'size' in table 'a' must be an array [x, y] of integers or \"auto\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"eavg\"\nsize = [16, 16]\n",
                  "bad.toml:4: key 'size' in table 'a' must be an array [n] of integers or \"auto\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16.5, 16]\n",
                  "bad.toml:4: key 'size' in table 'a' must be an array [x, y] of integers or \"auto\""},
        BadRecipe{"[[table]]\nname = 3\nkind = \"dfg\"\nsize = [16, 16]\n",
                  "bad.toml:2: key 'name' in table #1 must be a string"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nmasking = \"smith\"\n",
                  "bad.toml:5: key 'masking' in table 'a' is 'smith', expected height-correlated, separable or schlick-k"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"energy\"\nsize = [16, 16]\nlayout = \"filament\"\n",
                  "bad.toml:5: key 'layout' in table 'a' applies only to kind dfg"},
        BadRecipe{"[outputs]\ndir = \"x\"\n", "bad.toml:1: unknown key 'outputs' in the recipe (did you mean 'output'?)"},
        BadRecipe{"[output]\ndir = \"x\"\n", "bad.toml: the recipe has no [[table]] entries"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\n[[table]]\nname = \"a\"\nkind = \"g1\"\nsize = [8, 8]\n",
                  "bad.toml:6: table name 'a' is used twice"},
        BadRecipe{"[[table]]\nname = \"../a\"\nkind = \"dfg\"\nsize = [16, 16]\n",
                  "bad.toml:2: key 'name' in table #1 must be a file stem of letters, digits, '_', '-' or '.', not starting with '.'"},
        BadRecipe{"[[table]]\nname = \"a\"\nsize = [16, 16]\n", "bad.toml:1: table 'a' needs a key 'kind'"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nprecision = \"double\"\n",
                  "bad.toml:5: key 'precision' in table 'a' is 'double', expected half, float, unorm16 or unorm8"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nformats = [\"jpg\"]\n",
                  "bad.toml:5: key 'formats' in table 'a' lists 'jpg', expected exr, ktx2, header, inc, png, png16, glsl, hlsl, tiff, hdr or sheet"},
        BadRecipe{"[[table]\nname = \"a\"\n", "bad.toml:1: invalid TOML: Error while parsing table header: expected ']', saw '\\n'"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nsampler = \"ndf\"\n",
                  "bad.toml:5: key 'sampler' in table 'a' applies only to method = \"mc\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"g1\"\nsize = [16, 16]\nmethod = \"mc\"\nsampler = \"vndf\"\n",
                  "bad.toml:6: key 'sampler' in table 'a' is 'vndf', which samples visible normals: kind g1 integrates the back-facing ones, use uniform, cosine or ndf"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\ndistribution = \"beckmann\"\nmethod = \"mc\"\nsampler = \"vndf-caps\"\n",
                  "bad.toml:7: key 'sampler' in table 'a' is 'vndf-caps', which samples GGX's visible normals: it needs distribution = \"ggx\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nmethod = \"mc\"\nsamples = 100\n",
                  "bad.toml:6: key 'samples' in table 'a' is 100, not a multiple of replicas = 8"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nmethod = \"mc\"\nreplicas = 1\n",
                  "bad.toml:6: key 'replicas' in table 'a' is 1, outside [2, 64]"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\ntolerance = -1e-3\n",
                  "bad.toml:5: key 'tolerance' in table 'a' must be a finite number > 0"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\ntolerance = nan\n",
                  "bad.toml:5: key 'tolerance' in table 'a' must be a finite number > 0"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nmethod = \"mc\"\ntolerance = 1e-3\n",
                  "bad.toml:6: key 'tolerance' in table 'a' applies only to method = \"auto\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nlookup_tolerance = 1e-3\n",
                  "bad.toml:5: key 'lookup_tolerance' in table 'a' applies only to size = \"auto\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"eavg\"\nsize = [16]\ntranspose = true\n",
                  "bad.toml:5: key 'transpose' in table 'a' applies only to kind dfg, energy, g1, sheen, diffuse, glass"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nmin_mu = 1\n",
                  "bad.toml:5: key 'min_mu' in table 'a' must be a number in [0, 1)"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\ncompat_shipped = 1\n",
                  "bad.toml:5: key 'compat_shipped' in table 'a' must be true or false"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\ngrid = \"node\"\ncompat_shipped = true\n",
                  "bad.toml:6: key 'compat_shipped' in table 'a' reproduces Filament's texel-centre rows: it needs grid = \"texel-center\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"glass\"\nsize = [4, 4, 4]\nformats = [\"png16\"]\n",
                  "bad.toml:5: key 'formats' in table 'a' lists 'png16': a data PNG holds 1-D and 2-D tables"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"glass\"\nsize = [4, 4, 4]\nior_mapping = \"f0-sqrt\"\nior = [1.0, inf]\n",
                  "bad.toml:6: key 'ior' in table 'a' must be [lo, hi], two finite numbers with 0 < lo < hi (hi = inf with ior_clamp)"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = \"big\"\n",
                  "bad.toml:4: key 'size' in table 'a' must be an array [x, y] of integers or \"auto\""},
        // The storage keys (flip_y, ktx2_1d, unorm precision) where they cannot apply.
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"eavg\"\nsize = [16]\nflip_y = true\n",
                  "bad.toml:5: key 'flip_y' in table 'a' reverses the rows of a 2-D table; kind eavg is 1-D"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"glass\"\nsize = [4, 4, 4]\nflip_y = true\n",
                  "bad.toml:5: key 'flip_y' in table 'a' reverses the rows of a 2-D table; kind glass is 3-D"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = [16, 16]\nformats = [\"ktx2\"]\nktx2_1d = \"2d\"\n",
                  "bad.toml:6: key 'ktx2_1d' in table 'a' applies only to 1-D tables (how their KTX2 is shaped); this table is 2-D"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"eavg\"\nsize = [16]\nktx2_1d = \"2d\"\n",
                  "bad.toml:5: key 'ktx2_1d' in table 'a' shapes the KTX2 file, but 'formats' does not list \"ktx2\""},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"eavg\"\nsize = [16]\nformats = [\"ktx2\"]\nktx2_1d = \"3d\"\n",
                  "bad.toml:6: key 'ktx2_1d' in table 'a' is '3d', expected 1d or 2d"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"g1\"\nsize = [16, 16]\nprecision = \"unorm16\"\n",
                  "bad.toml:5: key 'precision' in table 'a' stores \"unorm16\", which holds [0, 1], but channel Lambda of kind g1 has no upper bound: use precision \"half\" or \"float\" (unorm storage never clips)"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"sheen\"\nsize = [16, 16]\nformats = [\"ktx2\"]\nktx2_format = \"R8G8_UNORM\"\n",
                  "bad.toml:6: key 'ktx2_format' in table 'a' stores \"unorm8\", which holds [0, 1], but channel E of kind sheen has no upper bound: use precision \"half\" or \"float\" (unorm storage never clips)"},
        BadRecipe{"[[table]]\nname = \"a\"\nprecision = \"unorm8\"\nsize = [16, 16]\n[[table.channel]]\nkind = \"g1\"\nchannel = \"G1\"\n"
                  "[[table.channel]]\nkind = \"g1\"\nchannel = \"Lambda\"\n",
                  "bad.toml:3: key 'precision' in table 'a' stores \"unorm8\", which holds [0, 1], but channel Lambda of kind g1 has no upper bound: use precision \"half\" or \"float\" (unorm storage never clips)"},
        BadRecipe{"[[table]]\nname = \"a\"\nkind = \"dfg\"\nsize = \"auto\"\nprecision = \"unorm8\"\nlookup_tolerance = 1e-3\n",
                  "bad.toml:6: table 'a': size = \"auto\" with lookup_tolerance 0.001 cannot be met at precision \"unorm8\", whose rounding alone is up to 0.00196: raise lookup_tolerance above it or store half or float"}));

TEST(Recipe, ReadsTheStorageKeys) {
  const Recipe r = parse_recipe(R"([[table]]
name = "gf"
kind = "dfg"
size = [16, 8]
flip_y = true
formats = ["ktx2"]
ktx2_format = "R16G16_UNORM"
[[table]]
name = "eavg"
kind = "eavg"
size = [32]
precision = "unorm8"
formats = ["ktx2", "png16"]
ktx2_1d = "2d"
[[table]]
name = "g"
size = [8, 8]
precision = "unorm16"
flip_y = true
[[table.channel]]
kind = "g1"
channel = "G1"
)",
                                "r.toml");
  EXPECT_TRUE(job(r, 0).flip_y);
  EXPECT_EQ(job(r, 0).precision, Precision::unorm16) << "ktx2_format R16G16_UNORM sets it";
  EXPECT_FALSE(job(r, 0).ktx2_2d);
  EXPECT_EQ(job(r, 1).precision, Precision::unorm8);
  EXPECT_TRUE(job(r, 1).ktx2_2d);
  EXPECT_FALSE(job(r, 1).flip_y);
  const CombinedJob& g = std::get<CombinedJob>(r.tables.at(2));
  EXPECT_EQ(g.precision, Precision::unorm16) << "G1 is bounded by 1: a g1 table's G1 channel may be unorm";
  EXPECT_TRUE(g.channels.at(0).job.flip_y) << "the table's flip_y reaches its sources";
  EXPECT_FALSE(job(parse_recipe(minimal, "r.toml"), 0).flip_y);
}

TEST(Recipe, ReadsTheMethodAndAutoSizeKeys) {
  const Recipe r = parse_recipe(R"([[table]]
name = "mc"
kind = "dfg"
size = [16, 16]
method = "mc"
sampler = "vndf-bounded"
points = "prng"
samples = 256
replicas = 4
seed = 9
arithmetic = "float"
[[table]]
name = "sized"
kind = "energy"
size = "auto"
lookup_tolerance = 1e-3
lookup_min_nov = 0.05
tolerance = 1e-8
)",
                                "r.toml");
  const McSettings& mc = job(r, 0).mc;
  EXPECT_EQ(job(r, 0).method, Method::mc);
  EXPECT_EQ(mc.sampler, Sampler::vndf_bounded);
  EXPECT_EQ(mc.points, PointSet::prng);
  EXPECT_EQ(mc.samples, 256);
  EXPECT_EQ(mc.replicas, 4);
  EXPECT_EQ(mc.seed, 9u);
  EXPECT_TRUE(mc.single_precision);
  const Job& s = job(r, 1);
  EXPECT_EQ(s.method, Method::automatic);
  EXPECT_TRUE(s.auto_size);
  EXPECT_TRUE(s.auto_precision);
  EXPECT_EQ(s.lookup_tolerance, 1e-3);
  EXPECT_EQ(s.lookup_min_nov, 0.05);
  EXPECT_EQ(s.tolerance, 1e-8);
}

TEST(Recipe, ReadsTheEngineLayoutKeys) {
  const Recipe r = parse_recipe(R"([[table]]
name = "E"
kind = "energy"
size = [32, 32]
grid = "node"
transpose = true
min_mu = 1e-4
formats = ["png16", "header"]
[[table]]
name = "dfg"
kind = "dfg"
size = [16, 16]
compat_shipped = true
[[table]]
name = "glass"
kind = "glass"
size = [4, 4, 4]
grid = "node"
ior_mapping = "f0-sqrt"
ior = [1.0, inf]
ior_clamp = [1e-4, 0.99]
)", "r.toml");
  const Job& e = job(r, 0);
  EXPECT_TRUE(e.transposed);
  EXPECT_EQ(e.min_mu, 1e-4);
  EXPECT_FALSE(e.compat_shipped);
  EXPECT_EQ(e.formats, (std::vector<Format>{Format::png16, Format::header}));
  EXPECT_EQ(extension(Format::png16), ".png");
  EXPECT_EQ(job_mu_axis(e).coordinate(0), 1e-4);  // Cycles: mu = max(j / 31, 1e-4)
  EXPECT_EQ(job_mu_axis(e).coordinate(1), 1.0 / 31);
  const Job& d = job(r, 1);
  EXPECT_TRUE(d.compat_shipped);
  EXPECT_FALSE(d.transposed);
  EXPECT_EQ(job_roughness_axis(d, d.size[1]).coordinate(0), 1.5 / 16);
  EXPECT_EQ(job_roughness_axis(d, d.size[1]).coordinate(15), 1.0);
  EXPECT_EQ(job_mu_axis(d).coordinate(0), 0.5 / 16);  // NoV is not shifted
  const Job& glass = job(r, 2);
  const Axis ior = job_ior_axis(glass, glass.size[2]);
  EXPECT_EQ(ior.coordinate(0), 1e-4);
  EXPECT_EQ(ior.coordinate(3), 0.99);
  EXPECT_NEAR(ior.parameter_at(3), 99.5025, 1e-3);  // (1 + z^2) / (1 - z^2) at z = 0.99: Cycles' largest IOR
  EXPECT_NEAR(ior.parameter_at(1), (1 + 1.0 / 9) / (1 - 1.0 / 9), 1e-12);
}

TEST(Recipe, ReadsMultiChannelTables) {
  const Recipe r = parse_recipe(R"([[table]]
name = "packed"
size = [16, 8]
precision = "half"
method = "auto"
tolerance = 1e-4
[[table.channel]]
kind = "dfg"
layout = "filament"
channel = "B"
[[table.channel]]
kind = "sheen"
visibility = "ashikhmin"
channel = "E"
name = "cloth"
)", "r.toml");
  ASSERT_TRUE(std::holds_alternative<CombinedJob>(r.tables[0]));
  const CombinedJob& s = std::get<CombinedJob>(r.tables[0]);
  ASSERT_EQ(s.channels.size(), 2u);
  EXPECT_EQ(size_of(r.tables[0]), (std::vector<int>{16, 8}));
  EXPECT_EQ(s.precision, Precision::half);
  EXPECT_EQ(s.channels[0].job.kind->name, "dfg");
  EXPECT_EQ(s.channels[0].job.layout, DfgLayout::filament);
  EXPECT_EQ(s.channels[0].channel, "B");
  EXPECT_EQ(s.channels[0].as, "B");
  EXPECT_EQ(s.channels[1].job.kind->name, "sheen");
  EXPECT_EQ(s.channels[1].job.visibility, SheenVisibility::ashikhmin);
  EXPECT_EQ(s.channels[1].as, "cloth");
  for (const ChannelSource& src : s.channels) {  // the table's keys are inherited
    EXPECT_EQ(src.job.size, size_of(r.tables[0]));
    EXPECT_EQ(src.job.precision, Precision::half);
    EXPECT_EQ(src.job.tolerance, 1e-4);
  }
}

TEST(Recipe, Ktx2FormatSetsTheComponentsAndThePrecision) {
  const Recipe r = parse_recipe(R"([[table]]
name = "dfg"
kind = "dfg"
size = [8, 8]
formats = ["exr", "ktx2"]
ktx2_format = "R16G16B16A16_SFLOAT"
[[table]]
name = "packed"
size = [8, 8]
formats = ["ktx2"]
ktx2_format = "R32G32_SFLOAT"
[[table.channel]]
kind = "energy"
channel = "E"
)", "r.toml");
  EXPECT_EQ(output_of(r.tables[0]).ktx2_components, 4);
  EXPECT_EQ(output_of(r.tables[0]).precision, Precision::half);
  EXPECT_EQ(output_of(r.tables[1]).ktx2_components, 2);
  EXPECT_EQ(output_of(r.tables[1]).precision, Precision::float32);
  EXPECT_EQ(output_of(parse_recipe(minimal, "r.toml").tables[0]).ktx2_components, 0);
}

}  // namespace
}  // namespace brdfbake

namespace brdfbake {
namespace {

// Found by the recipe fuzzer: toml++ quotes the offending character, which can be a newline, and
// a quoted key may hold one; every message must still be one line.
TEST(Recipe, MessagesStayOneLineWhateverTheInputHolds) {
  for (const char* text : {"[[table]]\nname = \"x\"\nkind = \"dfg\"\nsize = [na\n, 0e400]\n",
                           "[[table]]\n\"bad\\nkey\" = 1\n", "[[table]]\nname = \"x\"\nkind = \"dfg\\t\"\nsize = [8, 8]\n"}) {
    try {
      parse_recipe(text, "r.toml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const RecipeError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("r.toml:", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace brdfbake
