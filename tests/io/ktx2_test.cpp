// SPDX-License-Identifier: MIT
// KTX2 writer and reader: the file structure the spec asks for (shared/docs/ktx2.md), the round
// trip decode -> encode that ktx-parse also passes (tests/ktx/check_ktx2.mjs), and bad files.
#include <Imath/half.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numeric>

#include "platform/atomic_file.h"
#include "io/description.h"
#include "io/ktx2.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/version.h"
#include "sample_tables.h"

namespace brdfbake {
namespace {

using Bytes = std::vector<uint8_t>;
using ktx_test::all_samples;
using ktx_test::Sample;
using ktx_test::sample_table;

uint32_t u32(const Bytes& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);  // x86-64 is little-endian, as KTX2 is
  return v;
}
uint64_t u64(const Bytes& b, size_t at) {
  uint64_t v;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}
void set32(Bytes& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void set64(Bytes& b, size_t at, uint64_t v) { std::memcpy(b.data() + at, &v, 8); }

// Header field offsets (§2).
enum : size_t {
  vk_format = 12, type_size = 16, pixel_width = 20, pixel_height = 24, pixel_depth = 28, layer_count = 32,
  face_count = 36, level_count = 40, scheme = 44, dfd_offset = 48, dfd_length = 52, kvd_offset = 56,
  kvd_length = 60, sgd_offset = 64, sgd_length = 72, level_offset = 80, level_length = 88, level_uncompressed = 96
};

/// The entries of the key/value data in file order, values with their NUL.
std::vector<std::pair<std::string, std::string>> entries(const Bytes& b) {
  std::vector<std::pair<std::string, std::string>> kv;
  const size_t end = u32(b, kvd_offset) + u32(b, kvd_length);
  for (size_t at = u32(b, kvd_offset); at < end;) {
    const uint32_t length = u32(b, at);
    const std::string entry(b.begin() + at + 4, b.begin() + at + 4 + length);
    kv.push_back({entry.substr(0, entry.find('\0')), entry.substr(entry.find('\0') + 1)});
    for (at += 4 + length; at % 4; ++at) EXPECT_EQ(b[at], 0) << "valuePadding of " << kv.back().first;
  }
  EXPECT_EQ(u32(b, kvd_offset) + u32(b, kvd_length), end);
  return kv;
}

// The spec's per-format facts (shared/docs/ktx2.md §3, KDF §5.15-5.17), stated here
// independently of the writer: per precision the vkFormats of 1, 2 and 4 components, the bytes of
// a component, the channelType qualifiers and the sample range.
struct FormatFacts {
  uint32_t vk_format, type_size, texel_bytes, dfd_total;
  std::vector<uint32_t> sample_words;  // bitOffset | bitLength << 16 | channelType << 24
  uint32_t lower, upper;
};
FormatFacts facts(const Sample& s) {
  struct PerPrecision {
    Precision p;
    uint32_t vk[3], bytes, qualifiers, lower, upper;
  };
  static const PerPrecision known[] = {
      {Precision::half, {76, 83, 97}, 2, 0xC0, 0xBF800000, 0x3F800000},     // SFLOAT: -1.0f, 1.0f
      {Precision::float32, {100, 103, 109}, 4, 0xC0, 0xBF800000, 0x3F800000},
      {Precision::unorm16, {70, 77, 91}, 2, 0x00, 0, 65535},                 // UNORM: 0, 2^16 - 1
      {Precision::unorm8, {9, 16, 37}, 1, 0x00, 0, 255}};
  const PerPrecision& k = *std::find_if(std::begin(known), std::end(known), [&](const auto& e) { return e.p == s.storage; });
  const uint32_t components = s.channels == 3 ? 4 : s.channels, bits = 8 * k.bytes;
  const uint32_t channel_id[4] = {0, 1, 2, 15};  // RGBSDA R, G, B, A
  FormatFacts f{k.vk[components == 4 ? 2 : components - 1], k.bytes, k.bytes * components, 28 + 16 * components, {}, k.lower, k.upper};
  for (uint32_t i = 0; i < components; ++i) f.sample_words.push_back(i * bits | (bits - 1) << 16 | (k.qualifiers | channel_id[i]) << 24);
  return f;
}

TEST(Ktx2, HeaderAndLevelIndexFollowTheSpec) {
  for (const Sample& s : all_samples()) {
    SCOPED_TRACE(s.name());
    const Table t = sample_table(s);
    const Bytes b = encode_ktx2(t);
    const FormatFacts f = facts(s);
    const uint8_t id[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
    EXPECT_EQ(std::memcmp(b.data(), id, 12), 0);
    EXPECT_EQ(u32(b, vk_format), f.vk_format);
    EXPECT_EQ(u32(b, type_size), f.type_size);
    EXPECT_EQ(u32(b, pixel_width), 5u);
    EXPECT_EQ(u32(b, pixel_height), s.dimensions > 1 ? 3u : 0u);
    EXPECT_EQ(u32(b, pixel_depth), s.dimensions > 2 ? 2u : 0u);
    EXPECT_EQ(u32(b, layer_count), 0u);
    EXPECT_EQ(u32(b, face_count), 1u);
    EXPECT_EQ(u32(b, level_count), 1u);
    EXPECT_EQ(u32(b, scheme), 0u);
    EXPECT_EQ(u32(b, dfd_offset), 104u);
    EXPECT_EQ(u32(b, dfd_length), f.dfd_total);
    EXPECT_EQ(u32(b, u32(b, dfd_offset)), f.dfd_total) << "dfdTotalSize";
    EXPECT_EQ(u32(b, kvd_offset), 104u + f.dfd_total);
    EXPECT_EQ(u32(b, kvd_length) % 4, 0u);
    EXPECT_EQ(u64(b, sgd_offset), 0u);
    EXPECT_EQ(u64(b, sgd_length), 0u);
    const uint64_t kvd_end = u32(b, kvd_offset) + u32(b, kvd_length);
    const uint64_t alignment = std::lcm(uint64_t(f.texel_bytes), uint64_t(4));
    EXPECT_EQ(u64(b, level_offset), (kvd_end + alignment - 1) / alignment * alignment);
    const uint64_t texels = s.dimensions == 1 ? 5 : s.dimensions == 2 ? 15 : 30;
    EXPECT_EQ(u64(b, level_length), texels * f.texel_bytes);
    EXPECT_EQ(u64(b, level_uncompressed), texels * f.texel_bytes);
    EXPECT_EQ(b.size(), u64(b, level_offset) + u64(b, level_length));
    for (uint64_t at = kvd_end; at < u64(b, level_offset); ++at) EXPECT_EQ(b[at], 0) << "mipPadding";
  }
}

TEST(Ktx2, DataFormatDescriptorIsTheSpecsForEachFormat) {
  for (const Sample& s : all_samples()) {
    SCOPED_TRACE(s.name());
    const Bytes b = encode_ktx2(sample_table(s));
    const FormatFacts f = facts(s);
    // colorModel RGBSDA, colorPrimaries UNSPECIFIED (data, not colour), transfer LINEAR, flags 0
    std::vector<uint32_t> want{f.dfd_total, 0, (f.dfd_total - 4) << 16 | 2, 0x00010001, 0, f.texel_bytes, 0};
    for (uint32_t w : f.sample_words) want.insert(want.end(), {w, 0, f.lower, f.upper});
    std::vector<uint32_t> got;
    for (size_t k = 0; k < want.size(); ++k) got.push_back(u32(b, 104 + 4 * k));
    EXPECT_EQ(got, want);
  }
}

TEST(Ktx2, KeyValueDataIsSortedAndCarriesTheSelfDescription) {
  for (const Sample& s : all_samples()) {
    SCOPED_TRACE(s.name());
    const Table t = sample_table(s);
    std::vector<std::pair<std::string, std::string>> want{
        {"KTXorientation", std::string("rdi").substr(0, s.dimensions) + '\0'},
        {"KTXwriter", std::string("brdfbake ") + version + '\0'}};
    for (const auto& [k, v] : describe(t)) want.push_back({k, v + '\0'});
    std::sort(want.begin(), want.end());
    auto got = entries(encode_ktx2(t));
    ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
    const auto pad = std::find_if(got.begin(), got.end(), [](const auto& e) { return e.first == "brdfbake:padding"; });
    ASSERT_EQ(pad != got.end(), s.channels == 3);
    if (pad != got.end()) {
      EXPECT_EQ(pad->second.substr(0, 2), "A:");
      got.erase(pad);
    }
    EXPECT_EQ(got, want);
  }
}

TEST(Ktx2, RowsAreInTableOrderAndThePadChannelIsZero) {
  Table t = sample_table({3, Precision::float32, 2});
  const Bytes b = encode_ktx2(t);
  const size_t data = u64(b, level_offset);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      for (int c = 0; c < 4; ++c) {
        const float v = std::bit_cast<float>(u32(b, data + 16 * (y * 5 + x) + 4 * c));
        EXPECT_EQ(v, c < 3 ? t.at(x, y, c) : 0.0) << x << ", " << y << ", " << c;
      }
    }
  }
  const auto kv = describe(t);
  const auto axis_y = std::find_if(kv.begin(), kv.end(), [](const auto& e) { return e.first == "brdfbake:axis.y"; });
  ASSERT_NE(axis_y, kv.end());
  EXPECT_NE(axis_y->second.find("row 0 is the first row in the file"), std::string::npos);
}

TEST(Ktx2, HalfStorageRoundsToNearestEven) {
  Table t = sample_table({1, Precision::half, 1});
  // 1 + 2^-11 lies halfway between 1 and 1 + 2^-10: even is 1. 1 + 3 * 2^-11: even is 1 + 2^-9.
  t.values = {1 + 0x1p-11, 1 + 3 * 0x1p-11, -2.0, 65504.0, 1.0 / 3};
  const Bytes b = encode_ktx2(t);
  const std::vector<uint16_t> want{0x3C00, 0x3C02, 0xC000, 0x7BFF, half(1.0f / 3).bits()};
  for (size_t i = 0; i < want.size(); ++i) {
    uint16_t got;
    std::memcpy(&got, b.data() + u64(b, level_offset) + 2 * i, 2);
    EXPECT_EQ(got, want[i]) << "value " << i;
  }
}

TEST(Ktx2, ReadsBackTheTable) {
  for (const Sample& s : all_samples()) {
    SCOPED_TRACE(s.name());
    const Table t = sample_table(s);
    const Table r = decode_ktx2(encode_ktx2(t), "t.ktx2");
    EXPECT_EQ(r.name, t.name);
    EXPECT_EQ(r.kind, t.kind);
    EXPECT_EQ(r.values, t.values);
    EXPECT_EQ(r.storage, t.storage);
    ASSERT_EQ(r.channel_count(), t.channel_count());
    for (int c = 0; c < t.channel_count(); ++c) {
      EXPECT_EQ(r.channels[c].name, t.channels[c].name);
      EXPECT_EQ(r.channels[c].meaning, t.channels[c].meaning);
      EXPECT_DOUBLE_EQ(r.max_error(c), t.max_error(c));
    }
    ASSERT_EQ(r.dimensions(), t.dimensions());
    for (int a = 0; a < t.dimensions(); ++a) {
      EXPECT_EQ(r.axes[a].size, t.axes[a].size);
      EXPECT_EQ(r.axes[a].name, t.axes[a].name);
      EXPECT_EQ(r.axes[a].mapping_text() + r.axes[a].sampling_text(), t.axes[a].mapping_text() + t.axes[a].sampling_text());
    }
    EXPECT_EQ(r.attribute("recipe_entry"), t.attribute("recipe_entry"));
    EXPECT_EQ(r.attribute("padding"), "");
  }
}

TEST(Ktx2, UnormComponentsAreTheNearestIntegersOfTheScale) {
  const std::vector<double> values{0, 1, 0.5, 1.0 / 3, 0.99999};
  for (Precision p : {Precision::unorm16, Precision::unorm8}) {
    SCOPED_TRACE(name(p));
    Table t = sample_table({1, p, 1});
    t.values = values;
    const Bytes b = encode_ktx2(t);
    // round(v * (2^bits - 1)): 0.5 * 65535 = 32767.5 rounds away from zero, 0.99999 * 255 = 254.997 to 255.
    const std::vector<uint32_t> want = p == Precision::unorm16 ? std::vector<uint32_t>{0, 65535, 32768, 21845, 65534}
                                                               : std::vector<uint32_t>{0, 255, 128, 85, 255};
    const size_t bytes = p == Precision::unorm16 ? 2 : 1, data = u64(b, level_offset);
    for (size_t i = 0; i < want.size(); ++i) {
      const uint32_t got = bytes == 2 ? uint32_t(b[data + 2 * i] | b[data + 2 * i + 1] << 8) : uint32_t(b[data + i]);
      EXPECT_EQ(got, want[i]) << "value " << i;
    }
    const Table r = decode_ktx2(b, "t.ktx2");
    EXPECT_EQ(r.storage, p);
    for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(r.values[i], want[i] / (p == Precision::unorm16 ? 65535.0 : 255.0));
  }
}

// ktx2_1d = "2d": WebGL has no 1-D textures, and three.js returns height 0 for a 1-D KTX2.
TEST(Ktx2, OneDimensionalTablesCanBeStoredNByOne) {
  for (bool two_d : {false, true}) {
    SCOPED_TRACE(two_d ? "N x 1" : "1-D");
    Table t = sample_table({2, Precision::half, 1});
    t.ktx2_2d = two_d;
    const Bytes b = encode_ktx2(t);
    EXPECT_EQ(u32(b, pixel_width), 5u);
    EXPECT_EQ(u32(b, pixel_height), two_d ? 1u : 0u);
    EXPECT_EQ(u32(b, pixel_depth), 0u);
    const auto kv = entries(b);
    const auto orientation = std::find_if(kv.begin(), kv.end(), [](const auto& e) { return e.first == "KTXorientation"; });
    ASSERT_NE(orientation, kv.end());
    EXPECT_EQ(orientation->second, std::string(two_d ? "rd" : "r") + '\0') << "§5.2: 2-D orientations have two letters";
    const Table r = decode_ktx2(b, "t.ktx2");
    EXPECT_EQ(r.dimensions(), 1) << "the description says 1-D: the N x 1 texture reads back as the 1-D table";
    EXPECT_EQ(r.ktx2_2d, two_d);
    EXPECT_EQ(r.values, t.values);
    EXPECT_EQ(encode_ktx2(r), b);
  }
  // Without brdfbake's description an N x 1 texture is what it says: 2-D, one row.
  Table t = sample_table({1, Precision::float32, 1});
  t.ktx2_2d = true;
  Bytes b = encode_ktx2(t);
  set32(b, kvd_offset, 0), set32(b, kvd_length, 0);
  EXPECT_EQ(decode_ktx2(b, "foreign.ktx2").dimensions(), 2);
}

// The recipe's ktx2_format: more components than channels, the extra ones 0 and named as padding.
TEST(Ktx2, ComponentsBeyondTheChannelsArePaddingNamedAndZero) {
  struct Case {
    int channels, components;
    Precision storage;
    uint32_t vk_format;
    std::string padding;
  };
  for (const Case& c : {Case{1, 2, Precision::half, 83, "G"}, Case{1, 4, Precision::float32, 109, "G, B, A"},
                        Case{2, 4, Precision::half, 97, "B, A"}, Case{3, 4, Precision::float32, 109, "A"}}) {
    SCOPED_TRACE(std::to_string(c.channels) + " in " + std::to_string(c.components));
    Table t = sample_table({c.channels, c.storage, 2});
    t.ktx2_components = c.components;
    const Bytes b = encode_ktx2(t);
    EXPECT_EQ(u32(b, vk_format), c.vk_format);
    const auto kv = entries(b);
    const auto pad = std::find_if(kv.begin(), kv.end(), [](const auto& e) { return e.first == "brdfbake:padding"; });
    ASSERT_NE(pad, kv.end());
    EXPECT_EQ(pad->second.substr(0, c.padding.size() + 1), c.padding + ":");
    const uint32_t bytes = c.storage == Precision::half ? 2 : 4, texel = bytes * c.components;
    for (int i = 0; i < 15; ++i) {
      for (int k = c.channels; k < c.components; ++k) {
        for (uint32_t j = 0; j < bytes; ++j) EXPECT_EQ(b[u64(b, level_offset) + texel * i + bytes * k + j], 0) << "texel " << i;
      }
    }
    const Table r = decode_ktx2(b, "t.ktx2");
    EXPECT_EQ(r.channel_count(), c.channels);
    EXPECT_EQ(r.values, t.values);
    EXPECT_EQ(encode_ktx2(r), b);
  }
}

// What ktx-parse's write(read(file), {keepWriter: true}) shows for it, our reader shows for ours.
TEST(Ktx2, EncodeOfDecodeReproducesTheBytes) {
  for (const Sample& s : all_samples()) {
    SCOPED_TRACE(s.name());
    const Bytes b = encode_ktx2(sample_table(s));
    EXPECT_EQ(encode_ktx2(decode_ktx2(b, "t.ktx2")), b);
  }
}

TEST(Ktx2, ReadsFilesWithoutSelfDescription) {
  Bytes b = encode_ktx2(sample_table({2, Precision::float32, 2}));
  set32(b, kvd_offset, 0);  // §3.9.3: no key/value data, offset 0
  set32(b, kvd_length, 0);
  const Table r = decode_ktx2(b, "foreign.ktx2");
  ASSERT_EQ(r.dimensions(), 2);
  EXPECT_EQ(r.axes[0].name, "x");
  EXPECT_EQ(r.axes[1].name, "y");
  ASSERT_EQ(r.channel_count(), 2);
  EXPECT_EQ(r.channels[0].name, "R");
  EXPECT_EQ(r.channels[1].name, "G");
  EXPECT_EQ(r.values, sample_table({2, Precision::float32, 2}).values);
}

TEST(Ktx2, WritesAtomicallyAndReadTableDispatches) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "brdfbake_ktx2_test";
  std::filesystem::create_directories(dir);
  const Table t = sample_table({3, Precision::half, 3});
  write_ktx2(t, (dir / "t.ktx2").string());
  EXPECT_EQ(read_table((dir / "t.ktx2").string()).values, t.values);
  EXPECT_THROW(write_ktx2(t, (dir / "missing" / "t.ktx2").string()), OutputError);
  std::filesystem::remove_all(dir);
}

