// SPDX-License-Identifier: MIT
// Previews (NAME.preview.png): pixels equal to OpenColorIO's own processor on the normalised
// values, a second config that changes them as it says, the PNG's chunks and text, the
// enlargement and layout of 1-D, 2-D and 3-D tables, deterministic bytes and one-line errors.
// PNGs are read back with libpng.
#include <OpenColorIO/OpenColorIO.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "../preview/png_reader.h"
#include "platform/atomic_file.h"
#include "brdfbake/io/preview.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;
using namespace brdfbake;

namespace {

const std::string project_config = BRDFBAKE_SOURCE_DIR "/configs/ocio/config.ocio";
const std::string gamma_config = BRDFBAKE_PREVIEW_TEST_DATA "/gamma22.ocio";

using test::Png;
using test::read_png;
using test::Rgb;

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The chunk types of a PNG file in order (after the 8-byte signature).
std::vector<std::string> chunk_types(const std::string& bytes) {
  std::vector<std::string> types;
  for (size_t at = 8; at + 8 <= bytes.size();) {
    uint32_t length = 0;
    for (int k = 0; k < 4; ++k) length = length << 8 | static_cast<uint8_t>(bytes[at + k]);
    types.push_back(bytes.substr(at + 4, 4));
    at += 12 + size_t(length);
  }
  return types;
}

/// A fresh directory per test; $OCIO unset so that the default is the project's config.
class Preview : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* ocio = std::getenv("OCIO");
    if (ocio) saved_ocio_ = ocio;
    unsetenv("OCIO");
    dir_ = fs::temp_directory_path() /
           ("brdfbake_preview_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (saved_ocio_) setenv("OCIO", saved_ocio_->c_str(), 1);
    else unsetenv("OCIO");
    fs::remove_all(dir_);
  }
  /// Writes the preview of `t` to DIR/NAME.preview.png and reads it back.
  Png preview(const Table& t, const PreviewOptions& o = {}, const std::string& name = "t") {
    const fs::path path = dir_ / (name + ".preview.png");
    write_preview(t, path.string(), o);
    std::optional<Png> png = read_png(path);
    EXPECT_TRUE(png) << path;
    return png ? *png : Png{};
  }
  fs::path dir_;
  std::optional<std::string> saved_ocio_;
};

Table default_dfg() {
  Job spec;
  spec.kind = &kind_named("dfg");
  spec.name = "dfg";
  spec.size = {128, 128};
  return bake(spec);
}

/// Channel c of a 2-D table as (v - min) / (max - min), sample by sample.
std::vector<double> normalised_channel(const Table& t, int c) {
  std::vector<double> v;
  for (size_t i = c; i < t.values.size(); i += t.channel_count()) v.push_back(t.values[i]);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double min = *lo, max = *hi;
  for (double& x : v) x = (x - min) / (max - min);
  return v;
}

/// Channel c of a 2-D table on a log scale from the 1st percentile (nearest rank) of its positive
/// values to its max, clamped: how a channel of mostly small values (dfg's B) is shown.
std::vector<double> log_channel(const Table& t, int c) {
  std::vector<double> v, positive;
  for (size_t i = c; i < t.values.size(); i += t.channel_count()) v.push_back(t.values[i]);
  std::copy_if(v.begin(), v.end(), std::back_inserter(positive), [](double x) { return x > 0; });
  std::sort(positive.begin(), positive.end());
  const double hi = positive.back(), lo = std::max(positive[size_t(std::lround(0.01 * double(positive.size() - 1)))], hi * 1e-6);
  for (double& x : v) x = std::clamp(std::log(std::max(x, lo) / lo) / std::log(hi / lo), 0.0, 1.0);
  return v;
}

/// The pixel values OCIO gives the default dfg table: A normalised, B on its log scale, as R, G
/// with B = 0, through the config's processor for (display, view), then round(255 v).
std::vector<Rgb> ocio_expectation(const Table& t, const std::string& config_file, const char* display,
                                  const char* view) {
  const int samples = t.width() * t.height();
  std::vector<float> rgb(size_t(samples) * 3, 0.0f);
  for (int c = 0; c < t.channel_count(); ++c) {
    const std::vector<double> v = c == 0 ? normalised_channel(t, c) : log_channel(t, c);
    for (int i = 0; i < samples; ++i) rgb[i * 3 + c] = static_cast<float>(v[i]);
  }
  const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(config_file.c_str());
  OCIO::PackedImageDesc image(rgb.data(), samples, 1, 3);
  config->getProcessor(OCIO::ROLE_SCENE_LINEAR, display, view, OCIO::TRANSFORM_DIR_FORWARD)
      ->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_LOSSLESS)
      ->apply(image);
  std::vector<Rgb> expected(samples);
  for (size_t i = 0; i < rgb.size(); ++i) {
    expected[i / 3][i % 3] = rgb[i] > 0 ? static_cast<int>(std::lround(std::min(1.0, double(rgb[i])) * 255)) : 0;
  }
  return expected;
}

