// SPDX-License-Identifier: MIT
#include "recipe/table_keys.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "brdfbake/tables/kind.h"
#include "io/ktx2.h"

namespace brdfbake {

namespace {

constexpr double min_lookup_tolerance = 2e-5;  ///< size = "auto" (see where it is checked)

/// The smallest tolerance method = "auto" can be asked for: the error the ladder's finest level
/// measured for the kind on its default tables.
double reachable_tolerance(const KindInfo& kind) { return kind.expected_error[Level::finest]; }

/// The keys every single-kind entry may have, read below; each kind's own keys are learnt from
/// its option reader (keys_of).
const KeySet& common_keys() {
  static const KeySet keys{
      "name", "kind", "size", "distribution", "masking", "roughness_axis", "grid", "precision", "formats", "ktx2_format",
      "ktx2_1d", "flip_y",
      "method", "tolerance", "sampler", "points", "samples", "replicas", "seed", "arithmetic", "lookup_tolerance",
      "lookup_min_nov"};
  return keys;
}

/// The engine-layout keys of the kinds over (mu, roughness) that offer them.
const KeySet& engine_layout_keys() {
  static const KeySet keys{"transpose", "min_mu", "compat_shipped"};
  return keys;
}

/// The keys of its own that `kind` reads: its option reader run over no keys, and the engine layout's.
KeySet keys_of(const KindInfo& kind) {
  KeyRecorder recorder;
  Job job;
  job.kind = &kind;
  job.size.assign(kind.dimensions, min_table_size);
  kind.read_options(recorder, job);
  KeySet keys = recorder.keys();
  if (kind.engine_layout) keys.insert(engine_layout_keys().begin(), engine_layout_keys().end());
  return keys;
}


/// The kinds that read `key`, "favg, glass, glass_eavg".
std::string kinds_taking(const std::string& key) {
  return KeySource::comma_list(kind_names([&](const KindInfo& k) { return keys_of(k).count(key) > 0; }));
}


constexpr EnumNames roughness_axis_names{std::pair{Mapping::squared, std::string_view("perceptual")},
                                         std::pair{Mapping::linear, std::string_view("alpha")}};
constexpr EnumNames arithmetic_names{std::pair{false, std::string_view("double")}, std::pair{true, std::string_view("float")}};

void refuse_unread(KeyReader& r) {
  for (const std::string& key : r.unread()) {
    const std::string takers = kinds_taking(key);
    r.fail(key, r.key_in(key) + (takers.empty() ? " is not used here" : " applies only to kind " + takers));
  }
}

/// The engine layout keys of 2-D tables over (mu, roughness): transpose, min_mu, compat_shipped.
void read_engine_layout(KeyReader& r, Job& s) {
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

/// flip_y: the rows in reverse, row 0 the highest y; 2-D tables only (a 1-D table has one row,
/// a 3-D one's slices are not rows an engine flips).
void read_flip_y(KeyReader& r, Job& s) {
  s.flip_y = r.boolean("flip_y").value_or(false);
  if (r.has("flip_y") && s.kind->dimensions != 2) {
    r.fail("flip_y", r.key_in("flip_y") + " reverses the rows of a 2-D table; kind " + std::string(s.kind->name) + " is " +
                         std::to_string(s.kind->dimensions) + "-D");
  }
}

void read_monte_carlo(KeyReader& r, Job& s);

/// The method keys: method, tolerance, and for method = mc the sampler and its points.
void read_method(KeyReader& r, Job& s) {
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
  if (s.method == Method::mc) read_monte_carlo(r, s);
}

/// The kinds with a Monte Carlo estimator, "dfg, energy, eavg and g1".
std::string monte_carlo_kinds() {
  return KeySource::all_of(kind_names([](const KindInfo& k) { return k.monte_carlo; }));
}

void read_monte_carlo(KeyReader& r, Job& s) {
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
void read_distribution(KeyReader& r, Job& s) {
  const std::span<const Distribution> allowed = s.kind->distributions;
  s.distribution = r.choice("distribution", distribution_names, allowed.front());
  if (std::find(allowed.begin(), allowed.end(), s.distribution) != allowed.end()) return;
  if (allowed.size() == 1) {
    r.fail("distribution", r.key_in("distribution") + " is '" + std::string(name(s.distribution)) + "': kind " +
                               std::string(s.kind->name) + " uses the " + (allowed.front() == Distribution::charlie ? "Charlie" : std::string(name(allowed.front()))) +
                               " NDF (distribution = \"" + std::string(name(allowed.front())) + "\")");
  }
  const std::vector<std::string> takers = kind_names([&](const KindInfo& k) {
    return std::count(k.distributions.begin(), k.distributions.end(), s.distribution) > 0;
  });
  r.fail("distribution", r.key_in("distribution") + " is '" + std::string(name(s.distribution)) + "', a sheen NDF: it serves kinds " +
                             KeySource::one_of(takers));
}


std::vector<int> read_size(KeyReader& r, int dims) {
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
void read_auto_size(KeyReader& r, Job& s) {
  const std::string form = r.key_in("size") + ": size = \"auto\" serves kinds ";
  if (!s.kind->auto_size) {
    const std::vector<std::string> takers = kind_names([](const KindInfo& k) { return k.auto_size; });
    r.fail("size", form + KeySource::one_of(takers) + ", not " + std::string(s.kind->name));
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


/// size = "auto" with unorm storage: the lookups read values rounded by up to half a quantum, so a
/// lookup_tolerance below that is met by no size (the search would climb to 4096 in vain).
void refuse_unreachable_lookup(KeyReader& r, const Job& s) {
  if (!s.auto_size || !is_unorm(s.precision)) return;
  const double rounding = 0.5 / unorm_scale(s.precision);
  if (s.lookup_tolerance > rounding) return;
  r.fail(r.has("lookup_tolerance") ? "lookup_tolerance" : "size",
         r.where() + ": size = \"auto\" with lookup_tolerance " + format_number(s.lookup_tolerance, 3) + " cannot be met at precision \"" +
             name(s.precision) + "\", whose rounding alone is up to " + format_number(rounding, 3) +
             ": raise lookup_tolerance above it or store half or float");
}

/// The stem every file of the table is named by.
std::string read_table_name(KeyReader& r) {
  if (!r.has("name")) r.fail_entry(r.where() + " needs a key 'name'");
  const std::string name = r.text("name").value();
  if (name.empty() || name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") != std::string::npos ||
      name[0] == '.') {
    r.fail("name", r.key_in("name") + " must be a file stem of letters, digits, '_', '-' or '.', not starting with '.'");
  }
  return name;
}

const KindInfo& read_kind(KeyReader& r) {
  if (!r.has("kind")) r.fail_entry(r.where() + " needs a key 'kind'");
  const std::string k = r.text("kind").value();
  const KindInfo* info = find_kind(k);
  if (!info) r.fail("kind", r.key_in("kind") + " is '" + k + "', expected " + KeySource::one_of(kind_names()));
  return *info;
}


}  // namespace

/// Every key some kind's table may have.
const KeySet& known_keys() {
  static const KeySet keys = [] {
    KeySet all = common_keys();
    for (const KindInfo* k : kinds()) {
      const auto own = keys_of(*k);
      all.insert(own.begin(), own.end());
    }
    return all;
  }();
  return keys;
}

/// Keys of a multi-channel table that set its shared axes and storage: table-level only.
const KeySet& shared_keys() {
  static const KeySet keys{"size", "grid", "roughness_axis", "precision", "ior", "ior_mapping",
                                                       "ior_clamp", "transpose", "min_mu", "compat_shipped", "ktx2_format",
                           "ktx2_1d", "flip_y"};
  return keys;
}

std::vector<Format> read_formats(KeyReader& r) {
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
                            KeySource::one_of(format_names.names()));
    }
    if (std::count(out.begin(), out.end(), *f)) r.fail("formats", r.key_in("formats") + " lists '" + v + "' twice");
    out.push_back(*f);
  }
  return out;
}

namespace {

/// What a component of a format at precision `p` is, in words.
std::string component_text(Precision p) {
  switch (p) {
    case Precision::half: return "16-bit floats";
    case Precision::unorm16: return "16-bit unsigned normalised";
    case Precision::unorm8: return "8-bit unsigned normalised";
    case Precision::float32: break;
  }
  return "32-bit floats";
}

}  // namespace

/// ktx2_format: the Vulkan format of the KTX2 file, for engines that upload only some formats
/// (RGBA, say); components past the table's channels hold 0. It must hold every channel, agree
/// with a precision key, and come with formats listing "ktx2".
void read_ktx2_format(KeyReader& r, TableOutput& s, bool& auto_precision, int channels) {
  const std::optional<std::string> v = r.text("ktx2_format");
  if (!v) return;
  const std::vector<Ktx2Format> known = ktx2_formats();
  std::vector<std::string> names;
  for (const Ktx2Format& f : known) names.push_back(f.name);
  const auto it = std::find(names.begin(), names.end(), *v);
  if (it == names.end()) r.fail("ktx2_format", r.key_in("ktx2_format") + " is '" + *v + "', expected " + KeySource::one_of(names));
  const Ktx2Format& format = known[it - names.begin()];
  const std::string key = r.key_in("ktx2_format") + " is " + format.name;
  if (!std::count(s.formats.begin(), s.formats.end(), Format::ktx2)) r.fail("ktx2_format", key + ", but 'formats' does not list \"ktx2\"");
  if (format.components < channels) {
    r.fail("ktx2_format", key + ": it holds " + std::to_string(format.components) + " channel" + (format.components > 1 ? "s" : "") +
                              ", the table has " + std::to_string(channels));
  }
  if (r.has("precision") && s.precision != format.precision) {
    r.fail("ktx2_format", key + ": its components are " + component_text(format.precision) + ", but precision = \"" +
                              name(s.precision) + "\"");
  }
  s.precision = format.precision, auto_precision = false, s.ktx2_components = format.components;
}

constexpr EnumNames ktx2_1d_names{std::pair{false, std::string_view("1d")}, std::pair{true, std::string_view("2d")}};

void read_ktx2_1d(KeyReader& r, TableOutput& s, int dimensions) {
  if (!r.has("ktx2_1d")) return;
  s.ktx2_2d = r.choice("ktx2_1d", ktx2_1d_names, false);
  if (dimensions != 1) {
    r.fail("ktx2_1d", r.key_in("ktx2_1d") + " applies only to 1-D tables (how their KTX2 is shaped); this table is " +
                          std::to_string(dimensions) + "-D");
  }
  if (!std::count(s.formats.begin(), s.formats.end(), Format::ktx2)) {
    r.fail("ktx2_1d", r.key_in("ktx2_1d") + " shapes the KTX2 file, but 'formats' does not list \"ktx2\"");
  }
}

void refuse_unbounded_unorm(KeyReader& r, Precision precision, const Job& job, const std::vector<std::string>& channels) {
  if (!is_unorm(precision)) return;
  const char* key = r.has("precision") ? "precision" : "ktx2_format";  // the key that set it
  for (const std::string& c : channels) {
    const double bound = job.kind->upper_bound(job, c);
    if (bound <= 1) continue;
    r.fail(key, r.key_in(key) + " stores \"" + name(precision) + "\", which holds [0, 1], but channel " + c +
               " of kind " + std::string(job.kind->name) +
               (std::isinf(bound) ? " has no upper bound" : " reaches " + format_number(bound)) +
               ": use precision \"half\" or \"float\" (unorm storage never clips)");
  }
}

void refuse_unstorable_images(KeyReader& r, const std::vector<Format>& formats, int dimensions, int channels) {
  const auto lists = [&](Format f) { return std::count(formats.begin(), formats.end(), f) > 0; };
  for (Format f : {Format::tiff, Format::hdr}) {
    if (lists(f) && dimensions == 3) {
      r.fail("formats", r.key_in("formats") + " lists '" + name(f) + "': a " + (f == Format::tiff ? "TIFF" : "Radiance HDR") +
                            " file holds 1-D and 2-D tables");
    }
  }
  if (lists(Format::hdr) && channels > 3) {
    r.fail("formats", r.key_in("formats") + " lists 'hdr': a Radiance HDR file holds R, G, B, the table has " + std::to_string(channels) +
                          " channels (use tiff)");
  }
}

Job read_job(KeyReader& r, bool name_the_entry) {
  Job s;
  s.name = read_table_name(r);
  if (name_the_entry) r.set_where("table '" + s.name + "'");
  s.kind = &read_kind(r);
  const int dims = s.kind->dimensions;
  const toml::node* size_node = r.node("size");
  s.auto_size = size_node && size_node->is_string();
  if (s.auto_size) {
    read_auto_size(r, s);
  } else {
    s.size = read_size(r, dims);
    for (const char* key : {"lookup_tolerance", "lookup_min_nov"}) {
      if (r.has(key)) r.fail(key, r.key_in(key) + " applies only to size = \"auto\"");
    }
  }
  read_distribution(r, s);
  s.masking = r.choice("masking", masking_names, Masking::height_correlated);
  s.roughness = r.choice("roughness_axis", roughness_axis_names, Mapping::squared);
  s.grid = r.choice("grid", grid_names, Grid::texel_center);
  s.precision = r.choice("precision", precision_names, Precision::float32);
  s.formats = read_formats(r);
  if (dims == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
    r.fail("formats", r.key_in("formats") + " lists 'png16': a data PNG holds 1-D and 2-D tables");
  }
  s.kind->read_options(r, s);
  refuse_unstorable_images(r, s.formats, dims, static_cast<int>(s.kind->channels(s).size()));
  read_engine_layout(r, s);
  read_flip_y(r, s);
  read_method(r, s);
  read_ktx2_format(r, s, s.auto_precision, static_cast<int>(s.kind->channels(s).size()));
  read_ktx2_1d(r, s, dims);
  refuse_unreachable_lookup(r, s);
  // A combined table's sources are checked for the channel each gives (recipe.cpp).
  if (name_the_entry) refuse_unbounded_unorm(r, s.precision, s, s.kind->channels(s));
  refuse_unread(r);
  return s;
}

}  // namespace brdfbake