/// A file made bad in one way, and what the ReadError must say.
struct Bad {
  const char* what;
  std::function<void(Bytes&)> spoil;
  const char* message;
};

TEST(Ktx2, RejectsBadFilesWithOneLineNamingTheFileAndTheProblem) {
  const Bytes good = encode_ktx2(sample_table({2, Precision::half, 2}));  // DFD at 104, 60 bytes
  const uint32_t kvd = u32(good, kvd_offset);
  const std::vector<Bad> cases{
      {"empty", [](Bytes& b) { b.clear(); }, "truncated: 0 bytes"},
      {"cut in the header", [](Bytes& b) { b.resize(50); }, "truncated: 50 bytes"},
      {"cut in the level data", [](Bytes& b) { b.pop_back(); }, "level 0 runs past the end of the file"},
      {"identifier", [](Bytes& b) { b[5] = '1'; }, "no KTX 2.0 identifier"},
      {"RGBA8 SNORM", [](Bytes& b) { set32(b, vk_format, 38); }, "unsupported vkFormat 38"},
      {"RGB16F", [](Bytes& b) { set32(b, vk_format, 90); }, "unsupported vkFormat 90"},
      {"typeSize", [](Bytes& b) { set32(b, type_size, 4); }, "typeSize 4 for VK_FORMAT_R16G16_SFLOAT"},
      {"width 0", [](Bytes& b) { set32(b, pixel_width, 0); }, "pixel size 0x3x0 is not a 1-D, 2-D or 3-D texture"},
      {"depth, no height", [](Bytes& b) { set32(b, pixel_height, 0), set32(b, pixel_depth, 2); }, "pixel size 5x0x2 is not"},
      {"array", [](Bytes& b) { set32(b, layer_count, 4); }, "an array or cube map texture"},
      {"cube", [](Bytes& b) { set32(b, face_count, 6); }, "an array or cube map texture"},
      {"mipmaps", [](Bytes& b) { set32(b, level_count, 2); }, "levelCount 2: brdfbake reads one level"},
      {"generate mipmaps", [](Bytes& b) { set32(b, level_count, 0); }, "levelCount 0"},
      {"zstd", [](Bytes& b) { set32(b, scheme, 2); }, "supercompressionScheme 2"},
      {"4G^3 texels", [](Bytes& b) { set32(b, pixel_width, ~0u), set32(b, pixel_height, ~0u), set32(b, pixel_depth, ~0u); },
       "pixel size 4294967295x4294967295x4294967295 is larger than brdfbake reads"},
      {"2 GiB of values", [](Bytes& b) { set32(b, pixel_width, 1u << 14), set32(b, pixel_height, 1u << 14), set32(b, pixel_depth, 2); },
       "is larger than brdfbake reads"},
      {"1 GiB claimed, not there",
       [](Bytes& b) { set32(b, pixel_width, 1u << 14), set32(b, pixel_height, 1u << 14), set64(b, level_length, 1ull << 30), set64(b, level_uncompressed, 1ull << 30); },
       "level 0 runs past the end of the file"},
      {"dfdByteOffset", [](Bytes& b) { set32(b, dfd_offset, ~0u - 3); }, "dfdByteOffset 4294967292"},
      {"dfdByteLength", [](Bytes& b) { set32(b, dfd_length, ~0u); }, "the DFD (dfdByteLength) runs past the end"},
      {"kvdByteOffset", [](Bytes& b) { set32(b, kvd_offset, 8); }, "kvdByteOffset 8: the key/value data follow the DFD"},
      {"kvdByteLength", [](Bytes& b) { set32(b, kvd_length, ~0u); }, "the key/value data (kvdByteLength) run past the end"},
      {"sgd", [](Bytes& b) { set64(b, sgd_length, 16); }, "supercompression global data"},
      {"level misaligned", [](Bytes& b) { set64(b, level_offset, u64(b, level_offset) + 2); }, "level 0 byteOffset"},
      {"level inside KVD", [](Bytes& b) { set64(b, level_offset, 104); }, "level 0 byteOffset 104 is not aligned after"},
      {"level far away", [](Bytes& b) { set64(b, level_offset, ~0ull - 3); }, "level 0 runs past the end of the file"},
      {"level length", [](Bytes& b) { set64(b, level_length, 64); }, "level 0 is 64 bytes (60 uncompressed), 5x3x0 texels"},
      {"uncompressed length", [](Bytes& b) { set64(b, level_uncompressed, 0); }, "level 0 is 60 bytes (0 uncompressed)"},
      {"DFD size", [](Bytes& b) { set32(b, dfd_length, 44), set32(b, kvd_offset, 148); }, "DFD of 44 bytes"},
      {"dfdTotalSize", [](Bytes& b) { set32(b, 104, 64); }, "DFD dfdTotalSize does not match"},
      {"colour model", [](Bytes& b) { b[116] = 2; }, "DFD colorModel does not match VK_FORMAT_R16G16_SFLOAT"},
      {"sRGB", [](Bytes& b) { b[118] = 2; }, "DFD transferFunction does not match"},
      {"UFLOAT", [](Bytes& b) { b[151] = 0x81; }, "DFD sample 1 channelType does not match"},
      {"sampleUpper", [](Bytes& b) { set32(b, 104 + 4 * 14, 0x3C00); }, "DFD sample 1 sampleUpper"},
      {"entry length", [kvd](Bytes& b) { set32(b, kvd, ~0u); }, "key/value entry 0 (4294967295 bytes) runs past kvdByteLength"},
      {"no NUL after key", [kvd](Bytes& b) { set32(b, kvd, 14); }, "key/value entry 0 has no NUL-terminated key"},
      {"unsorted", [kvd](Bytes& b) { b[kvd + 4] = 'z'; }, "key/value entry 1 is out of order"},
      {"KVD cut", [](Bytes& b) { set32(b, kvd_length, u32(b, kvd_length) - 4); }, "runs past kvdByteLength"},
      {"KVD cut in padding", [kvd](Bytes& b) { set32(b, kvd_length, 4 + u32(b, kvd) + 1); }, "key/value entry 0's padding runs past"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.what);
    Bytes b = good;
    c.spoil(b);
    try {
      decode_ktx2(b, "dir/bad.ktx2");
      ADD_FAILURE() << "accepted";
    } catch (const ReadError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("dir/bad.ktx2: ", 0), 0u) << m;
      EXPECT_NE(m.find(c.message), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace brdfbake
