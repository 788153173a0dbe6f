// SPDX-License-Identifier: MIT
#include "brdfbake/tables/combine.h"

#include <algorithm>
#include <map>

#include "brdfbake/tables/bake.h"

namespace brdfbake {

std::vector<std::string> kind_channels(const TableSpec& s) {
  switch (s.kind) {
    case TableKind::dfg: return s.layout == DfgLayout::filament ? std::vector<std::string>{"B", "E"} : std::vector<std::string>{"A", "B"};
    case TableKind::energy: return {"E"};
    case TableKind::eavg: return {"E_avg"};
    case TableKind::g1: return {"Lambda", "G1"};
    case TableKind::sheen: return {"E"};
    case TableKind::diffuse: return {"Fd"};
    case TableKind::favg: return {"F_avg"};
    case TableKind::glass: return {"E_R", "E_T", "E"};
    case TableKind::glass_eavg: return {"E_R_avg", "E_T_avg", "E_avg"};
  }
  return {};
}

std::string source_key(const TableSpec& s) {
  std::string k = name(s.kind) + " " + std::string(name(s.distribution)) + " " + std::string(name(s.masking)) + " " +
                  name(s.layout) + " " + name(s.visibility) + " " + name(s.fresnel) + " " + name(s.transmission) + " " +
                  name(s.side) + " " + name(s.method) + " " + format_number(s.effective_tolerance(), 17) + " " +
                  std::to_string(s.quadrature_level) + " " + name(s.precision);
  if (s.method == Method::mc) {
    k += " mc " + std::string(name(s.mc.sampler)) + " " + std::string(name(s.mc.points)) + " " + std::to_string(s.mc.samples) +
         " " + std::to_string(s.mc.replicas) + " " + std::to_string(s.mc.seed) + (s.mc.single_precision ? " float" : " double");
  }
  for (int n : s.size) k += " " + std::to_string(n);
  const Axis& ior = s.ior;
  return k + " " + name(s.grid) + " " + name(s.roughness) + " " + format_number(s.min_mu, 17) + (s.compat_shipped ? " shipped" : "") +
         (s.transposed ? " transposed" : "") + " ior " + name(ior.mapping) + " " + format_number(ior.lo, 17) + " " +
         format_number(ior.hi, 17) + " " + format_number(ior.min_x, 17) + " " + format_number(ior.max_x, 17) +
         " smooth " + format_number(s.smooth_refraction_within, 17);
}

namespace {

/// The index of channel `name` in t, or an InternalError if the kind did not produce it.
int channel_index(const Table& t, const std::string& name) {
  for (int c = 0; c < t.channel_count(); ++c) {
    if (t.channels[c].name == name) return c;
  }
  throw InternalError("table '" + t.name + "' (kind " + t.kind + ") has no channel " + name);
}

/// "kind sheen (distribution charlie, visibility ashikhmin), method auto:float": what made a channel.
std::string provenance(const Table& source, const std::string& channel) {
  std::string model;
  for (const auto& [k, v] : source.attributes) {
    if (k == "distribution" || k == "masking" || k == "layout" || k == "visibility" || k == "fresnel" ||
        k == "transmission_masking" || k == "side") {
      model += (model.empty() ? "" : ", ") + k + " " + v;
    }
  }
  return "channel " + channel + " of kind " + source.kind + (model.empty() ? "" : " (" + model + ")") + ", method " +
         source.method + ", error estimate " + format_number(source.max_error(channel_index(source, channel)), 3);
}

/// Every source baked once, keyed by source_key().
std::map<std::string, Table> bake_sources(const TableSpec& spec, const ProgressFn& progress) {
  std::map<std::string, Table> baked;
  for (const TableSpec& s : spec.sources) {
    const std::string key = source_key(s);
    if (!baked.count(key)) baked.emplace(key, bake(s, progress));
  }
  return baked;
}

/// The source tables must share one shape and sampling: the combined table has one set of axes.
void check_axes(const Table& first, const Table& t) {
  if (first.axes == t.axes) return;
  throw InternalError("combined table: the channels of kinds " + first.kind + " and " + t.kind +
                      " come on different axes; every source must share the table's axes");
}

}  // namespace

Table bake_combined(const TableSpec& spec, const ProgressFn& progress) {
  const std::map<std::string, Table> baked = bake_sources(spec, progress);
  std::vector<const Table*> from;
  std::vector<int> picked;
  for (const TableSpec& s : spec.sources) {
    from.push_back(&baked.at(source_key(s)));
    picked.push_back(channel_index(*from.back(), s.source_channel));
    check_axes(*from.front(), *from.back());
  }
  std::vector<Channel> channels;
  for (size_t c = 0; c < from.size(); ++c) {
    channels.push_back({spec.sources[c].channel_name, from[c]->channels[picked[c]].meaning});
  }
  Table t = make_table(spec.name, "combined", from.front()->axes, channels);
  const int n = t.channel_count();
  const size_t texels = t.values.size() / n;
  for (int c = 0; c < n; ++c) {
    const Table& s = *from[c];
    for (size_t i = 0; i < texels; ++i) {
      t.values[i * n + c] = s.values[i * s.channel_count() + picked[c]];
      t.error[i * n + c] = s.error[i * s.channel_count() + picked[c]];
    }
  }
  std::string methods, summary;
  for (int c = 0; c < n; ++c) {
    const Table& s = *from[c];
    const std::string& as = channels[c].name;
    summary += (c == 0 ? "" : "; ") + as + " = " + provenance(s, spec.sources[c].source_channel);
    if (methods.find(s.method) == std::string::npos) methods += (methods.empty() ? "" : ", ") + s.method;
    t.attributes.push_back({"source." + as, provenance(s, spec.sources[c].source_channel)});
    for (const auto& [k, v] : s.attributes) {
      if (k != "recipe_entry") t.attributes.push_back({"source." + as + "." + k, v});
    }
    for (const std::string& w : s.warnings) t.warnings.push_back("channel " + as + ": " + w);
  }
  for (const auto& [key, s] : baked) t.integration_ms += s.integration_ms;
  t.attributes.insert(t.attributes.begin(), {"channels_from", summary});
  t.attributes.insert(t.attributes.begin() + 1, {"method", "per channel, each baked by its own kind's method (see source.NAME.method): " + methods});
  t.method = methods;
  t.storage = spec.precision;
  return t;
}

}  // namespace brdfbake
