// SPDX-License-Identifier: MIT
// The stated lookup error of a table that ships with lookup code (formats glsl, hlsl): the file
// read the way its generated shader reads it, against the true function. The generated lookup
// maps each physical argument to the axis coordinate x (clamped to [min_x, max_x]: min_mu, the
// IOR clamp), then to the sampler's texel position on the plain grid, less compat_shipped's shift
// and reversed if the axis is flipped; the sampler is linear (bilinear, trilinear for 3-D), clamp
// to edge, no mips. So each stored sample is read as if it sat on the plain grid, whatever
// coordinate it was really computed at (Axis::coordinate): the offsets and clamps of engine
// conventions show up as lookup error, where they cost any.
//
// The truth is the same model on a node grid at a quarter of the table's spacing (4N + 1 nodes,
// 4(N - 1) + 1 on a node grid: the samples, the midpoints and the quarter points), with no
// compat_shipped (a sampling offset, not a range) and not flipped; min_mu and the IOR clamp stay,
// because the lookup returns the quantity at the clamped argument, as Cycles reads its tables. 3-D
// tables (glass) take half that density, 2N + 1 (2(N - 1) + 1) nodes per axis, the samples and
// the midpoints: at a quarter spacing the truth of a 16^3 table costs 64^3 / 16^3 = 64 bakes of it,
// at half 8. As size = "auto" does (tables/auto_size.h), the error is absolute up to 1 and
// relative above, and two errors are stated: where the GPU interpolates (between the outermost
// sample positions of every axis) and NoV >= 0.02, and everywhere (clamped edges, grazing view).
#pragma once

#include <span>
#include <vector>

#include "brdfbake/integrate/parallel.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"
#include "tables/auto_size.h"

namespace brdfbake {

/// Where the generated lookup's sampler reads axis coordinate x, in texels of the stored order:
/// x clamped to [min_x, max_x], on the plain grid (texel centres x N - 0.5, nodes x (N - 1)), less
/// the shift, and counted from the other end if the axis is flipped.
double texel_position(const Axis& a, double x);

/// True if the sampler interpolates at coordinate x of axis a: its position lies between the
/// first and the last sample (not in a clamped outer half-texel).
bool interpolated(const Axis& a, double x);

/// The GPU's linear lookup (clamp to edge) of channel c at axis coordinates x (one per axis of
/// t: bilinear for 2-D, trilinear for 3-D), of values rounded to `storage`.
double gpu_lookup(const Table& t, int c, std::span<const double> x, Precision storage);

/// The number of truth nodes for an axis of n samples on `grid`: 4N + 1 (nodes: 4(N - 1) + 1),
/// half that density for a 3-D table.
int truth_nodes(int n, Grid grid, int dimensions);

/// The job whose table is the truth for the lookups of `job`'s table: its model on the truth
/// nodes, with no compat_shipped, no flip, no auto size and no files.
TableJob truth_job(const TableJob& job);

/// The largest |lookup - truth| / max(1, |truth|) over the samples of `truth` (a table of
/// truth_job(), or any table of the model on finer nodes), t's values rounded to `storage`: where
/// every axis interpolates and NoV >= min_nov (`inside`), and everywhere.
LookupError measured_lookup_error(const Table& t, const Table& truth, Precision storage, double min_nov);

/// True if `output` ships lookup code (formats glsl or hlsl): its table must state its lookup error.
bool ships_lookup_code(const TableOutput& output);

/// States t's lookup error against `truth` (a table of truth_job(job)): Table::lookup_error and
/// the attributes `lookup_error`, `lookup_error_everywhere` and `lookup_error.measured`.
void state_lookup_error(Table& t, const TableJob& job, const Table& truth);

/// Bakes the truth of `job` (its time counts in t's integration time) and states t's lookup error.
void state_lookup_error(Table& t, const TableJob& job, const ProgressFn& progress = {});

}  // namespace brdfbake
