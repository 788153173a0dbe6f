// SPDX-License-Identifier: MIT
#include "brdfbake/recipe/recipe.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "brdfbake/io/input_file.h"
#include "brdfbake/io/ktx2.h"
#include "brdfbake/tables/combine.h"
#include "brdfbake/tables/ladder.h"

namespace brdfbake {

namespace {

constexpr int min_size = 2, max_size = 4096, max_size_3d = 256;
constexpr double min_lookup_tolerance = 2e-5;  ///< size = "auto" (see where it is checked)
/// Recipes are a few kB (the largest preset is 2 kB); the recipe fuzzer runs inputs up to this size.
constexpr size_t max_recipe_bytes = 65536;
/// Keys, tables and arrays nest a few levels in a recipe ([[table.channel]] is 2); toml++ recurses
/// once per level, and 40 000 (an 80 kB dotted key or table header) overflowed its stack.
constexpr int max_recipe_nesting = 32;

/// The smallest tolerance method = "auto" can be asked for: the error the ladder's finest level
/// measured for the kind on the default tables (tables/ladder.h).
double reachable_tolerance(TableKind kind) { return quadrature_ladder().back().expected_error(kind); }

/// Edit distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return d[b.size()];
}

std::string one_of(const std::vector<std::string>& allowed) {
  std::string s;
  for (size_t i = 0; i < allowed.size(); ++i) {
    s += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + allowed[i];
  }
  return s;
}

/// The index of the character that ends the string starting at text[at] (a quote): TOML's basic
/// ("...", escapes) and literal ('...') strings, and their multi-line forms ("""...""", '''...''');
/// text.size() if it never ends. An unterminated one-line string ends before its line's newline.
size_t string_end(std::string_view text, size_t at) {
  const char quote = text[at];
  const std::string triple(3, quote);
  const bool basic = quote == '"', multi_line = text.substr(at, 3) == triple;
  for (size_t i = at + (multi_line ? 3 : 1); i < text.size(); ++i) {
    if (basic && text[i] == '\\') {
      ++i;  // the escaped character, a quote included
    } else if (!multi_line) {
      if (text[i] == quote) return i;
      if (text[i] == '\n') return i - 1;  // unterminated: toml++ reports it
    } else if (text.substr(i, 3) == triple) {
      // Up to two more quotes belong to the string ("""a""""" is a"): it ends at the last.
      size_t end = i + 2;
      while (end + 1 < text.size() && end < i + 4 && text[end + 1] == quote) ++end;
      return end;
    }
  }
  return text.size();
}

/// The line on which `text` first nests deeper than `limit`, or 0 if it never does. Outside strings
/// and comments, the depth is the open brackets ([ and {: tables, arrays, inline tables) plus the
/// dots of the dotted key each of them and the current line are in: at least toml++'s depth (a
/// float's point counts too, which only overstates it by one).
int line_nested_beyond(std::string_view text, int limit) {
  std::vector<int> saved_dots;  // per open bracket, the dots of the key it opened in
  int outer = 0, dots = 0, line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      const size_t end = std::min(string_end(text, i), text.size() - 1);
      line += static_cast<int>(std::count(text.begin() + i, text.begin() + end + 1, '\n'));
      i = end;
    } else if (c == '#') {
      i = std::min(text.find('\n', i), text.size()) - 1;  // the newline ends the comment
    } else if (c == '\n' || c == ',') {
      line += c == '\n';
      dots = 0;
    } else if (c == '.') {
      ++dots;
    } else if (c == '[' || c == '{') {
      saved_dots.push_back(dots);
      outer += dots + 1, dots = 0;
    } else if ((c == ']' || c == '}') && !saved_dots.empty()) {
      dots = saved_dots.back();
      outer -= dots + 1;
      saved_dots.pop_back();
    }
    if (outer + dots > limit) return line;
  }
  return 0;
}

/// Refuses, before toml++ parses it, a recipe larger or deeper than any recipe is.
void check_recipe_limits(std::string_view text, const std::string& path) {
  if (text.size() > max_recipe_bytes) {
    throw RecipeError(one_line(path + ": " + std::to_string(text.size()) + " bytes, more than the " +
                               std::to_string(max_recipe_bytes) + " a recipe may hold"));
  }
  if (const int line = line_nested_beyond(text, max_recipe_nesting)) {
    throw RecipeError(one_line(path + ":" + std::to_string(line) + ": keys, tables and arrays nest more than " +
                               std::to_string(max_recipe_nesting) + " levels deep"));
  }
}

