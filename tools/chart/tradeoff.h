// SPDX-License-Identifier: MIT
// Speed against accuracy: every integration method over a ladder of sample counts or quadrature
// levels, for the dfg, energy and g1 tables, timed as whole-table bakes and compared with the most
// accurate quadrature level.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "brdfbake/tables/job.h"
#include "brdfbake/tables/kind.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

struct ChartOptions {
  bool quick = false;           ///< small tables and short ladders (for tests)
  double budget_ms = 3000;      ///< skip a ladder step whose predicted bake time exceeds this
  std::function<void(const std::string&)> log;  ///< progress messages
};

/// One method of the chart: a spec template and the sample counts (or levels) it climbs.
struct ChartMethod {
  std::string label;     ///< e.g. "quadrature", "mc vndf-caps sobol", "peers: ndf hammersley float"
  Job spec;        ///< kind, size and model are set per kind
  std::vector<int> ladder;  ///< Monte Carlo samples per texel, or quadrature levels
  bool heatmap = false;  ///< write the |error| map at the peer-typical 1024 samples (or level q1)
};

/// One measured point.
struct ChartPoint {
  std::string kind, method, parameter;
  double time_ms = 0, max_error = 0, rms_error = 0, max_estimate = 0;
};

/// |baked - reference| per texel, the largest over channels, for a heatmap.
struct ErrorMap {
  std::string kind, method;
  Table errors;  ///< one channel
};

struct ChartResult {
  std::vector<ChartPoint> points;
  std::vector<ErrorMap> maps;
  std::string comparison;  ///< the peers' method against auto at tolerance 1e-6 on the DFG table
};

/// The methods charted for a kind.
std::vector<ChartMethod> chart_methods(const KindInfo& kind, bool quick);

/// Runs the chart.
ChartResult run_chart(const ChartOptions& options);

/// out/chart/tradeoff.csv
std::string tradeoff_csv(const std::vector<ChartPoint>& points);

/// The terminal summary: per kind and method the time needed to reach max error 1e-3 ... 1e-6.
std::string tradeoff_summary(const std::vector<ChartPoint>& points);

/// An error map as CSV (rows = roughness, row 0 = the lowest; columns = NoV).
std::string error_map_csv(const ErrorMap& m);

/// "heatmap_KIND_METHOD" with the method's label made file-safe.
std::string file_stem(const ErrorMap& m);

}  // namespace brdfbake
