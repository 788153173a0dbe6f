// SPDX-License-Identifier: MIT
// The C++ half of the WebGL2 test (run_webgl.mjs is the other): bakes every table of the given
// recipes with formats ktx2 and glsl into DIR/RECIPE/, states its lookup error as the bake does
// (bake/stated_lookup_error.h), and writes DIR/points.json: per table its files, lookup function,
// stated errors and the test points, each a node of the truth table (the same model baked on the
// fine node grid; 16N + 1 nodes for 1-D tables, so that they have >= 200) with its physical
// arguments (NoV, perceptual roughness r, IOR or F0), whether the GPU interpolates there and
// NoV >= 0.02 (the region held to lookup_error), and the truth's values there.
// Usage: webgl_points [--3d-size N] [--sheen-size N] DIR RECIPE.toml...   (for time, instead of the
// recipe's size: --3d-size bakes 3-D tables at N per axis (the truth of Cycles' 16^3 glass is 31^3
// albedos), --sheen-size tables with a sheen channel at N x N (a 128^2 sheen truth is 513^2 texels))
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "bake/stated_lookup_error.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"

namespace brdfbake {
namespace {

/// The shader argument an axis stands for, in the contract's argument order.
enum class Argument { NoV, roughness, ior };

Argument argument_of(const Axis& a) {
  if (a.parameter == "mu") return Argument::NoV;
  if (a.parameter == "alpha") return Argument::roughness;
  return Argument::ior;  // eta, IOR (leaving) or F0
}

/// The argument's value at axis coordinate x: NoV = mu, r = sqrt(alpha), the IOR (or F0) itself;
/// an infinite IOR (Cycles' range ends at inf) as 1e30, which the shader's f0-sqrt maps to 1.
double argument_value(const Axis& a, double x) {
  const double p = a.parameter_of(x);
  if (argument_of(a) == Argument::roughness) return std::sqrt(p);
  return std::isinf(p) ? 1e30 : p;
}

/// The lookup function's name: the table's name as an identifier, then _lookup.
std::string function_name(const std::string& table) {
  std::string s = table;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  }
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
  return s + "_lookup";
}

/// The truth's node indices of the test points: every corner, 64 random nodes on each face
/// (an argument at an end: NoV 0 or 1, r 0 or 1, the IOR range's ends) and 512 anywhere, seeded;
/// every node for a 1-D table.
std::vector<std::array<int, 3>> test_nodes(const Table& truth) {
  const int d = truth.dimensions();
  std::vector<std::array<int, 3>> nodes;
  if (d == 1) {
    for (int i = 0; i < truth.width(); ++i) nodes.push_back({i, 0, 0});
    return nodes;
  }
  std::mt19937_64 random(13);
  const auto any = [&](int k) { return std::uniform_int_distribution<int>(0, truth.axes[k].size - 1)(random); };
  for (int corner = 0; corner < (1 << d); ++corner) {
    std::array<int, 3> n{0, 0, 0};
    for (int k = 0; k < d; ++k) n[k] = corner >> k & 1 ? truth.axes[k].size - 1 : 0;
    nodes.push_back(n);
  }
  for (int k = 0; k < d; ++k) {
    for (int end = 0; end < 2; ++end) {
      for (int p = 0; p < 64; ++p) {
        std::array<int, 3> n{any(0), d > 1 ? any(1) : 0, d > 2 ? any(2) : 0};
        n[k] = end ? truth.axes[k].size - 1 : 0;
        nodes.push_back(n);
      }
    }
  }
  for (int p = 0; p < 512; ++p) nodes.push_back({any(0), any(1), d > 2 ? any(2) : 0});
  return nodes;
}

/// One test point: the arguments at the node's plain coordinates, in the lookup's order (unclamped:
/// the shader must clamp NoV to min_mu and the IOR coordinate itself), the held flag and the truth.
nlohmann::json test_point(const Table& t, const Table& truth, const std::array<int, 3>& node, double min_nov) {
  std::map<Argument, double> args;
  bool held = true;
  for (int k = 0; k < truth.dimensions(); ++k) {
    const Axis& a = truth.axes[k];
    const double x = a.coordinate(node[k]);
    args[argument_of(a)] = argument_value(a, static_cast<double>(node[k]) / (a.size - 1));
    held = held && interpolated(t.axes[k], x) && !(a.parameter == "mu" && a.parameter_of(x) < min_nov);
  }
  nlohmann::json ordered = nlohmann::json::array(), values = nlohmann::json::array();
  for (const auto& [_, v] : args) ordered.push_back(v);
  for (int c = 0; c < truth.channel_count(); ++c) values.push_back(truth.at(node[0], node[1], node[2], c));
  return {{"args", ordered}, {"held", held}, {"truth", values}};
}

/// The arguments of the table's lookup function, in the contract's order.
nlohmann::json argument_names(const Table& t) {
  std::set<Argument> used;
  for (const Axis& a : t.axes) used.insert(argument_of(a));
  nlohmann::json names = nlohmann::json::array();
  for (Argument a : used) names.push_back(a == Argument::NoV ? "NoV" : a == Argument::roughness ? "roughness" : "ior");
  return names;
}

/// The formats the test reads: ktx2 and the generated lookup (glsl, once the format exists).
std::vector<Format> test_formats() {
  std::vector<Format> f{Format::ktx2};
  if (const auto glsl = format_names.parse("glsl")) f.push_back(*glsl);
  return f;
}

/// Whether any source of `job` is of kind `kind`.
bool has_kind(const TableJob& job, std::string_view kind) {
  if (const Job* j = std::get_if<Job>(&job)) return j->kind->name == kind;
  for (const ChannelSource& s : std::get<CombinedJob>(job).channels) {
    if (s.job.kind->name == kind) return true;
  }
  return false;
}

/// `job` at n per axis (its layout, storage and conventions kept), where n > 0.
TableJob resized(TableJob job, int n) {
  if (n <= 0) return job;
  const std::vector<int> size(size_of(job).size(), n);
  if (Job* j = std::get_if<Job>(&job)) j->size = size;
  else for (ChannelSource& s : std::get<CombinedJob>(job).channels) s.job.size = size;
  return job;
}

/// `job` as the test bakes it: 3-D tables at size_3d per axis, tables with a sheen channel at
/// sheen_size (the sheen quadrature costs ~300x dfg's per texel, and the truth has 16x the texels).
TableJob for_time(const TableJob& job, int size_3d, int sheen_size) {
  if (size_of(job).size() == 3) return resized(job, size_3d);
  return has_kind(job, "sheen") ? resized(job, sheen_size) : job;
}

nlohmann::json bake_for_webgl(const TableJob& job, const std::filesystem::path& dir) {
  TableJob plain = job;
  std::visit([](auto& j) { j.formats = {}; }, plain);  // stated below, with the truth the test reads too
  Table t = bake(plain);
  TableJob truth_spec = truth_job(job);
  if (size_of(job).size() == 1) {
    std::visit([&](auto& j) {
      if constexpr (std::is_same_v<std::decay_t<decltype(j)>, Job>) j.size[0] = 4 * (j.size[0] - 1) + 1;
      else for (ChannelSource& s : j.channels) s.job.size[0] = 4 * (s.job.size[0] - 1) + 1;
    }, truth_spec);
  }
  const Table truth = bake(truth_spec);
  const Table stated_truth = size_of(job).size() == 1 ? bake(truth_job(job)) : truth;
  state_lookup_error(t, job, stated_truth);  // what the file states, to 3 digits
  const Job* single = std::get_if<Job>(&job);
  const double min_nov = single ? single->lookup_min_nov : Job{}.lookup_min_nov;
  const LookupError e = measured_lookup_error(t, stated_truth, t.storage, min_nov);  // the same, in full
  TableOutput out = output_of(job);
  out.formats = test_formats();
  out.ktx2_2d = t.ktx2_2d = t.dimensions() == 1;  // WebGL has no 1-D textures
  write_table(t, out, dir.string());
  nlohmann::json points = nlohmann::json::array();
  for (const auto& node : test_nodes(truth)) points.push_back(test_point(t, truth, node, min_nov));
  return {{"name", t.name},
          {"ktx2", (dir / (t.name + ".ktx2")).string()},
          {"glsl", out.formats.size() > 1 ? (dir / (t.name + ".glsl")).string() : ""},
          {"function", function_name(t.name)},
          {"arguments", argument_names(t)},
          {"dimensions", t.dimensions()},
          {"size", [&] { std::vector<int> n; for (const Axis& a : t.axes) n.push_back(a.size); return n; }()},
          {"channels", t.channel_count()},
          {"storage", name(t.storage)},
          {"lookup_error", e.inside},
          {"lookup_error_everywhere", e.everywhere},
          {"points", points}};
}

}  // namespace
}  // namespace brdfbake

