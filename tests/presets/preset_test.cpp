// SPDX-License-Identifier: MIT
// Every engine preset, baked, written, read back and sampled exactly as the engine's shader
// samples it (texture coordinates, bilinear filtering with clamp to edge at texel centres, or
// Cycles' node lookup; orientation; the transposed Cycles index), at 100 random points, against
// the reference integrator at those points: a small table with the point as one of its texel
// centres, baked by the quadrature ladder to a fifth of the table's tolerance. Allowed: the table's stated tolerance, plus the
// storage rounding, plus the interpolation error |bilinear of the reference at the surrounding
// texels - the reference at the point|.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include "brdfbake/io/reader.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "bake/combine.h"
#include "kinds/glass.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

namespace fs = std::filesystem;

Recipe preset(const std::string& name) {
  return load_recipe(std::string(BRDFBAKE_SOURCE_DIR) + "/configs/presets/" + name + ".toml");
}

/// A random point of the table's own coordinates, on a lattice of n_d cells per axis: the centre
/// of cell node[d], so that a texel-centre bake of that lattice has the point as a sample. (Cell
/// centres never fall on mu = 0 or alpha = 0, where some kinds are singular: Ashikhmin's sheen is
/// infinite at both.) n_d <= 10, or <= 6 for 3-D tables, whose lattices are baked whole for one
/// point at ~2 ms a texel (20 coordinates per axis, not 54: Cycles' test takes ~1/3 the time).
struct Point {
  std::vector<int> node, nodes;  ///< per axis in (mu, roughness[, ior]) order
  double coordinate(int d) const { return (node[d] + 0.5) / nodes[d]; }
};

Point random_point(std::mt19937& rng, int dims) {
  Point p;
  for (int d = 0; d < dims; ++d) {
    const int n = std::uniform_int_distribution<int>(2, dims == 3 ? 6 : 10)(rng);
    p.nodes.push_back(n);
    p.node.push_back(std::uniform_int_distribution<int>(0, n - 1)(rng));
  }
  return p;
}

/// The reference at p: channel `channel` of `source`, baked by the quadrature ladder on the
/// lattice of p (the source's mappings and clamps), untransposed. Cached per source
/// and lattice: the channels of one source, and sources shared by channels, cost one bake.
class References {
 public:
  explicit References(double tolerance) : tolerance_(tolerance) {}

  double at(const Job& source, const std::string& channel, const Point& p) {
    Job s = source;
    s.name = "reference";
    s.grid = Grid::texel_center;
    s.size = p.nodes;
    s.method = Method::automatic;
    s.tolerance = tolerance_;
    s.transposed = false;
    s.compat_shipped = false;
    s.ior.grid = Grid::texel_center;
    s.formats = {};
    auto it = std::find_if(cache_.begin(), cache_.end(), [&](const auto& c) { return same_values(c.first, s); });
    if (it == cache_.end()) it = cache_.insert(cache_.end(), {s, bake(s)});
    const Table& t = it->second;
    int c = 0;
    while (t.channels[c].name != channel) ++c;
    const int y = p.node.size() > 1 ? p.node[1] : 0, z = p.node.size() > 2 ? p.node[2] : 0;
    EXPECT_LE(t.error[t.index(p.node[0], y, z, c)], tolerance_) << "the reference must meet its own tolerance";
    return t.at(p.node[0], y, z, c);
  }

 private:
  double tolerance_;
  std::vector<std::pair<Job, Table>> cache_;
};

/// How an engine samples its table, written down from its shader, independently of the file:
/// GPU texture lookups (bilinear between texel centres, clamp to edge, x = NoV, t = 0 the first
/// row) or Cycles' lookup_table_read (linear between nodes x * (n - 1), x = rough fastest).
struct Engine {
  bool nodes = false;       ///< Cycles: nodes i / (n - 1); GPU: texel centres (i + 0.5) / n
  bool rough_first = false;  ///< Cycles indexes [mu][rough]: the fastest coordinate is sqrt(alpha)
};

/// One axis of a lookup: the two samples and the weight of the second.
struct Tap {
  int i0, i1;
  double w;
};

Tap tap(bool nodes, int size, double u) {
  const double s = nodes ? u * (size - 1) : u * size - 0.5;
  const double c = std::clamp(s, 0.0, static_cast<double>(size - 1));
  const int i0 = static_cast<int>(std::floor(c));
  return {i0, std::min(i0 + 1, size - 1), c - i0};
}

