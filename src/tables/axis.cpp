// SPDX-License-Identifier: MIT
#include "brdfbake/tables/axis.h"

#include <algorithm>
#include <cmath>

#include "brdfbake/tables/table.h"

namespace brdfbake {

namespace {

/// The coordinate of sample i with the shift, before the clamp.
double shifted_coordinate(const Axis& a, int i) {
  return a.grid == Grid::texel_center ? (i + 0.5 + a.shift) / a.size : (i + a.shift) / (a.size - 1);
}

}  // namespace

double Axis::coordinate(int i) const {
  const double x = shifted_coordinate(*this, flipped ? size - 1 - i : i);
  return plain() ? x : std::clamp(x, min_x, max_x);
}

namespace {

/// g of the mapping (axis.h) and its inverse.
double forward(Mapping m, double p) {
  switch (m) {
    case Mapping::linear: return p;
    case Mapping::squared: return std::sqrt(p);
    case Mapping::f0_sqrt: return std::isinf(p) ? 1.0 : std::sqrt((p - 1) / (p + 1));  // eta = inf: F0 = 1
  }
  return p;
}
double inverse(Mapping m, double g) {
  switch (m) {
    case Mapping::linear: return g;
    case Mapping::squared: return g * g;
    case Mapping::f0_sqrt: return (1 + g * g) / (1 - g * g);
  }
  return g;
}

}  // namespace

double Axis::parameter_of(double x) const {
  if (lo == 0 && hi == 1 && mapping != Mapping::f0_sqrt) return mapping == Mapping::squared ? x * x : x;  // exact
  const double a = forward(mapping, lo), b = forward(mapping, hi);
  return inverse(mapping, a + (b - a) * x);
}

double Axis::parameter_at(int i) const { return parameter_of(coordinate(i)); }

std::string Axis::mapping_text() const {
  const std::string symbol = name == "roughness" ? "r" : name;
  const bool unit = lo == 0 && hi == 1;
  const std::string range = format_number(lo) + " + (" + format_number(hi) + " - " + format_number(lo) + ") x";
  switch (mapping) {
    case Mapping::linear: return unit ? parameter + " = " + symbol : parameter + " = " + range;
    case Mapping::squared: return parameter + " = " + symbol + "^2" + (unit ? "" : ", " + symbol + " = sqrt(" + range + ")");
    case Mapping::f0_sqrt:
      return "sqrt((" + parameter + " - 1) / (" + parameter + " + 1)) = g(" + format_number(lo) + ") + (g(" +
             format_number(hi) + ") - g(" + format_number(lo) + ")) x";
  }
  return parameter;
}

std::string Axis::sampling_text() const {
  const std::string n = std::to_string(size);
  std::string s = grid == Grid::texel_center ? "texel centres (i + 0.5) / " + n : "nodes i / " + std::to_string(size - 1);
  if (shift != 0) {
    const std::string at = grid == Grid::texel_center ? "(i + " + format_number(0.5 + shift) + ") / " + n
                                                      : "(i + " + format_number(shift) + ") / " + std::to_string(size - 1);
    s += ", but computed at x = " + at + " (shifted " + format_number(shift) + " texel, as Filament's shipped table)";
    // The shifted coordinates past the end are clamped to it (cmgen saturates them): say which.
    int past = 0;
    for (int i = 0; i < size; ++i) past += shifted_coordinate(*this, i) > max_x;
    if (past == 1) s += ", the last sample (i = " + std::to_string(size - 1) + ") clamped to x = " + format_number(max_x);
    if (past > 1) {
      s += ", the last " + std::to_string(past) + " samples (i >= " + std::to_string(size - past) + ") clamped to x = " + format_number(max_x);
    }
  }
  if (min_x != 0 || max_x != 1) s += ", x clamped to [" + format_number(min_x) + ", " + format_number(max_x) + "]";
  if (flipped) s += "; stored in reverse (flip_y): stored sample i is sample " + std::to_string(size - 1) + " - i, at t = 1 - x";
  return s;
}

Mapping mapping_named(const std::string& s) { return mapping_names.parse(s).value_or(Mapping::linear); }

Axis mu_axis(int size, Grid grid) { return Axis{"NoV", "mu", Mapping::linear, grid, size}; }

Axis roughness_axis(int size, Grid grid, Mapping mapping) {
  return Axis{"roughness", "alpha", mapping, grid, size};
}

Axis ior_axis(int size, Grid grid, Mapping mapping, double lo, double hi) {
  return Axis{"IOR", "eta", mapping, grid, size, lo, hi};
}

}  // namespace brdfbake