double srgb_encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

/// A 1-D grey table of 5 samples whose values normalise to `levels` (min 2, max 5).
Table grey_ramp() {
  Table t = make_table("ramp", "eavg", {roughness_axis(5, Grid::texel_center, Mapping::squared)},
                       {{"E_avg", "test values"}});
  const double levels[5] = {0.0, 0.2, 0.45, 0.8, 1.0};
  for (int i = 0; i < 5; ++i) t.values[i] = 2 + 3 * levels[i];
  return t;
}

/// The grey level of each of the 5 samples of grey_ramp() in its 1-D preview, checking R = G = B.
std::vector<int> ramp_levels(const Png& png) {
  std::vector<int> levels;
  for (int i = 0; i < 5; ++i) {
    const Rgb p = png.at(i * png.width / 5, png.height / 2);
    EXPECT_TRUE(p[0] == p[1] && p[1] == p[2]) << "sample " << i;
    levels.push_back(p[0]);
  }
  return levels;
}

/// The message of the OutputError write_preview throws, or "" if it throws none.
std::string error_of(const Table& t, const fs::path& path, const PreviewOptions& o) {
  try {
    write_preview(t, path.string(), o);
  } catch (const std::runtime_error& e) {  // OutputError; InputError for a config that is no regular file
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PreviewConfig, ProjectConfigIsValidWithSrgbStandardAndRaw) {
  const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(project_config.c_str());
  EXPECT_NO_THROW(config->validate());
  EXPECT_TRUE(config->hasRole(OCIO::ROLE_SCENE_LINEAR));
  EXPECT_STREQ(config->getDefaultDisplay(), "sRGB");
  EXPECT_STREQ(config->getDefaultView("sRGB"), "Standard");
  ASSERT_EQ(config->getNumViews("sRGB"), 2);
  EXPECT_STREQ(config->getView("sRGB", 1), "Raw");
  EXPECT_NO_THROW(OCIO::Config::CreateFromFile(gamma_config.c_str())->validate());
}

TEST_F(Preview, DefaultDfgEqualsOcioProcessorOfItsScaledValues) {
  const Table t = default_dfg();
  const Png png = preview(t);
  ASSERT_EQ(png.width, 256);  // 128 samples, enlarged 2x to reach 256
  ASSERT_EQ(png.height, 256);
  const std::vector<Rgb> expected = ocio_expectation(t, project_config, "sRGB", "Standard");
  int mismatches = 0, blue = 0;
  for (int y = 0; y < png.height; ++y) {
    for (int x = 0; x < png.width; ++x) {
      const Rgb want = expected[(127 - y / 2) * t.width() + x / 2];  // row 0 at the bottom
      mismatches += png.at(x, y) != want;
    }
  }
  EXPECT_EQ(mismatches, 0);
  for (const Rgb& p : expected) blue += p[2] != 0;
  EXPECT_EQ(blue, 0);  // two channels: R = A, G = B, B = 0
  EXPECT_EQ(png.at(255, 255)[0], 255);  // A is largest at NoV = 1, the lowest roughness (bottom right)
  EXPECT_LT(png.at(255, 0)[0], 255);
}

TEST_F(Preview, DfgPixelsFollowTheSrgbCurve) {
  const Table t = default_dfg();
  const Png png = preview(t);
  const std::vector<double> a = normalised_channel(t, 0);
  int worst = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const int want = static_cast<int>(std::lround(255 * srgb_encode(a[y * 128 + x])));
      worst = std::max(worst, std::abs(png.at(2 * x, 2 * (127 - y))[0] - want));
    }
  }
  EXPECT_LE(worst, 1);  // OCIO's curve is continuous at the break, the standard's nearly so
}

