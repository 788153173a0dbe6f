// SPDX-License-Identifier: MIT
#include "io/foreign_image.h"

#include <cstdlib>
#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

#include "brdfbake/io/reader.h"
#include "platform/atomic_file.h"
#include "platform/image_module.h"
#include "brdfbake/util/text.h"

namespace brdfbake {

namespace {

/// The module's facts about a file arrive as attributes with this prefix (oiio_io.cpp).
constexpr char fact_prefix[] = "brdfbake-module:";

/// Where decode() puts an image: sizes are checked here before anything is allocated.
struct Receiver {
  ForeignImage image;
  std::string refused;  ///< why pixels() said no

  static float* pixels(void* context, const brdfbake_image_info* info) {
    auto* r = static_cast<Receiver*>(context);
    ForeignImage& m = r->image;
    m.width = info->width, m.height = info->height, m.depth = info->depth, m.channels = info->channels;
    m.format = info->format, m.sample_type = info->sample_type, m.srgb = info->srgb != 0;
    const uint64_t w = uint64_t(std::max(info->width, 0)), h = uint64_t(std::max(info->height, 0));
    const uint64_t d = uint64_t(std::max(info->depth, 0)), n = uint64_t(std::max(info->channels, 0));
    // Each factor is checked before the next multiplication: no product can overflow.
    const uint64_t most = max_table_bytes / sizeof(float);
    if (w == 0 || h == 0 || d == 0 || n == 0 || w > most || h > most / w || d > most / (w * h) || n > most / (w * h * d)) {
      r->refused = "its header states " + std::to_string(w) + " x " + std::to_string(h) + " x " + std::to_string(d) + " pixels of " +
                   std::to_string(n) + " channels, more than the " + std::to_string(max_table_bytes >> 30) + " GiB a table may hold";
      return nullptr;
    }
    m.pixels.assign(w * h * d * n, 0.0f);
    return m.pixels.data();
  }
  static void channel_name(void* context, int channel, const char* name) {
    auto& names = static_cast<Receiver*>(context)->image.channel_names;
    if (channel < 0 || channel > 64) return;
    if (names.size() <= size_t(channel)) names.resize(size_t(channel) + 1);
    names[channel] = name ? name : "";
  }
  static void attribute(void* context, const char* key, const char* value) {
    ForeignImage& m = static_cast<Receiver*>(context)->image;
    const std::string k = key ? key : "", v = value ? value : "";
    if (k == std::string(fact_prefix) + "subimages") {
      m.subimages = std::atoi(v.c_str());
    } else if (k == std::string(fact_prefix) + "miplevels") {
      m.mip_levels = std::atoi(v.c_str());
    } else {
      m.attributes.push_back({k, v});
    }
  }
};

struct Bytes {
  std::string data;
  static void write(void* context, const void* data, size_t size) {
    static_cast<Bytes*>(context)->data.append(static_cast<const char*>(data), size);
  }
};

}  // namespace

std::string image_signature(const std::string& head) {
  const auto starts = [&](const char* magic, size_t n) { return head.size() >= n && std::memcmp(head.data(), magic, n) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return "png";
  if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return "tiff";  // classic and BigTIFF
  if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6)) return "hdr";
  if (starts("DDS ", 4)) return "dds";
  if (starts("\xff\xd8\xff", 3)) return "jpeg";
  if (starts("BM", 2)) return "bmp";
  return "";
}

std::string description_text(const std::vector<std::pair<std::string, std::string>>& keys) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : keys) j[k] = v;
  return j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<std::pair<std::string, std::string>> expand_description(const std::vector<std::pair<std::string, std::string>>& attributes) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : attributes) {
    const std::string& v = kv.second;
    // Only an object of strings whose keys are all brdfbake's: any other text stays as it is.
    const nlohmann::ordered_json j = v.rfind("{", 0) == 0 ? nlohmann::ordered_json::parse(v, nullptr, false) : nlohmann::ordered_json();
    const bool ours = j.is_object() && !j.empty() && std::all_of(j.items().begin(), j.items().end(), [](const auto& item) {
      return item.key().rfind("brdfbake:", 0) == 0 && item.value().is_string();
    });
    if (!ours) {
      out.push_back(kv);
      continue;
    }
    for (const auto& item : j.items()) out.push_back({item.key(), item.value().template get<std::string>()});
  }
  return out;
}

/// The module, or (not installed) a ReadError naming the file: the reader's one kind of error.
const brdfbake_image_module& module_reading(const std::string& path) {
  try {
    return image_module("reading " + path);
  } catch (const UserError& e) {
    throw ReadError(e.what());
  }
}

ForeignImage decode_foreign_image(const std::string& bytes, const std::string& path) {
  const brdfbake_image_module& m = module_reading(path);
  Receiver r;
  const brdfbake_image_sink sink{&r, Receiver::pixels, Receiver::channel_name, Receiver::attribute};
  char error[512] = "";
  if (m.decode(bytes.data(), bytes.size(), path.c_str(), &sink, error, sizeof error) != 0) {
    throw ReadError(one_line(path + ": " + (r.refused.empty() ? std::string(error) : r.refused)));
  }
  if (r.image.pixels.empty()) throw ReadError(path + ": OpenImageIO gave no pixels");
  r.image.channel_names.resize(size_t(r.image.channels));
  return r.image;
}

std::string encode_image(const ImageRequest& r, const std::string& what) {
  const brdfbake_image_module& m = image_module(what + ": writing " + r.format);
  std::vector<const char*> keys, values;
  for (const auto& [k, v] : r.attributes) keys.push_back(k.c_str()), values.push_back(v.c_str());
  const brdfbake_image_request request{r.format.c_str(), r.sample_type.c_str(), r.width,        r.height,
                                       r.channels,       r.pixels.data(),       r.srgb ? 1 : 0, keys.data(),
                                       values.data(),    static_cast<int>(keys.size())};
  Bytes out;
  const brdfbake_byte_sink sink{&out, Bytes::write};
  char error[512] = "";
  if (m.encode(&request, &sink, error, sizeof error) != 0) throw OutputError(one_line(what + ": " + error));
  return out.data;
}

}  // namespace brdfbake