/// Linear interpolation in every dimension of channel c of the values `v` laid out as t.
double interpolate(const Table& t, const std::vector<double>& v, int c, const std::vector<Tap>& axes) {
  std::vector<Tap> taps = axes;
  while (taps.size() < 3) taps.push_back({0, 0, 0});
  double sum = 0;
  for (int k = 0; k < 8; ++k) {
    const int x = k & 1 ? taps[0].i1 : taps[0].i0, y = k & 2 ? taps[1].i1 : taps[1].i0, z = k & 4 ? taps[2].i1 : taps[2].i0;
    const double w = (k & 1 ? taps[0].w : 1 - taps[0].w) * (k & 2 ? taps[1].w : 1 - taps[1].w) * (k & 4 ? taps[2].w : 1 - taps[2].w);
    if (w != 0) sum += w * v[t.index(x, y, z, c)];
  }
  return sum;
}

/// The engine's lookup at the point: its coordinates in the engine's order and sampling.
double engine_lookup(const Engine& e, const Table& t, const std::vector<double>& v, int c, const Point& p) {
  std::vector<double> at;
  for (size_t d = 0; d < p.node.size(); ++d) at.push_back(p.coordinate(static_cast<int>(d)));
  if (e.rough_first && at.size() > 1) std::swap(at[0], at[1]);
  if (std::getenv("BRDFBAKE_TEST_FLIP")) at.back() = 1 - at.back();  // to see the test fail
  std::vector<Tap> taps;
  for (int d = 0; d < t.dimensions(); ++d) taps.push_back(tap(e.nodes, t.axes[d].size, at[d]));
  return interpolate(t, v, c, taps);
}

/// The point's surrounding samples by the file's own description of its axes (parameter, grid):
/// the reference values there, interpolated.
double surrounding(const Table& truth, int c, const Point& p) {
  std::vector<Tap> taps;
  for (const Axis& a : truth.axes) {
    const int d = a.parameter == "mu" ? 0 : a.parameter == "alpha" ? (p.node.size() == 1 ? 0 : 1) : 2;
    taps.push_back(tap(a.grid == Grid::node, a.size, p.coordinate(d)));
  }
  return interpolate(truth, truth.values, c, taps);
}

/// The sources of a table's channels: itself for a single-kind table.
std::vector<ChannelSource> sources_of(const TableJob& job, const Table& baked) {
  if (const auto* combined = std::get_if<CombinedJob>(&job)) return combined->channels;
  std::vector<ChannelSource> out;
  for (const Channel& ch : baked.channels) out.push_back({std::get<Job>(job), ch.name, ch.name});
  return out;
}

/// Calls f on the job of every channel source (the job itself for a single-kind table).
template <class F>
void for_each_job(TableJob& job, F f) {
  if (Job* single = std::get_if<Job>(&job)) return f(*single);
  for (ChannelSource& c : std::get<CombinedJob>(job).channels) f(c.job);
}

/// The tolerance method = auto met: the strictest of its jobs'.
double tolerance_of(TableJob job) {
  double t = INFINITY;
  for_each_job(job, [&](Job& j) { t = std::min(t, j.effective_tolerance()); });
  return t;
}

/// The 16-bit data PNG's values / 65535, channel by channel in the table's layout.
std::vector<double> read_data_png(const std::string& path, const Table& layout) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, layout.width());
  EXPECT_EQ(spec.height, layout.height());
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16);
  std::vector<uint16_t> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, pixels.data());
  std::vector<double> v(layout.values.size());
  for (size_t texel = 0; texel < v.size() / layout.channel_count(); ++texel) {
    for (int c = 0; c < layout.channel_count(); ++c) v[texel * layout.channel_count() + c] = pixels[texel * spec.nchannels + c] / 65535.0;
  }
  return v;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

