// SPDX-License-Identifier: MIT
// Foreign images through the OpenImageIO module, as a user compares their engine's LUT with
// brdfbake's: `diff` and `inspect` of PNG / HDR / TIFF files written by OpenImageIO itself (an
// independent writer, linked here), the NEW file's mapping options, the module missing, hostile
// files, and the tiff / hdr outputs of a bake.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

#include "cli_support.h"

using namespace brdfbake::cli_test;

namespace {

/// An image as OpenImageIO reads it: float samples, row 0 first.
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
  std::string description;
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Image m;
  m.width = in->spec().width, m.height = in->spec().height, m.channels = in->spec().nchannels;
  m.description = in->spec().get_string_attribute("ImageDescription");
  m.pixels.resize(size_t(m.width) * m.height * m.channels);
  in->read_image(0, 0, 0, m.channels, OIIO::TypeFloat, m.pixels.data());
  return m;
}

void write_image(const std::string& path, const Image& m, OIIO::TypeDesc type, bool srgb = false) {
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(m.width, m.height, m.channels, type);
  if (srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (!m.description.empty()) spec.attribute("ImageDescription", m.description);
  ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeFloat, m.pixels.data()) && out->close()) << path;
}

/// `m` with its pixels rearranged: new (x, y) takes old from(x, y), channel order `pick`.
template <class F>
Image rearranged(const Image& m, int w, int h, std::vector<int> pick, F from) {
  Image n;
  n.width = w, n.height = h, n.channels = static_cast<int>(pick.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto [ox, oy] = from(x, y);
      for (int c : pick) n.pixels.push_back(m.at(ox, oy, c));
    }
  }
  return n;
}

double srgb_encode(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055; }

nlohmann::json diff_json(const std::string& args) {
  const Result r = run("diff " + args + " --json");
  return nlohmann::json::parse(r.out.substr(0, r.out.rfind('}') + 1));
}

/// The glTF preset's lut_ggx (16-bit data PNG, R = scale, G = bias, B = 0) and its EXR.
class ForeignImages : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    const Result r = run("bake --preset gltf --only lut_ggx -q -o " + (dir() / "gltf").string());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  static fs::path dir() { return fs::temp_directory_path() / ("brdfbake_cli_foreign_" + std::to_string(getpid())); }
  static std::string lut() { return (dir() / "gltf" / "lut_ggx.png").string(); }
  static std::string file(const std::string& name) { return (dir() / name).string(); }
  /// The lut's R and G as OpenImageIO reads them, with B = 0: what an engine's own file holds.
  static Image lut_values() { return read_image(lut()); }
};

