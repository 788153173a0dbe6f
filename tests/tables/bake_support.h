// SPDX-License-Identifier: MIT
// Small specs for the table tests.
#pragma once

#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake::test {

/// A spec on the node grid with roughness = alpha, so that texel (i, j) sits at
/// mu = i / (nx - 1), alpha = j / (ny - 1) exactly, baked by the production quadrature.
inline Job node_spec(std::string_view kind, std::vector<int> size, Masking masking = Masking::height_correlated,
                           Distribution d = Distribution::ggx) {
  Job s;
  s.name = "test";
  s.kind = &kind_named(kind);
  s.size = std::move(size);
  s.masking = masking;
  s.distribution = d;
  s.grid = Grid::node;
  s.roughness = Mapping::linear;
  s.method = Method::quadrature;
  return s;
}

}  // namespace brdfbake::test
