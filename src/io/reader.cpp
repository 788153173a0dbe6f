// SPDX-License-Identifier: MIT
#include "brdfbake/io/reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include "io/exr.h"
#include "io/description.h"
#include "io/foreign_image.h"
#include "platform/input_file.h"
#include "io/ktx2.h"
#include "brdfbake/tables/job.h"

namespace brdfbake {

namespace {

constexpr char prefix[] = "brdfbake:";
constexpr uint64_t magic_bytes = 12;  ///< KTX2's identifier; EXR's magic is the first 4, Radiance's "#?RADIANCE" 10

/// The axis described by the keys "brdfbake:axis.K.*", or `fallback` if they are absent or invalid.
Axis axis_from(const std::map<std::string, std::string>& k, const std::string& key, const Axis& fallback) {
  auto get = [&](const std::string& field) {
    const auto it = k.find(key + "." + field);
    return it == k.end() ? std::string() : it->second;
  };
  Axis a = fallback;
  if (get("name").empty()) return a;
  a.name = get("name");
  a.parameter = get("parameter");
  a.mapping = mapping_named(get("mapping"));
  // strtod, unlike istream >>, reads "inf" (Cycles' IOR axis ends at infinity).
  auto pair = [&](const std::string& field, double& first, double& second) {
    const std::string v = get(field);
    if (v.empty()) return;
    char* end = nullptr;
    first = std::strtod(v.c_str(), &end);
    second = std::strtod(end, nullptr);
  };
  pair("range", a.lo, a.hi);
  pair("clamp", a.min_x, a.max_x);
  if (!get("shift").empty()) a.shift = std::strtod(get("shift").c_str(), nullptr);
  a.grid = get("grid") == "node" ? Grid::node : Grid::texel_center;
  a.flipped = get("flipped") == "true";
  return a;
}

/// How many of a foreign image's leading channels its self-description names ("Y": the first
/// alone, its grey copies and the padding after it are the writer's); 0 without one.
size_t described_channels(const ForeignImage& m) {
  auto has = [&](const std::string& c) {
    return std::any_of(m.attributes.begin(), m.attributes.end(), [&](const auto& kv) { return kv.first == "brdfbake:channel." + c; });
  };
  if (has("Y")) return 1;
  size_t n = 0;
  while (n < m.channel_names.size() && has(m.channel_names[n])) ++n;
  return n;
}

/// The precision closest to a foreign sample type (RGBE: float, with ReadFacts::rgbe).
Precision precision_of_sample(const std::string& sample_type, const std::string& path) {
  if (sample_type == "uint8") return Precision::unorm8;
  if (sample_type == "uint16") return Precision::unorm16;
  if (sample_type == "half") return Precision::half;
  if (sample_type == "float" || sample_type == "double" || sample_type == "rgbe" || sample_type == "uint32") return Precision::float32;
  throw ReadError(path + ": its samples are " + sample_type + ", which brdfbake does not compare (unsigned or floating-point samples only)");
}

/// A foreign image (io/foreign_image.h) as a table: generic axes, the file's channel names, its
/// self-description if it has one (a data PNG's text chunks, our TIFF's ImageDescription).
Table foreign_table(const std::string& bytes, const std::string& path, ReadFacts& found) {
  ForeignImage m = decode_foreign_image(bytes, path);
  found.format = m.format, found.sample_type = m.sample_type, found.srgb = m.srgb;
  found.rgbe = m.sample_type == "rgbe";
  found.pixels = precision_of_sample(m.sample_type, path);
  found.subimages = m.subimages, found.mip_levels = m.mip_levels;
  for (const auto& [k, v] : m.attributes) {
    if (k == "oiio:ColorSpace") found.colour_space = v;
  }
  Description keys = expand_description(m.attributes);
  m.attributes = keys;
  const size_t described = described_channels(m), n = described > 0 ? described : size_t(m.channels);
  Table t;
  t.axes = generic_axes(m.width, m.height, m.depth);
  std::vector<std::string> names(m.channel_names.begin(), m.channel_names.begin() + n);
  if (described == 1 && std::any_of(keys.begin(), keys.end(), [](const auto& kv) { return kv.first == "brdfbake:channel.Y"; })) names = {"Y"};
  for (const std::string& c : names) t.channels.push_back({c, ""});
  t.values.reserve(m.pixels.size() / m.channels * n);
  for (size_t i = 0; i < m.pixels.size(); ++i) {
    if (i % m.channels < n) t.values.push_back(m.pixels[i]);
  }
  t.error.assign(t.values.size(), 0.0);
  apply_description(t, keys, names);
  t.storage = found.pixels;  // what the file holds, whatever it says
  found.channel_names = names;
  return t;
}

void refuse_non_finite(const Table& t, const std::string& path) {
  for (size_t i = 0; i < t.values.size(); ++i) {
    if (std::isfinite(t.values[i])) continue;
    throw ReadError(one_line(path + ": channel " + t.channels[i % t.channel_count()].name + " is " +
                             (std::isnan(t.values[i]) ? "NaN" : "infinite") + " at texel " + t.texel_label(i / t.channel_count())));
  }
}

}  // namespace

std::vector<Axis> generic_axes(int w, int h, int d) {
  std::vector<Axis> axes{Axis{"x", "x", Mapping::linear, Grid::texel_center, w}};
  if (h > 1 || d > 1) axes.push_back(Axis{"y", "y", Mapping::linear, Grid::texel_center, h});
  if (d > 1) axes.push_back(Axis{"z", "z", Mapping::linear, Grid::texel_center, d});
  return axes;
}

void apply_description(Table& t, const std::vector<std::pair<std::string, std::string>>& keys,
                       const std::vector<std::string>& file_channels) {
  std::map<std::string, std::string> k;
  for (const auto& [key, value] : keys) {
    if (key.rfind(prefix, 0) == 0) k[key.substr(std::strlen(prefix))] = value;
  }
  if (k.empty()) return;
  const char* axis_key[3] = {"axis.x", "axis.y", "axis.z"};
  for (size_t i = 0; i < t.axes.size() && i < 3; ++i) t.axes[i] = axis_from(k, axis_key[i], t.axes[i]);
  for (size_t c = 0; c < t.channels.size() && c < file_channels.size(); ++c) {
    const auto it = k.find("channel." + file_channels[c]);
    if (it == k.end()) continue;
    const size_t colon = it->second.find(": ");
    t.channels[c] = {it->second.substr(0, colon), colon == std::string::npos ? "" : it->second.substr(colon + 2)};
    const auto err = k.find("error_estimate." + file_channels[c]);
    if (err != k.end()) {
      const double e = std::strtod(err->second.c_str(), nullptr);
      for (size_t i = c; i < t.error.size(); i += t.channels.size()) t.error[i] = e;
    }
  }
  if (k.count("table")) t.name = k["table"];
  if (k.count("kind")) t.kind = k["kind"];
  if (k.count("precision")) t.storage = precision_names.parse(k["precision"]).value_or(Precision::float32);
  for (const auto& [key, value] : keys) {  // the rest, in file order
    if (key.rfind(prefix, 0) != 0) continue;
    const std::string name = key.substr(std::strlen(prefix));
    if (name.rfind("axis.", 0) == 0 || name.rfind("channel.", 0) == 0 || name == "table" || name == "kind") continue;
    t.attributes.push_back({name, value});
  }
}

std::string format_of_bytes(const std::string& head) {
  static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
  static const unsigned char ktx[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
  if (head.size() >= 4 && std::memcmp(head.data(), exr, 4) == 0) return "exr";
  if (head.size() >= 12 && std::memcmp(head.data(), ktx, 12) == 0) return "ktx2";
  return "";
}

std::string file_format(const std::string& path) {
  try {
    return format_of_bytes(InputFile(path, "the table file").read_to(magic_bytes));
  } catch (const InputError&) {
    return "";
  }
}

Table read_table(const std::string& path, ReadFacts* facts) {
  ReadFacts found;
  Table t;
  try {
    InputFile file(path, "the table file");
    // The first bytes decide before the rest is read: /dev/zero is refused here, not at 2 GiB.
    const std::string head = file.read_to(magic_bytes);
    found.format = format_of_bytes(head);
    if (found.format.empty() && image_signature(head).empty()) {
      throw ReadError(path + ": not an EXR or KTX2 file, nor an image OpenImageIO reads (PNG, TIFF, HDR, DDS, JPEG, BMP)");
    }
    // A table's values are at most max_table_bytes; a file holds them and its header.
    const std::string bytes = file.read_all(max_table_bytes + (uint64_t(1) << 20));
    if (found.format.empty()) {
      t = foreign_table(bytes, path, found);  // loads the OpenImageIO module: only here
    } else if (found.format == "exr") {
      t = decode_exr(bytes, path, &found.pixels);
    } else {
      t = decode_ktx2(std::vector<uint8_t>(bytes.begin(), bytes.end()), path, &found.pixels);
    }
  } catch (const InputError& e) {
    throw ReadError(e.what());
  }
  refuse_non_finite(t, path);
  if (facts) *facts = found;
  return t;
}

Table read_image_bytes(const std::string& bytes, const std::string& path, ReadFacts* facts) {
  ReadFacts found;
  Table t = foreign_table(bytes, path, found);
  refuse_non_finite(t, path);
  if (facts) *facts = found;
  return t;
}

}  // namespace brdfbake