/// Reads one recipe, keeping the file name and the line of every message.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
    if (const auto it = origin_.find(at); it != origin_.end()) at = it->second;  // a merged channel's key
    const int line = at ? static_cast<int>(at->source().begin.line) : 0;
    throw RecipeError(one_line(path_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what));
  }

  /// Rejects keys outside `known`, suggesting the nearest one.
  void check_keys(const toml::table& t, const std::set<std::string>& known,
                  const std::string& where) const {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (known.count(k)) continue;
      std::string hint;
      for (const std::string& candidate : known) {
        if (distance(k, candidate) <= 2) hint = " (did you mean '" + candidate + "'?)";
      }
      fail(&node, "unknown key '" + k + "' in " + where + hint);
    }
  }

  std::string string(const toml::table& t, const std::string& key, const std::string& fallback,
                     const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(n, "key '" + key + "' in " + where + " must be a string");
    return n->value<std::string>().value();
  }

  /// A string key whose value must be one of `allowed`; returns its index.
  size_t choice(const toml::table& t, const std::string& key, const std::vector<std::string>& allowed,
                size_t fallback, const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const std::string v = string(t, key, "", where);
    const auto it = std::find(allowed.begin(), allowed.end(), v);
    if (it == allowed.end()) {
      fail(n, "key '" + key + "' in " + where + " is '" + v + "', expected " + one_of(allowed));
    }
    return static_cast<size_t>(it - allowed.begin());
  }

  int64_t integer(const toml::table& t, const std::string& key, int64_t lo, int64_t hi, int64_t fallback,
                  const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail(n, "key '" + key + "' in " + where + " must be an integer");
    const int64_t v = n->value<int64_t>().value();
    if (v < lo || v > hi) {
      fail(n, "key '" + key + "' in " + where + " is " + std::to_string(v) + ", outside [" +
                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }

  /// A finite positive number (integer or float).
  double positive(const toml::table& t, const std::string& key, const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return 0;
    if (!n->is_number()) fail(n, "key '" + key + "' in " + where + " must be a number");
    const double v = n->value<double>().value();
    if (!std::isfinite(v) || v <= 0) fail(n, "key '" + key + "' in " + where + " must be a finite number > 0");
    return v;
  }

  bool boolean(const toml::table& t, const std::string& key, const std::string& where) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (!n->is_boolean()) fail(n, "key '" + key + "' in " + where + " must be true or false");
    return n->value<bool>().value();
  }

  /// The engine layout keys of 2-D tables over (mu, roughness): transpose, min_mu, compat_shipped.
  void engine_layout(const toml::table& t, TableSpec& s, const std::string& where) const {
    const auto kinds = {TableKind::dfg, TableKind::energy, TableKind::g1, TableKind::sheen, TableKind::diffuse, TableKind::glass};
    for (const char* key : {"transpose", "min_mu", "compat_shipped"}) only_for(t, key, kinds, s.kind, where);
    s.transposed = boolean(t, "transpose", where);
    s.compat_shipped = boolean(t, "compat_shipped", where);
    if (const toml::node* n = t.get("min_mu")) {
      const double v = n->is_number() ? n->value<double>().value() : -1;
      if (!(v >= 0 && v < 1)) fail(n, "key 'min_mu' in " + where + " must be a number in [0, 1)");
      s.min_mu = v;
    }
    if (s.compat_shipped && s.grid != Grid::texel_center) {
      fail(t.get("compat_shipped"), "key 'compat_shipped' in " + where + " reproduces Filament's texel-centre rows: it needs grid = \"texel-center\"");
    }
  }

  /// The method keys: method, tolerance, and for method = mc the sampler and its points.
  void method(const toml::table& t, TableSpec& s, const std::string& where) const {
    s.method = static_cast<Method>(choice(t, "method", {"auto", "quadrature", "mc"}, 0, where));
    s.tolerance = positive(t, "tolerance", where);
    if (t.get("tolerance") && s.method != Method::automatic) {
      fail(t.get("tolerance"), "key 'tolerance' in " + where + " applies only to method = \"auto\"");
    }
    // The rule of lookup_tolerance too: a tolerance no bake can meet is refused before baking,
    // naming the floor (here what the ladder's finest level measured on the default tables).
    if (const double floor = reachable_tolerance(s.kind); t.get("tolerance") && s.tolerance < floor) {
      fail(t.get("tolerance"), "key 'tolerance' in " + where + " is " + format_number(s.tolerance, 3) + ", below " +
                                   format_number(floor, 2) + ", which the finest quadrature level (" +
                                   quadrature_ladder().back().name + ") reaches for kind " + name(s.kind) +
                                   ": no bake would meet it");
    }
    for (const char* key : {"sampler", "points", "samples", "replicas", "seed", "arithmetic"}) {
      if (t.get(key) && s.method != Method::mc) {
        fail(t.get(key), "key '" + std::string(key) + "' in " + where + " applies only to method = \"mc\"");
      }
    }
    if (s.method != Method::mc) return;
    McSettings& mc = s.mc;
    if (s.kind != TableKind::dfg && s.kind != TableKind::energy && s.kind != TableKind::eavg && s.kind != TableKind::g1) {
      fail(t.get("method"), "key 'method' in " + where + " is \"mc\": Monte Carlo serves kinds dfg, energy, eavg and g1; " +
                                name(s.kind) + " is baked by quadrature (method = \"auto\" or \"quadrature\")");
    }
    const bool lambda = s.kind == TableKind::g1;
    // Default: spherical-cap VNDF sampling for GGX reflection, NDF sampling otherwise.
    const size_t fallback = s.distribution == Distribution::charlie ? 1 : lambda || s.distribution != Distribution::ggx ? 2 : 4;
    mc.sampler = static_cast<Sampler>(choice(t, "sampler", {"uniform", "cosine", "ndf", "vndf", "vndf-caps", "vndf-bounded"},
                                             fallback, where));
    const bool visible = mc.sampler == Sampler::vndf || mc.sampler == Sampler::vndf_caps || mc.sampler == Sampler::vndf_bounded;
    if (visible && lambda) {
      fail(t.get("sampler"), "key 'sampler' in " + where + " is '" + std::string(name(mc.sampler)) +
                                 "', which samples visible normals: kind g1 integrates the back-facing "
                                 "ones, use uniform, cosine or ndf");
    }
    if (visible && s.distribution != Distribution::ggx) {
      fail(t.get("sampler"), "key 'sampler' in " + where + " is '" + std::string(name(mc.sampler)) +
                                 "', which samples GGX's visible normals: it needs distribution = \"ggx\"");
    }
    if (mc.sampler == Sampler::ndf && s.distribution == Distribution::charlie) {
      fail(t.get("sampler"), "key 'sampler' in " + where + " is 'ndf': the Charlie NDF has no sampler here, use uniform or cosine");
    }
    mc.points = static_cast<PointSet>(choice(t, "points", {"hammersley", "sobol", "prng"}, 1, where));
    mc.replicas = static_cast<int>(integer(t, "replicas", 2, 64, 8, where));
    mc.samples = static_cast<int>(integer(t, "samples", mc.replicas, 1 << 24, 1024, where));
    if (mc.samples % mc.replicas != 0) {
      fail(t.get("samples"), "key 'samples' in " + where + " is " + std::to_string(mc.samples) +
                                 ", not a multiple of replicas = " + std::to_string(mc.replicas));
    }
    mc.seed = static_cast<uint64_t>(integer(t, "seed", 0, INT64_MAX, 1, where));
    mc.single_precision = choice(t, "arithmetic", {"double", "float"}, 0, where) == 1;
  }

  static int dimensions(TableKind k) {
    switch (k) {
      case TableKind::eavg:
      case TableKind::favg: return 1;
      case TableKind::glass: return 3;
      default: return 2;
    }
  }

  /// The NDF: ggx or beckmann for reflection and glass; charlie for sheen (its only one) and g1.
  Distribution distribution(const toml::table& t, TableKind k, const std::string& where) const {
    const bool charlie_ok = k == TableKind::g1 || k == TableKind::sheen;
    const size_t fallback = k == TableKind::sheen ? 2 : 0;
    const auto d = static_cast<Distribution>(choice(t, "distribution", {"ggx", "beckmann", "charlie"}, fallback, where));
    if (d == Distribution::charlie && !charlie_ok) {
      fail(t.get("distribution"), "key 'distribution' in " + where + " is 'charlie', a sheen NDF: it serves kinds sheen and g1");
    }
    if (k == TableKind::sheen && d != Distribution::charlie) {
      fail(t.get("distribution"), "key 'distribution' in " + where + " is '" + std::string(name(d)) +
                                      "': kind sheen uses the Charlie NDF (distribution = \"charlie\")");
    }
    return d;
  }

  /// Fails if `key` is present but the table's kind is not one of `kinds`.
  void only_for(const toml::table& t, const char* key, std::initializer_list<TableKind> kinds, TableKind k,
                const std::string& where) const {
    if (!t.get(key) || std::find(kinds.begin(), kinds.end(), k) != kinds.end()) return;
    std::string list;
    for (TableKind x : kinds) list += (list.empty() ? "" : ", ") + name(x);
    fail(t.get(key), "key '" + std::string(key) + "' in " + where + " applies only to kind " + list);
  }

  /// The IOR range [lo, hi]: numbers with 0 < lo < hi (lo >= 1 for glass, whose side key chooses
  /// the direction, and for the f0-sqrt mapping).
  void ior_range(const toml::table& t, TableSpec& s, const std::string& where) const {
    const toml::node* n = t.get("ior");
    const bool glass = s.kind == TableKind::glass || s.kind == TableKind::glass_eavg;
    if (!n) {
      if (s.kind == TableKind::favg && s.fresnel == FresnelModel::dielectric) s.ior.lo = 1.0 / 3, s.ior.hi = 3;
      return;
    }
    const toml::array* a = n->as_array();
    const std::string form = "key 'ior' in " + where + " must be [lo, hi], two finite numbers with 0 < lo < hi" +
                             (s.ior.mapping == Mapping::f0_sqrt ? " (hi = inf with ior_clamp)" : "");
    if (!a || a->size() != 2 || !a->at(0).is_number() || !a->at(1).is_number()) fail(n, form);
    const double lo = a->at(0).value<double>().value(), hi = a->at(1).value<double>().value();
    // f0-sqrt covers [1, inf) in x in [0, 1] (Cycles): an infinite end needs the clamp below 1.
    const bool open_end = s.ior.mapping == Mapping::f0_sqrt && std::isinf(hi) && hi > 0 && s.ior.max_x < 1;
    if (!std::isfinite(lo) || !(std::isfinite(hi) || open_end) || !(lo > 0) || !(lo < hi)) fail(n, form);
    if ((glass || s.ior.mapping == Mapping::f0_sqrt) && lo < 1) {
      fail(n, "key 'ior' in " + where + " starts at " + format_number(lo) +
                  (glass ? ": glass IORs are >= 1 (side = \"leave\" gives eta = 1 / IOR)" : ": the f0-sqrt mapping needs IOR >= 1"));
    }
    s.ior.lo = lo, s.ior.hi = hi;
  }

  /// ior_clamp = [lo, hi]: the IOR coordinate x clamped to [lo, hi] within [0, 1] (Cycles: [1e-4, 0.99]).
  void ior_clamp(const toml::table& t, TableSpec& s, const std::string& where) const {
    const toml::node* n = t.get("ior_clamp");
    if (!n) return;
    const toml::array* a = n->as_array();
    const std::string form = "key 'ior_clamp' in " + where + " must be [lo, hi], two numbers with 0 <= lo < hi <= 1";
    if (!a || a->size() != 2 || !a->at(0).is_number() || !a->at(1).is_number()) fail(n, form);
    const double lo = a->at(0).value<double>().value(), hi = a->at(1).value<double>().value();
    if (!(lo >= 0 && lo < hi && hi <= 1)) fail(n, form);
    s.ior.min_x = lo, s.ior.max_x = hi;
  }

  /// The glass keys of refraction: transmission_masking (the old name "uncorrelated" is refused:
  /// it said G1(i) G1(o) while the form was pbrt's) and smooth_refraction_within.
  void transmission(const toml::table& t, TableSpec& s, const std::string& where) const {
    if (const toml::node* n = t.get("transmission_masking"); n && n->value<std::string>() == "uncorrelated") {
      fail(n, "key 'transmission_masking' in " + where + " is 'uncorrelated', a name no longer used (it computed "
              "1 / (1 + Lambda_i + Lambda_o)): expected " + one_of(transmission_masking_names()) +
              " (\"pbrt-cycles\" is that form, \"separable\" is G1(i) G1(o))");
    }
    s.transmission = static_cast<TransmissionMasking>(choice(t, "transmission_masking", transmission_masking_names(), 0, where));
    if (const toml::node* n = t.get("smooth_refraction_within")) {
      const double v = n->is_number() ? n->value<double>().value() : -1;
      if (!(v >= 0 && v < 1)) fail(n, "key 'smooth_refraction_within' in " + where + " must be a number in [0, 1) (Cycles: 1e-4)");
      s.smooth_refraction_within = v;
    }
  }

  /// The keys of the kinds beyond dfg, energy, eavg and g1.
  void kind_options(const toml::table& t, TableSpec& s, const std::string& where) const {
    const TableKind k = s.kind;
    only_for(t, "visibility", {TableKind::sheen}, k, where);
    only_for(t, "fresnel", {TableKind::favg}, k, where);
    only_for(t, "ior", {TableKind::favg, TableKind::glass, TableKind::glass_eavg}, k, where);
    only_for(t, "ior_mapping", {TableKind::favg, TableKind::glass, TableKind::glass_eavg}, k, where);
    only_for(t, "ior_clamp", {TableKind::favg, TableKind::glass, TableKind::glass_eavg}, k, where);
    only_for(t, "transmission_masking", {TableKind::glass, TableKind::glass_eavg}, k, where);
    only_for(t, "side", {TableKind::glass, TableKind::glass_eavg}, k, where);
    only_for(t, "smooth_refraction_within", {TableKind::glass, TableKind::glass_eavg}, k, where);
    s.visibility = static_cast<SheenVisibility>(choice(t, "visibility", {"gltf-fit", "smith", "ashikhmin"}, 0, where));
    s.fresnel = static_cast<FresnelModel>(choice(t, "fresnel", {"dielectric", "schlick"}, 0, where));
    transmission(t, s, where);
    s.side = static_cast<GlassSide>(choice(t, "side", {"enter", "leave"}, 0, where));
    s.ior.grid = s.grid;
    s.ior.mapping = choice(t, "ior_mapping", {"linear", "f0-sqrt"}, 0, where) == 0 ? Mapping::linear : Mapping::f0_sqrt;
    if (k == TableKind::favg && s.fresnel == FresnelModel::schlick) {
      if (t.get("ior") || t.get("ior_mapping")) {
        fail(t.get("ior") ? t.get("ior") : t.get("ior_mapping"),
             "key '" + std::string(t.get("ior") ? "ior" : "ior_mapping") + "' in " + where +
                 ": fresnel = \"schlick\" tabulates over F0 in [0, 1], not over an IOR");
      }
      s.ior = Axis{"F0", "F0", Mapping::linear, s.grid, 0};
    }
    ior_clamp(t, s, where);
    ior_range(t, s, where);
    if (k == TableKind::favg) s.ior.size = s.size[0];
    if (k == TableKind::glass) s.ior.size = s.size[2];
    if (k == TableKind::glass_eavg) s.ior.size = s.size[1];
  }

  /// ktx2_format: the Vulkan format of the KTX2 file, for engines that upload only some formats
  /// (RGBA, say); components past the table's channels hold 0. It must hold every channel, agree
  /// with a precision key, and come with formats listing "ktx2".
  void ktx2_format(const toml::table& t, TableSpec& s, int channels, const std::string& where) const {
    const toml::node* n = t.get("ktx2_format");
    if (!n) return;
    const std::vector<Ktx2Format> known = ktx2_formats();
    std::vector<std::string> names;
    for (const Ktx2Format& f : known) names.push_back(f.name);
    const Ktx2Format& format = known[choice(t, "ktx2_format", names, 0, where)];
    const int components = format.components;
    const Precision precision = format.precision;
    const std::string key = "key 'ktx2_format' in " + where + " is " + format.name;
    if (!std::count(s.formats.begin(), s.formats.end(), Format::ktx2)) fail(n, key + ", but 'formats' does not list \"ktx2\"");
    if (components < channels) {
      fail(n, key + ": it holds " + std::to_string(components) + " channel" + (components > 1 ? "s" : "") + ", the table has " +
                  std::to_string(channels));
    }
    if (t.get("precision") && s.precision != precision) {
      fail(n, key + ": its components are " + (precision == Precision::half ? "16" : "32") + "-bit floats, but precision = \"" +
                  name(s.precision) + "\"");
    }
    s.precision = precision, s.auto_precision = false, s.ktx2_components = components;
  }

  std::vector<int> size(const toml::table& t, const std::string& where, int dims) const {
    const toml::node* n = t.get("size");
    if (!n) fail(&t, where + " needs a key 'size'");
    const toml::array* a = n->as_array();
    const std::string shape = dims == 1 ? "[n]" : dims == 2 ? "[x, y]" : "[x, y, z]";
    const int64_t largest = dims == 3 ? max_size_3d : max_size;
    if (!a || static_cast<int>(a->size()) != dims) {
      fail(n, "key 'size' in " + where + " must be an array " + shape + " of integers or \"auto\"");
    }
    std::vector<int> out;
    for (const toml::node& e : *a) {
      if (!e.is_integer()) fail(n, "key 'size' in " + where + " must be an array " + shape + " of integers or \"auto\"");
      const int64_t v = e.value<int64_t>().value();
      if (v < min_size || v > largest) {
        fail(n, "key 'size' in " + where + " has " + std::to_string(v) + ", outside [" +
                    std::to_string(min_size) + ", " + std::to_string(largest) + "]" + (dims == 3 ? " for a 3-D table" : ""));
      }
      out.push_back(static_cast<int>(v));
    }
    return out;
  }

  std::vector<Format> formats(const toml::table& t, const std::string& where) const {
    const toml::node* n = t.get("formats");
    if (!n) return {Format::exr};
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(n, "key 'formats' in " + where + " must be a non-empty array of strings");
    const std::vector<std::string> known{"exr", "ktx2", "header", "inc", "png", "png16"};
    std::vector<Format> out;
    for (const toml::node& e : *a) {
      const std::string v = e.is_string() ? e.value<std::string>().value() : "";
      const auto it = std::find(known.begin(), known.end(), v);
      if (it == known.end()) {
        fail(n, "key 'formats' in " + where + " lists " + (e.is_string() ? "'" + v + "'" : "a non-string") +
                    ", expected " + one_of(known));
      }
      const Format f = static_cast<Format>(it - known.begin());
      if (std::find(out.begin(), out.end(), f) != out.end()) fail(n, "key 'formats' in " + where + " lists '" + v + "' twice");
      out.push_back(f);
    }
    return out;
  }

  static std::vector<std::string> kind_names() {
    return {"dfg", "energy", "eavg", "g1", "sheen", "diffuse", "favg", "glass", "glass_eavg"};
  }

  /// The keys of one kind's table (a [[table]] entry or a merged [[table.channel]] source).
  static std::set<std::string> table_keys() {
    return {"name", "kind", "size", "distribution", "masking", "roughness_axis", "grid",
            "layout", "precision", "formats", "method", "tolerance", "sampler", "points", "lookup_tolerance", "lookup_min_nov",
            "samples", "replicas", "seed", "arithmetic", "visibility", "fresnel", "ior", "ior_mapping",
            "transmission_masking", "side", "smooth_refraction_within", "transpose", "min_mu", "compat_shipped", "ior_clamp", "ktx2_format"};
  }

  /// Keys of a multi-channel table that set its shared axes and storage: table-level only.
  static std::set<std::string> shared_keys() {
    return {"size", "grid", "roughness_axis", "precision", "ior", "ior_mapping", "ior_clamp", "transpose", "min_mu", "compat_shipped",
            "ktx2_format"};
  }

  TableSpec table(const toml::table& t, int index, const std::string& label = "") const {
    std::string where = label.empty() ? "table #" + std::to_string(index + 1) : label;
    check_keys(t, table_keys(), where);
    TableSpec s;
    if (!t.get("name")) fail(&t, where + " needs a key 'name'");
    s.name = string(t, "name", "", where);
    if (s.name.empty() || s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") !=
                              std::string::npos || s.name[0] == '.') {
      fail(t.get("name"), "key 'name' in " + where + " must be a file stem of letters, digits, '_', '-' or '.', not starting with '.'");
    }
    if (label.empty()) where = "table '" + s.name + "'";
    if (!t.get("kind")) fail(&t, where + " needs a key 'kind'");
    s.kind = static_cast<TableKind>(choice(t, "kind", kind_names(), 0, where));
    const int dims = dimensions(s.kind);
    const toml::node* size_node = t.get("size");
    s.auto_size = size_node && size_node->is_string();
    if (s.auto_size && !(s.kind == TableKind::dfg || s.kind == TableKind::energy || s.kind == TableKind::g1)) {
      fail(size_node, "key 'size' in " + where + ": size = \"auto\" serves kinds dfg, energy and g1, not " + name(s.kind));
    }
    if (s.auto_size) {
      if (size_node->value<std::string>().value() != "auto") {
        fail(size_node, "key 'size' in " + where + " must be an array " + (dims == 1 ? "[n]" : dims == 2 ? "[x, y]" : "[x, y, z]") +
                            " of integers or \"auto\"");
      }
      s.size.assign(dims, 0);
      s.auto_precision = !t.get("precision");
      if (t.get("lookup_tolerance")) s.lookup_tolerance = positive(t, "lookup_tolerance", where);
      if (t.get("lookup_min_nov")) s.lookup_min_nov = positive(t, "lookup_min_nov", where);
      // Below 2e-5 only tables over 2048 a side would do, and the search would bake a reference
      // four times finer still (16385^2: 8 GiB and minutes): a size is the better way to ask.
      if (s.lookup_tolerance < min_lookup_tolerance) {
        fail(t.get("lookup_tolerance"), "key 'lookup_tolerance' in " + where + " is " + format_number(s.lookup_tolerance, 3) +
                                            ", below " + format_number(min_lookup_tolerance) +
                                            ", which tables of 2048 texels a side meet: give size = [N, N] instead");
      }
      if (s.lookup_min_nov >= 1) {
        fail(t.get("lookup_min_nov"), "key 'lookup_min_nov' in " + where + " must be a NoV below 1 (it excludes NoV < lookup_min_nov)");
      }
    } else {
      s.size = size(t, where, dims);
      for (const char* key : {"lookup_tolerance", "lookup_min_nov"}) {
        if (t.get(key)) fail(t.get(key), "key '" + std::string(key) + "' in " + where + " applies only to size = \"auto\"");
      }
    }
    s.distribution = distribution(t, s.kind, where);
    s.masking = static_cast<Masking>(
        choice(t, "masking", {"height-correlated", "separable", "schlick-k"}, 0, where));
    s.roughness = choice(t, "roughness_axis", {"perceptual", "alpha"}, 0, where) == 0 ? Mapping::squared
                                                                                   : Mapping::linear;
    s.grid = choice(t, "grid", {"texel-center", "node"}, 0, where) == 0 ? Grid::texel_center : Grid::node;
    if (t.get("layout") && s.kind != TableKind::dfg) {
      fail(t.get("layout"), "key 'layout' in " + where + " applies only to kind dfg");
    }
    s.layout = static_cast<DfgLayout>(choice(t, "layout", {"scale-bias", "filament"}, 0, where));
    s.precision = static_cast<Precision>(choice(t, "precision", {"half", "float"}, 1, where));
    s.formats = formats(t, where);
    if (dims == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
      fail(t.get("formats"), "key 'formats' in " + where + " lists 'png16': a data PNG holds 1-D and 2-D tables");
    }
    kind_options(t, s, where);
    engine_layout(t, s, where);
    method(t, s, where);
    ktx2_format(t, s, static_cast<int>(kind_channels(s).size()), where);
    std::ostringstream entry;
    entry << toml::toml_formatter(t, toml::format_flags::none);
    s.recipe_entry = entry.str();
    return s;
  }

  /// One [[table.channel]] entry as a table of its own: the table's keys (but its name and
  /// formats), overridden by the channel's; the channel's nodes keep their lines for messages.
  /// Messages about `m` and its keys name the lines of the recipe's own nodes (copies have none).
  toml::table merged(const toml::table& t, const toml::table& c) const {
    toml::table m;
    for (const auto& [key, node] : t) {
      if (key != "channel" && key != "formats" && key != "name" && key != "ktx2_format") m.insert(key, node);
    }
    for (const auto& [key, node] : c) {
      if (key != "channel" && key != "name") m.insert_or_assign(key, node);
    }
    return m;
  }

  void remember_origins(const toml::table& m, const toml::table& t, const toml::table& c) const {
    origin_[&m] = &c;
    for (const auto& [key, node] : m) origin_[&node] = c.get(key.str()) ? c.get(key.str()) : t.get(key.str());
  }

  /// The source of one channel: its kind's spec, the channel it takes and the name it gets.
  TableSpec channel_source(const toml::table& t, const toml::table& c, const std::string& table_name, int number) const {
    std::string where = "channel #" + std::to_string(number) + " of table '" + table_name + "'";
    for (const auto& [key, node] : c) {
      if (shared_keys().count(std::string(key.str()))) {
        fail(&node, "key '" + std::string(key.str()) + "' in " + where + " belongs to the table: all its channels share one set of axes");
      }
    }
    std::set<std::string> keys = table_keys();
    for (const std::string& k : shared_keys()) keys.erase(k);
    for (const char* k : {"formats", "lookup_tolerance", "lookup_min_nov"}) keys.erase(k);
    keys.insert("channel");
    check_keys(c, keys, where);
    if (!c.get("kind")) fail(&c, where + " needs a key 'kind'");
    if (!c.get("channel")) fail(&c, where + " needs a key 'channel' (the channel of its kind)");
    const std::string channel = string(c, "channel", "", where);
    const std::string as = string(c, "name", channel, where);
    toml::table m = merged(t, c);
    m.insert_or_assign("name", table_name + "." + as);
    remember_origins(m, t, c);
    TableSpec s = table(m, number - 1, where);
    origin_.clear();
    const std::vector<std::string> names = kind_channels(s);
    if (std::find(names.begin(), names.end(), channel) == names.end()) {
      fail(c.get("channel"), "key 'channel' in " + where + " is '" + channel + "', but kind " + name(s.kind) + " has channels " + one_of(names));
    }
    if (as.empty() || as.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      fail(c.get("name"), "key 'name' in " + where + " must be a channel name of letters, digits and '_'");
    }
    s.source_channel = channel;
    s.channel_name = as;
    return s;
  }

  /// What the axes of a kind stand for: channels of one table must agree.
  static std::string axes_of(TableKind k) {
    switch (k) {
      case TableKind::eavg: return "a 1-D table over roughness";
      case TableKind::favg: return "a 1-D table over IOR or F0";
      case TableKind::glass: return "a 3-D table over (NoV, roughness, IOR)";
      case TableKind::glass_eavg: return "a 2-D table over (roughness, IOR)";
      default: return "a 2-D table over (NoV, roughness)";
    }
  }

  /// A [[table]] with [[table.channel]] entries: one texture holding channels of several kinds.
  TableSpec combined(const toml::table& t, int index) const {
    std::string where = "table #" + std::to_string(index + 1);
    if (!t.get("name")) fail(&t, where + " needs a key 'name'");
    const std::string table_name = string(t, "name", "", where);
    where = "table '" + table_name + "'";
    if (t.get("kind")) fail(t.get("kind"), "key 'kind' in " + where + ": a table with [[table.channel]] entries takes its kinds from them");
    const toml::array* list = t.get("channel")->as_array();
    if (!list || !list->is_array_of_tables() || list->empty()) fail(t.get("channel"), "'channel' in " + where + " must be [[table.channel]] entries");
    if (list->size() > static_cast<size_t>(max_combined_channels)) {
      fail(list->at(max_combined_channels).as_table(), where + " has " + std::to_string(list->size()) + " channels; a texel holds at most " +
                                                           std::to_string(max_combined_channels));
    }
    TableSpec s;
    std::set<std::string> names;
    for (size_t i = 0; i < list->size(); ++i) {
      const toml::table& c = *list->at(i).as_table();
      const std::string label = "channel #" + std::to_string(i + 1) + " of " + where;
      const auto kind = static_cast<TableKind>(choice(c, "kind", kind_names(), 0, label));
      if (i > 0 && c.get("kind") && axes_of(kind) != axes_of(s.sources.front().kind)) {
        fail(c.get("kind"), label + " (kind " + name(kind) + ") is " + axes_of(kind) + ", channel '" + s.sources.front().channel_name +
                                "' (kind " + name(s.sources.front().kind) + ") is " + axes_of(s.sources.front().kind) +
                                ": the channels of a table share its axes");
      }
      TableSpec source = channel_source(t, c, table_name, static_cast<int>(i + 1));
      const toml::node* at = c.get("name") ? c.get("name") : c.get("channel");
      if (!names.insert(source.channel_name).second) {
        fail(at, where + " has two channels named '" + source.channel_name + "': give one a key 'name'");
      }
      if (source.auto_size) fail(t.get("size"), "key 'size' in " + where + ": size = \"auto\" serves single-kind tables");
      s.sources.push_back(std::move(source));
    }
    const TableSpec& first = s.sources.front();
    s.name = table_name;
    s.kind = first.kind;
    s.size = first.size;
    s.grid = first.grid, s.roughness = first.roughness, s.precision = first.precision, s.method = first.method;
    s.tolerance = first.tolerance, s.ior = first.ior, s.transposed = first.transposed, s.min_mu = first.min_mu;
    s.compat_shipped = first.compat_shipped;
    s.formats = formats(t, where);
    if (s.sources.size() == 4 && std::count(s.formats.begin(), s.formats.end(), Format::png)) {
      fail(t.get("formats"), "key 'formats' in " + where + " lists 'png': a preview shows at most 3 channels, the table has 4");
    }
    if (first.size.size() == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
      fail(t.get("formats"), "key 'formats' in " + where + " lists 'png16': a data PNG holds 1-D and 2-D tables");
    }
    ktx2_format(t, s, static_cast<int>(s.sources.size()), where);
    std::ostringstream entry;
    entry << toml::toml_formatter(t, toml::format_flags::none);
    s.recipe_entry = entry.str();
    return s;
  }

  Recipe recipe(const toml::table& root) const {
    check_keys(root, {"output", "table"}, "the recipe");
    Recipe r;
    r.path = path_;
    if (const toml::node* out = root.get("output")) {
      const toml::table* o = out->as_table();
      if (!o) fail(out, "'output' must be a table");
      check_keys(*o, {"dir"}, "[output]");
      r.output_dir = string(*o, "dir", "out", "[output]");
      if (r.output_dir.empty()) fail(o->get("dir"), "key 'dir' in [output] must not be empty");
    }
    const toml::node* tables = root.get("table");
    if (!tables) fail(nullptr, "the recipe has no [[table]] entries");
    const toml::array* a = tables->as_array();
    if (!a || !a->is_array_of_tables()) fail(tables, "'table' must be an array of tables: [[table]]");
    std::set<std::string> names;
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::table& entry = *a->at(i).as_table();
      TableSpec s = entry.get("channel") ? combined(entry, static_cast<int>(i)) : table(entry, static_cast<int>(i));
      if (!names.insert(s.name).second) fail(a->at(i).as_table()->get("name"), "table name '" + s.name + "' is used twice");
      r.tables.push_back(std::move(s));
    }
    return r;
  }

 private:
  std::string path_;
  /// Nodes of a merged channel table -> the recipe's nodes they copy (for the lines in messages).
  mutable std::map<const toml::node*, const toml::node*> origin_;
};

}  // namespace

Recipe parse_recipe(const std::string& text, const std::string& path) {
  check_recipe_limits(text, path);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw RecipeError(one_line(path + ":" + std::to_string(e.source().begin.line) + ": invalid TOML: " +
                               std::string(e.description())));
  }
  return Reader(path).recipe(root);
}

Recipe load_recipe(const std::string& path) {
  std::string text;
  try {
    text = read_input(path, max_recipe_bytes, "the recipe file");  // /dev/zero stops here
  } catch (const InputError& e) {
    throw RecipeError(e.what());
  }
  return parse_recipe(text, path);
}

size_t edit_distance(const std::string& a, const std::string& b) { return distance(a, b); }

}  // namespace brdfbake
