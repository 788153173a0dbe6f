// SPDX-License-Identifier: MIT
// The true-error reference of the half-vector quadrature's tests: a rule beyond the finest level
// (14 nodes per panel, twice its theta steps, every G2 layer graded), whose own error is at the
// rounding level (dfg_estimate_test.cpp checks it against the finest level's estimate).
#pragma once

#include "integrate/half_vector_quadrature.h"

namespace brdfbake::test {

inline QuadratureOrder half_vector_reference_order() {
  QuadratureOrder o = quadrature_levels()[Level::finest].order;
  o.n_s = 14;
  o.n_phi = 2 * o.n_phi;
  o.layer_threshold = 0;
  return o;
}

}  // namespace brdfbake::test
