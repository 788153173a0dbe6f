// SPDX-License-Identifier: MIT
// shader_samples OUT RECIPE...: bakes every table of each recipe small (sides at most 8, 4 for
// 3-D tables; method quadrature at the draft level: the code depends on the axes and channels,
// not on the values), writes its NAME.glsl and NAME.hlsl through the writers into
// OUT/<recipe stem>/, and beside them the wrappers compile_shaders.py compiles: NAME.es.frag
// (GLSL ES 3.00), NAME.vk.frag (GLSL 4.50 for Vulkan) and NAME.ps.hlsl (an HLSL pixel shader),
// each the generated text after the includer's #version and precision lines, with a main() that
// calls every generated function (a function nobody calls would not be compiled through); and
// NAME.json, the stored values and the sample arguments apply_functions.py runs the code on.
// Also writes, per recipe, a copy of its first 2-D table with the roughness axis flipped.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "io/shader_code.h"
#include "sample_arguments.h"

namespace fs = std::filesystem;
using namespace brdfbake;

namespace {

/// The job baked small and fast, writing only the shader formats.
void make_quick(Job& j) {
  const int most = j.size.size() == 3 ? 4 : 8;
  j.auto_size = false;
  if (j.size.empty()) j.size = {8, 8};
  for (int& n : j.size) n = std::min(n, most);
  j.method = Method::quadrature;
  j.quadrature_level = Level::draft;
}

TableJob quick(TableJob job) {
  if (Job* j = std::get_if<Job>(&job)) {
    make_quick(*j);
    j->formats = {Format::glsl, Format::hlsl};
    return job;
  }
  CombinedJob& c = std::get<CombinedJob>(job);
  for (ChannelSource& s : c.channels) make_quick(s.job);
  c.formats = {Format::glsl, Format::hlsl};
  return job;
}

/// The argument a wrapper passes for a parameter: the texture's global, or a swizzle of the input.
std::string argument(const ShaderParameter& p) {
  if (p.components == 0) return p.name;
  const char* swizzles[] = {"", "v.x", "v.xy", "v.xyz", "v"};
  return swizzles[p.components];
}

/// main()'s body: every function called, the results summed into acc.
std::string calls(const std::vector<ShaderFunction>& functions) {
  const char* into[] = {"", "acc.x", "acc.xy", "acc.xyz", "acc"};
  std::string s;
  for (const ShaderFunction& f : functions) {
    std::string args;
    for (const ShaderParameter& p : f.parameters) args += (args.empty() ? "" : ", ") + argument(p);
    s += "  " + std::string(into[f.result_components]) + " += " + f.name + "(" + args + ");\n";
  }
  return s;
}

/// The opaque parameters of the lookup (texture, HLSL's sampler) as globals.
std::vector<ShaderParameter> opaque(const std::vector<ShaderFunction>& functions) {
  std::vector<ShaderParameter> out;
  for (const ShaderParameter& p : functions.front().parameters) {
    if (p.components == 0) out.push_back(p);
  }
  return out;
}

std::string glsl_wrapper(const Table& t, bool es) {
  const std::vector<ShaderFunction> fs = shader_functions(t, ShaderDialect::glsl);
  std::string s = es ? "#version 300 es\nprecision highp float;\nprecision highp sampler3D;\n" : "#version 450\n";
  s += shader_code(t, ShaderDialect::glsl) + "\n";
  for (const ShaderParameter& p : opaque(fs)) s += std::string(es ? "" : "layout(binding = 0) ") + "uniform " + p.type + " " + p.name + ";\n";
  s += es ? "in vec4 v;\nout vec4 o;\n" : "layout(location = 0) in vec4 v;\nlayout(location = 0) out vec4 o;\n";
  return s + "void main() {\n  vec4 acc = vec4(0.0);\n" + calls(fs) + "  o = acc;\n}\n";
}

std::string hlsl_wrapper(const Table& t) {
  const std::vector<ShaderFunction> fs = shader_functions(t, ShaderDialect::hlsl);
  std::string s = shader_code(t, ShaderDialect::hlsl) + "\n";
  for (const ShaderParameter& p : opaque(fs)) {
    s += p.type + " " + p.name + " : register(" + (p.type == "SamplerState" ? "s0" : "t0") + ");\n";
  }
  return s + "float4 main(float4 v : TEXCOORD0) : SV_Target {\n  float4 acc = 0;\n" + calls(fs) + "  return acc;\n}\n";
}

/// NAME.json for apply_functions.py: the values as stored, the channel names, per axis the lookup
/// argument it takes and the argument of each stored sample.
void write_values(const Table& t, const fs::path& path) {
  nlohmann::ordered_json axes = nlohmann::json::array();
  for (const Axis& a : t.axes) {
    std::vector<double> args;
    for (int i = 0; i < a.size; ++i) args.push_back(shader_test::argument_of_sample(a, i));
    axes.push_back({{"parameter", a.parameter}, {"size", a.size}, {"arguments", args}});
  }
  std::vector<std::string> channels;
  for (const Channel& c : t.channels) channels.push_back(c.name);
  std::vector<double> stored;
  for (double v : t.values) stored.push_back(stored_value(v, t.storage));
  const nlohmann::ordered_json j{{"name", t.name}, {"kind", t.kind}, {"channels", channels}, {"axes", axes},
                                 {"distribution", t.attribute("distribution")}, {"masking", t.attribute("masking")},
                                 {"error_estimate", t.max_error()}, {"values", stored}};
  std::ofstream(path) << j.dump() << "\n";
}

void write_samples(const Table& t, const TableOutput& spec, const fs::path& dir) {
  write_table(t, spec, dir.string());
  write_values(t, dir / (spec.name + ".json"));
  std::ofstream(dir / (spec.name + ".es.frag")) << glsl_wrapper(t, true);
  std::ofstream(dir / (spec.name + ".vk.frag")) << glsl_wrapper(t, false);
  std::ofstream(dir / (spec.name + ".ps.hlsl")) << hlsl_wrapper(t);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: shader_samples OUT RECIPE...\n";
    return 2;
  }
  int tables = 0;
  for (int a = 2; a < argc; ++a) {
    const Recipe recipe = load_recipe(argv[a]);
    const fs::path dir = fs::path(argv[1]) / fs::path(argv[a]).stem();
    fs::create_directories(dir);
    bool flipped_written = false;
    for (const TableJob& job : recipe.tables) {
      const TableJob q = quick(job);
      const Table t = bake(q, {});
      write_samples(t, output_of(q), dir);
      ++tables;
      if (t.dimensions() != 2 || flipped_written || t.axes[1].parameter != "alpha") continue;
      Table f = t;  // the values are not the flipped table's: the code depends only on the axes
      f.name += "_flipped";
      f.axes[1].flipped = true;
      TableOutput spec = output_of(q);
      spec.name = f.name;
      write_samples(f, spec, dir);
      flipped_written = true, ++tables;
    }
  }
  std::cout << "wrote the shader code of " << tables << " tables and their wrappers into " << argv[1] << "\n";
  return 0;
}
