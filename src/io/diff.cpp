// SPDX-License-Identifier: MIT
#include "brdfbake/io/diff.h"

#include <Imath/half.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "brdfbake/io/preview.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/tables/job.h"

namespace brdfbake {

namespace {

/// Model differences both tables state (a table without the attribute says nothing about it).
void model_mismatches(const Table& g, const Table& n, std::vector<std::string>& m) {
  for (const char* key : {"distribution", "masking", "layout"}) {
    const std::string a = g.attribute(key), b = n.attribute(key);
    if (!a.empty() && !b.empty() && a != b) m.push_back(std::string(key) + ": golden " + a + ", new " + b);
  }
}

/// The differences in what the two tables are, before any value is compared. With
/// `ignore_metadata` only the shape counts: dimensions, axis sizes and channel count.
std::vector<std::string> structure_mismatches(const Table& g, const Table& n, bool ignore_metadata) {
  std::vector<std::string> m;
  auto differ = [&](const std::string& what, const std::string& a, const std::string& b) {
    if (a != b) m.push_back(one_line(what + ": golden " + a + ", new " + b));
  };
  differ("dimensions", std::to_string(g.dimensions()) + "-D", std::to_string(n.dimensions()) + "-D");
  differ("channel count", std::to_string(g.channel_count()), std::to_string(n.channel_count()));
  const char* axis_name[3] = {"x", "y", "z"};
  for (int a = 0; a < std::min(g.dimensions(), n.dimensions()) && a < 3; ++a) {
    differ(std::string("axis ") + axis_name[a] + " size", std::to_string(g.axes[a].size), std::to_string(n.axes[a].size));
  }
  if (ignore_metadata) return m;
  for (int c = 0; c < std::min(g.channel_count(), n.channel_count()); ++c) {
    differ("channel " + std::to_string(c) + " name", g.channels[c].name, n.channels[c].name);
  }
  for (int a = 0; a < std::min(g.dimensions(), n.dimensions()) && a < 3; ++a) {
    const Axis &ga = g.axes[a], &na = n.axes[a];
    const std::string axis = std::string("axis ") + axis_name[a] + " ";
    differ(axis + "name", ga.name, na.name);
    differ(axis + "parameter", ga.parameter, na.parameter);
    differ(axis + "mapping", ga.mapping_text(), na.mapping_text());
    differ(axis + "sampling", ga.sampling_text(), na.sampling_text());
  }
  model_mismatches(g, n, m);
  return m;
}

/// The absolute tolerance of channel c: given, else (when no tolerance is given at all) the
/// golden's stated estimate (rounding comes on top, per value); -1: not applied.
double abs_tolerance(const TableDiff& d, const Table& g, int c, const DiffTolerance& tol) {
  if (tol.abs) return *tol.abs;
  if (d.tolerance_given) return -1;
  return g.max_error(c);
}

/// The absolute limit for golden value a in a texel whose largest |golden| is texel_max: the
/// channel's absolute tolerance, plus (defaulted) the rounding at a; -1: none.
double absolute_limit(const TableDiff& d, const ChannelDiff& r, double a, double texel_max) {
  if (r.abs_tolerance < 0) return -1;
  return r.abs_tolerance +
         (r.rounding ? rounding_allowance(d.golden_pixels, d.candidate_pixels, a, texel_max, d.candidate_srgb) : 0.0);
}

/// The largest |value| of the texel holding value i (what RGBE rounds relative to).
double texel_max(const Table& t, size_t i) {
  const size_t n = size_t(t.channel_count()), first = i / n * n;
  double m = 0;
  for (size_t k = first; k < first + n; ++k) m = std::max(m, std::abs(t.values[k]));
  return m;
}

/// How far a value may move under the tolerances given: the most lenient of them, in absolute terms.
double allowance(double a, double b, double limit, const DiffTolerance& tol, PixelType p) {
  const double magnitude = std::max(std::abs(a), std::abs(b));
  double allowed = std::max(limit, 0.0);
  if (tol.rel) allowed = std::max(allowed, *tol.rel * magnitude);
  if (tol.ulps) allowed = std::max(allowed, double(*tol.ulps) * storage_unit(p, magnitude));
  return allowed;
}

ChannelDiff compare_channel(TableDiff& d, const Table& g, const Table& n, int c, const DiffTolerance& tol) {
  ChannelDiff r;
  r.name = g.channels[c].name;
  r.abs_tolerance = abs_tolerance(d, g, c, tol);
  r.rounding = !d.tolerance_given;
  const int channels = g.channel_count();
  double sum2 = 0, worst_excess = -std::numeric_limits<double>::infinity();
  size_t count = 0, largest = c;
  for (size_t i = c; i < g.values.size(); i += channels, ++count) {
    const double a = g.values[i], b = n.values[i], e = std::abs(b - a);
    const double rel = e == 0 ? 0 : e / std::max(std::abs(a), std::abs(b));
    // RGBE's units are those of the texel's largest component (storage_unit), not of the value.
    const int64_t ulps = d.ulp_type == PixelType::rgbe ? std::llround(e / storage_unit(PixelType::rgbe, texel_max(g, i)))
                                                       : ulp_distance(a, b, d.ulp_type);
    sum2 += e * e;
    r.max_rel = std::max(r.max_rel, rel);
    r.max_ulps = std::max(r.max_ulps, ulps);
    const double limit = absolute_limit(d, r, a, texel_max(g, i));
    const bool pass = (limit >= 0 && e <= limit) || (tol.rel && rel <= *tol.rel) ||
                      (tol.ulps && ulps <= *tol.ulps);
    r.exceeding += pass ? 0 : 1;
    d.beyond[i] = !pass;
    if (e > r.max_abs) r.max_abs = e, largest = i;
    // The worst texel: the largest excess over its tolerance among failing values.
    const double excess = e - allowance(a, b, limit, tol, d.ulp_type);
    if (!pass && excess > worst_excess) worst_excess = excess, r.worst = i;
  }
  if (r.exceeding == 0) r.worst = largest;  // none fails: the largest difference
  if (r.worst < g.values.size()) r.golden_value = g.values[r.worst], r.new_value = n.values[r.worst];
  r.worst /= channels;
  r.rms = count ? std::sqrt(sum2 / count) : 0;
  return r;
}

std::string axis_value(const Axis& a, int i) { return a.name + " " + format_number(a.coordinate(i), 6); }

}  // namespace

bool TableDiff::equal() const {
  if (!mismatches.empty()) return false;
  return std::all_of(channels.begin(), channels.end(), [](const ChannelDiff& c) { return c.exceeding == 0; });
}

int64_t ulp_distance(double a, double b, Precision p) {
  if (is_unorm(p)) return ulp_distance(a, b, pixel_type(p));
  // Map each value to an integer that is monotone in the value (sign-magnitude to two's complement).
  auto ordinal = [p](double v) -> int64_t {
    if (p == Precision::half) {
      const uint16_t bits = half(static_cast<float>(v)).bits();
      return bits & 0x8000 ? -int64_t(bits & 0x7fff) : int64_t(bits);
    }
    const uint32_t bits = std::bit_cast<uint32_t>(static_cast<float>(v));
    return bits & 0x80000000u ? -int64_t(bits & 0x7fffffffu) : int64_t(bits);
  };
  return std::abs(ordinal(a) - ordinal(b));
}

namespace {

/// The storage precision of a pixel type.
Precision precision_of(PixelType p) {
  switch (p) {
    case PixelType::unorm8: return Precision::unorm8;
    case PixelType::unorm16: return Precision::unorm16;
    case PixelType::half: return Precision::half;
    case PixelType::rgbe:
    case PixelType::float32: break;
  }
  return Precision::float32;
}

}  // namespace

int64_t ulp_distance(double a, double b, PixelType p) {
  if (p == PixelType::rgbe) return std::llround(std::abs(a - b) / storage_unit(p, std::max(std::abs(a), std::abs(b))));
  const Precision q = precision_of(p);
  if (!is_unorm(q)) return ulp_distance(a, b, q);
  // Steps of 1 / (2^bits - 1) (unorm values are k / 65535 or k / 255 exactly, so llround recovers k).
  return std::abs(std::llround(a * unorm_scale(q)) - std::llround(b * unorm_scale(q)));
}

std::string name(PixelType p) {
  switch (p) {
    case PixelType::rgbe: return "RGBE (8-bit mantissas, shared exponent)";
    case PixelType::unorm8: return "8-bit unsigned normalised";
    case PixelType::unorm16: return "16-bit unsigned normalised";
    case PixelType::half: return "half";
    case PixelType::float32: break;
  }
  return "float";
}

PixelType pixel_type(Precision p) {
  switch (p) {
    case Precision::unorm8: return PixelType::unorm8;
    case Precision::unorm16: return PixelType::unorm16;
    case Precision::half: return PixelType::half;
    case Precision::float32: break;
  }
  return PixelType::float32;
}

PixelType pixel_type(const ReadFacts& f) { return f.rgbe ? PixelType::rgbe : pixel_type(f.pixels); }

PixelType coarser(PixelType a, PixelType b) { return std::min(a, b); }  // the enum is ordered coarse to fine

double storage_unit(PixelType p, double v) {
  // RGBE: M = f 2^E with f in [0.5, 1) has mantissas k 2^(E - 8); E - 8 = ilogb(M) - 7. An all-zero
  // pixel is stored exactly: the smallest step there is (exponent byte 0 means zero).
  if (p == PixelType::rgbe) return v == 0 ? std::ldexp(1.0, -136) : std::ldexp(1.0, std::ilogb(std::abs(v)) - 7);
  if (is_unorm(precision_of(p))) return 1.0 / unorm_scale(precision_of(p));
  // The exponent of |v|, clamped at the smallest normal one (subnormals share its spacing).
  const bool is_half = p == PixelType::half;
  const int min_exponent = is_half ? -14 : -126, mantissa_bits = is_half ? 10 : 23;
  const int e = v == 0 ? min_exponent : std::max(std::ilogb(v), min_exponent);
  return std::ldexp(1.0, e - mantissa_bits);
}

double rounding_allowance(PixelType golden_pixels, PixelType candidate_pixels, double g) {
  return rounding_allowance(golden_pixels, candidate_pixels, g, std::abs(g), false);
}

namespace {

/// The unit of `p` for value v in a texel whose largest |value| is m.
double unit_at(PixelType p, double v, double m) { return storage_unit(p, p == PixelType::rgbe ? m : std::abs(v)); }

}  // namespace

double rounding_allowance(PixelType golden_pixels, PixelType candidate_pixels, double g, double texel_max, bool candidate_srgb) {
  double candidate = unit_at(candidate_pixels, g, texel_max);
  if (candidate_srgb) {
    // The candidate's steps are steps of the encoded value e = srgb(g): in linear terms a step
    // times the curve's slope, taken at the top of the two steps above e (the slope only grows).
    const double e = linear_to_srgb(std::min(std::abs(g), 1.0));
    const double step = unit_at(candidate_pixels, e, linear_to_srgb(std::min(texel_max, 1.0)));
    candidate = step * srgb_slope(std::min(e + 2 * step, 1.0));
  }
  return 2 * std::max(unit_at(golden_pixels, g, texel_max), candidate);
}

double srgb_to_linear(double v) {
  const double a = std::abs(v), l = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
  return std::copysign(l, v);
}

double srgb_slope(double v) {
  const double a = std::abs(v);
  return a <= 0.04045 ? 1 / 12.92 : 2.4 / 1.055 * std::pow((a + 0.055) / 1.055, 1.4);
}

double linear_to_srgb(double v) {
  const double a = std::abs(v), e = a <= 0.0031308 ? 12.92 * a : 1.055 * std::pow(a, 1 / 2.4) - 0.055;
  return std::copysign(e, v);
}

Table as_stored(Table t) {
  for (double& v : t.values) v = stored_value(v, t.storage);
  return t;
}

namespace {

TableDiff compare_tables(const Table& golden, const Table& candidate, const DiffTolerance& tol, PixelType golden_pixels,
                         PixelType candidate_pixels, bool candidate_srgb) {
  TableDiff d;
  d.shape = golden;
  d.tolerance_given = tol.given();
  d.candidate_srgb = candidate_srgb;
  d.mismatches = structure_mismatches(golden, candidate, tol.ignore_metadata);
  if (!d.mismatches.empty()) return d;
  d.ulp_type = coarser(golden_pixels, candidate_pixels);
  d.golden_pixels = golden_pixels, d.candidate_pixels = candidate_pixels;
  d.beyond.assign(golden.values.size(), false);
  for (int c = 0; c < golden.channel_count(); ++c) d.channels.push_back(compare_channel(d, golden, candidate, c, tol));
  d.difference.resize(golden.values.size());
  for (size_t i = 0; i < golden.values.size(); ++i) d.difference[i] = std::abs(candidate.values[i] - golden.values[i]);
  return d;
}

}  // namespace

TableDiff diff_tables(const Table& golden, const Table& candidate, const DiffTolerance& tol, PixelType golden_pixels,
                      PixelType candidate_pixels) {
  return compare_tables(golden, candidate, tol, golden_pixels, candidate_pixels, false);
}

TableDiff diff_tables(const Table& golden, const Table& candidate, const DiffTolerance& tol) {
  return diff_tables(golden, candidate, tol, pixel_type(golden.storage), pixel_type(candidate.storage));
}

namespace {

/// The rounding a default tolerance adds, in words.
std::string rounding_text(const TableDiff& d, const ChannelDiff& c) {
  if (!c.rounding) return "";
  return " + 2 units of " + name(d.ulp_type) + " rounding at each golden value";
}

/// Where the absolute tolerance came from: never from the candidate.
std::string tolerance_origin(const TableDiff& d) {
  return d.tolerance_given ? "given on the command line" : "from the golden file " + d.golden;
}

}  // namespace

std::string texel_coordinates(const Table& t, size_t texel) {
  const int x = static_cast<int>(texel % t.width());
  const int y = static_cast<int>(texel / t.width() % t.height());
  const int z = static_cast<int>(texel / t.width() / t.height());
  std::string s = axis_value(t.axes[0], x);
  if (t.dimensions() > 1) s += ", " + axis_value(t.axes[1], y);
  if (t.dimensions() > 2) s += ", " + axis_value(t.axes[2], z);
  return s + " (texel " + t.texel_label(texel) + ")";
}

std::string diff_text(const TableDiff& d) {
  std::string s = d.golden + " vs " + d.candidate + ": ";
  if (!d.mismatches.empty()) {
    s += "different tables\n";
    for (const std::string& m : d.mismatches) s += "  " + m + "\n";
    return s;
  }
  // No channels: a comparison of bytes (a preview), which has no tolerance.
  s += d.equal() ? (d.channels.empty() ? "the same bytes" : "equal within tolerance") : "DIFFERENT";
  s += d.channels.empty() ? "\n" : " (tolerance " + tolerance_origin(d) + ")\n";
  for (const ChannelDiff& c : d.channels) {
    s += "  channel " + c.name + ": max abs " + format_number(c.max_abs, 3) + ", max rel " + format_number(c.max_rel, 3) +
         ", rms " + format_number(c.rms, 3) + ", max ulps " + std::to_string(c.max_ulps) + " (" + name(d.ulp_type) +
         "), " + std::to_string(c.exceeding) + " values beyond tolerance" +
         (c.abs_tolerance >= 0 ? " (abs " + format_number(c.abs_tolerance, 3) + rounding_text(d, c) + ")" : "") + "\n";
    if (c.max_abs == 0) continue;  // no worst texel to name
    s += "    worst at " + texel_coordinates(d.shape, c.worst) + ": golden " + format_number(c.golden_value, 9) +
         ", new " + format_number(c.new_value, 9) + "\n";
  }
  return s;
}

nlohmann::json diff_json(const TableDiff& d) {
  nlohmann::json j{{"golden", d.golden}, {"new", d.candidate}, {"equal", d.equal()}, {"mismatches", d.mismatches}};
  if (!d.channels.empty()) j["tolerance"] = tolerance_origin(d);
  j["channels"] = nlohmann::json::array();
  for (const ChannelDiff& c : d.channels) {
    const size_t x = c.worst % d.shape.width(), y = c.worst / d.shape.width() % d.shape.height();
    nlohmann::json texel{{"index", c.worst}, {"x", x}, {"coordinates", texel_coordinates(d.shape, c.worst)},
                         {"golden", c.golden_value}, {"new", c.new_value}};
    if (d.shape.dimensions() > 1) texel["y"] = y;
    j["channels"].push_back({{"name", c.name}, {"max_abs", c.max_abs}, {"max_rel", c.max_rel}, {"rms", c.rms},
                             {"max_ulps", c.max_ulps}, {"ulp_precision", name(d.ulp_type)},
                             {"exceeding", c.exceeding}, {"abs_tolerance", c.abs_tolerance}, {"rounding", c.rounding},
                             {"worst", texel}});
  }
  return j;
}

bool PathDiff::equal() const {
  return one_sided.empty() && std::all_of(tables.begin(), tables.end(), [](const TableDiff& t) { return t.equal(); });
}

namespace {

/// The names of the table files in `dir`, sorted.
std::set<std::string> table_files(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".exr" || ext == ".ktx2" || ext == ".tiff" || ext == ".hdr")) names.insert(e.path().filename().string());
  }
  if (ec) throw ReadError(dir.string() + ": cannot list the directory: " + ec.message());
  return names;
}

