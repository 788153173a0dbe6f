// SPDX-License-Identifier: MIT
// Speed against accuracy: every integration method over a ladder of sample counts or quadrature
// levels, for the dfg, energy and g1 tables, timed as whole-table bakes (the median of repeated
// bakes) and compared with the most accurate quadrature level.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/kind.h"
#include "brdfbake/tables/table.h"
#include "chart/machine.h"

namespace brdfbake {

struct ChartOptions {
  bool quick = false;           ///< small tables and short ladders (for tests)
  int repeats = 5;              ///< bakes per point: the time is their median, min and max their spread
  double budget_ms = 3000;      ///< skip a ladder step whose predicted bake time exceeds this
  std::function<void(const std::string&)> log;  ///< progress messages
};

/// --repeats when none is given: 5, or 3 with --quick (enough for a median that ignores one
/// outlier, at a third of the time).
int default_repeats(bool quick);

/// What the timings were measured on, stated on the figure, the CSV's header and the summary.
struct ChartSetup {
  Machine machine;
  int threads = 0;  ///< worker threads the bakes could use
  bool quick = false;
  int repeats = 0;
};

/// The median and the range of repeated timings.
struct Timing {
  double median_ms = 0, min_ms = 0, max_ms = 0;
};

/// Of one or more times (an even count: the mean of the middle two).
Timing timing_of(std::vector<double> times_ms);

/// One method of the chart: a spec template and the sample counts (or levels) it climbs.
struct ChartMethod {
  std::string label;     ///< e.g. "quadrature", "mc vndf-caps sobol", "peers: ndf hammersley float"
  Job spec;        ///< kind, size and model are set per kind
  std::vector<int> ladder;  ///< Monte Carlo samples per texel, or quadrature levels
  bool heatmap = false;  ///< write the |error| map at the peer-typical 1024 samples (256 with --quick) or the draft level
};

/// One measured point.
struct ChartPoint {
  std::string kind, method, parameter;
  Timing time;  ///< of the whole-table bake, over the repeats
  double max_error = 0, rms_error = 0, max_estimate = 0;
};

/// |baked - reference| per texel and channel, for a heatmap.
struct ErrorMap {
  std::string kind, method;
  std::string step;  ///< "1024 samples" or "level draft"
  Table errors;      ///< the baked table's axes and channels
};

struct ChartResult {
  std::vector<ChartPoint> points;  ///< per kind and method, in cost order (median time)
  std::vector<ErrorMap> maps;
  std::string comparison;  ///< the peers' method against auto at tolerance 1e-6 on the DFG table
};

/// The methods charted for a kind.
std::vector<ChartMethod> chart_methods(const KindInfo& kind, bool quick);

/// Runs the chart.
ChartResult run_chart(const ChartOptions& options);

/// Sorts each run of points of one kind and method by median time (stable: ties keep the ladder
/// order), so that every curve is drawn from the cheapest point to the dearest.
void sort_by_cost(std::vector<ChartPoint>& points);

/// The charted tables and their sizes: "dfg 128x128, energy 32x32, g1 64x64".
std::string charted_tables(bool quick);

/// The setup as "# key: value" lines (tables, machine, cpus, threads, quick, repeats, what the
/// columns are).
std::string setup_comments(const ChartSetup& setup);

/// out/chart/tradeoff.csv: setup_comments, then a column line and one row per point.
std::string tradeoff_csv(const std::vector<ChartPoint>& points, const ChartSetup& setup);

/// The terminal summary: the setup, then per kind and method the time needed to reach max error
/// 1e-3 ... 1e-6 and the best error, in aligned columns.
std::string tradeoff_summary(const std::vector<ChartPoint>& points, const ChartSetup& setup);

/// An error map as CSV: "# key: value" lines (kind, method, step, axis labels, extent), then per
/// channel a "# channel NAME: meaning" line and its rows (row 0 = the lowest roughness; columns =
/// NoV). Byte-identical across runs: the errors do not depend on timing or threads.
std::string error_map_csv(const ErrorMap& m);

/// "heatmap_KIND_METHOD" with the method's label made file-safe.
std::string file_stem(const ErrorMap& m);

}  // namespace brdfbake
