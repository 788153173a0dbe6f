// SPDX-License-Identifier: MIT
// One entry point for every table: a job in, a self-describing table out.
#pragma once

#include <stdexcept>

#include "brdfbake/integrate/parallel.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// A baked value broke a bound its quantity must obey (finite, non-negative): a bug, not bad input.
struct InternalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bakes the table `job` describes through its kind (method auto climbs the kind's ladder; size
/// auto searches the size), timing the integration; throws InternalError if a value breaks
/// check_bounds.
Table bake(const Job& job, const ProgressFn& progress = {});
/// Bakes each source once and packs the channels (bake/combine.h).
Table bake(const CombinedJob& job, const ProgressFn& progress = {});
Table bake(const TableJob& job, const ProgressFn& progress = {});

/// Every value finite, >= 0 and at most its quantity's bound (1 for albedos, A, B, F_avg, G1 and
/// the Smith sheen; 1.1 for the renormalised Disney diffuse; none for Lambda and the fitted
/// sheens; none for Monte Carlo values, whose noise their estimate states), allowing the value's
/// own error estimate; every estimate >= 0. Otherwise an InternalError naming the table, the
/// channel, the texel and the value.
void check_bounds(const Table& t, const Job& job);

}  // namespace brdfbake
