// SPDX-License-Identifier: MIT
// diff --heatmap FILE: a picture of |new - golden|.
#include "brdfbake/io/diff.h"

#include <algorithm>

#include "brdfbake/io/preview.h"

namespace brdfbake {

void write_diff_heatmap(const TableDiff& d, const std::string& path) {
  // Per texel: pure red if any channel is beyond tolerance, else grey rising to 0.8 with the
  // largest |difference| / absolute tolerance (black without one), so red marks the tolerance.
  Table h = make_table(d.shape.name + " difference", "diff", d.shape.axes,
                       {{"R", "red: beyond tolerance"}, {"G", "grey: |difference| / tolerance"}, {"B", "grey"}});
  const int n = d.shape.channel_count();
  for (size_t texel = 0; texel * n < d.difference.size(); ++texel) {
    double worst = 0;
    bool beyond = false;
    for (int c = 0; c < n; ++c) {
      const double tol = d.channels[c].abs_tolerance;
      beyond = beyond || d.beyond[texel * n + c];
      if (tol > 0) worst = std::max(worst, std::min(1.0, d.difference[texel * n + c] / tol));
    }
    const double grey = beyond ? 0 : 0.8 * worst;
    h.values[texel * 3] = beyond ? 1 : grey;
    h.values[texel * 3 + 1] = h.values[texel * 3 + 2] = grey;
  }
  PreviewOptions options;
  options.normalise = false;
  write_preview(h, path, options);
}

}  // namespace brdfbake
