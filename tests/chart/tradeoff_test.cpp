// SPDX-License-Identifier: MIT
// The chart's own pieces: the median and range of timings, the cost order, the machine read from
// /proc/cpuinfo's text, and the CSV files' exact text.
#include "chart/tradeoff.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

namespace brdfbake {
namespace {

TEST(Chart, TimingIsTheMedianAndTheRange) {
  const Timing odd = timing_of({5, 1, 3});
  EXPECT_EQ(odd.median_ms, 3);
  EXPECT_EQ(odd.min_ms, 1);
  EXPECT_EQ(odd.max_ms, 5);
  const Timing even = timing_of({4, 1, 30, 2});
  EXPECT_EQ(even.median_ms, 3);  // (2 + 4) / 2: the outlier 30 moves only the max
  EXPECT_EQ(even.max_ms, 30);
  const Timing one = timing_of({7});
  EXPECT_EQ(one.median_ms, 7);
  EXPECT_EQ(one.min_ms, 7);
}

ChartPoint point(std::string kind, std::string method, std::string parameter, double ms) {
  return {std::move(kind), std::move(method), std::move(parameter), {ms, ms, ms}};
}

TEST(Chart, SortByCostOrdersEachMethodByMedianTimeAndKeepsTheMethodsInPlace) {
  std::vector<ChartPoint> p{point("dfg", "quadrature", "draft", 3),  point("dfg", "quadrature", "coarse", 1),
                            point("dfg", "quadrature", "medium", 1), point("dfg", "mc", "16", 9),
                            point("dfg", "mc", "64", 0.5),           point("g1", "quadrature", "draft", 2)};
  sort_by_cost(p);
  std::vector<std::string> order;
  for (const ChartPoint& q : p) order.push_back(q.kind + " " + q.method + " " + q.parameter);
  EXPECT_EQ(order, (std::vector<std::string>{"dfg quadrature coarse", "dfg quadrature medium", "dfg quadrature draft", "dfg mc 64",
                                             "dfg mc 16", "g1 quadrature draft"}));
}

TEST(Chart, MachineIsTheFirstModelNameAndTheProcessorCount) {
  const std::string x86 =
      "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\nmodel\t\t: 1\nmodel name\t: AMD EPYC 7B13 64-Core Processor  \n\n"
      "processor\t: 1\nmodel\t\t: 1\nmodel name\t: AMD EPYC 7B13 64-Core Processor\n\n";
  const Machine m = machine_from_cpuinfo(x86);
  EXPECT_EQ(m.cpu, "AMD EPYC 7B13 64-Core Processor");
  EXPECT_EQ(m.cpus, 2);
  const Machine arm = machine_from_cpuinfo("processor\t: 0\nBogoMIPS\t: 50.00\nCPU part\t: 0xd0c\n\nprocessor\t: 1\n\nprocessor\t: 2\n");
  EXPECT_EQ(arm.cpu, "unknown CPU");
  EXPECT_EQ(arm.cpus, 3);
  EXPECT_EQ(machine_from_cpuinfo("").cpus, 0);
}

TEST(Chart, TradeoffCsvStatesTheSetupThenTheColumns) {
  std::vector<ChartPoint> p{point("dfg", "quadrature", "draft", 2.5)};
  p[0].time = {2.5, 2, 4};
  p[0].max_error = 1.25e-8, p[0].rms_error = 5e-9, p[0].max_estimate = 1e-7;
  const ChartSetup setup{{"AMD EPYC", 2}, 1, true, 3};
  EXPECT_EQ(tradeoff_csv(p, setup),
            "# brdfbake chart: speed against accuracy\n"
            "# tables: dfg 32x32, energy 16x16, g1 16x16\n"
            "# machine: AMD EPYC\n"
            "# cpus: 2 logical\n"
            "# threads: 1\n"
            "# quick: yes\n"
            "# repeats: 3\n"
            "# time_ms: the median whole-table bake time of the repeats; time_min_ms, time_max_ms: their range\n"
            "# max_error, rms_error: |baked - finest quadrature level| over every value (byte-identical across runs)\n"
            "# rows: per kind and method in cost order (median time)\n"
            "kind,method,parameter,time_ms,max_error,rms_error,max_estimate,time_min_ms,time_max_ms\n"
            "dfg,quadrature,draft,2.5,1.25e-08,5e-09,1e-07,2,4\n");
  EXPECT_EQ(charted_tables(false), "dfg 128x128, energy 32x32, g1 64x64");
}

TEST(Chart, SummaryIsInAlignedColumns) {
  std::vector<ChartPoint> p{point("dfg", "quadrature", "draft", 2.5), point("energy", "peers: ndf hammersley float", "16", 1234.5)};
  p[0].max_error = 1e-8, p[1].max_error = 2e-4;
  const std::string s = tradeoff_summary(p, {{"AMD EPYC", 2}, 2, false, 5});
  EXPECT_EQ(s,
            "machine: AMD EPYC, 2 logical CPUs; threads: 2; full ladders; time: the median of 5 bakes\n"
            "median time (ms) to reach max error 1e-3 ... 1e-6, and the best max error:\n"
            "kind    method                       1e-3  1e-4  1e-5  1e-6  best error\n"
            "dfg     quadrature                    2.5   2.5   2.5   2.5    1.00e-08\n"
            "energy  peers: ndf hammersley float  1234     -     -     -    2.00e-04\n");
}

TEST(Chart, ErrorMapCsvNamesItsStepAxesAndChannelsRowZeroTheLowestRoughness) {
  Table errors = make_table("error", "g1", {mu_axis(2, Grid::texel_center), roughness_axis(2, Grid::texel_center, Mapping::squared)},
                            {{"Lambda", "Smith Lambda"}, {"G1", "1 / (1 + Lambda)"}});
  for (size_t k = 0; k < errors.values.size(); ++k) errors.values[k] = static_cast<double>(k + 1) / 1000;  // (x, y, c) -> k
  const ErrorMap m{"g1", "mc ndf sobol", "256 samples", errors};
  EXPECT_EQ(error_map_csv(m),
            "# brdfbake chart heatmap: |baked - finest quadrature level| per texel\n"
            "# kind: g1\n# method: mc ndf sobol\n# step: 256 samples\n"
            "# x: NoV (mu)\n# y: perceptual roughness r (alpha = r^2)\n# extent: 0 1 0 1\n"
            "# rows: roughness, row 0 = the lowest; columns: NoV, column 0 = the lowest\n"
            "# channel Lambda: Smith Lambda\n0.001,0.003\n0.005,0.007\n"
            "# channel G1: 1 / (1 + Lambda)\n0.002,0.004\n0.006,0.008\n");
  EXPECT_EQ(file_stem(m), "heatmap_g1_mc_ndf_sobol");
}

}  // namespace
}  // namespace brdfbake
