// SPDX-License-Identifier: MIT
// The 36 small tables the KTX2 tests write: 1, 2 or 3 channels, half, float, unorm16 or unorm8,
// 1-D, 2-D or 3-D, with odd sizes (5, 5x3, 5x3x2) and values i * 0.25 + c (texel i, channel c)
// that the float formats store exactly, so that a reader's floats must equal the table's; for
// unorm, (i * 0.25 + c) / 10 rounded to the format's k / (2^bits - 1), which it then holds exactly.
#pragma once

#include <string>
#include <vector>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake::ktx_test {

struct Sample {
  int channels;
  Precision storage;
  int dimensions;

  std::string name() const { return brdfbake::name(storage) + "_" + std::to_string(channels) + "ch_" + std::to_string(dimensions) + "d"; }
};

inline std::vector<Sample> all_samples() {
  std::vector<Sample> s;
  for (Precision p : {Precision::half, Precision::float32, Precision::unorm16, Precision::unorm8}) {
    for (int channels = 1; channels <= 3; ++channels) {
      for (int dimensions = 1; dimensions <= 3; ++dimensions) s.push_back({channels, p, dimensions});
    }
  }
  return s;
}

inline Table sample_table(const Sample& s) {
  std::vector<Axis> axes{mu_axis(5, Grid::texel_center), roughness_axis(3, Grid::texel_center, Mapping::squared),
                         Axis{"ior", "eta", Mapping::linear, Grid::node, 2}};
  axes.resize(s.dimensions);
  std::vector<Channel> channels{{"A", "scale of F0"}, {"B", "bias"}, {"E", "directional albedo"}};
  channels.resize(s.channels);
  Table t = make_table(s.name(), "dfg", axes, channels);
  for (size_t i = 0; i < t.values.size(); ++i) {
    t.values[i] = static_cast<double>(i / s.channels) * 0.25 + static_cast<double>(i % s.channels);
    if (is_unorm(s.storage)) t.values[i] = stored_value(t.values[i] / 10, s.storage);
    t.error[i] = 1e-4 * static_cast<double>(i % s.channels + 1);
  }
  t.storage = s.storage;
  t.attributes = {{"method", "test values i * 0.25 + c"},
                  {"recipe_entry", "[tables." + s.name() + "]\nkind = \"dfg\"\nformats = [\"ktx2\"]"}};
  return t;
}

}  // namespace brdfbake::ktx_test
