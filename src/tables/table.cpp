// SPDX-License-Identifier: MIT
#include "brdfbake/tables/table.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brdfbake/errors.h"
#include "brdfbake/tables/job.h"

namespace brdfbake {

double stored_value(double v, Precision p) {
  if (is_unorm(p)) {
    // Vulkan's float -> unorm conversion: round(clamp(v, 0, 1) * (2^bits - 1)) (Vulkan spec,
    // "Conversion from Floating-Point to Normalized Fixed-Point"), ties away from zero as the
    // data PNG has always rounded; read back as k / (2^bits - 1).
    const double scale = unorm_scale(p);
    return static_cast<double>(std::lround(std::clamp(v, 0.0, 1.0) * scale)) / scale;
  }
  const float f = static_cast<float>(v);
  return p == Precision::half ? static_cast<float>(half(f)) : f;
}

std::string unorm_clamp_note(const Table& t) {
  if (!is_unorm(t.storage)) return "";
  size_t outside = 0;
  double excess = 0;
  const int n = t.channel_count();
  for (size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i], beyond = std::max(v - 1, -v);
    if (!(beyond > 0)) continue;
    if (!(beyond <= t.error[i])) {
      throw UserError(one_line("table '" + t.name + "': channel " + t.channels[i % n].name + " at texel (" + t.texel_label(i / n) +
                               ") is " + format_number(v) + ", outside [0, 1] by more than its error estimate " +
                               format_number(t.error[i], 3) + ": precision \"" + name(t.storage) +
                               "\" cannot store it (use \"half\" or \"float\")"));
    }
    ++outside, excess = std::max(excess, beyond);
  }
  if (outside == 0) return "";
  return std::to_string(outside) + " value" + (outside > 1 ? "s" : "") + " outside [0, 1] by at most " + format_number(excess, 3) +
         ", each within its error estimate, stored as the nearest of 0 and 1";
}

double Table::max_error(int c) const {
  double m = 0;
  const int n = channel_count();
  for (size_t i = 0; i < error.size(); ++i) {
    if (c < 0 || static_cast<int>(i % n) == c) m = std::max(m, error[i]);
  }
  return m;
}

std::string Table::shape_text(std::string_view separator) const {
  std::vector<int> sizes;
  for (const Axis& a : axes) sizes.push_back(a.size);
  return size_text(sizes, separator);
}

std::string Table::texel_label(size_t texel) const {
  std::string at = std::to_string(texel % width());
  if (dimensions() > 1) at += ", " + std::to_string(texel / width() % height());
  if (dimensions() > 2) at += ", " + std::to_string(texel / width() / height());
  return at;
}

std::string Table::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return v;
  }
  return "";
}

std::vector<size_t> transposed_order(const Table& t) {
  const int w = t.width(), h = t.height(), n = t.channel_count();
  std::vector<size_t> order;
  order.reserve(t.values.size());
  for (int z = 0; z < t.depth(); ++z) {
    for (int x = 0; x < w; ++x) {      // a row of the transposed table: one column of t
      for (int y = 0; y < h; ++y) {
        for (int c = 0; c < n; ++c) order.push_back(t.index(x, y, z, c));
      }
    }
  }
  return order;
}

Table transposed(const Table& t) {
  if (t.dimensions() < 2) return t;
  Table out = t;
  std::swap(out.axes[0], out.axes[1]);
  const std::vector<size_t> order = transposed_order(t);
  for (size_t i = 0; i < order.size(); ++i) {
    out.values[i] = t.values[order[i]];
    if (t.error.size() == t.values.size()) out.error[i] = t.error[order[i]];
  }
  return out;
}

Table make_table(std::string name, std::string kind, std::vector<Axis> axes,
                 std::vector<Channel> channels) {
  Table t;
  t.name = std::move(name);
  t.kind = std::move(kind);
  t.axes = std::move(axes);
  t.channels = std::move(channels);
  const size_t n = static_cast<size_t>(t.width()) * t.height() * t.depth() * t.channel_count();
  t.values.assign(n, 0.0);
  t.error.assign(n, 0.0);
  return t;
}

}  // namespace brdfbake
