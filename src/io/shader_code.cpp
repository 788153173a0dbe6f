// SPDX-License-Identifier: MIT
#include "io/shader_code.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "io/shader_dialect.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/version.h"

namespace brdfbake {

// ---- the dialects ------------------------------------------------------------------------------

std::string Dialect::vec(int n) const {
  if (n == 1) return "float";
  return (which == ShaderDialect::glsl ? "vec" : "float") + std::to_string(n);
}

std::string Dialect::splat(int n, const std::string& e) const {
  if (n == 1) return e;
  return which == ShaderDialect::glsl ? vec(n) + "(" + e + ")" : "((" + vec(n) + ")(" + e + "))";
}

const Dialect& dialect_of(ShaderDialect d) {
  static const Dialect glsl{ShaderDialect::glsl}, hlsl{ShaderDialect::hlsl};
  return d == ShaderDialect::glsl ? glsl : hlsl;
}

std::string literal(double v) {
  if (!std::isfinite(v)) throw InternalError("shader code: the constant " + format_number(v) + " is not finite");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string shader_identifier(const std::string& table_name) {
  std::string id;
  for (char c : table_name) {
    const char k = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (k != '_' || id.empty() || id.back() != '_') id += k;
  }
  while (!id.empty() && id.back() == '_') id.pop_back();  // NAME_lookup: no "__"
  if (id.empty()) return "t";
  if (std::isdigit(static_cast<unsigned char>(id[0])) || id.rfind("gl_", 0) == 0) id = "t_" + id;
  return id;
}

// ---- one axis: the argument to the texture coordinate -------------------------------------------

namespace {

ShaderArgument argument_of(const Axis& a) {
  if (a.parameter == "mu") return ShaderArgument::NoV;
  if (a.parameter == "alpha") return ShaderArgument::roughness;
  if (a.parameter == "F0") return ShaderArgument::f0;
  if (a.parameter == "eta" || a.parameter == "IOR") return ShaderArgument::ior;
  throw InternalError("shader code: no lookup argument for an axis over '" + a.parameter + "'");
}

const char* argument_name(ShaderArgument a) {
  switch (a) {
    case ShaderArgument::NoV: return "NoV";
    case ShaderArgument::roughness: return "roughness";
    case ShaderArgument::ior: return "ior";
    case ShaderArgument::f0: return "f0";
  }
  return "";
}

/// The shader's g of the axis mapping (axis.h: g(lo) + (g(hi) - g(lo)) x = g(p)), at p.
double g(Mapping m, double p) {
  if (m == Mapping::squared) return std::sqrt(p);
  if (m == Mapping::f0_sqrt) return std::isinf(p) ? 1.0 : std::sqrt((p - 1) / (p + 1));  // F0(inf)^(1/4) = 1
  return p;
}

/// The argument that stands for parameter p: r = sqrt(alpha) for roughness, p itself otherwise.
double argument_at(ShaderArgument a, double p) { return a == ShaderArgument::roughness ? std::sqrt(p) : p; }

/// The axis coordinate of an argument is the argument itself (perceptual r on an r axis), or g
/// of the parameter without a range to remove: the code prints neither "- 0" nor "* 1".
bool coordinate_is_argument(const AxisLookup& l) {
  return l.g_lo == 0 && l.g_scale == 1 && (l.argument == ShaderArgument::roughness ? l.mapping == Mapping::squared : l.mapping == Mapping::linear);
}
bool unit_range(const AxisLookup& l) { return l.g_lo == 0 && l.g_scale == 1; }

/// The plain (unflipped) coordinate of sample i before any clamp: the inverse of the grid line.
double regular_coordinate(const AxisLookup& l, int i) { return (i + 0.5 - l.grid_offset) / l.grid_scale; }

/// The pieces for samples whose x the axis clamps (samples are computed at coordinate(i), the
/// plain grid's clamped): below the first unclamped sample from (min_x, last low sample) and
/// above the last one to (max_x, first high sample), each straight to its unclamped neighbour.
void clamped_pieces(AxisLookup& l, const Axis& a) {
  Axis plain = a;
  plain.flipped = false;
  int last_low = -1, first_high = l.size;
  for (int i = 0; i < l.size; ++i) {
    if (regular_coordinate(l, i) < a.min_x) last_low = i;
    if (regular_coordinate(l, i) > a.max_x && first_high == l.size) first_high = i;
  }
  if (last_low >= 0 && last_low + 1 < l.size) {
    l.has_low = true;
    l.low = {a.min_x, last_low + 0.5, 1 / (plain.coordinate(last_low + 1) - a.min_x)};
  }
  if (first_high < l.size && first_high > 0) {
    const double from = plain.coordinate(first_high - 1);
    l.has_high = true;
    l.high = {from, first_high - 0.5, 1 / (a.max_x - from)};
  }
}

double piece(const TexelPiece& p, double x, int size) { return (p.at + (x - p.from) * p.slope) / size; }

}  // namespace

AxisLookup axis_lookup(const Axis& a) {
  AxisLookup l;
  l.argument = argument_of(a);
  l.argument_lo = argument_at(l.argument, a.lo), l.argument_hi = argument_at(l.argument, a.hi);
  l.mapping = a.mapping;
  l.g_lo = g(a.mapping, a.lo);
  l.g_scale = 1 / (g(a.mapping, a.hi) - l.g_lo);
  l.min_x = a.min_x, l.max_x = a.max_x;
  l.size = a.size;
  const bool centres = a.grid == Grid::texel_center;
  l.grid_scale = centres ? a.size : a.size - 1;
  l.grid_offset = (centres ? 0.0 : 0.5) - a.shift;
  clamped_pieces(l, a);
  l.flipped = a.flipped;
  return l;
}

double axis_coordinate(const AxisLookup& l, double v) {
  v = std::max(v, l.argument_lo);
  if (std::isfinite(l.argument_hi)) v = std::min(v, l.argument_hi);
  if (!coordinate_is_argument(l)) {
    const double p = l.argument == ShaderArgument::roughness ? v * v : v;  // alpha = r^2
    const double gp = l.argument == ShaderArgument::roughness && l.mapping == Mapping::squared ? v : g(l.mapping, p);
    v = unit_range(l) ? gp : (gp - l.g_lo) * l.g_scale;
  }
  return std::clamp(v, l.min_x, l.max_x);
}

double texture_coordinate(const AxisLookup& l, double v) {
  const double x = axis_coordinate(l, v);
  double p = (x * l.grid_scale + l.grid_offset) / l.size;
  if (l.has_low) p = std::min(p, piece(l.low, x, l.size));
  if (l.has_high) p = std::max(p, piece(l.high, x, l.size));
  return l.flipped ? 1 - p : p;
}

// ---- the lookup function --------------------------------------------------------------------------

namespace {

/// "x" for the value of the axis coordinate variable `x` as g of the parameter, printed.
std::string g_text(const AxisLookup& l, const std::string& x) {
  const std::string p = l.argument == ShaderArgument::roughness ? x + " * " + x : x;
  if (l.argument == ShaderArgument::roughness && l.mapping == Mapping::squared) return x;  // sqrt(r * r) = r
  switch (l.mapping) {
    case Mapping::linear: return p;
    case Mapping::squared: return "sqrt(" + p + ")";
    case Mapping::f0_sqrt: return "sqrt((" + p + " - 1.0) / (" + p + " + 1.0))";
  }
  return p;
}

/// The statements that compute the axis coordinate `x` (named by the axis letter) of the argument.
std::string coordinate_statements(const AxisLookup& l, const Axis& a, const std::string& x) {
  const std::string arg = argument_name(l.argument);
  const std::string clamped = std::isfinite(l.argument_hi)
                                  ? "clamp(" + arg + ", " + literal(l.argument_lo) + ", " + literal(l.argument_hi) + ")"
                                  : "max(" + arg + ", " + literal(l.argument_lo) + ")";
  std::string s = "  float " + x + " = " + clamped + ";  // " + arg + " within the axis range\n";
  if (!coordinate_is_argument(l)) {
    const std::string gx = g_text(l, x);
    s += "  " + x + " = " + (unit_range(l) ? gx : "(" + gx + " - " + literal(l.g_lo) + ") * " + literal(l.g_scale)) +
         ";  // the axis coordinate: " + a.mapping_text() + "\n";
  }
  if (l.min_x != 0 || l.max_x != 1) {
    s += "  " + x + " = clamp(" + x + ", " + literal(l.min_x) + ", " + literal(l.max_x) + ");  // the samples were computed with x clamped to this range\n";
  }
  return s;
}

std::string piece_text(const TexelPiece& p, const std::string& x, int size) {
  return std::string("(") + literal(p.at) + " + (" + x + " - " + literal(p.from) + ") * " + literal(p.slope) + ") / " + literal(size);
}

/// The statements that set uv.<x> from the axis coordinate x: the grid, the clamped samples, the flip.
std::string texel_statements(const AxisLookup& l, const std::string& x) {
  const std::string u = "uv." + x;
  std::string s;
  if (l.grid_scale == l.size && l.grid_offset == 0) {
    s = "  " + u + " = " + x + ";  // texel centres: sample i is at its texel centre (i + 0.5) / " + std::to_string(l.size) + "\n";
  } else {
    s = "  " + u + " = (" + x + " * " + literal(l.grid_scale) + " + " + literal(l.grid_offset) + ") / " + literal(l.size) +
        ";  // sample i onto its texel centre (i + 0.5) / " + std::to_string(l.size) + "\n";
  }
  if (l.has_low) s += "  " + u + " = min(" + u + ", " + piece_text(l.low, x, l.size) + ");  // samples computed at the clamp: a straight piece from it to the first unclamped one\n";
  if (l.has_high) s += "  " + u + " = max(" + u + ", " + piece_text(l.high, x, l.size) + ");  // samples computed at the clamp: a straight piece from the last unclamped one to it\n";
  if (l.flipped) s += "  " + u + " = 1.0 - " + u + ";  // the file stores this axis in reverse\n";
  return s;
}

/// The lookup's arguments in the contract's order (NoV, roughness, then ior or f0), whatever
/// the order of the axes in the file.
std::vector<ShaderArgument> arguments_of(const Table& t) {
  std::vector<ShaderArgument> args;
  for (const Axis& a : t.axes) args.push_back(argument_of(a));
  std::sort(args.begin(), args.end());
  return args;
}

std::vector<ShaderParameter> texture_parameters(const Table& t, const Dialect& d) {
  const bool volume = t.dimensions() == 3;
  if (d.which == ShaderDialect::glsl) return {{volume ? "sampler3D" : "sampler2D", "tex", 0}};
  const std::string texel = d.vec(t.channel_count());
  return {{std::string(volume ? "Texture3D<" : "Texture2D<") + texel + ">", "tex", 0}, {"SamplerState", "s", 0}};
}

std::string sample_text(const Table& t, const Dialect& d) {
  if (d.which == ShaderDialect::hlsl) return "tex.SampleLevel(s, uv, 0)";
  const int n = t.channel_count();
  return "textureLod(tex, uv, 0.0)" + (n == 4 ? std::string() : "." + std::string("rgba").substr(0, n));
}

std::string lookup_comment(const Table& t) {
  std::string args;
  for (ShaderArgument a : arguments_of(t)) args += std::string(args.empty() ? "" : ", ") + argument_name(a);
  return "// The table at (" + args + "): NoV the cosine n.v, roughness the perceptual r (alpha = r^2) whatever\n"
         "// the axis stores, ior the index of refraction (f0: the normal-incidence reflectance); each clamped to\n"
         "// the table's range. Returns the channels in the file's order.\n";
}

ShaderFunction lookup_function(const Table& t, const Dialect& d, const std::string& id) {
  ShaderFunction f;
  f.comment = lookup_comment(t);
  f.result_components = t.channel_count();
  f.result = d.vec(f.result_components);
  f.name = id + "_lookup";
  f.parameters = texture_parameters(t, d);
  for (ShaderArgument a : arguments_of(t)) f.parameters.push_back({"float", argument_name(a), 1});
  const int coordinates = std::max(2, t.dimensions());
  f.body = "  " + d.vec(coordinates) + " uv;\n";
  const char* letters = "xyz";
  for (int k = 0; k < t.dimensions(); ++k) {
    const AxisLookup l = axis_lookup(t.axes[k]);
    const std::string x(1, letters[k]);
    f.body += coordinate_statements(l, t.axes[k], x) + texel_statements(l, x);
  }
  if (t.dimensions() == 1) f.body += "  uv.y = 0.5;  // the one row of the N x 1 texture\n";
  f.body += "  return " + sample_text(t, d) + ";\n";
  return f;
}

// ---- the file -------------------------------------------------------------------------------------

std::string channel_lines(const Table& t) {
  std::string s = "// Channels, returned in this order (" + dialect_of(ShaderDialect::glsl).vec(t.channel_count()) + "):\n";
  for (int c = 0; c < t.channel_count(); ++c) {
    s += "//   ." + std::string(1, "xyzw"[c]) + " = " + t.channels[c].name + ": " + t.channels[c].meaning + "\n";
  }
  return s;
}

std::string axis_lines(const Table& t) {
  std::string s = "// Axes (texture coordinate: the parameter's mapping, where the samples are):\n";
  const char* coords = "str";
  for (int k = 0; k < t.dimensions(); ++k) {
    const Axis& a = t.axes[k];
    s += "//   " + std::string(1, coords[k]) + " = " + a.name + ": " + a.mapping_text() + ", " + a.sampling_text() +
         (a.flipped ? ", stored in reverse (texel 0 is the last sample)" : "") + "\n";
  }
  return s;
}

std::string sampler_lines(const Table& t, const Dialect& d) {
  const bool hlsl = d.which == ShaderDialect::hlsl;
  std::string s = "// Sampler: linear filtering (" + std::string(hlsl ? "MIN_MAG_LINEAR_MIP_POINT" : "LINEAR min and mag") +
                  "), clamp to edge on every axis (" + (hlsl ? "CLAMP" : "CLAMP_TO_EDGE") +
                  "),\n//   no mipmaps (the lookup reads LOD 0), no sRGB decode (the values are data: a float, half or\n"
                  "//   UNORM format, never an sRGB one).\n";
  if (t.dimensions() == 1) {
    s += "// Texture: a 1-D table uploaded as an N x 1 2-D texture (" + std::to_string(t.width()) +
         " x 1; WebGL has no 1-D textures; as KTX2: ktx2_1d = \"2d\").\n";
  }
  if (t.dimensions() == 3) s += "// Texture: a 3-D texture, one slice per sample of the third axis (KTX2 depth).\n";
  return s;
}

std::string accuracy_lines(const Table& t) {
  std::string s = "// Accuracy: values within " + format_number(t.max_error(), 3) + " of the integrals (the bake's error estimate)";
  if (t.lookup_error < 0) return s + ".\n";
  s += ";\n//   this lookup within " + format_number(t.lookup_error, 3) + " of the truth where the sampler interpolates";
  if (t.dimensions() > 1 && t.axes[0].parameter == "mu") s += " (grazing NoV excepted)";
  const std::string everywhere = t.attribute("lookup_error_everywhere");
  if (!everywhere.empty()) s += ",\n//   " + everywhere + " everywhere";
  return s + " (relative above 1; how it was measured: the table's brdfbake:lookup_error.measured).\n";
}

std::string header_comment(const Table& t, const Dialect& d) {
  const std::string ext = d.which == ShaderDialect::glsl ? ".glsl" : ".hlsl";
  return "// " + t.name + ext + ": generated by brdfbake " + version + "; do not edit.\n" + "// Table " + t.name + ", kind " +
         t.kind + ", " + t.shape_text(" x ") + ", stored as " + name(t.storage) + ".\n" + channel_lines(t) + axis_lines(t) +
         sampler_lines(t, d) + accuracy_lines(t) +
         "// Include after your #version and precision statements (GLSL ES 3.00 needs precision highp sampler3D for\n"
         "// 3-D tables); every name starts with " + shader_identifier(t.name) + "_.\n";
}

std::string function_text(const ShaderFunction& f) {
  std::string s = f.comment + f.result + " " + f.name + "(";
  for (size_t i = 0; i < f.parameters.size(); ++i) s += (i ? ", " : "") + f.parameters[i].type + " " + f.parameters[i].name;
  return s + ") {\n" + f.body + "}\n";
}

}  // namespace

std::vector<ShaderFunction> shader_functions(const Table& t, ShaderDialect which) {
  const Dialect& d = dialect_of(which);
  const std::string id = shader_identifier(t.name);
  std::vector<ShaderFunction> fs{lookup_function(t, d, id)};
  for (ShaderFunction& f : apply_functions(t, d, id)) fs.push_back(std::move(f));
  return fs;
}

std::string shader_code(const Table& t, ShaderDialect which) {
  std::string s = header_comment(t, dialect_of(which));
  for (const ShaderFunction& f : shader_functions(t, which)) s.append("\n").append(function_text(f));
  return s;
}

}  // namespace brdfbake
