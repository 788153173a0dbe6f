// SPDX-License-Identifier: MIT
// size = "auto": bake no more than a scene needs. The smallest power-of-two size N (N x N, or N
// for a 1-D table), and half storage where it suffices, such that the stored table read the way
// a GPU reads it (bilinear, texel-centre convention, clamp to edge; linear between nodes for the
// node grid) reproduces the true function to lookup_tolerance at the texel centres, the
// midpoints between them (where bilinear interpolation of a smooth function errs most) and the
// quarter points (a node grid of 4N + 1 points per axis). The error is absolute for values up to 1 and relative beyond
// (Lambda grows like alpha / mu). The reported integration time covers the whole search.
//
// Two regions no size can serve are measured but not held to the tolerance, and the file states
// both errors: the outer half-texels, where clamp-to-edge holds the edge value and the error
// falls only like 1/N (4e-3 at N = 128 for the DFG table at NoV = roughness = 1), and grazing
// view below lookup_min_nov (default 0.02). There E, A and B have a boundary layer whose shape
// depends on mu / alpha only (E returns to 1 at mu = 0): whatever N, some row of the roughness axis
// puts it between the first NoV samples, and the lookup error there stays ~2e-2 at every size
// (measured for the DFG table at N = 32 ... 256; excluding mu < 16 alpha still leaves 3e-3).
// Above a fixed NoV floor the error falls like 1/N^2.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "brdfbake/integrate/parallel.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The value a GPU's bilinear lookup of channel c returns at axis coordinates (x, y) in [0, 1]
/// (y ignored for 1-D tables), for values rounded to `storage` (unorm included: its quantum is in
/// the lookup error size = "auto" measures). A flipped axis is sampled at t = 1 - x.
double lookup(const Table& t, int c, double x, double y, Precision storage);

/// The largest |lookup - truth| (relative above 1) over the samples of `truth` (a table of the same
/// model at the test points): inside the region held to the tolerance (`inside`) and everywhere.
struct LookupError {
  double inside = 0;
  double everywhere = 0;
};
LookupError lookup_error(const Table& t, const Table& truth, Precision storage, double min_nov);

/// What the size search tells a person while it runs (both optional). A search can take minutes
/// (1024x1024 and its 4097x4097 reference for a float dfg table at lookup_tolerance 1e-4), so
/// each measured size is reported before the next, larger one starts.
struct AutoSizeObserver {
  /// The progress reporter of one bake of the search, `stage` naming it ("trial 64x64",
  /// "reference 257x257 for 64x64"); without it every bake reports to the plain `progress`.
  std::function<ProgressFn(const std::string& stage)> stage;
  /// One line per measured size: its lookup error against the tolerance, and what comes next.
  std::function<void(const std::string& line)> log;
};

/// Bakes `spec` (auto_size set) at the smallest sufficient size; records the choice.
Table bake_auto_size(const Job& spec, const ProgressFn& progress, const AutoSizeObserver& observer = {});

/// The note for one measured size of the search: "64x64 float: lookup error 3.1e-04 > 1e-04;
/// falling like 1/N^2, about 256x256 meets it; next 128x128", or "... <= 1e-04: chosen".
std::string auto_size_note(const std::vector<int>& size, Precision storage, double error, double tolerance, bool last);

}  // namespace brdfbake
