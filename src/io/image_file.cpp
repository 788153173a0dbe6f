// SPDX-License-Identifier: MIT
#include "io/image_file.h"

#include <algorithm>

#include "brdfbake/io/reader.h"
#include "brdfbake/util/text.h"
#include "io/description.h"
#include "io/foreign_image.h"
#include "platform/atomic_file.h"
#include "platform/input_file.h"

namespace brdfbake {

namespace {

std::string tiff_sample_type(Precision p) {
  switch (p) {
    case Precision::unorm8: return "uint8";
    case Precision::unorm16: return "uint16";
    case Precision::half: return "half";
    case Precision::float32: break;
  }
  return "float";
}

/// The file's samples: the table's channels as stored (TIFF), or spread over RGB (HDR: one
/// channel grey in all three, two with B = 0).
std::vector<float> samples(const Table& t, int components) {
  const int n = t.channel_count();
  std::vector<float> out;
  out.reserve(t.values.size() / n * components);
  for (size_t texel = 0; texel * n < t.values.size(); ++texel) {
    for (int c = 0; c < components; ++c) {
      const int from = n == 1 ? 0 : c;
      out.push_back(from < n ? static_cast<float>(stored_value(t.values[texel * n + from], t.storage)) : 0.0f);
    }
  }
  return out;
}

}  // namespace

std::string image_file_problem(const Table& t, Format f) {
  const std::string what = "table '" + t.name + "': a " + std::string(f == Format::hdr ? "Radiance HDR" : "TIFF") + " file ";
  if (t.dimensions() > 2) return what + "holds 1-D and 2-D tables, not 3-D";
  if (f != Format::hdr) return "";
  if (t.channel_count() > 3) return what + "holds R, G, B: not " + std::to_string(t.channel_count()) + " channels";
  const auto negative = std::find_if(t.values.begin(), t.values.end(), [](double v) { return v < 0; });
  if (negative != t.values.end()) {
    const size_t i = size_t(negative - t.values.begin());
    return what + "holds no negative value: channel " + t.channels[i % t.channel_count()].name + " is " + format_number(*negative) +
           " at texel " + t.texel_label(i / t.channel_count());
  }
  return "";
}

std::string image_file_bytes(const Table& t, Format f) {
  if (const std::string problem = image_file_problem(t, f); !problem.empty()) throw OutputError(problem);
  ImageRequest r;
  r.format = f == Format::hdr ? "hdr" : "tiff";
  r.sample_type = f == Format::hdr ? "float" : tiff_sample_type(t.storage);
  r.width = t.width(), r.height = t.height();
  r.channels = f == Format::hdr ? 3 : t.channel_count();
  r.pixels = samples(t, r.channels);
  // Radiance's header has no room for text: an HDR file carries no self-description.
  if (f == Format::tiff) r.attributes.push_back({"ImageDescription", description_text(describe(t))});
  return encode_image(r, "table '" + t.name + "'");
}

void write_image_file(const Table& t, Format f, const std::string& path) { write_text_file(path, image_file_bytes(t, f)); }

TableDiff check_image_file(const Table& t, Format f, const std::string& path, const DiffTolerance& tol) {
  ReadFacts golden_facts, new_facts;  // the real pixel types, not any attribute's claim
  const Table golden = read_table(path, &golden_facts);
  const Table candidate = read_image_bytes(image_file_bytes(t, f), path, &new_facts);
  return diff_tables(golden, candidate, tol, pixel_type(golden_facts), pixel_type(new_facts));
}

}  // namespace brdfbake
