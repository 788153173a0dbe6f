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

#include "platform/input_file.h"
#include "io/ktx2.h"
#include "brdfbake/tables/kind.h"
#include "recipe/keys.h"

namespace brdfbake {

namespace {

constexpr double min_lookup_tolerance = 2e-5;  ///< size = "auto" (see where it is checked)
/// Recipes are a few kB (the largest preset is 2 kB); the recipe fuzzer runs inputs up to this size.
constexpr size_t max_recipe_bytes = 65536;
/// Keys, tables and arrays nest a few levels in a recipe ([[table.channel]] is 2); toml++ recurses
/// once per level, and 40 000 (an 80 kB dotted key or table header) overflowed its stack.
constexpr int max_recipe_nesting = 32;

/// The smallest tolerance method = "auto" can be asked for: the error the ladder's finest level
/// measured for the kind on its default tables.
double reachable_tolerance(const KindInfo& kind) { return kind.expected_error[Level::finest]; }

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

std::string one_of(const std::vector<std::string>& allowed) { return KeySource::one_of(allowed); }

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

/// The keys every single-kind entry may have, read below; each kind's own keys are learnt from
/// its option reader (keys_of).
const std::set<std::string, std::less<>>& common_keys() {
  static const std::set<std::string, std::less<>> keys{
      "name", "kind", "size", "distribution", "masking", "roughness_axis", "grid", "precision", "formats", "ktx2_format",
      "method", "tolerance", "sampler", "points", "samples", "replicas", "seed", "arithmetic", "lookup_tolerance",
      "lookup_min_nov"};
  return keys;
}

/// The engine-layout keys of the kinds over (mu, roughness) that offer them.
const std::set<std::string, std::less<>>& engine_layout_keys() {
  static const std::set<std::string, std::less<>> keys{"transpose", "min_mu", "compat_shipped"};
  return keys;
}

/// The keys of its own that `kind` reads: its option reader run over no keys, and the engine layout's.
std::set<std::string, std::less<>> keys_of(const KindInfo& kind) {
  KeyRecorder recorder;
  Job job;
  job.kind = &kind;
  job.size.assign(kind.dimensions, min_table_size);
  kind.read_options(recorder, job);
  std::set<std::string, std::less<>> keys = recorder.keys();
  if (kind.engine_layout) keys.insert(engine_layout_keys().begin(), engine_layout_keys().end());
  return keys;
}

/// Every key some kind's table may have.
const std::set<std::string, std::less<>>& known_keys() {
  static const std::set<std::string, std::less<>> keys = [] {
    std::set<std::string, std::less<>> all = common_keys();
    for (const KindInfo* k : kinds()) {
      const auto own = keys_of(*k);
      all.insert(own.begin(), own.end());
    }
    return all;
  }();
  return keys;
}

/// The kinds that read `key`, "favg, glass, glass_eavg".
std::string kinds_taking(const std::string& key) {
  std::string list;
  for (const KindInfo* k : kinds()) {
    if (keys_of(*k).count(key)) list += (list.empty() ? "" : ", ") + std::string(k->name);
  }
  return list;
}

/// Keys of a multi-channel table that set its shared axes and storage: table-level only.
const std::set<std::string, std::less<>>& shared_keys() {
  static const std::set<std::string, std::less<>> keys{"size", "grid", "roughness_axis", "precision", "ior", "ior_mapping",
                                                       "ior_clamp", "transpose", "min_mu", "compat_shipped", "ktx2_format"};
  return keys;
}

constexpr EnumNames roughness_axis_names{std::pair{Mapping::squared, std::string_view("perceptual")},
                                         std::pair{Mapping::linear, std::string_view("alpha")}};
constexpr EnumNames arithmetic_names{std::pair{false, std::string_view("double")}, std::pair{true, std::string_view("float")}};

/// Reads one recipe, keeping the file name and the line of every message.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
    if (const auto it = origin_.find(at); it != origin_.end()) at = it->second;  // a merged channel's key
    const int line = at ? static_cast<int>(at->source().begin.line) : 0;
    throw RecipeError(one_line(path_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what));
  }