TEST_F(Preview, SecondConfigGamma22DiffersAsItSays) {
  const Table t = grey_ramp();
  // 255 v^(1/2.4 sRGB), 255 v^(1/2.2), 255 v for v = 0, 0.2, 0.45, 0.8, 1, rounded.
  const Png srgb = preview(t, {}, "srgb");
  const Png gamma = preview(t, {gamma_config, "", ""}, "gamma");
  const Png raw = preview(t, {gamma_config, "Gamma 2.2", "Raw"}, "raw");
  EXPECT_EQ(ramp_levels(srgb), (std::vector<int>{0, 124, 179, 231, 255}));
  EXPECT_EQ(ramp_levels(gamma), (std::vector<int>{0, 123, 177, 230, 255}));
  EXPECT_EQ(ramp_levels(raw), (std::vector<int>{0, 51, 115, 204, 255}));
  EXPECT_TRUE(srgb.srgb);
  EXPECT_FALSE(gamma.srgb);
  EXPECT_FALSE(raw.srgb);
  EXPECT_NE(gamma.text.at("brdfbake:colour").find("untagged: display 'Gamma 2.2' is not sRGB"), std::string::npos);
  EXPECT_NE(raw.text.at("brdfbake:colour").find("untagged: view 'Raw' is data"), std::string::npos);
}

TEST_F(Preview, OcioEnvironmentSelectsTheConfigAndOptionsOverrideIt) {
  const Table t = grey_ramp();
  setenv("OCIO", gamma_config.c_str(), 1);
  EXPECT_EQ(ramp_levels(preview(t, {}, "env")), (std::vector<int>{0, 123, 177, 230, 255}));
  EXPECT_EQ(ramp_levels(preview(t, {project_config, "", ""}, "option")), (std::vector<int>{0, 124, 179, 231, 255}));
}

TEST_F(Preview, ProjectRawViewWritesTheNormalisedValues) {
  const Png raw = preview(grey_ramp(), {"", "sRGB", "Raw"});
  EXPECT_EQ(ramp_levels(raw), (std::vector<int>{0, 51, 115, 204, 255}));
  EXPECT_FALSE(raw.srgb);
}

TEST_F(Preview, PngSignatureSrgbChunkAndNoTimestamp) {
  const fs::path path = dir_ / "dfg.preview.png";
  Table t = make_table("small", "dfg", {mu_axis(4, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared)},
                       {{"A", ""}, {"B", ""}});
  for (size_t i = 0; i < t.values.size(); ++i) t.values[i] = double(i);
  write_preview(t, path.string());
  const std::string bytes = file_bytes(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::vector<std::string> types = chunk_types(bytes);
  ASSERT_FALSE(types.empty());
  EXPECT_EQ(types.front(), "IHDR");
  EXPECT_EQ(types.back(), "IEND");
  EXPECT_EQ(std::count(types.begin(), types.end(), "sRGB"), 1);
  EXPECT_EQ(std::count(types.begin(), types.end(), "tIME"), 0);
  EXPECT_GT(std::count(types.begin(), types.end(), "tEXt"), 8);
  const std::optional<Png> png = read_png(path);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->bit_depth, 8);
  EXPECT_EQ(png->color_type, PNG_COLOR_TYPE_RGB);
  EXPECT_TRUE(png->srgb);
}

TEST_F(Preview, TextChunksCarryAxisDirectionsNameKindAndNotData) {
  const Png png = preview(default_dfg());
  const auto& m = png.text;
  EXPECT_EQ(m.at("brdfbake:table"), "dfg");
  EXPECT_EQ(m.at("brdfbake:kind"), "dfg");
  EXPECT_EQ(m.at("brdfbake:preview"), "a preview, not data");
  EXPECT_NE(m.at("Description").find("not data"), std::string::npos);
  EXPECT_EQ(m.at("brdfbake:image.left_to_right"),
            "x axis NoV (mu = NoV) at texel centres (i + 0.5) / 128: the i-th lowest NoV in pixel columns 2i to 2i + 1; "
            "file column 0 = NoV 0.003906, drawn at the left");
  EXPECT_EQ(m.at("brdfbake:image.bottom_to_top"),
            "y axis roughness (alpha = r^2) at texel centres (i + 0.5) / 128: increasing upward, as in a plot: the i-th "
            "lowest roughness in pixel rows 2i to 2i + 1 counted from the bottom; file row 0 = r 0.003906, drawn at the bottom");
  EXPECT_EQ(m.count("brdfbake:image.top_to_bottom"), 0u);
  EXPECT_EQ(m.at("brdfbake:image.scale"), "nearest neighbour: each sample is a block of 2 x 2 pixels");
  EXPECT_EQ(m.count("brdfbake:image.slices"), 0u);
  EXPECT_EQ(m.at("brdfbake:channel.R").rfind("A, drawn as its position 0..1 on a linear scale: linear from ", 0), 0u);
  EXPECT_EQ(m.at("brdfbake:channel.G").rfind("B, drawn as its position 0..1 on a log scale: log10 from ", 0), 0u);
  EXPECT_EQ(m.at("brdfbake:channel.B"), "0 (the table has 2 channels)");
  EXPECT_EQ(m.at("brdfbake:colour"),
            "OpenColorIO config 'brdfbake' (config.ocio): scene_linear to display 'sRGB', view 'Standard'; tagged sRGB");
}

