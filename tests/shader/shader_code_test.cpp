// SPDX-License-Identifier: MIT
// The generated lookup's arithmetic (texture_coordinate, which the code prints term by term):
// at the physical arguments of every stored sample the texture coordinate is that texel's centre
// (i + 0.5) / N, for every grid, mapping, clamp, shift and flip; and the text the generator writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/job.h"
#include "io/check.h"
#include "io/shader_code.h"
#include "sample_arguments.h"

namespace brdfbake {
namespace {

/// Every stored sample of `a` must be read at its texel centre.
void expect_samples_at_centres(const Axis& a, const std::string& what) {
  const AxisLookup l = axis_lookup(a);
  for (int i = 0; i < a.size; ++i) {
    const double t = texture_coordinate(l, shader_test::argument_of_sample(a, i));
    EXPECT_NEAR(t, (i + 0.5) / a.size, 1e-12) << what << ", stored sample " << i << " of " << a.size;
  }
}

Axis flipped(Axis a) {
  a.flipped = true;
  return a;
}

TEST(ShaderLookup, TexelCentreAndNodeGridsReadEachSampleAtItsCentre) {
  expect_samples_at_centres(mu_axis(128, Grid::texel_center), "mu, texel centres");
  expect_samples_at_centres(mu_axis(32, Grid::node), "mu, nodes");
  expect_samples_at_centres(roughness_axis(32, Grid::texel_center, Mapping::squared), "perceptual r, texel centres");
  expect_samples_at_centres(roughness_axis(17, Grid::node, Mapping::squared), "perceptual r, nodes");
}

TEST(ShaderLookup, AlphaAxesTakePerceptualRoughness) {
  // The axis stores alpha itself (MaterialX): the argument is still r, alpha = r^2.
  const Axis a = roughness_axis(64, Grid::texel_center, Mapping::linear);
  expect_samples_at_centres(a, "alpha axis, texel centres");
  expect_samples_at_centres(roughness_axis(9, Grid::node, Mapping::linear), "alpha axis, nodes");
  // r = 0.5 is alpha = 0.25: a quarter of the way, not half (the bug of squaring twice or never).
  EXPECT_NEAR(texture_coordinate(axis_lookup(a), 0.5), 0.25, 1e-15);
  EXPECT_NEAR(texture_coordinate(axis_lookup(roughness_axis(64, Grid::texel_center, Mapping::squared)), 0.5), 0.5, 1e-15);
}

TEST(ShaderLookup, FlippedAxesReadTheReversedSamples) {
  expect_samples_at_centres(flipped(roughness_axis(16, Grid::texel_center, Mapping::squared)), "flipped r, texel centres");
  expect_samples_at_centres(flipped(roughness_axis(16, Grid::node, Mapping::squared)), "flipped r, nodes");
  // r = 0 is the last texel of a flipped axis.
  EXPECT_NEAR(texture_coordinate(axis_lookup(flipped(roughness_axis(16, Grid::texel_center, Mapping::squared))), 0.0), 1.0, 1e-15);
}

TEST(ShaderLookup, MinMuClampedSamplesAreReadAtTheirCentres) {
  // Cycles: nodes, mu computed at max(j / 31, 1e-4): sample 0 holds mu = 1e-4.
  Axis cycles = mu_axis(32, Grid::node);
  cycles.min_x = 1e-4;
  expect_samples_at_centres(cycles, "mu on nodes, min_mu 1e-4");
  // A min_mu above the first texel centre (0.5 / 16): sample 0 holds mu = 0.05.
  Axis centres = mu_axis(16, Grid::texel_center);
  centres.min_x = 0.05;
  expect_samples_at_centres(centres, "mu at texel centres, min_mu 0.05");
  // Below min_mu the lookup reads sample 0, never the edge beyond it.
  EXPECT_NEAR(texture_coordinate(axis_lookup(centres), 0.0), 0.5 / 16, 1e-15);
}

TEST(ShaderLookup, CompatShippedRowsAreReadWhereTheyWereComputed) {
  // Filament's shipped rows: r = min((j + 1.5) / N, 1), the last row clamped to r = 1.
  Job job;
  job.size = {128, 128};
  job.compat_shipped = true;
  const Axis a = job_roughness_axis(job, 128);
  ASSERT_EQ(a.shift, 1);
  expect_samples_at_centres(a, "compat_shipped");
  // r = (j + 1.5) / N is row j: the texel centre of row j + 1 in the plain table.
  EXPECT_NEAR(texture_coordinate(axis_lookup(a), 10.5 / 128), 9.5 / 128, 1e-12);
}

TEST(ShaderLookup, IorAxesClampTheIorAndUndoTheF0SqrtMapping) {
  expect_samples_at_centres(ior_axis(16, Grid::texel_center, Mapping::linear, 1.0, 3.0), "IOR linear [1, 3]");
  expect_samples_at_centres(ior_axis(16, Grid::node, Mapping::f0_sqrt, 1.0, 2.5), "IOR f0-sqrt [1, 2.5]");
  // Cycles' glass: z = sqrt((ior - 1) / (ior + 1)) on 16 nodes over [1, inf), z clamped to [1e-4, 0.99].
  Axis cycles = ior_axis(16, Grid::node, Mapping::f0_sqrt, 1.0, INFINITY);
  cycles.min_x = 1e-4, cycles.max_x = 0.99;
  expect_samples_at_centres(cycles, "Cycles' IOR axis");
  const AxisLookup l = axis_lookup(cycles);
  // ior = 1.5: z = sqrt(0.5 / 2.5) = 0.4472..., between nodes 6 and 7.
  EXPECT_NEAR(texture_coordinate(l, 1.5), (std::sqrt(0.2) * 15 + 0.5) / 16, 1e-12);
  EXPECT_NEAR(texture_coordinate(l, 0.5), 0.5 / 16, 1e-15) << "an IOR below the range reads the first slice";
  EXPECT_NEAR(texture_coordinate(l, 1e30), 15.5 / 16, 1e-12) << "an IOR past the clamp reads the last slice";
  expect_samples_at_centres(Axis{"F0", "F0", Mapping::linear, Grid::texel_center, 32}, "F0");
  EXPECT_EQ(axis_lookup(Axis{"F0", "F0", Mapping::linear, Grid::texel_center, 32}).argument, ShaderArgument::f0);
}

TEST(ShaderLookup, ArgumentsAreClampedToTheAxis) {
  const AxisLookup mu = axis_lookup(mu_axis(8, Grid::texel_center));
  EXPECT_EQ(axis_coordinate(mu, -0.5), 0.0);
  EXPECT_EQ(axis_coordinate(mu, 1.5), 1.0);
  const AxisLookup ior = axis_lookup(ior_axis(8, Grid::texel_center, Mapping::linear, 1.0, 3.0));
  EXPECT_EQ(axis_coordinate(ior, 5.0), 1.0);
  EXPECT_EQ(axis_coordinate(ior, 2.0), 0.5);
}

/// A table of the given kind, axes and channel names (values are irrelevant to the code).
Table code_table(const std::string& kind, std::vector<Axis> axes, std::vector<std::string> channels) {
  std::vector<Channel> cs;
  for (const std::string& c : channels) cs.push_back({c, "the " + c + " channel"});
  return make_table("t", kind, std::move(axes), cs);
}

bool has_function(const Table& t, ShaderDialect d, const std::string& name) {
  for (const ShaderFunction& f : shader_functions(t, d)) {
    if (f.name == name) return true;
  }
  return false;
}

TEST(ShaderText, LookupSignatureFollowsTheContract) {
  const Table dfg = code_table("dfg", {mu_axis(8, Grid::texel_center), roughness_axis(8, Grid::texel_center, Mapping::squared)}, {"A", "B"});
  const std::string glsl = shader_code(dfg, ShaderDialect::glsl);
  EXPECT_NE(glsl.find("vec2 t_lookup(sampler2D tex, float NoV, float roughness) {"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("textureLod(tex, uv, 0.0).rg"), std::string::npos);
  EXPECT_EQ(glsl.find("\n#version"), std::string::npos) << "the includer states the version";
  EXPECT_EQ(glsl.find("\nprecision "), std::string::npos) << "and the precision";
  const std::string hlsl = shader_code(dfg, ShaderDialect::hlsl);
  EXPECT_NE(hlsl.find("float2 t_lookup(Texture2D<float2> tex, SamplerState s, float NoV, float roughness) {"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("tex.SampleLevel(s, uv, 0)"), std::string::npos);
  EXPECT_EQ(glsl, shader_code(dfg, ShaderDialect::glsl)) << "the same table must give the same text";
}

TEST(ShaderText, TransposedTablesTakeNoVFirstAndPutRoughnessOnX) {
  const Table cycles = code_table("energy", {roughness_axis(32, Grid::node, Mapping::squared), mu_axis(32, Grid::node)}, {"E"});
  const std::string glsl = shader_code(cycles, ShaderDialect::glsl);
  EXPECT_NE(glsl.find("float t_lookup(sampler2D tex, float NoV, float roughness)"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("float x = clamp(roughness, 0.0, 1.0);"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("float y = clamp(NoV, 0.0, 1.0);"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("uv.x = (x * 31.0 + 0.5) / 32.0;"), std::string::npos) << glsl;
}

TEST(ShaderText, OneAndThreeDimensionalTables) {
  const Table eavg = code_table("eavg", {roughness_axis(32, Grid::texel_center, Mapping::squared)}, {"E_avg"});
  const std::string glsl = shader_code(eavg, ShaderDialect::glsl);
  EXPECT_NE(glsl.find("float t_lookup(sampler2D tex, float roughness)"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("uv.y = 0.5;"), std::string::npos);
  EXPECT_NE(glsl.find("ktx2_1d = \"2d\""), std::string::npos);
  const Table glass = code_table("glass", {mu_axis(4, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared),
                                           ior_axis(4, Grid::texel_center, Mapping::linear, 1, 2)},
                                 {"E_R", "E_T", "E"});
  EXPECT_NE(shader_code(glass, ShaderDialect::glsl).find("vec3 t_lookup(sampler3D tex, float NoV, float roughness, float ior)"), std::string::npos);
  EXPECT_NE(shader_code(glass, ShaderDialect::hlsl).find("float3 t_lookup(Texture3D<float3> tex, SamplerState s, float NoV, float roughness, float ior)"),
            std::string::npos);
  const Table schlick = code_table("favg", {Axis{"F0", "F0", Mapping::linear, Grid::texel_center, 8}}, {"F_avg"});
  EXPECT_NE(shader_code(schlick, ShaderDialect::glsl).find("float t_lookup(sampler2D tex, float f0)"), std::string::npos);
}

TEST(ShaderText, ApplyFunctionsFollowTheChannels) {
  const std::vector<Axis> axes{mu_axis(8, Grid::texel_center), roughness_axis(8, Grid::texel_center, Mapping::squared)};
  const ShaderDialect glsl = ShaderDialect::glsl;
  const Table ab = code_table("dfg", axes, {"A", "B"});
  for (const char* f : {"t_specular_albedo", "t_multiscatter_specular", "t_energy_compensation", "t_kulla_conty_fms"}) {
    EXPECT_TRUE(has_function(ab, glsl, f)) << f;
  }
  // Filament's texture: (B, E, cloth) from three sources, named as combine.cpp names them.
  Table filament = code_table("combined", axes, {"B", "E", "cloth"});
  filament.attributes = {{"source.B", "channel B of kind dfg (layout filament), method auto:fine"},
                         {"source.E", "channel E of kind dfg (layout filament), method auto:fine"},
                         {"source.cloth", "channel E of kind sheen (distribution charlie, visibility ashikhmin), method auto:fine"}};
  const std::string code = shader_code(filament, glsl);
  EXPECT_NE(code.find("return mix(vec3(texel.x), vec3(texel.y), f0);"), std::string::npos) << code;
  EXPECT_NE(code.find("return 1.0 + f0 * (1.0 / texel.y - 1.0);"), std::string::npos) << code;
  EXPECT_NE(code.find("max(max(sheen_color.r, sheen_color.g), sheen_color.b) * texel.z"), std::string::npos) << code;
  EXPECT_NE(shader_code(filament, ShaderDialect::hlsl).find("lerp(((float3)(texel.x)), ((float3)(texel.y)), f0)"), std::string::npos);
  const Table g1 = code_table("g1", axes, {"Lambda", "G1"});
  EXPECT_NE(shader_code(g1, glsl).find("return 1.0 / (1.0 + texel_v.x + texel_l.x);"), std::string::npos);
  const Table energy = code_table("energy", axes, {"E"});
  EXPECT_NE(shader_code(energy, glsl).find("(1.0 - texel_o) * (1.0 - texel_i)"), std::string::npos) << shader_code(energy, glsl);
  EXPECT_FALSE(has_function(energy, glsl, "t_specular_albedo")) << "E alone is no split sum";
}

TEST(ShaderText, StatesTheLookupErrorWhenMeasured) {
  Table t = code_table("dfg", {mu_axis(8, Grid::texel_center), roughness_axis(8, Grid::texel_center, Mapping::squared)}, {"A", "B"});
  EXPECT_EQ(shader_code(t, ShaderDialect::glsl).find("this lookup within"), std::string::npos);
  t.lookup_error = 3.25e-5;
  t.attributes.push_back({"lookup_error_everywhere", "0.0125"});
  const std::string code = shader_code(t, ShaderDialect::glsl);
  EXPECT_NE(code.find("this lookup within 3.25e-05 of the truth where the sampler interpolates (grazing NoV excepted),\n"
                      "//   0.0125 everywhere"), std::string::npos) << code;
}

TEST(ShaderText, IdentifiersAreValidInBothDialects) {
  EXPECT_EQ(shader_identifier("lut-ggx.v2"), "lut_ggx_v2");
  EXPECT_EQ(shader_identifier("1dfg"), "t_1dfg");
  EXPECT_EQ(shader_identifier("a__b"), "a_b");
  EXPECT_EQ(shader_identifier("gl_dfg"), "t_gl_dfg");
  EXPECT_EQ(shader_identifier("dfg_"), "dfg");
  EXPECT_EQ(shader_identifier("-"), "t");
  EXPECT_EQ(shader_identifier("PreIntegratedGF"), "PreIntegratedGF");
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ShaderFiles, RecipesWriteThemAndCheckComparesTheirBytes) {
  const Recipe r = parse_recipe("[[table]]\nname = \"lut\"\nkind = \"dfg\"\nsize = [4, 4]\nformats = [\"glsl\", \"hlsl\"]\n", "r.toml");
  const TableOutput& spec = output_of(r.tables.at(0));
  ASSERT_EQ(spec.formats, (std::vector<Format>{Format::glsl, Format::hlsl}));
  Table t = code_table("dfg", {mu_axis(4, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared)}, {"A", "B"});
  t.name = spec.name;
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "shader_files";
  std::filesystem::remove_all(dir);
  const std::vector<std::string> written = write_table(t, spec, dir.string());
  ASSERT_EQ(written, (std::vector<std::string>{(dir / "lut.glsl").string(), (dir / "lut.hlsl").string()}));
  EXPECT_EQ(file_text(dir / "lut.glsl"), shader_code(t, ShaderDialect::glsl));
  EXPECT_EQ(file_text(dir / "lut.hlsl"), shader_code(t, ShaderDialect::hlsl));
  PathDiff same;
  check_table(t, spec, dir.string(), {}, {}, same);
  ASSERT_EQ(same.tables.size(), 2u);
  EXPECT_TRUE(same.equal());
  // One byte changed in the golden copy: the check names the file and the byte.
  std::string golden = file_text(dir / "lut.hlsl");
  golden[100] ^= 1;
  std::ofstream(dir / "lut.hlsl", std::ios::binary) << golden;
  PathDiff changed;
  check_table(t, spec, dir.string(), {}, {}, changed);
  EXPECT_FALSE(changed.equal());
  ASSERT_EQ(changed.tables.at(1).mismatches.size(), 1u);
  EXPECT_NE(changed.tables[1].mismatches[0].find("shader code bytes"), std::string::npos) << changed.tables[1].mismatches[0];
  EXPECT_NE(changed.tables[1].mismatches[0].find("first difference at byte 100"), std::string::npos) << changed.tables[1].mismatches[0];
  EXPECT_TRUE(changed.tables.at(0).mismatches.empty());
}

}  // namespace
}  // namespace brdfbake
