// SPDX-License-Identifier: MIT
// method = "auto" and size = "auto".
#include <gtest/gtest.h>

#include <cmath>

#include "bake_support.h"
#include "brdfbake/recipe/recipe.h"
#include "tables/auto_size.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {


TEST(Auto, DefaultRecipeMeetsOneMicroAtEveryTexel) {
  // Every table of configs/default.toml is float and method = auto (tolerance 1e-7): against the
  // finest quadrature level, every value is within 1e-6, and within its own estimate (up to
  // 1e-10: the half-vector rule misses by at most a few 1e-12 at a handful of texels).
  const Recipe r = load_recipe(BRDFBAKE_SOURCE_DIR "/configs/default.toml");
  ASSERT_EQ(r.tables.size(), 4u);
  for (const TableJob& table : r.tables) {
    const Job& spec = std::get<Job>(table);
    ASSERT_EQ(spec.method, Method::automatic) << spec.name;
    ASSERT_EQ(spec.precision, Precision::float32) << spec.name;
    const Table t = bake(spec);
    Job ref_spec = spec;
    ref_spec.method = Method::quadrature;
    ref_spec.quadrature_level = Level::finest;
    const Table ref = bake(ref_spec);
    double worst = 0;
    for (size_t k = 0; k < t.values.size(); ++k) {
      const double d = std::abs(t.values[k] - ref.values[k]);
      worst = std::max(worst, d);
      EXPECT_LE(d, t.error[k] + ref.error[k] + 1e-10) << spec.name << " value " << k;
    }
    EXPECT_LT(worst, 1e-6) << spec.name;
    EXPECT_LE(t.max_error(), 1e-7) << spec.name;
    EXPECT_NE(t.attribute("auto").find("chose quadrature level"), std::string::npos);
  }
}

TEST(Auto, LooserTolerancesPickCheaperLevels) {
  Job s = test::node_spec("dfg", {16, 16});
  s.method = Method::automatic;
  s.tolerance = 1e-4;
  const Table loose = bake(s);
  s.tolerance = 1e-12;
  const Table tight = bake(s);
  EXPECT_LE(loose.max_error(), 1e-4);
  EXPECT_LE(tight.max_error(), 1e-12);
  EXPECT_NE(loose.method, tight.method);
  // Half storage defaults to 1e-5, float to 1e-7.
  s.tolerance = 0;
  s.precision = Precision::half;
  EXPECT_LE(bake(s).max_error(), 1e-5);
}

/// A kind whose every texel states `stated_error` at its level, recording the levels baked.
std::vector<Level> levels_baked;
constexpr PerLevel<double> stated_error{1e-3, 1e-6, 1e-6, 1e-8, 1e-10, 1e-12};
Table bake_stating_the_ladder(const Job& job, const ProgressFn&) {
  levels_baked.push_back(job.level());
  Table t = make_table(job.name, "ladder", {job_mu_axis(job), job_roughness_axis(job, job.size[1])}, {{"E", "test"}});
  for (double& e : t.error) e = stated_error[job.level()];
  return t;
}

TEST(Auto, ClimbsPastALevelExpectedNoMoreAccurate) {
  // The table states 4x its ladder entry at coarse (as a table larger than the ladder's measured
  // ones may): medium, which the ladder says is coarse's rule, is skipped for fine.
  KindInfo ladder = kind_named("dfg");
  ladder.bake = bake_stating_the_ladder;
  ladder.model_expected_error = nullptr;
  ladder.expected_error = {1e-3, 2.5e-7, 2.5e-7, 1e-8, 1e-10, 1e-12};
  Job s = test::node_spec("dfg", {4, 4});
  s.kind = &ladder;
  s.method = Method::automatic;
  s.tolerance = 5e-7;
  levels_baked.clear();
  const Table t = bake(s);
  EXPECT_EQ(levels_baked, (std::vector<Level>{Level::coarse, Level::fine}));
  EXPECT_EQ(t.method, "auto:fine");
  // Distinct entries are climbed one by one.
  ladder.expected_error = {1e-3, 2.5e-7, 2e-7, 1e-8, 1e-10, 1e-12};
  levels_baked.clear();
  bake(s);
  EXPECT_EQ(levels_baked, (std::vector<Level>{Level::coarse, Level::medium, Level::fine}));
}

TEST(AutoSize, PicksTheSmallestSizeMeetingTheLookupTolerance) {
  Job s = test::node_spec("energy", {0, 0});
  s.grid = Grid::texel_center;
  s.roughness = Mapping::squared;
  s.method = Method::automatic;
  s.auto_size = true;
  s.auto_precision = true;
  s.lookup_tolerance = 1e-2;
  const Table t = bake(s);
  EXPECT_LE(t.lookup_error, 1e-2);
  // Half the size must fail: recompute its lookup error independently of the search.
  Job half_size = s;
  half_size.auto_size = false;
  half_size.size = {t.width() / 2, t.width() / 2};
  Job truth_spec = half_size;
  truth_spec.size = {2 * t.width() + 1, 2 * t.width() + 1};
  truth_spec.grid = Grid::node;
  const LookupError smaller = lookup_error(bake(half_size), bake(truth_spec), Precision::float32, s.lookup_min_nov);
  EXPECT_GT(smaller.inside, 1e-2) << "size " << t.width() / 2 << " would have done";
  EXPECT_NE(t.attribute("auto_size").find("chose " + std::to_string(t.width())), std::string::npos);
}

TEST(AutoSize, LookupIsTheGpusBilinearTexelCentreRead) {
  // A 2 x 2 table: a GPU returns the texel value at each centre, the mean in the middle, and
  // clamps outside the centres.
  Table t = make_table("t", "x", {mu_axis(2, Grid::texel_center), roughness_axis(2, Grid::texel_center, Mapping::linear)},
                       {{"v", ""}});
  t.at(0, 0, 0) = 0, t.at(1, 0, 0) = 1, t.at(0, 1, 0) = 2, t.at(1, 1, 0) = 3;
  EXPECT_EQ(lookup(t, 0, 0.25, 0.25, Precision::float32), 0.0);
  EXPECT_EQ(lookup(t, 0, 0.75, 0.75, Precision::float32), 3.0);
  EXPECT_EQ(lookup(t, 0, 0.5, 0.5, Precision::float32), 1.5);
  EXPECT_EQ(lookup(t, 0, 0.0, 0.25, Precision::float32), 0.0);  // clamp to edge
  EXPECT_EQ(lookup(t, 0, 1.0, 0.25, Precision::float32), 1.0);
  t.axes[0].grid = Grid::node;  // nodes i / (N - 1): x = 0 and 1 are the samples
  EXPECT_EQ(lookup(t, 0, 0.5, 0.25, Precision::float32), 0.5);
}

}  // namespace
}  // namespace brdfbake