TEST_F(Preview, SmallTableIsEnlargedByNearestNeighbour) {
  Table t = make_table("small", "energy", {mu_axis(8, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared)},
                       {{"E", ""}});
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) t.at(x, y, 0) = x + 8 * y;
  }
  const Png png = preview(t);
  EXPECT_EQ(png.height, 256);  // the short side: 4 rows of 64 pixels
  EXPECT_EQ(png.width, 512);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) {
      const Rgb corner = png.at(64 * x, 64 * (3 - y));  // row 0 at the bottom
      EXPECT_EQ(png.at(64 * x + 63, 64 * (3 - y) + 63), corner);
      EXPECT_TRUE(corner[0] == corner[1] && corner[1] == corner[2]);  // one channel: grey
    }
  }
  EXPECT_EQ(png.at(0, 255)[0], 0);    // row 0, at the bottom, holds the smallest value
  EXPECT_EQ(png.at(511, 0)[0], 255);  // the largest at the top right
  EXPECT_LT(png.at(511, 255)[0], png.at(0, 0)[0]);
}

TEST_F(Preview, FlippedRoughnessIsDrawnUpwardToo) {
  // flip_y stores row 0 = the highest roughness: the picture is the same as the plain table's.
  Table plain = make_table("plain", "energy", {mu_axis(8, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared)},
                           {{"E", ""}});
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) plain.at(x, y, 0) = x + 8 * y;
  }
  Table flipped = plain;
  flipped.axes[1].flipped = true;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) flipped.at(x, y, 0) = plain.at(x, 3 - y, 0);
  }
  const Png a = preview(plain, {}, "plain"), b = preview(flipped, {}, "flipped");
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(b.at(0, 255)[0], 0);  // the lowest roughness (stored last) at the bottom
  EXPECT_NE(b.text.at("brdfbake:image.bottom_to_top").find("file row 0 = r 0.875, drawn at the top"), std::string::npos)
      << b.text.at("brdfbake:image.bottom_to_top");
}

TEST_F(Preview, OneDimensionalTableIsAStrip) {
  Job spec;
  spec.name = "eavg";
  spec.kind = &kind_named("eavg");
  spec.size = {32};
  const Png png = preview(bake(spec));
  EXPECT_EQ(png.height, 256);
  EXPECT_EQ(png.width, 1024);
  for (int x = 0; x < png.width; x += 7) EXPECT_EQ(png.at(x, 0), png.at(x, 255)) << x;
  EXPECT_EQ(png.text.at("brdfbake:image.bottom_to_top"), "nothing: a 1-D table, every row the same");
  EXPECT_EQ(png.text.at("brdfbake:image.left_to_right").rfind("x axis roughness (alpha = r^2)", 0), 0u);
  EXPECT_EQ(png.text.at("brdfbake:channel.grey").rfind("R = G = B = E_avg, drawn as its position 0..1 on a", 0), 0u);
}

