// SPDX-License-Identifier: MIT
// The lookup the stated error is measured with (bake/stated_lookup_error.h). A linear sampler
// reproduces a function linear in the axis coordinate exactly wherever it interpolates, so a table
// of f(x) = a + b x stored at each sample's real coordinate (Axis::coordinate) and read at the
// shader's texel positions must give f back exactly, for every engine convention that moves the
// samples (shift, flip, node grid, clamps), unless the position or the order is wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "bake/stated_lookup_error.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

/// A 1-D table of `a` holding f(x) = 0.25 + 0.5 x at each stored sample's coordinate.
Table linear_table(const Axis& a) {
  Table t = make_table("t", "x", {a}, {{"v", ""}});
  for (int i = 0; i < a.size; ++i) t.at(i, 0, 0) = 0.25 + 0.5 * a.coordinate(i);
  return t;
}

double read_at(const Table& t, double x) { return gpu_lookup(t, 0, std::span(&x, 1), Precision::float32); }

TEST(LookupError, LinearFunctionReadBackAtEveryConvention) {
  std::vector<Axis> axes;
  for (Grid g : {Grid::texel_center, Grid::node}) {
    for (double shift : {0.0, 1.0}) {
      for (bool flipped : {false, true}) {
        Axis a = roughness_axis(16, g, Mapping::squared);
        a.shift = shift, a.flipped = flipped;
        a.max_x = 1 + shift;  // the shifted samples past x = 1 unclamped: here only the shift is read
        axes.push_back(a);
      }
    }
  }
  for (const Axis& a : axes) {
    const Table t = linear_table(a);
    int checked = 0;
    for (int k = 0; k <= 64; ++k) {
      const double x = k / 64.0;
      if (!interpolated(a, x)) continue;
      // The stored float values round to ~3e-8; the blend adds nothing of its own in double.
      EXPECT_NEAR(read_at(t, x), 0.25 + 0.5 * x, 1e-7) << a.sampling_text() << (a.flipped ? " flipped" : "") << " at x = " << x;
      ++checked;
    }
    EXPECT_GT(checked, 40) << a.sampling_text();
  }
}

TEST(LookupError, ClampedAxisReadsTheClampedArgument) {
  // As Cycles' mu >= 1e-4 on a node grid, but large: samples 0 and 1 (x = 0, 1/7) hold f(0.25).
  // The shader clamps x to 0.25 (position 1.75: a quarter of sample 1, three quarters of sample
  // 2 = f(2/7)), so below the clamp every read is that one.
  Axis a = mu_axis(8, Grid::node);
  a.min_x = 0.25;
  const Table t = linear_table(a);
  const double at_clamp = 0.25 + 0.5 * (0.25 * 0.25 + 0.75 * 2.0 / 7);
  EXPECT_NEAR(read_at(t, 0.0), at_clamp, 1e-7);
  EXPECT_NEAR(read_at(t, 0.1), at_clamp, 1e-7);
  EXPECT_NEAR(read_at(t, 0.5), 0.25 + 0.5 * 0.5, 1e-7);  // above the clamp: exact
}

TEST(LookupError, TrilinearReproducesAMultilinearFunction) {
  const std::vector<Axis> axes{mu_axis(5, Grid::texel_center), roughness_axis(4, Grid::node, Mapping::linear),
                               ior_axis(3, Grid::node, Mapping::linear, 1, 3)};
  Table t = make_table("t", "x", axes, {{"v", ""}});
  const auto f = [](double x, double y, double z) { return 0.1 + 0.2 * x + 0.3 * y + 0.1 * z + 0.2 * x * y * z; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) t.at(i, j, k, 0) = f(axes[0].coordinate(i), axes[1].coordinate(j), axes[2].coordinate(k));
  for (const auto& x : {std::array<double, 3>{0.1, 0.0, 0.0}, {0.5, 0.4, 0.7}, {0.9, 1.0, 0.3}, {0.33, 0.66, 1.0}}) {
    EXPECT_NEAR(gpu_lookup(t, 0, x, Precision::float32), f(x[0], x[1], x[2]), 1e-7) << x[0] << " " << x[1] << " " << x[2];
  }
}

/// A default-recipe dfg job of n x n.
Job dfg_job(int n) {
  Job j;
  j.name = "dfg";
  j.kind = &kind_named("dfg");
  j.size = {n, n};
  return j;
}

TEST(LookupError, CompatShippedOffsetIsUndoneByTheLookup) {
  // compat_shipped computes every row one texel rougher; the lookup reads it one texel lower, so
  // where both interpolate the error is the plain table's (the same interpolation of the same
  // function): within 2x of it, not the ~1e-2 of reading the rows at their nominal place.
  const Job plain = dfg_job(16);
  Job shipped = plain;
  shipped.compat_shipped = true;
  const Table truth = bake(truth_job(plain));
  const LookupError e_plain = measured_lookup_error(bake(plain), truth, Precision::float32, 0.02);
  const LookupError e_shipped = measured_lookup_error(bake(shipped), bake(truth_job(shipped)), Precision::float32, 0.02);
  EXPECT_GT(e_plain.inside, 1e-4);
  EXPECT_LT(e_shipped.inside, 2 * e_plain.inside);
  Table nominal = bake(shipped);
  nominal.axes[1].shift = 0;  // read as if the rows sat where a plain table's do
  EXPECT_GT(measured_lookup_error(nominal, truth, Precision::float32, 0.02).inside, 5 * e_plain.inside);
}

TEST(LookupError, StatedOnTheTableAndItsAttributes) {
  const Job j = dfg_job(8);
  Table t = bake(j);
  EXPECT_LT(t.lookup_error, 0);  // no lookup code: not measured
  state_lookup_error(t, j);
  EXPECT_GT(t.lookup_error, 0);
  EXPECT_EQ(t.attribute("lookup_error"), format_number(t.lookup_error, 3));
  EXPECT_GE(std::stod(t.attribute("lookup_error_everywhere")), t.lookup_error);
  EXPECT_NE(t.attribute("lookup_error.measured").find("33x33 nodes"), std::string::npos) << t.attribute("lookup_error.measured");
}

}  // namespace
}  // namespace brdfbake