/// Bakes, writes and reads back every table of the preset, and checks 100 engine lookups per table.
void check_preset(const std::string& name, Engine engine = {}, bool compat = false) {
  Recipe recipe = preset(name);
  const fs::path dir = fs::temp_directory_path() / ("brdfbake_preset_" + name + (compat ? "_compat" : ""));
  fs::remove_all(dir);
  std::mt19937 rng(20261213);
  for (TableJob& spec : recipe.tables) {
    if (compat) for_each_job(spec, [](Job& j) { j.compat_shipped = true; });
    SCOPED_TRACE(name + " table " + output_of(spec).name);
    const Table baked = bake(spec);
    const double tolerance = tolerance_of(spec);
    EXPECT_LE(baked.max_error(), tolerance) << "method auto must meet its tolerance";
    const auto written = write_table(baked, output_of(spec), dir.string());
    std::vector<double> stored;
    bool png = false;  // values from a data PNG are clamped to [0, 1] (io/data_png.cpp)
    Table file;
    for (const std::string& path : written) {
      if (path.ends_with(".exr") || path.ends_with(".ktx2")) file = read_table(path);
    }
    ASSERT_EQ(file.values.size(), baked.values.size());
    stored = file.values;
    for (const std::string& path : written) {
      if (!path.ends_with(".png")) continue;
      stored = read_data_png(path, file);  // the viewer samples the PNG: it is what we check
      png = true;
      for (size_t i = 0; i < stored.size(); ++i) ASSERT_NEAR(stored[i], clamp01(baked.values[i]), 0.5 / 65535 + 1e-12) << path;
    }
    double storage = 0;
    for (size_t i = 0; i < stored.size(); ++i) {
      storage = std::max(storage, std::abs(stored[i] - (png ? clamp01(baked.values[i]) : baked.values[i])));
    }
    // The references, at the texels (in the file's layout) and at the points: the quadrature
    // ladder climbed to a fifth of the table's tolerance, their own estimates within it.
    const double reference_tolerance = tolerance / 5;
    TableJob truth_spec = spec;
    for_each_job(truth_spec, [&](Job& j) { j.tolerance = reference_tolerance; });
    Table truth = bake(truth_spec);
    EXPECT_LE(truth.max_error(), reference_tolerance);
    if (png) std::transform(truth.values.begin(), truth.values.end(), truth.values.begin(), clamp01);
    const std::vector<ChannelSource> sources = sources_of(spec, baked);
    References references(reference_tolerance);
    int checked = 0;
    for (int k = 0; k < 100; ++k) {
      const Point p = random_point(rng, baked.dimensions());
      for (int c = 0; c < baked.channel_count(); ++c) {
        const double exact = references.at(sources[c].job, sources[c].channel, p);
        const double ref = png ? clamp01(exact) : exact;
        const double interpolation = std::abs(surrounding(truth, c, p) - ref);
        const double got = engine_lookup(engine, file, stored, c, p);
        EXPECT_NEAR(got, ref, tolerance + storage + interpolation + 2 * reference_tolerance)
            << "channel " << baked.channels[c].name << " at point " << k;
        ++checked;
      }
    }
    EXPECT_EQ(checked, 100 * baked.channel_count());
  }
}

TEST(Presets, Filament) { check_preset("filament"); }
TEST(Presets, FilamentMobile) { check_preset("filament_mobile"); }
TEST(Presets, FilamentCompatShipped) { check_preset("filament_mobile", {}, true); }
TEST(Presets, Ue4) { check_preset("ue4"); }
TEST(Presets, Frostbite) { check_preset("frostbite"); }
TEST(Presets, Gltf) { check_preset("gltf"); }
TEST(Presets, Cycles) { check_preset("cycles", Engine{.nodes = true, .rough_first = true}); }
TEST(Presets, MaterialX) { check_preset("materialx"); }

TEST(Presets, EveryPresetFileParsesAndDocumentsItsShader) {
  int presets = 0;
  for (const auto& e : fs::directory_iterator(std::string(BRDFBAKE_SOURCE_DIR) + "/configs/presets")) {
    const Recipe r = load_recipe(e.path().string());
    EXPECT_FALSE(r.tables.empty()) << e.path();
    for (TableJob t : r.tables) {
      for_each_job(t, [&](Job& s) { EXPECT_EQ(s.method, Method::automatic) << e.path() << " " << s.name; });
    }
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << e.path() << " must start with a comment naming what it feeds";
    ++presets;
  }
  EXPECT_EQ(presets, 7);
}

TEST(Presets, CompatShippedMovesTheRowsOneTexelAndSaysSo) {
  Recipe r = preset("filament_mobile");
  Job& spec = std::get<CombinedJob>(r.tables[0]).channels[0].job;
  const Axis plain = job_roughness_axis(spec, spec.size[1]);
  spec.compat_shipped = true;
  const Axis shipped = job_roughness_axis(spec, spec.size[1]);
  EXPECT_DOUBLE_EQ(plain.coordinate(0), 0.5 / 64);
  EXPECT_DOUBLE_EQ(shipped.coordinate(0), 1.5 / 64);
  EXPECT_DOUBLE_EQ(shipped.coordinate(62), 63.5 / 64);
  EXPECT_DOUBLE_EQ(shipped.coordinate(63), 1.0);  // cmgen saturates the last row
  EXPECT_NE(shipped.sampling_text().find("(i + 1.5) / 64"), std::string::npos) << shipped.sampling_text();
  // The text says so too: the last row is r = 1, not r = 64.5 / 64.
  EXPECT_NE(shipped.sampling_text().find("the last sample (i = 63) clamped to x = 1"), std::string::npos) << shipped.sampling_text();
  EXPECT_EQ(plain.sampling_text().find("clamped"), std::string::npos) << plain.sampling_text();
}

