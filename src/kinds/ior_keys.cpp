// SPDX-License-Identifier: MIT
#include "kinds/ior_keys.h"

#include <cmath>

namespace brdfbake {

namespace {

inline constexpr EnumNames ior_mapping_names{std::pair{Mapping::linear, std::string_view("linear")},
                                             std::pair{Mapping::f0_sqrt, std::string_view("f0-sqrt")}};

/// ior_clamp = [lo, hi]: the IOR coordinate x clamped to [lo, hi] within [0, 1] (Cycles: [1e-4, 0.99]).
void read_clamp(KeySource& keys, Axis& ior) {
  const std::string form = keys.key_in("ior_clamp") + " must be [lo, hi], two numbers with 0 <= lo < hi <= 1";
  const auto clamp = keys.number_pair("ior_clamp", form);
  if (!clamp) return;
  const auto [lo, hi] = *clamp;
  if (!(lo >= 0 && lo < hi && hi <= 1)) keys.fail("ior_clamp", form);
  ior.min_x = lo, ior.max_x = hi;
}

void read_range(KeySource& keys, Axis& ior, bool at_least_one) {
  const bool f0_sqrt = ior.mapping == Mapping::f0_sqrt;
  const std::string form = keys.key_in("ior") + " must be [lo, hi], two finite numbers with 0 < lo < hi" +
                           (f0_sqrt ? " (hi = inf with ior_clamp)" : "");
  const auto range = keys.number_pair("ior", form);
  if (!range) return;
  const auto [lo, hi] = *range;
  // f0-sqrt covers [1, inf) in x in [0, 1] (Cycles): an infinite end needs the clamp below 1.
  const bool open_end = f0_sqrt && std::isinf(hi) && hi > 0 && ior.max_x < 1;
  if (!std::isfinite(lo) || !(std::isfinite(hi) || open_end) || !(lo > 0) || !(lo < hi)) keys.fail("ior", form);
  if ((at_least_one || f0_sqrt) && lo < 1) {
    keys.fail("ior", keys.key_in("ior") + " starts at " + format_number(lo) +
                         (at_least_one ? ": glass IORs are >= 1 (side = \"leave\" gives eta = 1 / IOR)"
                                       : ": the f0-sqrt mapping needs IOR >= 1"));
  }
  ior.lo = lo, ior.hi = hi;
}

}  // namespace

void read_ior_axis(KeySource& keys, Job& job, bool at_least_one) {
  job.ior.grid = job.grid;
  job.ior.mapping = keys.choice("ior_mapping", ior_mapping_names, Mapping::linear);
  read_clamp(keys, job.ior);
  read_range(keys, job.ior, at_least_one);
}

}  // namespace brdfbake
