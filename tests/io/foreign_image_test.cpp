// SPDX-License-Identifier: MIT
// The C++ side of foreign images: RGBE's rounding unit against OpenImageIO's own round trip, the
// sRGB curve and its allowance, diff's mapping of the NEW table, the module's decode of memory.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brdfbake/io/diff.h"
#include "brdfbake/io/reader.h"
#include "io/foreign_image.h"
#include "io/image_file.h"
#include "platform/atomic_file.h"

namespace brdfbake {
namespace {

TEST(Rgbe, UnitIsTheMantissaStepOfThePixelsLargestComponent) {
  // M in [2^e, 2^(e+1)): RGBE stores k 2^(e-7), k < 256.
  EXPECT_EQ(storage_unit(PixelType::rgbe, 1.0), 1.0 / 128);
  EXPECT_EQ(storage_unit(PixelType::rgbe, 0.99), 1.0 / 256);
  EXPECT_EQ(storage_unit(PixelType::rgbe, 0.5), 1.0 / 256);
  EXPECT_EQ(storage_unit(PixelType::rgbe, 0.3), 1.0 / 512);
  EXPECT_EQ(coarser(PixelType::rgbe, PixelType::unorm16), PixelType::rgbe);
  // The allowance is relative to the texel's largest component, not to the value.
  EXPECT_EQ(rounding_allowance(PixelType::unorm16, PixelType::rgbe, 0.01, 0.9, false), 2.0 / 256);
}

TEST(Rgbe, OpenImageIosRoundTripStaysWithinOneUnit) {
  // Encoded and decoded by the module: the measured error over random pixels, against the bound.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  ImageRequest r;
  r.format = "hdr", r.sample_type = "float", r.width = 64, r.height = 64, r.channels = 3;
  for (int i = 0; i < 64 * 64 * 3; ++i) r.pixels.push_back(std::pow(u(rng), 3.0f) * (i % 7 == 0 ? 20 : 1));
  const ForeignImage m = decode_foreign_image(encode_image(r, "test"), "test.hdr");
  ASSERT_EQ(m.sample_type, "rgbe");
  ASSERT_EQ(m.pixels.size(), r.pixels.size());
  double worst = 0, worst_relative = 0;
  for (size_t p = 0; p < r.pixels.size(); p += 3) {
    const double big = std::max({r.pixels[p], r.pixels[p + 1], r.pixels[p + 2]});
    for (size_t c = p; c < p + 3; ++c) {
      const double e = std::abs(double(m.pixels[c]) - r.pixels[c]);
      worst = std::max(worst, e);
      worst_relative = std::max(worst_relative, e / storage_unit(PixelType::rgbe, big));
    }
  }
  EXPECT_LE(worst_relative, 1.0);
  EXPECT_GT(worst_relative, 0.4) << "the bound is not loose by more than a factor 2.5";
  std::cout << "RGBE round trip: max error " << worst << ", at most " << worst_relative << " of a unit\n";
}

TEST(Srgb, CurveAndItsSlope) {
  EXPECT_NEAR(srgb_to_linear(0.5), 0.21404114, 1e-8);
  EXPECT_NEAR(srgb_to_linear(0.04), 0.04 / 12.92, 1e-12);
  EXPECT_NEAR(linear_to_srgb(srgb_to_linear(0.73)), 0.73, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(srgb_slope(0.6), (srgb_to_linear(0.6 + h) - srgb_to_linear(0.6 - h)) / (2 * h), 1e-6);
  // 8-bit sRGB at linear 0.5 (encoded 0.7354, slope 1.517 there, 1.539 two steps above): a step
  // of 1/255 moves it by ~1.54/255 in linear terms; the allowance is two such steps.
  const double a = rounding_allowance(PixelType::unorm16, PixelType::unorm8, 0.5, 0.5, true);
  EXPECT_NEAR(linear_to_srgb(0.5), 0.735357, 1e-6);
  EXPECT_GT(a, 2 * 1.517 / 255);
  EXPECT_LT(a, 2 * 1.545 / 255);
  EXPECT_LT(rounding_allowance(PixelType::unorm16, PixelType::unorm8, 0.001, 0.001, true), 2 / 255.0 / 12);
}

Table three_by_two() {
  Table t = make_table("t", "test", generic_axes(3, 2, 1), {{"R", ""}, {"G", ""}, {"B", ""}});
  for (size_t i = 0; i < t.values.size(); ++i) t.values[i] = double(i);  // value = (y * 3 + x) * 3 + c
  return t;
}

TEST(Mapping, ChannelsTransposeFlipAndSrgb) {
  CandidateMapping m;
  m.channels = {"B", "0"};
  Table t = map_candidate(three_by_two(), m, {"R", "G", "B"}, "f.png");
  ASSERT_EQ(t.channel_count(), 2);
  EXPECT_EQ(t.at(1, 1, 0), (4 * 3) + 2);
  EXPECT_EQ(t.at(1, 1, 1), 4 * 3);
  m = {};
  m.transpose = true;
  t = map_candidate(three_by_two(), m, {}, "f.png");
  ASSERT_EQ(t.width(), 2);
  ASSERT_EQ(t.height(), 3);
  EXPECT_EQ(t.at(1, 2, 0), (1 * 3 + 2) * 3);  // new (1, 2) = old (2, 1)
  m = {};
  m.flip_y = true;
  t = map_candidate(three_by_two(), m, {}, "f.png");
  EXPECT_EQ(t.at(2, 0, 1), (1 * 3 + 2) * 3 + 1);  // new row 0 = old row 1
  m = {};
  m.srgb = true;
  t = map_candidate(three_by_two(), m, {}, "f.png");
  EXPECT_NEAR(t.at(0, 0, 1), 1.0, 1e-12);
  m = {};
  m.channels = {"A"};
  EXPECT_THROW(map_candidate(three_by_two(), m, {"R", "G", "B"}, "f.png"), ReadError);
}

TEST(ForeignImage, DecodesPngAndReportsWhatTheFileSays) {
  ImageRequest r;
  r.format = "png", r.sample_type = "uint16", r.width = 4, r.height = 2, r.channels = 2;
  for (int i = 0; i < 16; ++i) r.pixels.push_back(i / 15.0f);
  r.attributes = {{"brdfbake:kind", "dfg"}};
  const std::string bytes = encode_image(r, "test");
  EXPECT_EQ(bytes, encode_image(r, "test")) << "the same image, the same bytes";
  ForeignImage m = decode_foreign_image(bytes, "no_extension");
  EXPECT_EQ(m.format, "png");
  EXPECT_EQ(m.sample_type, "uint16");
  EXPECT_EQ(m.width, 4);
  EXPECT_EQ(m.channels, 2);
  EXPECT_NEAR(m.pixels[9], 9 / 15.0, 1 / 65535.0);
  bool kind = false;
  for (const auto& [k, v] : m.attributes) kind = kind || (k == "brdfbake:kind" && v == "dfg");
  EXPECT_TRUE(kind);
  EXPECT_THROW(decode_foreign_image(bytes.substr(0, 40), "t.png"), ReadError);
  EXPECT_THROW(decode_foreign_image("not an image at all", "t.png"), ReadError);
}

TEST(ForeignImage, DescriptionTextRoundTrips) {
  const std::vector<std::pair<std::string, std::string>> keys{{"brdfbake:table", "dfg"}, {"brdfbake:note", "a\nb"}};
  const auto back = expand_description({{"Software", "x"}, {"ImageDescription", description_text(keys)}});
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1], keys[0]);
  EXPECT_EQ(back[2], keys[1]);
  EXPECT_EQ(expand_description({{"ImageDescription", "{\"other\": \"x\"}"}}).size(), 1u);
}

}  // namespace
}  // namespace brdfbake

namespace brdfbake {
namespace {

TEST(ImageFile, WhatTiffAndHdrCannotHoldIsNamed) {
  Table t = make_table("lut", "test", generic_axes(2, 2, 1), {{"A", ""}, {"B", ""}, {"C", ""}, {"D", ""}});
  EXPECT_EQ(image_file_problem(t, Format::tiff), "");
  EXPECT_NE(image_file_problem(t, Format::hdr).find("table 'lut': a Radiance HDR file holds R, G, B: not 4 channels"), std::string::npos);
  t = make_table("lut", "test", generic_axes(2, 2, 1), {{"A", ""}, {"B", ""}});
  t.values[3] = -0.25;
  EXPECT_NE(image_file_problem(t, Format::hdr).find("no negative value: channel B is -0.25 at texel 1, 0"), std::string::npos)
      << image_file_problem(t, Format::hdr);
  EXPECT_THROW(image_file_bytes(t, Format::hdr), OutputError);
  t = make_table("vol", "test", generic_axes(2, 2, 2), {{"A", ""}});
  EXPECT_NE(image_file_problem(t, Format::tiff).find("not 3-D"), std::string::npos);
}

}  // namespace
}  // namespace brdfbake
