// SPDX-License-Identifier: MIT
#include "io/inspect.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/description.h"
#include "brdfbake/tables/job.h"

namespace brdfbake {

namespace {

struct Range {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
};

std::vector<Range> ranges(const Table& t) {
  std::vector<Range> r(t.channel_count());
  for (size_t i = 0; i < t.values.size(); ++i) {
    Range& c = r[i % t.channel_count()];
    c.min = std::min(c.min, t.values[i]), c.max = std::max(c.max, t.values[i]);
  }
  return r;
}

const char* axis_letter[3] = {"x", "y", "z"};

/// One line of the report: whatever the file's names and attributes hold, control characters
/// reach the terminal escaped, as in error messages (one_line), never raw.
std::string line(const std::string& text) { return one_line(text) + "\n"; }

bool foreign(const ReadFacts& f) { return f.format != "exr" && f.format != "ktx2"; }

/// What a foreign image's file says of itself (read_table's facts, not its attributes).
std::string file_facts(const Table& t, const ReadFacts& f) {
  std::string channels;
  for (const std::string& c : f.channel_names) channels += (channels.empty() ? "" : ", ") + c;
  std::string s = line("  file: " + f.format + ", " + f.sample_type + " samples, " + (f.srgb ? "tagged sRGB" : "not tagged sRGB") + ", " +
                       t.shape_text() + ", channels " + channels +
                       (f.colour_space.empty() ? "" : " (OpenImageIO's colour space: " + f.colour_space + ")"));
  if (f.srgb) s += line("  hint: the file says its values are sRGB-encoded; they are shown as stored (diff --srgb decodes them)");
  if (f.subimages > 1) s += line("  note: the file has " + std::to_string(f.subimages) + " subimages; the first was read");
  if (f.mip_levels > 1) s += line("  note: the file has " + std::to_string(f.mip_levels) + " mip levels; the first was read");
  return s;
}

}  // namespace

std::string inspect_text(const Table& t, const std::string& path, const ReadFacts& facts) {
  const std::string& format = facts.format;
  std::string s = line(path + ": " + (t.kind.empty() ? "a" : t.kind) + " table" + (t.name.empty() ? "" : " '" + t.name + "'") +
                       ", " + t.shape_text() + ", " + std::to_string(t.channel_count()) + " channel" + (t.channel_count() > 1 ? "s" : "") +
                       ", " + name(t.storage) + ", " + format +
                       (t.ktx2_components > t.channel_count() ? " in " + std::to_string(t.ktx2_components) + " components (ktx2_format)" : ""));
  if (foreign(facts)) s += file_facts(t, facts);
  const std::vector<Range> r = ranges(t);
  const std::vector<std::string> file = foreign(facts) ? facts.channel_names : file_channel_names(std::min(3, t.channel_count()));
  for (int c = 0; c < t.channel_count(); ++c) {
    s += line("  channel " + (c < static_cast<int>(file.size()) ? file[c] + " = " : std::string()) + t.channels[c].name +
              (t.channels[c].meaning.empty() ? "" : " (" + t.channels[c].meaning + ")") + ": min " + format_number(r[c].min) +
              ", max " + format_number(r[c].max));
  }
  for (int a = 0; a < t.dimensions(); ++a) {
    const Axis& ax = t.axes[a];
    s += line(std::string("  axis ") + axis_letter[a] + ": " + ax.name + " (" + ax.mapping_text() + ") at " + ax.sampling_text());
  }
  for (const auto& [key, value] : t.attributes) {
    std::string v = value;
    for (size_t p = v.find('\n'); p != std::string::npos; p = v.find('\n', p + 1)) v.replace(p, 1, "; ");
    s += line("  " + key + ": " + v);
  }
  return s;
}

std::string inspect_json(const Table& t, const std::string& path, const ReadFacts& facts) {
  nlohmann::ordered_json j;
  j["file"] = path;
  j["format"] = facts.format;
  if (foreign(facts)) {
    j["sample_type"] = facts.sample_type;
    j["srgb_tagged"] = facts.srgb;
    j["colour_space"] = facts.colour_space;
    j["file_channels"] = facts.channel_names;
    j["subimages"] = facts.subimages;
    j["mip_levels"] = facts.mip_levels;
  }
  j["name"] = t.name;
  j["kind"] = t.kind;
  j["dimensions"] = nlohmann::ordered_json::array();
  for (const Axis& a : t.axes) j["dimensions"].push_back(a.size);
  j["storage"] = name(t.storage);
  if (t.ktx2_components > 0) j["ktx2_components"] = t.ktx2_components;
  const std::vector<Range> r = ranges(t);
  j["channels"] = nlohmann::ordered_json::array();
  for (int c = 0; c < t.channel_count(); ++c) {
    j["channels"].push_back({{"name", t.channels[c].name}, {"meaning", t.channels[c].meaning}, {"min", r[c].min}, {"max", r[c].max}});
  }
  j["axes"] = nlohmann::ordered_json::array();
  for (const Axis& a : t.axes) {
    j["axes"].push_back({{"name", a.name}, {"parameter", a.parameter}, {"mapping", a.mapping_text()}, {"grid", name(a.grid)},
                         {"size", a.size}, {"sampling", a.sampling_text()}});
  }
  j["attributes"] = nlohmann::ordered_json::object();
  for (const auto& [key, value] : t.attributes) j["attributes"][key] = value;
  // JSON escapes control characters itself; bytes that are not UTF-8 (a hostile name) become
  // U+FFFD instead of failing the dump.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace brdfbake