TEST_F(ForeignImages, EightBitPngHdrAndTiffOfTheGltfLutAgainstTheSixteenBitOne) {
  const Image v = lut_values();
  ASSERT_EQ(v.width, 128);
  ASSERT_EQ(v.channels, 3);
  write_image(file("lut8.png"), v, OIIO::TypeUInt8);
  write_image(file("lut.hdr"), v, OIIO::TypeFloat);
  write_image(file("lut16.tiff"), v, OIIO::TypeUInt16);
  write_image(file("lutf.tiff"), v, OIIO::TypeFloat);
  const std::string opts = " --ignore-metadata --channels R,G";

  // 8-bit: the quantisation |round(255 v) / 255 - v| <= 1/510 of 16-bit values; passes by the
  // coarser storage's rounding allowance (2 / 255), fails at --abs-tol 1e-4.
  Result r = run("diff " + lut() + " " + file("lut8.png") + opts);
  EXPECT_EQ(r.code, 0) << r.out;
  nlohmann::json j = diff_json(lut() + " " + file("lut8.png") + opts);
  double worst8 = 0;
  for (const auto& c : j["tables"][0]["channels"]) worst8 = std::max(worst8, c["max_abs"].get<double>());
  EXPECT_GT(worst8, 1 / 1024.0) << r.out;
  EXPECT_LE(worst8, 1 / 510.0 + 1 / 65535.0) << r.out;
  r = run("diff " + lut() + " " + file("lut8.png") + opts + " --abs-tol 1e-4");
  EXPECT_EQ(r.code, 1) << r.out;
  std::cout << "8-bit PNG: max |difference| " << worst8 << "\n";

  // HDR: RGBE keeps 8 mantissa bits of each pixel's largest component M: |error| <= 2^(floor(log2 M) - 7).
  const Image hdr = read_image(file("lut.hdr"));
  double worst_hdr = 0, worst_relative = 0;
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) {
      const double m = std::max({v.at(x, y, 0), v.at(x, y, 1), v.at(x, y, 2)});
      for (int c = 0; c < 2; ++c) {
        const double e = std::abs(hdr.at(x, y, c) - v.at(x, y, c));
        worst_hdr = std::max(worst_hdr, e);
        if (m > 0) worst_relative = std::max(worst_relative, e / std::ldexp(1.0, std::ilogb(m) - 7));
      }
    }
  }
  EXPECT_LE(worst_relative, 1.0) << "the RGBE bound 2^(floor(log2 M) - 7)";
  std::cout << "HDR: max |difference| " << worst_hdr << ", at most " << worst_relative << " of the RGBE unit\n";
  r = run("diff " + lut() + " " + file("lut.hdr") + opts);
  EXPECT_EQ(r.code, 0) << r.out;
  j = diff_json(lut() + " " + file("lut.hdr") + opts);
  double reported = 0;
  for (const auto& c : j["tables"][0]["channels"]) reported = std::max(reported, c["max_abs"].get<double>());
  EXPECT_NEAR(reported, worst_hdr, 1e-7);
  EXPECT_EQ(j["tables"][0]["channels"][0]["ulp_precision"], "RGBE (8-bit mantissas, shared exponent)");

  // TIFF: uint16 holds the same integers; float holds k / 65535 as floats.
  for (const char* name : {"lut16.tiff", "lutf.tiff"}) {
    j = diff_json(lut() + " " + file(name) + opts);
    EXPECT_TRUE(j["equal"].get<bool>()) << name;
    for (const auto& c : j["tables"][0]["channels"]) EXPECT_LE(c["max_abs"].get<double>(), 1 / 65535.0) << name;
  }
  EXPECT_EQ(run("diff " + lut() + " " + file("lut16.tiff") + opts + " --abs-tol 0").code, 0);
}

TEST_F(ForeignImages, MappedCopiesFailWithoutTheirOptionAndPassWithIt) {
  const Image v = lut_values();
  const int n = v.width;
  const auto same = [](int x, int y) { return std::pair{x, y}; };
  write_image(file("transposed.png"), rearranged(v, n, n, {0, 1, 2}, [](int x, int y) { return std::pair{y, x}; }), OIIO::TypeUInt16);
  write_image(file("flipped.png"), rearranged(v, n, n, {0, 1, 2}, [n](int x, int y) { return std::pair{x, n - 1 - y}; }), OIIO::TypeUInt16);
  write_image(file("bgr.png"), rearranged(v, n, n, {2, 1, 0}, same), OIIO::TypeUInt16);
  Image encoded = v;
  for (float& s : encoded.pixels) s = static_cast<float>(srgb_encode(s));
  write_image(file("srgb.png"), encoded, OIIO::TypeUInt16, true);
  const std::string base = lut() + " ";
  const std::string rg = " --ignore-metadata --channels R,G";
  EXPECT_EQ(run("diff " + base + file("transposed.png") + rg).code, 1);
  EXPECT_EQ(run("diff " + base + file("transposed.png") + rg + " --transpose").code, 0);
  EXPECT_EQ(run("diff " + base + file("flipped.png") + rg).code, 1);
  EXPECT_EQ(run("diff " + base + file("flipped.png") + rg + " --flip-y").code, 0);
  EXPECT_EQ(run("diff " + base + file("bgr.png") + rg).code, 1);
  EXPECT_EQ(run("diff " + base + file("bgr.png") + " --ignore-metadata --channels B,G").code, 0);
  EXPECT_EQ(run("diff " + base + file("bgr.png") + " --ignore-metadata --channels 2,1").code, 0);
  EXPECT_EQ(run("diff " + base + file("srgb.png") + rg).code, 1);
  const Result r = run("diff " + base + file("srgb.png") + rg + " --srgb");
  EXPECT_EQ(r.code, 0) << r.out;
  // A channel the file does not have: exit 2, one line naming it.
  const Result bad = run("diff " + base + file("bgr.png") + " --ignore-metadata --channels R,Q");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--channels Q"), std::string::npos) << bad.out;
  // inspect says what the file is and hints at the sRGB tag.
  const Result i = run("inspect " + file("srgb.png"));
  EXPECT_EQ(i.code, 0) << i.out;
  EXPECT_NE(i.out.find("file: png, uint16 samples, tagged sRGB, 128x128, channels R, G, B"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("hint:"), std::string::npos) << i.out;
}

TEST_F(ForeignImages, OurOwnDataPngAndTiffComeBackDescribed) {
  Result r = run("inspect " + lut());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("dfg table 'lut_ggx'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 channels"), std::string::npos) << r.out;
  // The data PNG against its own EXR: described alike, so no --ignore-metadata is needed.
  r = run("diff " + (dir() / "gltf" / "lut_ggx.exr").string() + " " + lut());
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST_F(ForeignImages, WithoutTheModuleAPngNeedsItAndAnExrDoesNot) {
  const std::string none = "BRDFBAKE_IMAGE_MODULE=none ";
  Result r = shell(none + BRDFBAKE_BINARY + " diff " + lut() + " " + lut());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("OpenImageIO"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lut_ggx.png"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const std::string exr = (dir() / "gltf" / "lut_ggx.exr").string();
  r = shell(none + BRDFBAKE_BINARY + " diff " + exr + " " + exr);
  EXPECT_EQ(r.code, 0) << r.out;
}

/// A PNG chunk: length, type, data, CRC-32 (PNG's, bit by bit).
std::string png_chunk(const std::string& type, const std::string& data) {
  auto be = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16 & 255), char(v >> 8 & 255), char(v & 255)}; };
  const std::string body = type + data;
  uint32_t crc = 0xffffffffu;
  for (unsigned char c : body) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
  }
  return be(uint32_t(data.size())) + body + be(~crc);
}

