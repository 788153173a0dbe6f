// SPDX-License-Identifier: MIT
#include "bake/stated_lookup_error.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "brdfbake/tables/bake.h"

namespace brdfbake {

double texel_position(const Axis& a, double x) {
  const double clamped = std::clamp(x, a.min_x, a.max_x);
  const double plain = (a.grid == Grid::texel_center ? clamped * a.size - 0.5 : clamped * (a.size - 1)) - a.shift;
  return a.flipped ? (a.size - 1) - plain : plain;
}

bool interpolated(const Axis& a, double x) {
  const double u = texel_position(a, x);
  return u >= 0 && u <= a.size - 1;
}

namespace {

/// The two texels a linear sampler blends along one axis (clamped to the edge) and the weight of the second.
struct Tap {
  int i0, i1;
  double f;
};

Tap tap(const Axis& a, double x) {
  const double u = texel_position(a, x);
  const double fl = std::floor(u);
  const int i = static_cast<int>(fl);
  return {std::clamp(i, 0, a.size - 1), std::clamp(i + 1, 0, a.size - 1), u - fl};
}

}  // namespace

double gpu_lookup(const Table& t, int c, std::span<const double> x, Precision storage) {
  const int d = t.dimensions();
  std::array<Tap, 3> taps{Tap{0, 0, 0}, Tap{0, 0, 0}, Tap{0, 0, 0}};
  for (int k = 0; k < d; ++k) taps[k] = tap(t.axes[k], x[k]);
  double sum = 0;
  // The 2^d corners of the cell, each weighted by the product of its per-axis weights.
  for (int corner = 0; corner < (1 << d); ++corner) {
    std::array<int, 3> i{0, 0, 0};
    double w = 1;
    for (int k = 0; k < d; ++k) {
      const bool second = corner >> k & 1;
      i[k] = second ? taps[k].i1 : taps[k].i0;
      w *= second ? taps[k].f : 1 - taps[k].f;
    }
    if (w != 0) sum += w * stored_value(t.at(i[0], i[1], i[2], c), storage);
  }
  return sum;
}

int truth_nodes(int n, Grid grid, int dimensions) {
  const int per_spacing = dimensions > 2 ? 2 : 4;
  return per_spacing * (grid == Grid::node ? n - 1 : n) + 1;
}

namespace {

/// `job` with no files to write (its truth is not a table of the recipe's).
template <class J>
J unwritten(J job) {
  job.name += " (truth)";
  job.formats = {};
  job.recipe_entry = "";
  return job;
}

/// The truth of one kind's job: its model on the truth nodes, the plain axes but for the clamps.
Job truth_of(Job j) {
  const int d = static_cast<int>(j.size.size());
  for (int& n : j.size) n = truth_nodes(n, j.grid, d);
  j.grid = j.ior.grid = Grid::node;
  j.compat_shipped = j.flip_y = false;
  j.auto_size = j.auto_precision = false;
  if (j.method == Method::mc) j.method = Method::automatic;  // the function, not another draw of its noise
  return unwritten(std::move(j));
}

/// The storage-independent sample coordinates of sample `texel` of `truth`, one per axis.
std::array<double, 3> coordinates(const Table& truth, size_t texel) {
  const int w = truth.width(), h = truth.height();
  const std::array<int, 3> i{static_cast<int>(texel % w), static_cast<int>(texel / w % h), static_cast<int>(texel / w / h)};
  std::array<double, 3> x{0, 0, 0};
  for (int k = 0; k < truth.dimensions(); ++k) x[k] = truth.axes[k].coordinate(i[k]);
  return x;
}

/// True at view directions below min_nov (the grazing layer, stated but not held to the error).
bool grazing(const Table& truth, const std::array<double, 3>& x, double min_nov) {
  for (int k = 0; k < truth.dimensions(); ++k) {
    const Axis& a = truth.axes[k];
    if (a.parameter == "mu" && a.parameter_of(x[k]) < min_nov) return true;
  }
  return false;
}

bool inside(const Table& t, const std::array<double, 3>& x) {
  for (int k = 0; k < t.dimensions(); ++k) {
    if (!interpolated(t.axes[k], x[k])) return false;
  }
  return true;
}

}  // namespace

TableJob truth_job(const TableJob& job) {
  if (const Job* j = std::get_if<Job>(&job)) return truth_of(*j);
  CombinedJob c = std::get<CombinedJob>(job);
  for (ChannelSource& s : c.channels) s.job = truth_of(s.job);
  return unwritten(std::move(c));
}

LookupError measured_lookup_error(const Table& t, const Table& truth, Precision storage, double min_nov) {
  LookupError e;
  const size_t texels = truth.values.size() / truth.channel_count();
  for (size_t texel = 0; texel < texels; ++texel) {
    const std::array<double, 3> x = coordinates(truth, texel);
    const bool held = inside(t, x) && !grazing(truth, x, min_nov);
    for (int c = 0; c < t.channel_count(); ++c) {
      const double v = truth.values[texel * truth.channel_count() + c];
      const double d = std::abs(gpu_lookup(t, c, std::span(x.data(), t.dimensions()), storage) - v) / std::max(1.0, std::abs(v));
      e.everywhere = std::max(e.everywhere, d);
      if (held) e.inside = std::max(e.inside, d);
    }
  }
  return e;
}

bool ships_lookup_code(const TableOutput& output) {
  return std::any_of(output.formats.begin(), output.formats.end(), [](Format f) { return f == Format::glsl || f == Format::hlsl; });
}

void state_lookup_error(Table& t, const TableJob& job, const Table& truth) {
  const Job* single = std::get_if<Job>(&job);
  const double min_nov = single ? single->lookup_min_nov : Job{}.lookup_min_nov;
  const LookupError e = measured_lookup_error(t, truth, t.storage, min_nov);
  t.lookup_error = e.inside;
  t.attributes.push_back({"lookup_error", format_number(e.inside, 3)});
  t.attributes.push_back({"lookup_error_everywhere", format_number(e.everywhere, 3)});
  t.attributes.push_back(
      {"lookup_error.measured",
       std::string(t.dimensions() > 2 ? "trilinear" : t.dimensions() > 1 ? "bilinear" : "linear") +
           " lookup (clamp to edge) of the values as stored (" + name(t.storage) +
           ") at the texel positions the generated lookup code reads, against the same model baked at " + truth.shape_text() +
           " nodes (" + (t.dimensions() > 2 ? "the samples and midpoints" : "the samples, midpoints and quarter points") +
           "), |lookup - truth| / max(1, |truth|): " + format_number(e.inside, 3) +
           " where the GPU interpolates and NoV >= " + format_number(min_nov, 3) + ", " + format_number(e.everywhere, 3) +
           " everywhere (clamped edges, grazing layer)"});
}

void state_lookup_error(Table& t, const TableJob& job, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  state_lookup_error(t, job, bake(truth_job(job), progress));
  t.integration_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace brdfbake