/// Blender's shipped table_ggx_glass_E (tests/data/cycles_ggx_glass_E.txt): 16^3 values in
/// Cycles' order [z][y][x], x = rough = sqrt(alpha) fastest, y = mu, z the IOR coordinate.
std::vector<double> blender_ggx_glass_E() {
  std::ifstream in(std::string(BRDFBAKE_TEST_DATA) + "/cycles_ggx_glass_E.txt");
  std::vector<double> v;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream values(line);
    for (double x; values >> x;) v.push_back(x);
  }
  return v;
}

struct Difference {
  double max = 0, rms = 0;
};

/// E = E_R + E_T of the glass source `glass` at every node of the slices `z` (its model and its
/// axes: x = rough, y = mu, as the preset stores them), by glass_albedo at the production level
/// (~1e-9, below the preset's 2e-6), against Blender's values at the same nodes.
Difference against_blender(const Job& glass, const std::vector<int>& z, const std::vector<double>& blender) {
  const Axis mu = job_mu_axis(glass), rough = job_roughness_axis(glass, glass.size[1]), ior = job_ior_axis(glass, glass.size[2]);
  std::vector<double> d(z.size() * 256);
  parallel_items(static_cast<int>(d.size()), [&](int i) {
    const int x = i % 16, y = i / 16 % 16, k = z[i / 256];
    const double eta = glass_eta(glass, ior.parameter_at(k));
    const Estimate<2> e = glass_albedo(glass_model(glass), mu.parameter_at(y), rough.parameter_at(x), eta, production_level);
    d[i] = e.value[0] + e.value[1] - blender[(k * 16 + y) * 16 + x];
  }, {});
  Difference r;
  for (const double v : d) r.max = std::max(r.max, std::abs(v)), r.rms += v * v;
  r.rms = std::sqrt(r.rms / d.size());
  return r;
}

TEST(Presets, CyclesGlassIsBlendersShippedGgxGlassE) {
  // Cycles' own G2 for refraction, 1 / (1 + Lambda_v + Lambda_t), and its smooth refraction at
  // |eta - 1| < 1e-4 (slice z = 0, IOR 1 + 2e-8, where Blender stores ~1): the preset's glass
  // against Blender's Monte Carlo table (2^23 samples a texel, its noise ~1e-5), slices
  // 0, 1, 2, 5, 10 and 15 of 16. The Beta form misses by ~0.97 (slice 1) and the microfacet
  // forms at z = 0 by 0.5 (NoV 1e-4, alpha 1). At z = 0 one texel (NoV 1e-4, alpha 0.0044)
  // differs by ~8.5e-5: microfacets at v.h ~ 1e-4 reflect (F ~ 0.15 at IOR 1 + 2e-8), where
  // Cycles, computing the IOR in float, has IOR = 1 and F = 0.
  const Recipe r = preset("cycles");
  const auto table = std::find_if(r.tables.begin(), r.tables.end(), [](const TableJob& t) { return output_of(t).name == "ggx_glass_E"; });
  ASSERT_NE(table, r.tables.end());
  ASSERT_EQ(std::get<CombinedJob>(*table).channels.size(), 1u);
  const Job& glass = std::get<CombinedJob>(*table).channels[0].job;
  const std::vector<double> blender = blender_ggx_glass_E();
  ASSERT_EQ(blender.size(), 4096u);
  const Difference unit = against_blender(glass, {0}, blender), rest = against_blender(glass, {1, 2, 5, 10, 15}, blender);
  std::cout << "cycles preset against Blender's ggx_glass_E: slice 0 max " << unit.max << ", rms " << unit.rms
            << "; slices 1, 2, 5, 10, 15 max " << rest.max << ", rms " << rest.rms << "\n";
  EXPECT_LT(unit.max, 1e-4);
  EXPECT_LT(unit.rms, 1e-5);
  EXPECT_LT(rest.max, 3e-5);
  EXPECT_LT(rest.rms, 1e-5);
  // The Beta form fails it, and so does the microfacet form at z = 0 without the smooth rule.
  Job beta = glass, microfacet = glass;
  beta.transmission = TransmissionMasking::height_correlated;
  microfacet.smooth_refraction_within = 0;
  EXPECT_GT(against_blender(beta, {1}, blender).max, 0.5);
  EXPECT_GT(against_blender(microfacet, {0}, blender).max, 0.4);
}

}  // namespace
}  // namespace brdfbake