/// A PNG whose IHDR states w x h (RGB 8-bit), with the start of an IDAT and nothing more.
std::string png_header(uint32_t w, uint32_t h) {
  auto be = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16 & 255), char(v >> 8 & 255), char(v & 255)}; };
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", be(w) + be(h) + std::string{8, 2, 0, 0, 0}) +
         png_chunk("IDAT", std::string("\x78\x9c", 2));
}

TEST_F(ForeignImages, TruncatedAndHugePngsAreOneLineExitTwo) {
  const std::string bytes = read_file(lut());
  std::ofstream(file("truncated.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::ofstream(file("huge.png"), std::ios::binary) << png_header(100000, 100000);
  for (const char* name : {"truncated.png", "huge.png"}) {
    for (const std::string& verb : {"diff " + lut() + " ", std::string("inspect ")}) {
      const Result r = run(verb + file(name));
      EXPECT_EQ(r.code, 2) << name << ": " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
      EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
    }
  }
  EXPECT_NE(run("inspect " + file("huge.png")).out.find("100000 x 100000"), std::string::npos);
}

/// Tables baked as TIFF and HDR.
class ImageOutputs : public ForeignImages {
 protected:
  static std::string recipe() {
    const std::string path = file("images.toml");
    std::ofstream(path) << "[[table]]\nname = \"dfg\"\nkind = \"dfg\"\nsize = [32, 16]\nformats = [\"exr\", \"tiff\", \"hdr\"]\n"
                           "[[table]]\nname = \"dfg16\"\nkind = \"dfg\"\nsize = [32, 16]\nprecision = \"unorm16\"\n"
                           "formats = [\"exr\", \"tiff\"]\n"
                           "[[table]]\nname = \"eavg\"\nkind = \"eavg\"\nsize = [32]\nprecision = \"half\"\nformats = [\"exr\", \"tiff\", \"hdr\"]\n";
    return path;
  }
};

TEST_F(ImageOutputs, ValuesReadBackByOpenImageIoMatchAndBytesAreReproducible) {
  const std::string a = file("a"), b = file("b"), c = file("c");
  ASSERT_EQ(run("bake " + recipe() + " -q -j1 -o " + a).code, 0);
  ASSERT_EQ(run("bake " + recipe() + " -q -j2 -o " + b).code, 0);
  sleep(1);  // a clock in the file (TIFF's DateTime) would now differ
  ASSERT_EQ(run("bake " + recipe() + " -q -j2 -o " + c).code, 0);
  for (const char* name : {"dfg.tiff", "dfg.hdr", "dfg16.tiff", "eavg.tiff", "eavg.hdr"}) {
    const std::string bytes = read_file(fs::path(a) / name);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_EQ(bytes, read_file(fs::path(b) / name)) << name << ": -j1 and -j2 differ";
    EXPECT_EQ(bytes, read_file(fs::path(c) / name)) << name << ": two runs differ";
  }
  const Image exr = read_image(a + "/dfg.exr"), tiff = read_image(a + "/dfg.tiff"), hdr = read_image(a + "/dfg.hdr");
  ASSERT_EQ(tiff.channels, 2);
  ASSERT_EQ(hdr.channels, 3);
  EXPECT_EQ(tiff.pixels, exr.pixels) << "float TIFF holds the EXR's floats";
  EXPECT_NE(tiff.description.find("\"brdfbake:kind\": \"dfg\""), std::string::npos) << tiff.description;
  for (int y = 0; y < exr.height; ++y) {
    for (int x = 0; x < exr.width; ++x) {
      const double m = std::max(exr.at(x, y, 0), exr.at(x, y, 1));
      for (int ch = 0; ch < 2; ++ch) EXPECT_LE(std::abs(hdr.at(x, y, ch) - exr.at(x, y, ch)), std::ldexp(1.0, std::ilogb(m) - 7));
      EXPECT_EQ(hdr.at(x, y, 2), 0.0f) << "B = 0 for a 2-channel table";
    }
  }
  const Image exr16 = read_image(a + "/dfg16.exr"), tiff16 = read_image(a + "/dfg16.tiff");
  for (size_t i = 0; i < exr16.pixels.size(); ++i) EXPECT_NEAR(tiff16.pixels[i], std::round(exr16.pixels[i] * 65535) / 65535, 1e-7);
  const Image eavg = read_image(a + "/eavg.hdr");
  EXPECT_EQ(eavg.at(3, 0, 0), eavg.at(3, 0, 1)) << "a 1-channel table is grey";
  EXPECT_EQ(eavg.at(3, 0, 0), eavg.at(3, 0, 2));
  // Half storage: a half TIFF (16-bit floats) holding the EXR's halves.
  auto half_tiff = OIIO::ImageInput::open(a + "/eavg.tiff");
  ASSERT_TRUE(half_tiff);
  EXPECT_EQ(half_tiff->spec().format, OIIO::TypeHalf);
  EXPECT_EQ(read_image(a + "/eavg.tiff").pixels, read_image(a + "/eavg.exr").pixels);
  // inspect and diff of our TIFF: described (kind, channels), equal to the EXR as it stands.
  Result r = run("inspect " + a + "/dfg.tiff");
  EXPECT_NE(r.out.find("dfg table 'dfg'"), std::string::npos) << r.out;
  r = run("diff " + a + "/dfg.exr " + a + "/dfg.tiff --ulps 0");
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST_F(ImageOutputs, CheckPassesAndFailsWhenAGoldenValueChanges) {
  const std::string golden = file("golden");
  ASSERT_EQ(run("bake " + recipe() + " -q -o " + golden).code, 0);
  Result r = run("bake " + recipe() + " -q --check " + golden);
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* name : {"dfg.tiff", "dfg.hdr"}) {
    const std::string path = golden + "/" + name;
    const std::string kept = read_file(path);
    Image m = read_image(path);
    m.pixels[5 * m.channels] += 0.05f;
    fs::remove(path);
    write_image(path, m, OIIO::TypeFloat);
    r = run("bake " + recipe() + " -q --check " + golden);
    EXPECT_EQ(r.code, 1) << name << ": " << r.out;
    EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << kept;
  }
  EXPECT_EQ(run("bake " + recipe() + " -q --check " + golden).code, 0);
}

TEST_F(ImageOutputs, ASymlinkAtTheTiffsNameIsNotFollowed) {
  const std::string out = file("planted");
  fs::create_directories(out);
  const std::string victim = file("victim.txt");
  std::ofstream(victim) << "keep me";
  fs::create_symlink(victim, out + "/dfg.tiff");
  fs::create_symlink(victim, out + "/dfg.hdr");
  run("bake " + recipe() + " -q -o " + out);
  EXPECT_EQ(read_file(victim), "keep me");
}

TEST_F(ImageOutputs, TablesAnImageCannotHoldAreRefusedBeforeBaking) {
  const std::string path = file("bad.toml"), out = file("bad_out");
  std::ofstream(path) << "[[table]]\nname = \"glass\"\nkind = \"glass\"\nsize = [8, 8, 4]\nformats = [\"exr\", \"hdr\"]\n";
  Result r = run("bake " + path + " -q -o " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("'hdr'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out + "/glass.exr"));
}

}  // namespace