TEST_F(Preview, ThreeDimensionalTableShowsItsSlicesSideBySide) {
  const Axis f0{"F0", "F0", Mapping::linear, Grid::texel_center, 3};
  Table t = make_table("cube", "test",
                       {mu_axis(4, Grid::texel_center), roughness_axis(4, Grid::texel_center, Mapping::squared), f0},
                       {{"z", ""}, {"x", ""}, {"y", ""}});
  for (int z = 0; z < 3; ++z) {
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        t.at(x, y, z, 0) = z;  // R tells the slice, G the column, B the row
        t.at(x, y, z, 1) = x;
        t.at(x, y, z, 2) = y;
      }
    }
  }
  const Png png = preview(t, {"", "sRGB", "Raw"});  // Raw: the normalised values themselves
  EXPECT_EQ(png.height, 256);  // 4 rows of 64 pixels
  EXPECT_EQ(png.width, 3 * 4 * 64 + 2 * 16);  // two white gaps of 16 pixels between the slices
  for (int z = 0; z < 3; ++z) {
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        const Rgb want{int(std::lround(255 * z / 2.0)), int(std::lround(255 * x / 3.0)), int(std::lround(255 * y / 3.0))};
        EXPECT_EQ(png.at((256 + 16) * z + 64 * x + 32, 64 * (3 - y) + 32), want) << x << " " << y << " " << z;
      }
    }
  }
  for (int z = 0; z < 2; ++z) {
    for (int x = 256; x < 256 + 16; ++x) EXPECT_EQ(png.at((256 + 16) * z + x, 100), (Rgb{255, 255, 255})) << z << " " << x;
  }
  EXPECT_EQ(png.text.at("brdfbake:image.slices"),
            "z axis F0 (F0 = F0) at texel centres (i + 0.5) / 3: the slices side by side, the i-th lowest F0 from "
            "pixel column 272i, each 256 wide, with white gaps of 16 columns between them; file slice 0 = F0 0.1667, "
            "drawn at the left");
  EXPECT_NE(png.text.at("brdfbake:image.left_to_right").find("of its slice"), std::string::npos);
}

TEST_F(Preview, LambdaIsShownOnALogScaleSoThatMoreThanOneColumnIsSeen) {
  Job spec;
  spec.kind = &kind_named("g1");
  spec.name = "g1";
  spec.size = {32, 32};
  const Png png = preview(bake(spec));
  EXPECT_EQ(png.text.at("brdfbake:channel.R").rfind("Lambda, drawn as its position 0..1 on a log scale: log10 from ", 0), 0u)
      << png.text.at("brdfbake:channel.R");
  // On min..max every column but the first (NoV 1/64) would be below 1/10 of the red range.
  int lit = 0;
  for (int x = 0; x < png.width; x += png.width / 32) lit += png.at(x, png.height / 2)[0] > 64;
  EXPECT_GT(lit, 16);
}

TEST_F(Preview, BytesAreDeterministic) {
  const Table t = grey_ramp();
  write_preview(t, (dir_ / "a.preview.png").string());
  write_preview(t, (dir_ / "b.preview.png").string());
  EXPECT_EQ(file_bytes(dir_ / "a.preview.png"), file_bytes(dir_ / "b.preview.png"));
}

TEST_F(Preview, ErrorsAreOneLineOutputErrorsAndLeaveNoFile) {
  const Table t = grey_ramp();
  const fs::path path = dir_ / "t.preview.png";
  const std::string display = error_of(t, path, {"", "Nope", ""});
  EXPECT_NE(display.find("has no display 'Nope' (displays: sRGB)"), std::string::npos) << display;
  const std::string view = error_of(t, path, {"", "", "Nope"});
  EXPECT_NE(view.find("has no view 'Nope' for display 'sRGB' (views: Standard, Raw)"), std::string::npos) << view;
  const std::string config = error_of(t, path, {(dir_ / "missing.ocio").string(), "", ""});
  EXPECT_NE(config.find("missing.ocio"), std::string::npos) << config;
  const std::string unwritable = error_of(t, dir_ / "no" / "such" / "t.preview.png", {});
  EXPECT_NE(unwritable.find("cannot write"), std::string::npos) << unwritable;
  for (const std::string& m : {display, view, config, unwritable}) {
    EXPECT_FALSE(m.empty());
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_EQ(unwritable.rfind("cannot write ", 0), 0u) << unwritable;
  // About the config, and where it came from, not about the file written (issue 11).
  EXPECT_NE(config.find("missing.ocio: cannot read the colour config (from --ocio)"), std::string::npos) << config;
  for (const std::string& m : {display, view}) EXPECT_NE(m.find(": cannot use the colour config ("), std::string::npos) << m;
  for (const std::string& m : {display, view, config}) EXPECT_EQ(m.find("cannot write"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_empty(dir_));  // atomic: no preview, no temporary
}
