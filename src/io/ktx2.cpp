// SPDX-License-Identifier: MIT
// KTX 2.0 for lookup tables: float and UNORM formats. Section numbers are those of the KTX 2.0 specification
// (ktxspec.adoc) and, for the descriptor, of the Khronos Data Format Specification ("KDF") 1.3+;
// the facts used are collected in shared/docs/ktx2.md.
#include "io/ktx2.h"

#include <Imath/half.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>

#include "platform/atomic_file.h"
#include "io/description.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/version.h"

namespace brdfbake {

namespace {

// §3.1: «KTX 20»\r\n\x1A\n.
constexpr uint8_t identifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint64_t header_bytes = 80;       // identifier, §3.2-3.8 fields and the §3.9 index
constexpr uint64_t level_index_bytes = 24;  // §3.9.7: byteOffset, byteLength, uncompressedByteLength
constexpr uint64_t dfd_offset = header_bytes + level_index_bytes;  // one level; the DFD follows (§2)

/// The key of the entry that names the components that are padding, not channels of the table:
/// "A: ..." for a 3-channel table, or those a recipe's ktx2_format adds ("B, A: ..." for 2 in 4).
constexpr char padding_key[] = "brdfbake:padding";
constexpr char three_in_four[] =
    "0 in every texel, not part of the table (3-channel tables are stored as RGBA because few GPUs "
    "sample R16G16B16_SFLOAT or R32G32B32_SFLOAT images)";
constexpr char by_recipe[] = "0 in every texel, not part of the table (the recipe's ktx2_format)";
const char* const component_names[] = {"R", "G", "B", "A"};

/// An uncompressed format (§3.2 vkFormat, with Vulkan's enum values): signed float, or unsigned
/// normalised integers (UNORM: k / (2^bits - 1)).
struct TexelFormat {
  uint32_t vk_format;
  const char* name;
  int channels;
  Precision precision;
  uint32_t type_size;  ///< §3.3: bytes of one component
  uint32_t texel_bytes() const { return channels * type_size; }
};

constexpr TexelFormat formats[] = {
    {76, "VK_FORMAT_R16_SFLOAT", 1, Precision::half, 2},
    {83, "VK_FORMAT_R16G16_SFLOAT", 2, Precision::half, 2},
    {97, "VK_FORMAT_R16G16B16A16_SFLOAT", 4, Precision::half, 2},
    {100, "VK_FORMAT_R32_SFLOAT", 1, Precision::float32, 4},
    {103, "VK_FORMAT_R32G32_SFLOAT", 2, Precision::float32, 4},
    {109, "VK_FORMAT_R32G32B32A32_SFLOAT", 4, Precision::float32, 4},
    {70, "VK_FORMAT_R16_UNORM", 1, Precision::unorm16, 2},
    {77, "VK_FORMAT_R16G16_UNORM", 2, Precision::unorm16, 2},  // UE4's G16R16 PreIntegratedGF
    {91, "VK_FORMAT_R16G16B16A16_UNORM", 4, Precision::unorm16, 2},
    {9, "VK_FORMAT_R8_UNORM", 1, Precision::unorm8, 1},
    {16, "VK_FORMAT_R8G8_UNORM", 2, Precision::unorm8, 1},
    {37, "VK_FORMAT_R8G8B8A8_UNORM", 4, Precision::unorm8, 1},
};

}  // namespace

std::vector<Ktx2Format> ktx2_formats() {
  std::vector<Ktx2Format> out;
  for (const TexelFormat& f : formats) {
    out.push_back({std::string(f.name).substr(std::string("VK_FORMAT_").size()), f.channels, f.precision});
  }
  return out;
}

namespace {

/// The components per texel: as the recipe's ktx2_format says, else the channels (3 padded to 4).
int components_of(const Table& t) {
  if (t.ktx2_components >= t.channel_count()) return t.ktx2_components;
  return t.channel_count() == 3 ? 4 : t.channel_count();
}

/// The format a table is stored in: its components at its storage precision.
const TexelFormat& format_of(const Table& t) {
  const int channels = components_of(t);
  for (const TexelFormat& f : formats) {
    if (f.channels == channels && f.precision == t.storage) return f;
  }
  throw std::invalid_argument("KTX2 tables have 1 to 4 channels, not " + std::to_string(t.channel_count()));
}

/// The padding entry's value: the padded components, then why ("" if none is padding).
std::string padding_value(const Table& t) {
  const int components = components_of(t);
  std::string names;
  for (int c = t.channel_count(); c < components; ++c) names += std::string(names.empty() ? "" : ", ") + component_names[c];
  if (names.empty()) return "";
  return names + ": " + (t.ktx2_components > 0 ? by_recipe : three_in_four);
}

/// How many leading components of a file are the table's channels: all but the last ones its
/// padding entry names ("B, A: ..." for two of four).
int table_channels(int components, const std::string& padding) {
  const size_t colon = padding.find(':');
  if (colon == std::string::npos) return components;
  std::vector<std::string> named;
  for (size_t at = 0; at < colon;) {
    const size_t comma = std::min(padding.find(", ", at), colon);
    named.push_back(padding.substr(at, comma - at));
    at = comma == colon ? colon : comma + 2;
  }
  const int padded = static_cast<int>(named.size());
  if (padded >= components) return components;
  for (int k = 0; k < padded; ++k) {
    if (named[k] != component_names[components - padded + k]) return components;
  }
  return components - padded;
}

/// The fields of the header (§3.2-3.9) in file order, each read and written by one loop.
struct Header {
  uint32_t vk_format = 0, type_size = 0, width = 0, height = 0, depth = 0, layers = 0, faces = 0, levels = 0;
  uint32_t scheme = 0, dfd_offset = 0, dfd_length = 0, kvd_offset = 0, kvd_length = 0;
  uint64_t sgd_offset = 0, sgd_length = 0;
  uint64_t level_offset = 0, level_length = 0, level_uncompressed = 0;  // the level index, one level
};
constexpr uint32_t Header::*header_u32[] = {
    &Header::vk_format, &Header::type_size, &Header::width,  &Header::height,     &Header::depth,
    &Header::layers,    &Header::faces,     &Header::levels, &Header::scheme,     &Header::dfd_offset,
    &Header::dfd_length, &Header::kvd_offset, &Header::kvd_length};
constexpr uint64_t Header::*header_u64[] = {&Header::sgd_offset, &Header::sgd_length, &Header::level_offset,
                                            &Header::level_length, &Header::level_uncompressed};

// ---------------------------------------------------------------------------------------------
// Little-endian bytes (§2: every field of a KTX 2.0 file is little-endian).

template <typename U>
void put(std::vector<uint8_t>& out, U v) {
  for (size_t i = 0; i < sizeof(U); ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

template <typename U>
U get(const uint8_t* p) {
  U v = 0;
  for (size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(p[i]) << (8 * i);
  return v;
}

/// `n` rounded up to a multiple of `a` (§2 "align(n)").
uint64_t align(uint64_t n, uint64_t a) { return (n + a - 1) / a * a; }

/// §3.13.2: each level starts at a multiple of lcm(texel block size, 4).
uint64_t level_alignment(const TexelFormat& f) { return std::lcm(uint64_t(f.texel_bytes()), uint64_t(4)); }

// ---------------------------------------------------------------------------------------------
// Data Format Descriptor (§3.10): one basic block, written word by word (KDF §5).

/// The sample's channelType qualifiers and its range (KDF §5.15-5.17): FLOAT | SIGNED with
/// -1.0f and 1.0f for the float formats, even 16-bit ones (dfdutils' createdfd.c does the same);
/// none with 0 and 2^bits - 1 for UNORM (the integers that stand for 0.0 and 1.0).
struct SampleRange {
  uint32_t qualifiers, lower, upper;
};
SampleRange sample_range(const TexelFormat& f) {
  if (is_unorm(f.precision)) return {0, 0, static_cast<uint32_t>(unorm_scale(f.precision))};
  return {0xC0, std::bit_cast<uint32_t>(-1.0f), std::bit_cast<uint32_t>(1.0f)};  // FLOAT 0x80 | SIGNED 0x40
}

/// dfdTotalSize followed by the basic descriptor block the spec gives for `f`: RGBSDA colour model,
/// primaries UNSPECIFIED, linear transfer, straight alpha, 1x1x1x1 texel blocks, one sample per
/// channel. Every brdfbake table is data, not colour: with BT.709 primaries loaders take it for
/// colour (three.js' KTX2Loader reports 'srgb-linear'); UNSPECIFIED gives NoColorSpace there.
std::vector<uint32_t> dfd_words(const TexelFormat& f) {
  const uint32_t n = f.channels, bits = 8 * f.type_size;
  const uint32_t block_size = 24 + 16 * n;  // KDF §5.5: six words, then four per sample
  std::vector<uint32_t> w = {
      4 + block_size,          // dfdTotalSize (§3.10.1)
      0,                       // vendorId KHRONOS, descriptorType BASICFORMAT (KDF §5.1, §5.2)
      block_size << 16 | 2,    // versionNumber 2 = KDF 1.3 (KDF §5.3), descriptorBlockSize
      1 | 0 << 8 | 1 << 16,    // colorModel RGBSDA, primaries UNSPECIFIED, transfer LINEAR, flags 0 (KDF §5.6-5.9)
      0,                       // texelBlockDimension0..3 = size - 1 = 0 (KDF §5.10)
      f.texel_bytes(), 0};     // bytesPlane0 = bytes per texel, bytesPlane1..7 = 0 (KDF §5.11)
  const SampleRange range = sample_range(f);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t channel_id = i < 3 ? i : 15;  // RGBSDA red, green, blue, alpha (KDF §5.12)
    w.push_back(i * bits | (bits - 1) << 16 | (range.qualifiers | channel_id) << 24);  // bitOffset, bitLength - 1
    w.push_back(0);            // samplePosition0..3 (KDF §5.13)
    w.push_back(range.lower);  // sampleLower, sampleUpper (KDF §5.16-5.17)
    w.push_back(range.upper);
  }
  return w;
}

/// The name of the DFD field of word `k` (dfdTotalSize = word 0) holding the bits in `differ`.
std::string dfd_field(size_t k, uint32_t differ) {
  struct Field {
    const char* name;
    size_t word;
    int shift, bits;
  };
  static constexpr Field fields[] = {
      {"dfdTotalSize", 0, 0, 32},     {"vendorId", 1, 0, 17},          {"descriptorType", 1, 17, 15},
      {"versionNumber", 2, 0, 16},    {"descriptorBlockSize", 2, 16, 16}, {"colorModel", 3, 0, 8},
      {"colorPrimaries", 3, 8, 8},    {"transferFunction", 3, 16, 8},  {"flags", 3, 24, 8},
      {"texelBlockDimension", 4, 0, 32}, {"bytesPlane0..3", 5, 0, 32}, {"bytesPlane4..7", 6, 0, 32},
      {"bitOffset", 7, 0, 16},        {"bitLength", 7, 16, 8},         {"channelType", 7, 24, 8},
      {"samplePosition", 8, 0, 32},   {"sampleLower", 9, 0, 32},       {"sampleUpper", 10, 0, 32}};
  const std::string sample = k < 7 ? "" : "sample " + std::to_string((k - 7) / 4) + " ";
  const size_t word = k < 7 ? k : 7 + (k - 7) % 4;
  for (const Field& f : fields) {
    const uint32_t mask = static_cast<uint32_t>(((uint64_t(1) << f.bits) - 1) << f.shift);
    if (f.word == word && (differ & mask)) return sample + f.name;
  }
  return sample + "word";
}

// ---------------------------------------------------------------------------------------------
// Key/value data (§3.11).

/// §5.2: "r" for 1-D, "rd" for 2-D (and a 1-D table stored N x 1), "rdi" for 3-D: x increases to
/// the right, y down (row 0 is the first row in the file), z into the screen. The value is logical
/// only ("the first pixel in the data stream is closest to the origin" whatever it says), so flip_y
/// keeps "rd": what changed is the data order, which brdfbake:axis.y states; "ru" would tell
/// loaders that honour it (libktx can) to flip the rows back on upload.
std::string orientation(const Table& t) { return std::string("rdi").substr(0, std::max(t.dimensions(), t.ktx2_2d ? 2 : 1)); }

/// The entries brdfbake writes, sorted by key (§3.11: by Unicode code point, which for UTF-8 is
/// byte order) and unique. describe() lists a table's attributes before the values it derives
/// from the stored data, so a table read back from a file keeps the file's storage_error (its
/// own values are already rounded) and writes the bytes it was read from.
std::vector<std::pair<std::string, std::string>> key_values(const Table& t) {
  auto kv = describe(t);
  kv.push_back({"KTXorientation", orientation(t)});
  kv.push_back({"KTXwriter", std::string("brdfbake ") + version});  // §5.5
  if (const std::string padding = padding_value(t); !padding.empty()) kv.push_back({padding_key, padding});
  std::stable_sort(kv.begin(), kv.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  kv.erase(std::unique(kv.begin(), kv.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
           kv.end());
  return kv;
}

/// §3.11: per entry, keyAndValueByteLength, the key, NUL, the value and its NUL (counted in the
/// length), then align(4) valuePadding (not counted in the length, counted in kvdByteLength).
std::vector<uint8_t> key_value_data(const std::vector<std::pair<std::string, std::string>>& kv) {
  std::vector<uint8_t> out;
  for (const auto& [key, value] : kv) {
    put<uint32_t>(out, static_cast<uint32_t>(key.size() + 1 + value.size() + 1));
    out.insert(out.end(), key.begin(), key.end());
    out.push_back(0);
    out.insert(out.end(), value.begin(), value.end());
    out.push_back(0);
    out.resize(align(out.size(), 4), 0);  // align(4)
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Level data (§3.13): texels x fastest, then y (row 0 first), then z; channels interleaved.

/// One component of `v` at the format's precision: half rounds to nearest even (Imath), UNORM
/// to the nearest k / (2^bits - 1) (stored_value).
void put_component(std::vector<uint8_t>& out, double v, const TexelFormat& f) {
  if (is_unorm(f.precision)) {
    const auto k = static_cast<uint16_t>(std::lround(stored_value(v, f.precision) * unorm_scale(f.precision)));
    if (f.type_size == 1) out.push_back(static_cast<uint8_t>(k));
    else put<uint16_t>(out, k);
  } else if (f.type_size == 2) {
    put<uint16_t>(out, half(static_cast<float>(v)).bits());
  } else {
    put<uint32_t>(out, std::bit_cast<uint32_t>(static_cast<float>(v)));
  }
}

double get_component(const uint8_t* p, const TexelFormat& f) {
  if (is_unorm(f.precision)) return (f.type_size == 1 ? *p : get<uint16_t>(p)) / unorm_scale(f.precision);
  if (f.type_size == 4) return std::bit_cast<float>(get<uint32_t>(p));
  half h;
  h.setBits(get<uint16_t>(p));
  return static_cast<float>(h);
}

/// The table's values in `f`; a fourth channel of a 3-channel table is 0.0 (the padding).
std::vector<uint8_t> level_data(const Table& t, const TexelFormat& f) {
  std::vector<uint8_t> out;
  out.reserve(t.values.size() / t.channel_count() * f.texel_bytes());
  for (size_t i = 0; i < t.values.size(); i += t.channel_count()) {
    for (int c = 0; c < f.channels; ++c) put_component(out, c < t.channel_count() ? t.values[i + c] : 0.0, f);
  }
  return out;
}

/// The header of `t` with DFD, KVD and level 0 of the given sizes, laid out as §2 orders them.
Header layout(const Table& t, const TexelFormat& f, uint64_t dfd_length, uint64_t kvd_length, uint64_t level_length) {
  Header h;
  h.vk_format = f.vk_format;
  h.type_size = f.type_size;
  h.width = t.width();
  // §4.1: 1-D textures have height 0 and depth 0 (ktx2_1d = "2d": an N x 1 2-D one), 2-D ones depth 0
  h.height = t.dimensions() > 1 ? t.height() : t.ktx2_2d ? 1 : 0;
  h.depth = t.dimensions() > 2 ? t.depth() : 0;
  h.layers = 0;  // §3.5: not an array
  h.faces = 1;
  h.levels = 1;  // §3.7: one level, which also tells loaders not to generate mipmaps
  h.dfd_offset = dfd_offset;
  h.dfd_length = static_cast<uint32_t>(dfd_length);
  h.kvd_offset = static_cast<uint32_t>(dfd_offset + dfd_length);
  h.kvd_length = static_cast<uint32_t>(kvd_length);
  h.level_offset = align(h.kvd_offset + kvd_length, level_alignment(f));  // §3.13.2 mipPadding
  h.level_length = h.level_uncompressed = level_length;                     // no supercompression
  return h;
}

}  // namespace

std::vector<uint8_t> encode_ktx2(const Table& t) {
  const TexelFormat& f = format_of(t);
  const std::vector<uint32_t> dfd = dfd_words(f);
  const std::vector<uint8_t> kvd = key_value_data(key_values(t));
  const std::vector<uint8_t> level = level_data(t, f);
  const Header h = layout(t, f, 4 * dfd.size(), kvd.size(), level.size());

  std::vector<uint8_t> out(std::begin(identifier), std::end(identifier));  // §3.1
  for (auto field : header_u32) put(out, h.*field);                        // §3.2-3.9.4
  for (auto field : header_u64) put(out, h.*field);                        // §3.9.5-3.9.7
  for (uint32_t w : dfd) put(out, w);                                      // §3.10
  out.insert(out.end(), kvd.begin(), kvd.end());                           // §3.11
  out.resize(h.level_offset, 0);                                           // §3.13.2 align(lcm)
  out.insert(out.end(), level.begin(), level.end());                       // §3.13 level 0
  return out;
}

void write_ktx2(const Table& t, const std::string& path) {
  const std::vector<uint8_t> bytes = encode_ktx2(t);
  AtomicFile file(path);
  file.write(bytes.data(), bytes.size());
  file.commit();
}

namespace {

// ---------------------------------------------------------------------------------------------
// Reading: every check is against the file's own size before anything it claims is allocated.

class Decoder {
 public:
  Decoder(const std::vector<uint8_t>& bytes, const std::string& path) : b_(bytes), path_(path) {}

  Table decode(Precision* pixels) {
    read_header();
    const TexelFormat& f = check_texture();
    check_regions(f);
    check_dfd(f);
    if (pixels) *pixels = stored_precision(f);
    return table(f, key_values());
  }

 private:
  const std::vector<uint8_t>& b_;
  const std::string& path_;
  Header h_;

  [[noreturn]] void fail(const std::string& why) const { throw ReadError(path_ + ": " + why); }

  static Precision stored_precision(const TexelFormat& f) { return f.precision; }

  /// Whether [offset, offset + length) lies inside the file.
  bool inside(uint64_t offset, uint64_t length) const { return offset <= b_.size() && length <= b_.size() - offset; }

  void read_header() {
    if (b_.size() < dfd_offset) {
      fail("truncated: " + std::to_string(b_.size()) + " bytes, a KTX2 header and level index are " +
           std::to_string(dfd_offset));
    }
    if (!std::equal(std::begin(identifier), std::end(identifier), b_.begin())) fail("no KTX 2.0 identifier (§3.1)");
    const uint8_t* p = b_.data() + sizeof identifier;
    for (auto field : header_u32) {
      h_.*field = get<uint32_t>(p);
      p += 4;
    }
    for (auto field : header_u64) {
      h_.*field = get<uint64_t>(p);
      p += 8;
    }
  }

  /// The format, and a 1-D, 2-D or 3-D texture of one level brdfbake can hold (§4.1).
  const TexelFormat& check_texture() const {
    const TexelFormat* f = nullptr;
    for (const TexelFormat& g : formats) f = g.vk_format == h_.vk_format ? &g : f;
    if (!f) {
      std::string known;
      for (const Ktx2Format& g : ktx2_formats()) known += (known.empty() ? "" : ", ") + g.name;
      fail("unsupported vkFormat " + std::to_string(h_.vk_format) + " (brdfbake reads " + known + ")");
    }
    if (h_.type_size != f->type_size) fail("typeSize " + std::to_string(h_.type_size) + " for " + f->name + " (§3.3)");
    if (h_.width == 0 || (h_.height == 0 && h_.depth > 0)) {
      fail("pixel size " + dims() + " is not a 1-D, 2-D or 3-D texture (§4.1)");
    }
    if (h_.layers != 0 || h_.faces != 1) fail("an array or cube map texture (layerCount, faceCount), not a table");
    if (h_.levels != 1) fail("levelCount " + std::to_string(h_.levels) + ": brdfbake reads one level");
    if (h_.scheme != 0) fail("supercompressionScheme " + std::to_string(h_.scheme) + ": brdfbake reads none (0)");
    // texels() cannot overflow (see there), and the product is only formed once it is small.
    if (texels() > max_table_bytes || texels() * f->channels * sizeof(float) > max_table_bytes) {
      fail("pixel size " + dims() + " is larger than brdfbake reads");
    }
    return *f;
  }

  std::string dims() const {
    return std::to_string(h_.width) + "x" + std::to_string(h_.height) + "x" + std::to_string(h_.depth);
  }
  /// width x height x depth, or a number above max_table_bytes when that is larger: no overflow.
  uint64_t texels() const {
    const uint64_t wh = uint64_t(h_.width) * std::max(h_.height, 1u);
    return wh > max_table_bytes ? wh : wh * std::max(h_.depth, 1u);
  }

  /// §2 lays the file out as header, level index, DFD, KVD, padding, level data; §3.9 says how.
  void check_regions(const TexelFormat& f) const {
    if (h_.dfd_offset != dfd_offset) {
      fail("dfdByteOffset " + std::to_string(h_.dfd_offset) + ", the DFD follows the level index at 104 (§3.9.1)");
    }
    if (!inside(h_.dfd_offset, h_.dfd_length)) fail("the DFD (dfdByteLength) runs past the end of the file");
    const uint64_t dfd_end = uint64_t(h_.dfd_offset) + h_.dfd_length;
    if (h_.kvd_length == 0 ? h_.kvd_offset != 0 : h_.kvd_offset != dfd_end) {
      fail("kvdByteOffset " + std::to_string(h_.kvd_offset) + ": the key/value data follow the DFD, 0 if none (§3.9.3)");
    }
    if (!inside(h_.kvd_offset, h_.kvd_length)) fail("the key/value data (kvdByteLength) run past the end of the file");
    if (h_.sgd_offset != 0 || h_.sgd_length != 0) fail("supercompression global data with no supercompression (§3.9.5)");
    const uint64_t data_start = dfd_end + h_.kvd_length;
    if (h_.level_offset < data_start || h_.level_offset % level_alignment(f) != 0) {
      fail("level 0 byteOffset " + std::to_string(h_.level_offset) + " is not aligned after the key/value data (§3.13.2)");
    }
    const uint64_t need = texels() * f.texel_bytes();
    if (h_.level_length != need || h_.level_uncompressed != need) {
      fail("level 0 is " + std::to_string(h_.level_length) + " bytes (" + std::to_string(h_.level_uncompressed) +
           " uncompressed), " + dims() + " texels of " + f.name + " are " + std::to_string(need) + " (§3.9.7)");
    }
    if (!inside(h_.level_offset, h_.level_length)) fail("level 0 runs past the end of the file (truncated)");
  }

  /// The DFD must be exactly the one §3.10 and KDF §5 give for the format.
  void check_dfd(const TexelFormat& f) const {
    const std::vector<uint32_t> want = dfd_words(f);
    if (h_.dfd_length != 4 * want.size()) {
      fail("DFD of " + std::to_string(h_.dfd_length) + " bytes, " + f.name + " has one basic block of " +
           std::to_string(4 * want.size() - 4) + " (§3.10)");
    }
    for (size_t k = 0; k < want.size(); ++k) {
      const uint32_t got = get<uint32_t>(b_.data() + h_.dfd_offset + 4 * k);
      if (got == want[k]) continue;
      const std::string field = dfd_field(k, got ^ want[k]);
      fail("DFD " + field + " does not match " + f.name + " (word " + std::to_string(k) + " is 0x" + hex(got) +
           ", the spec gives 0x" + hex(want[k]) + ")");
    }
  }

  static std::string hex(uint32_t v) {
    char s[9];
    std::snprintf(s, sizeof s, "%08X", v);
    return s;
  }

  /// The entries of the key/value data (§3.11), each a string value without its NUL.
  std::vector<std::pair<std::string, std::string>> key_values() const {
    std::vector<std::pair<std::string, std::string>> kv;
    const uint64_t end = uint64_t(h_.kvd_offset) + h_.kvd_length;
    for (uint64_t at = h_.kvd_offset; at < end;) {
      const std::string entry = "key/value entry " + std::to_string(kv.size());
      if (end - at < 4) fail(entry + " is cut off by kvdByteLength");
      const uint32_t length = get<uint32_t>(b_.data() + at);
      if (length > end - at - 4) fail(entry + " (" + std::to_string(length) + " bytes) runs past kvdByteLength");
      const char* p = reinterpret_cast<const char*>(b_.data() + at + 4);
      const size_t key_length = std::find(p, p + length, '\0') - p;
      if (key_length == 0 || key_length == length) fail(entry + " has no NUL-terminated key");
      std::string value(p + key_length + 1, p + length);
      if (!value.empty() && value.back() == '\0') value.pop_back();
      kv.push_back({std::string(p, key_length), value});
      if (kv.size() > 1 && !(kv[kv.size() - 2].first < kv.back().first)) fail(entry + " is out of order: keys must be sorted and unique (§3.11)");
      at += align(4 + uint64_t(length), 4);
      if (at > end) fail(entry + "'s padding runs past kvdByteLength (§3.11)");
    }
    return kv;
  }

  /// Whether the brdfbake keys describe a 1-D table: an x axis and no y axis.
  static bool described_one_d(const std::vector<std::pair<std::string, std::string>>& kv) {
    const auto has = [&](const std::string& key) {
      return std::any_of(kv.begin(), kv.end(), [&](const auto& e) { return e.first == key; });
    };
    return has("brdfbake:axis.x.size") && !has("brdfbake:axis.y.size");
  }

  /// The table of the level data, described by the brdfbake keys if there are any.
  Table table(const TexelFormat& f, const std::vector<std::pair<std::string, std::string>>& kv) const {
    const auto pad = std::find_if(kv.begin(), kv.end(), [](const auto& e) { return e.first == padding_key; });
    const int n = pad == kv.end() ? f.channels : table_channels(f.channels, pad->second);
    Table t;
    t.axes.push_back({"x", "x", Mapping::linear, Grid::texel_center, static_cast<int>(h_.width)});
    // A 1-D table stored N x 1 (ktx2_1d = "2d") says so: its description has no y axis.
    t.ktx2_2d = h_.height == 1 && h_.depth == 0 && described_one_d(kv);
    if (h_.height > 0 && !t.ktx2_2d) t.axes.push_back({"y", "y", Mapping::linear, Grid::texel_center, static_cast<int>(h_.height)});
    if (h_.depth > 0) t.axes.push_back({"z", "z", Mapping::linear, Grid::texel_center, static_cast<int>(h_.depth)});
    const std::vector<std::string> dfd_names{"R", "G", "B", "A"};
    for (int c = 0; c < n; ++c) t.channels.push_back({dfd_names[c], ""});
    t.values.reserve(texels() * n);
    const uint8_t* p = b_.data() + h_.level_offset;
    for (uint64_t i = 0; i < texels(); ++i, p += f.texel_bytes()) {
      for (int c = 0; c < n; ++c) t.values.push_back(get_component(p + c * f.type_size, f));
    }
    t.error.assign(t.values.size(), 0.0);
    t.storage = stored_precision(f);
    // describe() names one channel "Y" (io/description.h); four are foreign, R G B A.
    apply_description(t, kv, n < 4 ? file_channel_names(n) : dfd_names);
    std::erase_if(t.attributes, [](const auto& a) { return "brdfbake:" + a.first == padding_key; });
    if (pad != kv.end() && pad->second.find(by_recipe) != std::string::npos) t.ktx2_components = f.channels;  // re-encodes alike
    return t;
  }
};

}  // namespace

Table decode_ktx2(const std::vector<uint8_t>& bytes, const std::string& path, Precision* pixels) {
  return Decoder(bytes, path).decode(pixels);
}

}  // namespace brdfbake
