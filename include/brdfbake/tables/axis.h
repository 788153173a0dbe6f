// SPDX-License-Identifier: MIT
// A table axis: where its samples sit on [0, 1] and which physical parameter they stand for.
#pragma once

#include <string>

#include "brdfbake/util/enum_names.h"

namespace brdfbake {

/// Where the samples of an axis of N entries sit on the unit interval.
enum class Grid {
  texel_center,  ///< x_i = (i + 0.5) / N: what a GPU sampler reads at the texel centre
  node,          ///< x_i = i / (N - 1): both ends included (Blender Cycles)
};

/// How the stored coordinate x maps to the physical parameter p over the axis range [lo, hi]:
/// g(p) = g(lo) + (g(hi) - g(lo)) x for the mapping's g.
enum class Mapping {
  linear,   ///< g(p) = p (mu = NoV; alpha itself; an IOR range)
  squared,  ///< g(p) = sqrt(p): alpha = r^2, r the perceptual roughness (or Cycles' sqrt(alpha))
  f0_sqrt,  ///< g(eta) = sqrt((eta - 1) / (eta + 1)) = F0(eta)^(1/4): Blender Cycles' IOR axis
};

struct Axis {
  std::string name;       ///< the coordinate as users know it: "NoV", "roughness"
  std::string parameter;  ///< the physical parameter: "mu" (= n.v) or "alpha" (GGX width)
  Mapping mapping = Mapping::linear;
  Grid grid = Grid::texel_center;
  int size = 0;
  double lo = 0, hi = 1;  ///< the parameter at x = 0 and x = 1
  /// Engine conventions that move the samples: `shift` texels added to every coordinate
  /// (Filament's shipped DFG rows, computed one texel rougher), then x clamped to [min_x, max_x]
  /// (Blender Cycles clamps mu >= 1e-4 and its IOR coordinate to [1e-4, 0.99]).
  double shift = 0;
  double min_x = 0, max_x = 1;
  /// The file stores the axis in reverse: stored sample i is the plain grid's sample size-1-i, so
  /// with flip_y = true row 0 holds the highest roughness. The texture coordinate t (0 at the first
  /// stored texel, 1 at the last) relates to the axis coordinate x by t = flipped ? 1 - x : x.
  bool flipped = false;

  /// The coordinate x of stored sample i, in [0, 1].
  double coordinate(int i) const;
  /// The physical parameter at stored sample i.
  double parameter_at(int i) const;
  /// The texture coordinate t of axis coordinate x (and back: the map is its own inverse).
  double texture_coordinate(double x) const { return flipped ? 1 - x : x; }
  /// The physical parameter at coordinate x.
  double parameter_of(double x) const;
  /// The mapping written out, e.g. "alpha = r^2" or "mu = NoV".
  std::string mapping_text() const;
  /// The sampling written out, e.g. "texel centres (i + 0.5) / 128", with any shift, clamp and flip.
  std::string sampling_text() const;
  /// True if the axis samples the plain grid: no shift, no clamp.
  bool plain() const { return shift == 0 && min_x == 0 && max_x == 1; }

  friend bool operator==(const Axis&, const Axis&) = default;
};

inline constexpr EnumNames grid_names{std::pair{Grid::texel_center, std::string_view("texel-center")},
                                      std::pair{Grid::node, std::string_view("node")}};
inline constexpr EnumNames mapping_names{std::pair{Mapping::linear, std::string_view("linear")},
                                         std::pair{Mapping::squared, std::string_view("squared")},
                                         std::pair{Mapping::f0_sqrt, std::string_view("f0-sqrt")}};

inline std::string name(Grid g) { return std::string(grid_names(g)); }
inline std::string name(Mapping m) { return std::string(mapping_names(m)); }
/// The mapping of name(m); "linear" for anything else.
Mapping mapping_named(const std::string& s);

/// The x axis of a 2-D table: mu = NoV, linear.
Axis mu_axis(int size, Grid grid);
/// A roughness axis: perceptual r (alpha = r^2) or alpha itself.
Axis roughness_axis(int size, Grid grid, Mapping mapping);
/// An IOR axis over [lo, hi], linear in eta or in sqrt((eta - 1) / (eta + 1)).
Axis ior_axis(int size, Grid grid, Mapping mapping, double lo, double hi);

}  // namespace brdfbake
