// SPDX-License-Identifier: MIT
#include "brdfbake/tables/table.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstdio>

namespace brdfbake {

double stored_value(double v, Precision p) {
  const float f = static_cast<float>(v);
  return p == Precision::half ? static_cast<float>(half(f)) : f;
}

double Table::max_error(int c) const {
  double m = 0;
  const int n = channel_count();
  for (size_t i = 0; i < error.size(); ++i) {
    if (c < 0 || static_cast<int>(i % n) == c) m = std::max(m, error[i]);
  }
  return m;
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
