// SPDX-License-Identifier: MIT
#include "bake/combine.h"

#include <algorithm>

#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {

namespace {

/// The index of channel `name` in t, or an InternalError if the kind did not produce it.
int channel_index(const Table& t, const std::string& name) {
  for (int c = 0; c < t.channel_count(); ++c) {
    if (t.channels[c].name == name) return c;
  }
  throw InternalError("table '" + t.name + "' (kind " + t.kind + ") has no channel " + name);
}

/// "kind sheen (distribution charlie, visibility ashikhmin), method auto:float": what made a channel.
std::string provenance(const Table& source, const ChannelSource& c) {
  std::string model;
  for (const auto& [k, v] : c.job.kind->model_attributes(c.job)) model += (model.empty() ? "" : ", ") + k + " " + v;
  return "channel " + c.channel + " of kind " + source.kind + (model.empty() ? "" : " (" + model + ")") + ", method " +
         source.method + ", error estimate " + format_number(source.max_error(channel_index(source, c.channel)), 3);
}

/// Every distinct source job baked once: channel c comes from tables[of[c]].
struct BakedSources {
  std::vector<Table> tables;
  std::vector<size_t> of;  ///< per channel, its table in `tables`
};

BakedSources bake_sources(const CombinedJob& job, const ProgressFn& progress) {
  BakedSources baked;
  std::vector<const Job*> distinct;
  for (const ChannelSource& c : job.channels) {
    size_t k = 0;
    while (k < distinct.size() && !same_values(*distinct[k], c.job)) ++k;
    if (k == distinct.size()) distinct.push_back(&c.job), baked.tables.push_back(bake(c.job, progress));
    baked.of.push_back(k);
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

Table bake_combined(const CombinedJob& spec, const ProgressFn& progress) {
  const BakedSources baked = bake_sources(spec, progress);
  std::vector<const Table*> from;
  std::vector<int> picked;
  for (size_t c = 0; c < spec.channels.size(); ++c) {
    from.push_back(&baked.tables[baked.of[c]]);
    picked.push_back(channel_index(*from.back(), spec.channels[c].channel));
    check_axes(*from.front(), *from.back());
  }
  std::vector<Channel> channels;
  for (size_t c = 0; c < from.size(); ++c) {
    channels.push_back({spec.channels[c].as, from[c]->channels[picked[c]].meaning});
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
    summary += (c == 0 ? "" : "; ") + as + " = " + provenance(s, spec.channels[c]);
    if (methods.find(s.method) == std::string::npos) methods += (methods.empty() ? "" : ", ") + s.method;
    t.attributes.push_back({"source." + as, provenance(s, spec.channels[c])});
    for (const auto& [k, v] : s.attributes) {
      if (k != "recipe_entry") t.attributes.push_back({"source." + as + "." + k, v});
    }
    for (const std::string& w : s.warnings) t.warnings.push_back("channel " + as + ": " + w);
  }
  for (const Table& s : baked.tables) t.integration_ms += s.integration_ms;
  t.attributes.insert(t.attributes.begin(), {"channels_from", summary});
  t.attributes.insert(t.attributes.begin() + 1, {"method", "per channel, each baked by its own kind's method (see source.NAME.method): " + methods});
  t.method = methods;
  t.storage = spec.precision;
  return t;
}

}  // namespace brdfbake
