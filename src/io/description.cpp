// SPDX-License-Identifier: MIT
#include "io/description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "brdfbake/version.h"

namespace brdfbake {

std::vector<std::string> file_channel_names(int count) {
  if (count == 1) return {"Y"};
  const std::vector<std::string> rgb{"R", "G", "B"};
  if (count < 1 || count > 3) throw std::invalid_argument("tables have 1 to 3 channels");
  return {rgb.begin(), rgb.begin() + count};
}

std::vector<double> storage_error(const Table& t) {
  const Precision p = t.storage;
  const int n = t.channel_count();
  std::vector<double> worst(n, 0.0);
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i];
    worst[i % n] = std::max(worst[i % n], std::abs(stored_value(v, p) - v));
  }
  return worst;
}

std::vector<double> error_bound(const Table& t) {
  const int n = t.channel_count();
  std::vector<double> bound(n, 0.0);
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double rounding = std::abs(stored_value(t.values[i], t.storage) - t.values[i]);
    bound[i % n] = std::max(bound[i % n], t.error[i] + rounding);
  }
  return bound;
}

namespace {

/// Which end of the y axis row 0 holds.
std::string first_row_text(const Table& t) {
  const std::string lowest_row = t.axes.size() > 1 ? t.axes[1].name : std::string("value");
  const bool flipped = t.axes.size() > 1 && t.axes[1].flipped;
  return "row 0 is the first row in the file (top in image viewers) and holds the " + std::string(flipped ? "highest " : "lowest ") +
         lowest_row + (flipped ? " (flip_y: the rows in reverse)" : "");
}

/// The stored error of each channel: "error_bound.R" etc. A table read back from a file keeps the
/// file's own entries (its values are already rounded, so the rounding would read as 0).
namespace {

/// A bound in 3 significant digits, rounded up: the text must not state less than the bound.
std::string bound_text(double b) {
  if (!(b > 0) || !std::isfinite(b)) return format_number(b, 3);
  const double unit = std::pow(10.0, std::floor(std::log10(b)) - 2);
  return format_number(std::ceil(b / unit) * unit, 3);
}

}  // namespace

void add_error_bound(const Table& t, const std::vector<std::string>& names, Description& d) {
  if (!t.attribute("error_bound").empty()) return;
  const std::vector<double> bound = error_bound(t);
  d.push_back({"brdfbake:error_bound", bound_text(*std::max_element(bound.begin(), bound.end()))});
  for (int c = 0; c < t.channel_count(); ++c) d.push_back({"brdfbake:error_bound." + names[c], bound_text(bound[c])});
}

std::string axis_summary(const Axis& a, const std::string& direction) {
  return a.name + " (" + a.mapping_text() + ") at " + a.sampling_text() + ", " + direction;
}

}  // namespace

Description describe(const Table& t) {
  Description d;
  auto add = [&](const std::string& key, const std::string& value) { d.push_back({"brdfbake:" + key, value}); };
  add("version", version);
  add("table", t.name);
  add("kind", t.kind);
  const std::vector<std::string> names = file_channel_names(t.channel_count());
  std::string layout;
  for (int c = 0; c < t.channel_count(); ++c) {
    layout += (c ? ", " : "") + names[c] + " = " + t.channels[c].name;
  }
  add("channels", layout);
  for (int c = 0; c < t.channel_count(); ++c) {
    add("channel." + names[c], t.channels[c].name + ": " + t.channels[c].meaning);
  }
  const char* axis_key[3] = {"x", "y", "z"};
  const std::string direction[3] = {
      t.axes.size() == 1 ? "sample i in column i of a single row" : "sample i in column i (left to right)",
      "sample j in row j; " + first_row_text(t),
      "sample k in slice k (image k of a 3-D texture); slice 0 is the first in the file"};
  for (size_t k = 0; k < t.axes.size(); ++k) {
    const Axis& a = t.axes[k];
    const std::string key = std::string("axis.") + axis_key[k];
    add(key, axis_summary(a, direction[k]));
    add(key + ".name", a.name);
    add(key + ".parameter", a.parameter);
    add(key + ".mapping", name(a.mapping));
    add(key + ".grid", name(a.grid));
    add(key + ".size", std::to_string(a.size));
    if (a.lo != 0 || a.hi != 1) add(key + ".range", format_number(a.lo, 17) + " " + format_number(a.hi, 17));
    if (a.shift != 0) add(key + ".shift", format_number(a.shift, 17));
    if (a.min_x != 0 || a.max_x != 1) add(key + ".clamp", format_number(a.min_x, 17) + " " + format_number(a.max_x, 17));
    if (a.flipped) add(key + ".flipped", "true");
  }
  for (const auto& [k, v] : t.attributes) add(k, v);
  add("error_estimate", format_number(t.max_error(), 3));
  for (int c = 0; c < t.channel_count(); ++c) {
    add("error_estimate." + names[c], format_number(t.max_error(c), 3));
  }
  add("precision", name(t.storage));
  if (t.attribute("storage_error").empty()) {
    const std::vector<double> rounding = storage_error(t);
    add("storage_error", format_number(*std::max_element(rounding.begin(), rounding.end()), 3));
  }
  add_error_bound(t, names, d);
  return d;
}

}  // namespace brdfbake