TableDiff diff_files(const std::string& golden, const std::string& candidate, const DiffTolerance& tol, const CandidateMapping& m) {
  // The pixel types as read_table found them: a pipe (diff g.exr <(cat n.exr)) cannot be opened again.
  ReadFacts golden_file, candidate_file;
  const Table g = read_table(golden, &golden_file);
  const Table n = map_candidate(read_table(candidate, &candidate_file), m, candidate_file.channel_names, candidate);
  TableDiff d = compare_tables(g, n, tol, pixel_type(golden_file), pixel_type(candidate_file), m.srgb);
  d.golden = golden, d.candidate = candidate;
  return d;
}

}  // namespace

PathDiff diff_paths(const std::string& golden, const std::string& candidate, const DiffTolerance& tol, const CandidateMapping& mapping) {
  namespace fs = std::filesystem;
  PathDiff r;
  const bool gdir = fs::is_directory(golden), ndir = fs::is_directory(candidate);
  if (gdir != ndir) {
    throw ReadError((gdir ? candidate : golden) + ": not a directory, while " + (gdir ? golden : candidate) + " is one");
  }
  if (!gdir) {
    r.tables.push_back(diff_files(golden, candidate, tol, mapping));
    return r;
  }
  const std::set<std::string> g = table_files(golden), n = table_files(candidate);
  if (g.empty() && n.empty()) throw ReadError(golden + " and " + candidate + ": nothing to compare (no .exr, .ktx2, .tiff or .hdr file in either)");
  for (const std::string& name : g) {
    if (!n.count(name)) r.one_sided.push_back("only in " + golden + ": " + name);
  }
  for (const std::string& name : n) {
    if (!g.count(name)) r.one_sided.push_back("only in " + candidate + ": " + name);
  }
  for (const std::string& name : g) {
    if (n.count(name)) {
      r.tables.push_back(diff_files((fs::path(golden) / name).string(), (fs::path(candidate) / name).string(), tol, mapping));
    }
  }
  return r;
}

std::string diff_text(const PathDiff& d) {
  std::string s;
  for (const TableDiff& t : d.tables) s += diff_text(t);
  for (const std::string& o : d.one_sided) s += o + "\n";
  size_t different = std::count_if(d.tables.begin(), d.tables.end(), [](const TableDiff& t) { return !t.equal(); });
  if (d.tables.size() + d.one_sided.size() > 1 || !d.one_sided.empty()) {
    s += std::to_string(d.tables.size()) + " tables compared, " + std::to_string(different) + " different, " +
         std::to_string(d.one_sided.size()) + " on one side only\n";
  }
  return s;
}

nlohmann::json diff_json(const PathDiff& d) {
  nlohmann::json j{{"equal", d.equal()}, {"one_sided", d.one_sided}, {"tables", nlohmann::json::array()}};
  for (const TableDiff& t : d.tables) j["tables"].push_back(diff_json(t));
  return j;
}

}  // namespace brdfbake
