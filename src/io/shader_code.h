// SPDX-License-Identifier: MIT
// Formats glsl and hlsl: NAME.glsl / NAME.hlsl, the code that reads a table as its file stores it.
// NAME_lookup(texture, physical arguments) undoes every convention of the table's axes (alpha or
// perceptual roughness, the sqrt and f0-sqrt mappings, node grids, flips, transposition, clamps and
// shifts); apply functions use the channels as their kind is meant to be used, each citing its
// source. One generator writes both dialects: they differ only in type names, the texture
// parameters and the sampling call (Dialect in shader_code.cpp).
#pragma once

#include <string>
#include <vector>

#include "brdfbake/tables/table.h"

namespace brdfbake {

enum class ShaderDialect { glsl, hlsl };

/// The physical argument a lookup takes for an axis, by the axis' parameter: NoV for mu, the
/// perceptual roughness r for alpha (whatever the axis stores), the IOR for eta (or IOR when
/// leaving), F0 for an favg Schlick axis.
enum class ShaderArgument { NoV, roughness, ior, f0 };

/// One straight piece of the texture coordinate p (before a flip) as a function of the axis
/// coordinate x: p = (at + (x - from) * slope) / size.
struct TexelPiece {
  double from = 0, at = 0, slope = 0;
};

/// How a lookup turns its argument into the texture coordinate of one axis: the arithmetic the
/// generated code prints, term by term, and texture_coordinate() evaluates.
struct AxisLookup {
  ShaderArgument argument = ShaderArgument::NoV;
  double argument_lo = 0, argument_hi = 1;  ///< the argument is clamped to these first (hi may be inf)
  Mapping mapping = Mapping::linear;        ///< x = (g(p) - g_lo) * g_scale, p = the parameter
  double g_lo = 0, g_scale = 1;
  double min_x = 0, max_x = 1;  ///< then x is clamped to the axis' [min_x, max_x]
  int size = 0;
  /// The plain grid: p = (x * grid_scale + grid_offset) / size (texel centres: N and -shift;
  /// nodes: N - 1 and 0.5 - shift), so that sample i lands on its texel centre (i + 0.5) / N.
  double grid_scale = 0, grid_offset = 0;
  /// Samples computed at a clamped x (min_mu, ior_clamp, compat_shipped's last row): p = min(p,
  /// low) below the first unclamped sample, max(p, high) above the last, so that they too land
  /// on their centres.
  bool has_low = false, has_high = false;
  TexelPiece low, high;
  bool flipped = false;  ///< t = 1 - p (Axis::flipped: the file stores the axis in reverse)
};

/// The lookup of axis `a` (InternalError for an axis whose parameter no lookup argument names).
AxisLookup axis_lookup(const Axis& a);

/// The axis coordinate x of argument value `v`, clamped, as the generated code computes it.
double axis_coordinate(const AxisLookup& l, double v);

/// The texture coordinate t (0 at the first stored texel's edge, 1 at the last's) of argument
/// value `v`, as the generated code computes it.
double texture_coordinate(const AxisLookup& l, double v);

/// The name a table's functions start with: its name with every character but letters, digits
/// and '_' as '_', runs of '_' as one and none at the end (GLSL reserves "__"), "t_" before a digit
/// or "gl_" ("t" for a name of none of those).
std::string shader_identifier(const std::string& table_name);

/// A parameter of a generated function. `components` is 1..4 for float..vec4 values (a table's
/// texel type among them), 0 for the texture (and HLSL's SamplerState).
struct ShaderParameter {
  std::string type;  ///< as the dialect spells it: "vec3", "Texture2D<float2>", ...
  std::string name;
  int components = 1;
};

/// A generated function: its comment, signature and body, in one dialect.
struct ShaderFunction {
  std::string comment;  ///< "// ..." lines
  std::string result;   ///< the return type
  std::string name;
  std::vector<ShaderParameter> parameters;
  int result_components = 1;
  std::string body;  ///< the statements, indented, one per line
};

/// The functions of the file for `t`: NAME_lookup first, then the apply functions its channels serve.
std::vector<ShaderFunction> shader_functions(const Table& t, ShaderDialect d);

/// The text of NAME.glsl or NAME.hlsl: the header comment (table, channels, axes, sampler state,
/// accuracy) and the functions. No #version line and no precision statements: the includer
/// supplies them. Deterministic: the same table gives the same bytes.
std::string shader_code(const Table& t, ShaderDialect d);

}  // namespace brdfbake