int main(int argc, char** argv) {
  using namespace brdfbake;
  std::vector<std::string> args(argv + 1, argv + argc);
  int size_3d = 0, sheen_size = 0;
  while (args.size() > 1 && (args[0] == "--3d-size" || args[0] == "--sheen-size")) {
    (args[0] == "--3d-size" ? size_3d : sheen_size) = std::stoi(args[1]);
    args.erase(args.begin(), args.begin() + 2);
  }
  if (args.size() < 2) {
    std::cerr << "usage: webgl_points [--3d-size N] [--sheen-size N] DIR RECIPE.toml...\n";
    return 2;
  }
  const std::filesystem::path dir = args[0];
  nlohmann::json tables = nlohmann::json::array();
  try {
    for (size_t i = 1; i < args.size(); ++i) {
      const Recipe recipe = load_recipe(args[i]);
      const std::string stem = std::filesystem::path(args[i]).stem().string();
      std::filesystem::create_directories(dir / stem);
      for (const TableJob& job : recipe.tables) {
        const auto start = std::chrono::steady_clock::now();
        nlohmann::json table = bake_for_webgl(for_time(job, size_3d, sheen_size), dir / stem);
        table["recipe"] = stem;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cerr << "webgl_points: " << stem << "/" << table["name"].get<std::string>() << ": " << table["points"].size()
                  << " points, table and truth baked in " << std::fixed << std::setprecision(1) << s << " s\n";
        tables.push_back(std::move(table));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "webgl_points: " << e.what() << "\n";
    return 2;
  }
  std::ofstream(dir / "points.json") << tables.dump() << "\n";
  return 0;
}