  KeyReader keys(const toml::table& t, const std::string& where) const {
    return KeyReader(t, where, [this](const toml::node* at, const std::string& what) { fail(at, what); });
  }

  /// Rejects keys outside `known`, suggesting the nearest one.
  template <class Set>
  void check_keys(const toml::table& t, const Set& known, const std::string& where) const {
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

  /// The keys present that no reader asked for: another kind's ("applies only to kind ...").
  void refuse_unread(KeyReader& r) const {
    for (const std::string& key : r.unread()) {
      const std::string takers = kinds_taking(key);
      r.fail(key, r.key_in(key) + (takers.empty() ? " is not used here" : " applies only to kind " + takers));
    }
  }

  /// The engine layout keys of 2-D tables over (mu, roughness): transpose, min_mu, compat_shipped.
  void engine_layout(KeyReader& r, Job& s) const {
    if (!s.kind->engine_layout) return;
    s.transposed = r.boolean("transpose").value_or(false);
    s.compat_shipped = r.boolean("compat_shipped").value_or(false);
    if (const toml::node* n = r.node("min_mu")) {
      const double v = n->is_number() ? n->value<double>().value() : -1;
      if (!(v >= 0 && v < 1)) r.fail("min_mu", r.key_in("min_mu") + " must be a number in [0, 1)");
      s.min_mu = v;
    }
    if (s.compat_shipped && s.grid != Grid::texel_center) {
      r.fail("compat_shipped", r.key_in("compat_shipped") + " reproduces Filament's texel-centre rows: it needs grid = \"texel-center\"");
    }
  }

  /// The method keys: method, tolerance, and for method = mc the sampler and its points.
  void method(KeyReader& r, Job& s) const {
    s.method = r.choice("method", method_names, Method::automatic);
    s.tolerance = r.positive("tolerance").value_or(0);
    if (r.has("tolerance") && s.method != Method::automatic) {
      r.fail("tolerance", r.key_in("tolerance") + " applies only to method = \"auto\"");
    }
    // The rule of lookup_tolerance too: a tolerance no bake can meet is refused before baking,
    // naming the floor (here what the ladder's finest level measured on the default tables).
    if (const double floor = reachable_tolerance(*s.kind); r.has("tolerance") && s.tolerance < floor) {
      r.fail("tolerance", r.key_in("tolerance") + " is " + format_number(s.tolerance, 3) + ", below " + format_number(floor, 2) +
                              ", which the finest quadrature level (" + name(Level::finest) + ") reaches for kind " +
                              std::string(s.kind->name) + ": no bake would meet it");
    }
    for (const char* key : {"sampler", "points", "samples", "replicas", "seed", "arithmetic"}) {
      if (r.has(key) && s.method != Method::mc) r.fail(key, r.key_in(key) + " applies only to method = \"mc\"");
    }
    if (s.method == Method::mc) monte_carlo(r, s);
  }

  /// The kinds with a Monte Carlo estimator, "dfg, energy, eavg and g1".
  static std::string monte_carlo_kinds() {
    std::vector<std::string> names;
    for (const KindInfo* k : kinds()) {
      if (k->monte_carlo) names.emplace_back(k->name);
    }
    return KeySource::all_of(names);
  }

  void monte_carlo(KeyReader& r, Job& s) const {
    McSettings& mc = s.mc;
    if (!s.kind->monte_carlo) {
      r.fail("method", r.key_in("method") + " is \"mc\": Monte Carlo serves kinds " + monte_carlo_kinds() + "; " +
                           std::string(s.kind->name) + " is baked by quadrature (method = \"auto\" or \"quadrature\")");
    }
    const bool lambda = s.kind->mc_needs_back_facing_normals;
    // Default: spherical-cap VNDF sampling for GGX reflection, NDF sampling otherwise.
    const Sampler fallback = s.distribution == Distribution::charlie                  ? Sampler::cosine
                             : lambda || s.distribution != Distribution::ggx ? Sampler::ndf
                                                                             : Sampler::vndf_caps;
    mc.sampler = r.choice("sampler", sampler_names, fallback);
    const bool visible = mc.sampler == Sampler::vndf || mc.sampler == Sampler::vndf_caps || mc.sampler == Sampler::vndf_bounded;
    if (visible && lambda) {
      r.fail("sampler", r.key_in("sampler") + " is '" + std::string(name(mc.sampler)) + "', which samples visible normals: kind " +
                            std::string(s.kind->name) + " integrates the back-facing ones, use uniform, cosine or ndf");
    }
    if (visible && s.distribution != Distribution::ggx) {
      r.fail("sampler", r.key_in("sampler") + " is '" + std::string(name(mc.sampler)) +
                            "', which samples GGX's visible normals: it needs distribution = \"ggx\"");
    }
    if (mc.sampler == Sampler::ndf && s.distribution == Distribution::charlie) {
      r.fail("sampler", r.key_in("sampler") + " is 'ndf': the Charlie NDF has no sampler here, use uniform or cosine");
    }
    mc.points = r.choice("points", point_set_names, PointSet::sobol);
    mc.replicas = static_cast<int>(r.integer("replicas", 2, 64).value_or(8));
    mc.samples = static_cast<int>(r.integer("samples", mc.replicas, 1 << 24).value_or(1024));
    if (mc.samples % mc.replicas != 0) {
      r.fail("samples", r.key_in("samples") + " is " + std::to_string(mc.samples) + ", not a multiple of replicas = " +
                            std::to_string(mc.replicas));
    }
    mc.seed = static_cast<uint64_t>(r.integer("seed", 0, INT64_MAX).value_or(1));
    mc.single_precision = r.choice("arithmetic", arithmetic_names, false);
  }

  /// The NDF: one of those the kind takes, its first by default.
  void distribution(KeyReader& r, Job& s) const {
    const std::span<const Distribution> allowed = s.kind->distributions;
    s.distribution = r.choice("distribution", distribution_names, allowed.front());
    if (std::find(allowed.begin(), allowed.end(), s.distribution) != allowed.end()) return;
    if (allowed.size() == 1) {
      r.fail("distribution", r.key_in("distribution") + " is '" + std::string(name(s.distribution)) + "': kind " +
                                 std::string(s.kind->name) + " uses the " + (allowed.front() == Distribution::charlie ? "Charlie" : std::string(name(allowed.front()))) +
                                 " NDF (distribution = \"" + std::string(name(allowed.front())) + "\")");
    }
    std::vector<std::string> takers;
    for (const KindInfo* k : kinds()) {
      if (std::count(k->distributions.begin(), k->distributions.end(), s.distribution)) takers.emplace_back(k->name);
    }
    r.fail("distribution", r.key_in("distribution") + " is '" + std::string(name(s.distribution)) + "', a sheen NDF: it serves kinds " +
                               one_of(takers));
  }

  /// ktx2_format: the Vulkan format of the KTX2 file, for engines that upload only some formats
  /// (RGBA, say); components past the table's channels hold 0. It must hold every channel, agree
  /// with a precision key, and come with formats listing "ktx2".
  void ktx2_format(KeyReader& r, TableOutput& s, bool& auto_precision, int channels) const {
    const std::optional<std::string> v = r.text("ktx2_format");
    if (!v) return;
    const std::vector<Ktx2Format> known = ktx2_formats();
    std::vector<std::string> names;
    for (const Ktx2Format& f : known) names.push_back(f.name);
    const auto it = std::find(names.begin(), names.end(), *v);
    if (it == names.end()) r.fail("ktx2_format", r.key_in("ktx2_format") + " is '" + *v + "', expected " + one_of(names));
    const Ktx2Format& format = known[it - names.begin()];
    const std::string key = r.key_in("ktx2_format") + " is " + format.name;
    if (!std::count(s.formats.begin(), s.formats.end(), Format::ktx2)) r.fail("ktx2_format", key + ", but 'formats' does not list \"ktx2\"");
    if (format.components < channels) {
      r.fail("ktx2_format", key + ": it holds " + std::to_string(format.components) + " channel" + (format.components > 1 ? "s" : "") +
                                ", the table has " + std::to_string(channels));
    }
    if (r.has("precision") && s.precision != format.precision) {
      r.fail("ktx2_format", key + ": its components are " + (format.precision == Precision::half ? "16" : "32") +
                                "-bit floats, but precision = \"" + name(s.precision) + "\"");
    }
    s.precision = format.precision, auto_precision = false, s.ktx2_components = format.components;
  }

  std::vector<int> size(KeyReader& r, int dims) const {
    const toml::node* n = r.node("size");
    if (!n) r.fail_entry(r.where() + " needs a key 'size'");
    const toml::array* a = n->as_array();
    const std::string shape = dims == 1 ? "[n]" : dims == 2 ? "[x, y]" : "[x, y, z]";
    const int64_t largest = dims == 3 ? max_table_size_3d : max_table_size;
    const std::string form = r.key_in("size") + " must be an array " + shape + " of integers or \"auto\"";
    if (!a || static_cast<int>(a->size()) != dims) r.fail("size", form);
    std::vector<int> out;
    for (const toml::node& e : *a) {
      if (!e.is_integer()) r.fail("size", form);
      const int64_t v = e.value<int64_t>().value();
      if (v < min_table_size || v > largest) {
        r.fail("size", r.key_in("size") + " has " + std::to_string(v) + ", outside [" + std::to_string(min_table_size) + ", " +
                           std::to_string(largest) + "]" + (dims == 3 ? " for a 3-D table" : ""));
      }
      out.push_back(static_cast<int>(v));
    }
    return out;
  }

  /// size = "auto": the smallest power of two whose bilinear lookups meet lookup_tolerance.
  void auto_size(KeyReader& r, Job& s) const {
    const std::string form = r.key_in("size") + ": size = \"auto\" serves kinds ";
    if (!s.kind->auto_size) {
      std::vector<std::string> takers;
      for (const KindInfo* k : kinds()) {
        if (k->auto_size) takers.emplace_back(k->name);
      }
      r.fail("size", form + one_of(takers) + ", not " + std::string(s.kind->name));
    }
    if (r.text("size") != "auto") r.fail("size", r.key_in("size") + " must be an array [x, y] of integers or \"auto\"");
    s.size.assign(s.kind->dimensions, 0);
    s.auto_precision = !r.has("precision");
    s.lookup_tolerance = r.positive("lookup_tolerance").value_or(s.lookup_tolerance);
    s.lookup_min_nov = r.positive("lookup_min_nov").value_or(s.lookup_min_nov);
    // Below 2e-5 only tables over 2048 a side would do, and the search would bake a reference
    // four times finer still (16385^2: 8 GiB and minutes): a size is the better way to ask.
    if (s.lookup_tolerance < min_lookup_tolerance) {
      r.fail("lookup_tolerance", r.key_in("lookup_tolerance") + " is " + format_number(s.lookup_tolerance, 3) + ", below " +
                                     format_number(min_lookup_tolerance) + ", which tables of 2048 texels a side meet: give size = [N, N] instead");
    }
    if (s.lookup_min_nov >= 1) {
      r.fail("lookup_min_nov", r.key_in("lookup_min_nov") + " must be a NoV below 1 (it excludes NoV < lookup_min_nov)");
    }
  }

  std::vector<Format> formats(KeyReader& r) const {
    const toml::node* n = r.node("formats");
    if (!n) return {Format::exr};
    const toml::array* a = n->as_array();
    if (!a || a->empty()) r.fail("formats", r.key_in("formats") + " must be a non-empty array of strings");
    std::vector<Format> out;
    for (const toml::node& e : *a) {
      const std::string v = e.is_string() ? e.value<std::string>().value() : "";
      const std::optional<Format> f = format_names.parse(v);
      if (!f) {
        r.fail("formats", r.key_in("formats") + " lists " + (e.is_string() ? "'" + v + "'" : "a non-string") + ", expected " +
                              one_of(format_names.names()));
      }
      if (std::count(out.begin(), out.end(), *f)) r.fail("formats", r.key_in("formats") + " lists '" + v + "' twice");
      out.push_back(*f);
    }
    return out;
  }

  /// The stem every file of the table is named by.
  std::string table_name(KeyReader& r) const {
    if (!r.has("name")) r.fail_entry(r.where() + " needs a key 'name'");
    const std::string name = r.text("name").value();
    if (name.empty() || name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") != std::string::npos ||
        name[0] == '.') {
      r.fail("name", r.key_in("name") + " must be a file stem of letters, digits, '_', '-' or '.', not starting with '.'");
    }
    return name;
  }

  const KindInfo& kind(KeyReader& r) const {
    if (!r.has("kind")) r.fail_entry(r.where() + " needs a key 'kind'");
    const std::string k = r.text("kind").value();
    const KindInfo* info = find_kind(k);
    if (!info) r.fail("kind", r.key_in("kind") + " is '" + k + "', expected " + one_of(kind_names()));
    return *info;
  }

  Job table(const toml::table& t, int index, const std::string& label = "") const {
    check_keys(t, known_keys(), label.empty() ? "table #" + std::to_string(index + 1) : label);
    KeyReader r = keys(t, label.empty() ? "table #" + std::to_string(index + 1) : label);
    Job s;
    s.name = table_name(r);
    if (label.empty()) r.set_where("table '" + s.name + "'");
    s.kind = &kind(r);
    const int dims = s.kind->dimensions;
    const toml::node* size_node = r.node("size");
    s.auto_size = size_node && size_node->is_string();
    if (s.auto_size) {
      auto_size(r, s);
    } else {
      s.size = size(r, dims);
      for (const char* key : {"lookup_tolerance", "lookup_min_nov"}) {
        if (r.has(key)) r.fail(key, r.key_in(key) + " applies only to size = \"auto\"");
      }
    }
    distribution(r, s);
    s.masking = r.choice("masking", masking_names, Masking::height_correlated);
    s.roughness = r.choice("roughness_axis", roughness_axis_names, Mapping::squared);
    s.grid = r.choice("grid", grid_names, Grid::texel_center);
    s.precision = r.choice("precision", precision_names, Precision::float32);
    s.formats = formats(r);
    if (dims == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
      r.fail("formats", r.key_in("formats") + " lists 'png16': a data PNG holds 1-D and 2-D tables");
    }
    s.kind->read_options(r, s);
    engine_layout(r, s);
    method(r, s);
    ktx2_format(r, s, s.auto_precision, static_cast<int>(s.kind->channels(s).size()));
    refuse_unread(r);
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

  /// The source of one channel: its kind's job, the channel it takes and the name it gets.
  ChannelSource channel_source(const toml::table& t, const toml::table& c, const std::string& table_name, int number) const {
    std::string where = "channel #" + std::to_string(number) + " of table '" + table_name + "'";
    for (const auto& [key, node] : c) {
      if (shared_keys().count(key.str())) {
        fail(&node, "key '" + std::string(key.str()) + "' in " + where + " belongs to the table: all its channels share one set of axes");
      }
    }
    std::set<std::string, std::less<>> keys = known_keys();
    for (const std::string& k : shared_keys()) keys.erase(k);
    for (const char* k : {"formats", "lookup_tolerance", "lookup_min_nov"}) keys.erase(k);
    keys.insert("channel");
    check_keys(c, keys, where);
    KeyReader r = this->keys(c, where);
    if (!r.has("kind")) r.fail_entry(where + " needs a key 'kind'");
    if (!r.has("channel")) r.fail_entry(where + " needs a key 'channel' (the channel of its kind)");
    const std::string channel = r.text("channel").value();
    const std::string as = r.text("name").value_or(channel);
    toml::table m = merged(t, c);
    m.insert_or_assign("name", table_name + "." + as);
    remember_origins(m, t, c);
    ChannelSource source{table(m, number - 1, where), channel, as};
    origin_.clear();
    const std::vector<std::string> names = source.job.kind->channels(source.job);
    if (std::find(names.begin(), names.end(), channel) == names.end()) {
      r.fail("channel", r.key_in("channel") + " is '" + channel + "', but kind " + std::string(source.job.kind->name) + " has channels " +
                            one_of(names));
    }
    if (as.empty() || as.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      r.fail("name", r.key_in("name") + " must be a channel name of letters, digits and '_'");
    }
    return source;
  }

  /// A [[table]] with [[table.channel]] entries: one texture holding channels of several kinds.
  CombinedJob combined(const toml::table& t, int index) const {
    KeyReader r = keys(t, "table #" + std::to_string(index + 1));
    CombinedJob s;
    if (!r.has("name")) r.fail_entry(r.where() + " needs a key 'name'");
    s.name = r.text("name").value();
    r.set_where("table '" + s.name + "'");
    if (r.has("kind")) r.fail("kind", r.key_in("kind") + ": a table with [[table.channel]] entries takes its kinds from them");
    const toml::array* list = r.node("channel")->as_array();
    if (!list || !list->is_array_of_tables() || list->empty()) r.fail("channel", "'channel' in " + r.where() + " must be [[table.channel]] entries");
    if (list->size() > static_cast<size_t>(max_combined_channels)) {
      fail(list->at(max_combined_channels).as_table(), r.where() + " has " + std::to_string(list->size()) + " channels; a texel holds at most " +
                                                           std::to_string(max_combined_channels));
    }
    for (size_t i = 0; i < list->size(); ++i) {
      const toml::table& c = *list->at(i).as_table();
      const std::string label = "channel #" + std::to_string(i + 1) + " of " + r.where();
      const KindInfo* kind = c.get("kind") && c.get("kind")->is_string() ? find_kind(c.get("kind")->value<std::string>().value()) : nullptr;
      if (i > 0 && kind && kind->axes_text != s.channels.front().job.kind->axes_text) {
        const ChannelSource& first = s.channels.front();
        fail(c.get("kind"), label + " (kind " + std::string(kind->name) + ") is " + std::string(kind->axes_text) + ", channel '" + first.as +
                                "' (kind " + std::string(first.job.kind->name) + ") is " + std::string(first.job.kind->axes_text) +
                                ": the channels of a table share its axes");
      }
      ChannelSource source = channel_source(t, c, s.name, static_cast<int>(i + 1));
      const toml::node* at = c.get("name") ? c.get("name") : c.get("channel");
      for (const ChannelSource& other : s.channels) {
        if (other.as == source.as) fail(at, r.where() + " has two channels named '" + source.as + "': give one a key 'name'");
      }
      if (source.job.auto_size) r.fail("size", r.key_in("size") + ": size = \"auto\" serves single-kind tables");
      s.channels.push_back(std::move(source));
    }
    const Job& first = s.channels.front().job;
    s.precision = first.precision;
    s.formats = formats(r);
    if (s.channels.size() == 4 && std::count(s.formats.begin(), s.formats.end(), Format::png)) {
      r.fail("formats", r.key_in("formats") + " lists 'png': a preview shows at most 3 channels, the table has 4");
    }
    if (first.size.size() == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
      r.fail("formats", r.key_in("formats") + " lists 'png16': a data PNG holds 1-D and 2-D tables");
    }
    bool auto_precision = false;
    ktx2_format(r, s, auto_precision, static_cast<int>(s.channels.size()));
    std::ostringstream entry;
    entry << toml::toml_formatter(t, toml::format_flags::none);
    s.recipe_entry = entry.str();
    return s;
  }

  Recipe recipe(const toml::table& root) const {
    check_keys(root, std::set<std::string>{"output", "table"}, "the recipe");
    Recipe r;
    r.path = path_;
    if (const toml::node* out = root.get("output")) {
      const toml::table* o = out->as_table();
      if (!o) fail(out, "'output' must be a table");
      check_keys(*o, std::set<std::string>{"dir"}, "[output]");
      KeyReader keys = this->keys(*o, "[output]");
      r.output_dir = keys.text("dir").value_or("out");
      if (r.output_dir.empty()) keys.fail("dir", "key 'dir' in [output] must not be empty");
    }
    const toml::node* tables = root.get("table");
    if (!tables) fail(nullptr, "the recipe has no [[table]] entries");
    const toml::array* a = tables->as_array();
    if (!a || !a->is_array_of_tables()) fail(tables, "'table' must be an array of tables: [[table]]");
    std::set<std::string> names;
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::table& entry = *a->at(i).as_table();
      TableJob job = entry.get("channel") ? TableJob(combined(entry, static_cast<int>(i))) : TableJob(table(entry, static_cast<int>(i)));
      const std::string& name = output_of(job).name;
      if (!names.insert(name).second) fail(entry.get("name"), "table name '" + name + "' is used twice");
      r.tables.push_back(std::move(job));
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
