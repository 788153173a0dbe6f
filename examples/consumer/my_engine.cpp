// SPDX-License-Identifier: MIT
// my_engine.cpp
#include <cstdio>

#include "dfg.h"  // brdfbake_tables::dfg: the table, its shape and its conventions

int main() {
  namespace dfg = brdfbake_tables::dfg;
  // Channel A (the split-sum scale) at NoV sample 16, roughness sample 8.
  std::printf("%dx%d %s, %s: A = %g\n", dfg::width, dfg::height, dfg::axis_x, dfg::axis_y, dfg::data[dfg::index(16, 8, 0, 0)]);
}
