// SPDX-License-Identifier: MIT
// What GLSL and HLSL spell differently in the generated code (io/shader_code.h), and the apply
// functions of io/shader_apply.cpp.
#pragma once

#include <string>
#include <vector>

#include "io/shader_code.h"

namespace brdfbake {

/// The dialect's spellings: the generator writes every function once, through these.
struct Dialect {
  ShaderDialect which;
  /// The type of n floats: float, vec2, vec3, vec4 (HLSL float2 ...).
  std::string vec(int n) const;
  /// n copies of the scalar expression e as a vector: vec3(e) (HLSL (float3)(e)).
  std::string splat(int n, const std::string& e) const;
  /// The linear interpolation function: mix (HLSL lerp).
  std::string lerp() const { return which == ShaderDialect::glsl ? "mix" : "lerp"; }
};

const Dialect& dialect_of(ShaderDialect d);

/// A float literal both dialects read as float: 9 significant digits (round-trip for float),
/// always with a '.' or an exponent ("128.0", "0.0001", "1e-12").
std::string literal(double v);

/// The apply functions for the channels of `t` (prefix `id`), whose texel type has t's channel
/// count: split sum, multiscatter, energy compensation, G2, sheen scaling, ... as the channels'
/// kinds are used; none for channels no known quantity names.
std::vector<ShaderFunction> apply_functions(const Table& t, const Dialect& d, const std::string& id);

}  // namespace brdfbake
