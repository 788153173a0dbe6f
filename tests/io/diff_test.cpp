// SPDX-License-Identifier: MIT
#include "brdfbake/io/diff.h"

#include <gtest/gtest.h>

#include <map>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/c_header.h"
#include "io/check.h"
#include "io/data_png.h"
#include "io/exr.h"
#include "io/ktx2.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {
namespace {

namespace fs = std::filesystem;

/// A baked 16 x 8 DFG table (the real thing: axes, errors and self-description).
Table dfg(int nx = 16, int ny = 8, Precision p = Precision::float32) {
  Job s;
  s.kind = &kind_named("dfg");
  s.name = "dfg";
  s.size = {nx, ny};
  s.precision = p;
  s.method = Method::quadrature;
  return bake(s);
}

/// The next float (or half) above v.
double next_up(double v, Precision p) {
  if (p == Precision::half) {
    half h(static_cast<float>(v));
    h.setBits(h.bits() + 1);
    return static_cast<float>(h);
  }
  return std::nextafter(static_cast<float>(v), 2.0f);
}

class Diff : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("brdfbake_diff_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

TEST_F(Diff, IdenticalTablesAreEqual) {
  const Table t = dfg();
  write_exr(t, path("a.exr"));
  write_exr(t, path("b.exr"));
  const PathDiff d = diff_paths(path("a.exr"), path("b.exr"), {});
  ASSERT_EQ(d.tables.size(), 1u);
  EXPECT_TRUE(d.equal());
  for (const ChannelDiff& c : d.tables[0].channels) {
    EXPECT_EQ(c.max_abs, 0.0);
    EXPECT_EQ(c.max_ulps, 0);
    EXPECT_GT(c.abs_tolerance, 0.0) << "defaults to the stated error estimate";
  }
}

TEST_F(Diff, OneUlpPassesWithUlps1AndFailsWithUlps0NamingTheTexel) {
  for (Precision p : {Precision::float32, Precision::half}) {
    SCOPED_TRACE(name(p));
    const Table golden = dfg(16, 8, p);
    Table changed = golden;
    const int x = 5, y = 3;
    // The stored value (what the file holds), one unit in the last place up.
    const double stored = read_table([&] { write_exr(golden, path("g.exr")); return path("g.exr"); }()).at(x, y, 1);
    changed.at(x, y, 1) = next_up(stored, p);
    write_exr(changed, path("n.exr"));
    DiffTolerance one, zero;
    one.ulps = 1, zero.ulps = 0;
    EXPECT_TRUE(diff_paths(path("g.exr"), path("n.exr"), one).equal());
    const PathDiff d = diff_paths(path("g.exr"), path("n.exr"), zero);
    ASSERT_FALSE(d.equal());
    const ChannelDiff& b = d.tables[0].channels[1];
    EXPECT_EQ(b.exceeding, 1u);
    EXPECT_EQ(b.max_ulps, 1);
    EXPECT_EQ(b.worst, size_t(y * 16 + x));
    EXPECT_EQ(d.tables[0].channels[0].exceeding, 0u);
    const std::string text = diff_text(d);
    EXPECT_NE(text.find("NoV 0.34375, roughness 0.4375 (texel 5, 3)"), std::string::npos) << text;
    EXPECT_EQ(diff_json(d)["tables"][0]["channels"][1]["worst"]["x"], x);
  }
}

TEST_F(Diff, AbsoluteAndRelativeTolerances) {
  const Table golden = dfg();
  Table changed = golden;
  changed.at(0, 0, 0) += 1e-3;
  DiffTolerance abs, rel;
  abs.abs = 2e-3;
  rel.rel = 1e-3 / golden.at(0, 0, 0) * 1.01;
  EXPECT_TRUE(diff_tables(golden, changed, abs).equal());
  EXPECT_TRUE(diff_tables(golden, changed, rel).equal());
  abs.abs = 5e-4;
  const TableDiff d = diff_tables(golden, changed, abs);
  EXPECT_FALSE(d.equal());
  EXPECT_NEAR(d.channels[0].max_abs, 1e-3, 1e-12);
  EXPECT_NEAR(d.channels[0].rms, 1e-3 / std::sqrt(16.0 * 8), 1e-12);
  EXPECT_FALSE(diff_tables(golden, changed, {}).equal()) << "1e-3 is far above the stated error";
}

TEST_F(Diff, SizeAndAxisMismatchesAreNamed) {
  const TableDiff size = diff_tables(dfg(16, 8), dfg(16, 16), {});
  ASSERT_FALSE(size.equal());
  EXPECT_EQ(size.mismatches.at(0), "axis y size: golden 8, new 16");
  Table alpha = dfg();
  alpha.axes[1].mapping = Mapping::linear;
  const TableDiff axis = diff_tables(dfg(), alpha, {});
  ASSERT_EQ(axis.mismatches.size(), 1u);
  EXPECT_EQ(axis.mismatches[0], "axis y mapping: golden alpha = r^2, new alpha = r");
  EXPECT_NE(diff_text(axis).find("different tables"), std::string::npos);
}

TEST_F(Diff, ExrAgainstKtx2OfTheSameTableIsEqual) {
  for (Precision p : {Precision::float32, Precision::half}) {
    const Table t = dfg(16, 8, p);
    write_exr(t, path("t.exr"));
    write_ktx2(t, path("t.ktx2"));
    DiffTolerance exact;
    exact.ulps = 0;
    const PathDiff d = diff_paths(path("t.exr"), path("t.ktx2"), exact);
    EXPECT_TRUE(d.equal()) << diff_text(d);
  }
}

TEST_F(Diff, DirectoriesMatchByNameAndOneSidedFilesFail) {
  fs::create_directories(dir_ / "g"), fs::create_directories(dir_ / "n");
  const Table t = dfg();
  write_exr(t, path("g/dfg.exr")), write_exr(t, path("n/dfg.exr"));
  write_ktx2(t, path("g/dfg.ktx2")), write_ktx2(t, path("n/dfg.ktx2"));
  std::ofstream(path("g/manifest.json")) << "{}";  // not a table: ignored
  EXPECT_TRUE(diff_paths(path("g"), path("n"), {}).equal());
  write_exr(t, path("g/extra.exr"));
  const PathDiff d = diff_paths(path("g"), path("n"), {});
  EXPECT_FALSE(d.equal());
  ASSERT_EQ(d.one_sided.size(), 1u);
  EXPECT_EQ(d.one_sided[0], "only in " + path("g") + ": extra.exr");
  EXPECT_EQ(d.tables.size(), 2u);
}

TEST_F(Diff, BadFilesAreReadErrors) {
  const Table t = dfg();
  write_exr(t, path("good.exr"));
  write_ktx2(t, path("good.ktx2"));
  auto truncate = [&](const std::string& from, const std::string& to) {
    std::ifstream in(path(from), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(path(to), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  };
  truncate("good.exr", "cut.exr");
  truncate("good.ktx2", "cut.ktx2");
  std::ofstream(path("text.exr")) << "not a table\n";
  Table nan = t;
  nan.values[7] = NAN;
  write_exr(nan, path("nan.exr"));
  for (const char* bad : {"cut.exr", "cut.ktx2", "text.exr", "nan.exr", "missing.exr"}) {
    SCOPED_TRACE(bad);
    try {
      diff_paths(path("good.exr"), path(bad), {});
      ADD_FAILURE() << "accepted";
    } catch (const ReadError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path(bad), 0), 0u) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

TEST_F(Diff, HostileExrHeadersAreRefusedBeforeOpenExrAllocates) {
  write_exr(dfg(), path("good.exr"));
  std::ifstream in(path("good.exr"), std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), {});
  // The int32 size field after an attribute's name and type.
  const size_t channels_size = good.find(std::string("channels\0chlist\0", 16)) + 16;
  const size_t window = good.find(std::string("dataWindow\0box2i\0", 17)) + 17 + 4;  // its xMin, yMin, xMax, yMax
  auto hostile = [&](const std::string& name, size_t at, std::string bytes) {
    std::string b = good;
    b.replace(at, bytes.size(), bytes);
    std::ofstream(path(name), std::ios::binary) << b;
  };
  hostile("huge_attribute.exr", channels_size, std::string("\x00\x00\x00\x70", 4));  // 1879048192 bytes (3.1 allocated it)
  hostile("negative_size.exr", channels_size, std::string("\xff\xff\xff\xff", 4));
  hostile("tall_window.exr", window + 12, std::string("\x00\x00\x00\x40", 4));  // yMax = 2^30: an offset table of 2^30 lines
  hostile("multipart.exr", 5, std::string("\x10", 1));
  hostile("short_chlist.exr", channels_size, std::string("\x05\x00\x00\x00", 4));  // OpenEXR reads on past it
  const std::map<std::string, std::string> says{
      {"huge_attribute.exr", "not a readable EXR file (header attribute 'channels' claims 1879048192 bytes, but "},
      {"negative_size.exr", "not a readable EXR file (header attribute 'channels' claims -1 bytes"},
      {"tall_window.exr", "not a readable EXR file"},
      {"multipart.exr", "a deep or multi-part EXR file is not a table"},
      {"short_chlist.exr", "not a readable EXR file (header attribute 'channels' of type chlist does not hold the 5 bytes"}};
  for (const auto& [name, message] : says) {
    SCOPED_TRACE(name);
    try {
      read_table(path(name));
      ADD_FAILURE() << "accepted";
    } catch (const ReadError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path(name) + ": " + message), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

// A foreign EXR whose data window starts below (0, 0), as EXR allows: read in file order.
TEST_F(Diff, ExrDataWindowsNeedNotStartAtTheOrigin) {
  const Imath::Box2i window({-2, -3}, {1, -1});  // 4 x 3
  Imf::Header header(window, window);
  for (const char* c : {"R", "G"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  std::vector<float> values(4 * 3 * 2);
  for (size_t i = 0; i < values.size(); ++i) values[i] = 0.5f * static_cast<float>(i);
  Imf::FrameBuffer frame;
  for (int c = 0; c < 2; ++c) {
    frame.insert(c ? "G" : "R", Imf::Slice::Make(Imf::FLOAT, values.data() + c, window, 2 * sizeof(float), 8 * sizeof(float)));
  }
  {
    Imf::OutputFile out(path("offset.exr").c_str(), header);
    out.setFrameBuffer(frame);
    out.writePixels(3);
  }
  const Table t = read_table(path("offset.exr"));
  ASSERT_EQ(t.width(), 4);
  ASSERT_EQ(t.height(), 3);
  ASSERT_EQ(t.channel_count(), 2);
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(t.values[i], values[i]) << i;
}

// A foreign tiled EXR (tiles overhanging the data window, which starts off the origin; a half
// and a float channel; PIZ), as OpenEXR's C++ library writes it: read tile by tile through
// OpenEXRCore, half widened exactly.
TEST_F(Diff, TiledExrFilesReadTileByTile) {
  const Imath::Box2i window({1, -2}, {7, 2});  // 7 x 5, tiles of 3 x 2: the last column and row overhang
  Imf::Header header(window, window);
  header.compression() = Imf::PIZ_COMPRESSION;
  header.setTileDescription(Imf::TileDescription(3, 2, Imf::ONE_LEVEL));
  header.channels().insert("R", Imf::Channel(Imf::HALF));
  header.channels().insert("G", Imf::Channel(Imf::FLOAT));
  std::vector<half> red(7 * 5);
  std::vector<float> green(7 * 5);
  for (size_t i = 0; i < red.size(); ++i) red[i] = half(0.25f * static_cast<float>(i) - 3), green[i] = std::sqrt(static_cast<float>(i));
  Imf::FrameBuffer frame;
  frame.insert("R", Imf::Slice::Make(Imf::HALF, red.data(), window, sizeof(half), 7 * sizeof(half)));
  frame.insert("G", Imf::Slice::Make(Imf::FLOAT, green.data(), window, sizeof(float), 7 * sizeof(float)));
  {
    Imf::TiledOutputFile out(path("tiled.exr").c_str(), header);
    out.setFrameBuffer(frame);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  }
  Precision pixels = Precision::float32;
  std::ifstream file(path("tiled.exr"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const Table t = decode_exr(bytes, path("tiled.exr"), &pixels);
  ASSERT_EQ(t.width(), 7);
  ASSERT_EQ(t.height(), 5);
  ASSERT_EQ(t.channel_count(), 2);
  EXPECT_EQ(t.channels[0].name, "R");
  EXPECT_EQ(pixels, Precision::half);
  for (size_t i = 0; i < red.size(); ++i) {
    EXPECT_EQ(t.values[2 * i], static_cast<float>(red[i])) << i;
    EXPECT_EQ(t.values[2 * i + 1], green[i]) << i;
  }
}

// The other direction: what write_exr writes (through OpenEXRCore) OpenEXR's C++ library reads
// back, values and attributes, half and float.
TEST_F(Diff, WrittenExrFilesReadBackThroughOpenExrsCppLibrary) {
  for (const Precision storage : {Precision::float32, Precision::half}) {
    SCOPED_TRACE(name(storage));
    Table t = make_table("ab", "test", {mu_axis(5, Grid::node), roughness_axis(37, Grid::texel_center, Mapping::squared)},
                         {{"A", "scale"}, {"B", "bias"}});
    t.storage = storage;
    for (size_t i = 0; i < t.values.size(); ++i) t.values[i] = std::sin(0.1 * static_cast<double>(i));
    write_exr(t, path("ab.exr"));
    Imf::InputFile in(path("ab.exr").c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    ASSERT_EQ(dw.max.x - dw.min.x + 1, 5);
    ASSERT_EQ(dw.max.y - dw.min.y + 1, 37);
    EXPECT_EQ(in.header().compression(), Imf::ZIP_COMPRESSION);
    const auto* colour = in.header().findTypedAttribute<Imf::StringAttribute>("oiio:ColorSpace");
    ASSERT_NE(colour, nullptr);
    EXPECT_EQ(colour->value(), "Raw");
    EXPECT_NE(in.header().findTypedAttribute<Imf::StringAttribute>("brdfbake:axis.y.mapping"), nullptr);
    std::vector<float> back(t.values.size());
    Imf::FrameBuffer frame;
    for (int c = 0; c < 2; ++c) frame.insert(c ? "G" : "R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data() + c), 8, 40));
    in.setFrameBuffer(frame);
    in.readPixels(0, 36);
    for (size_t i = 0; i < back.size(); ++i) {
      const float want = storage == Precision::half ? static_cast<float>(half(static_cast<float>(t.values[i]))) : static_cast<float>(t.values[i]);
      EXPECT_EQ(back[i], want) << i;
    }
  }
}

TEST_F(Diff, ThreeDimensionalTablesRoundTripThroughExrAndKtx2) {
  Table t = make_table("glassy", "test", {mu_axis(5, Grid::node), roughness_axis(4, Grid::node, Mapping::squared),
                                           ior_axis(3, Grid::node, Mapping::f0_sqrt, 1.0, 3.0)},
                       {{"E_R", "r"}, {"E_T", "t"}, {"E", "sum"}});
  for (size_t i = 0; i < t.values.size(); ++i) t.values[i] = 0.001 * static_cast<double>(i);
  write_exr(t, path("g.exr"));
  write_ktx2(t, path("g.ktx2"));
  for (const char* f : {"g.exr", "g.ktx2"}) {
    SCOPED_TRACE(f);
    const Table back = read_table(path(f));
    ASSERT_EQ(back.dimensions(), 3);
    EXPECT_EQ(back.depth(), 3);
    EXPECT_EQ(back.height(), 4);
    EXPECT_EQ(back.axes[2].mapping_text(), t.axes[2].mapping_text());
    EXPECT_DOUBLE_EQ(back.axes[2].parameter_at(1), t.axes[2].parameter_at(1));
    EXPECT_EQ(back.at(4, 3, 2, 1), static_cast<float>(t.at(4, 3, 2, 1)));
  }
  DiffTolerance exact;
  exact.ulps = 0;
  EXPECT_TRUE(diff_paths(path("g.exr"), path("g.ktx2"), exact).equal());
}

// Regression (issue 11): the search was seeded with 1e300 + e, which rounds to 1e300, so the first
// texel beyond tolerance always won.
TEST_F(Diff, WorstTexelIsTheLargestExcessOverTheTolerance) {
  const Table golden = dfg();
  Table changed = golden;
  changed.at(1, 0, 0) += 2e-3;   // beyond 1e-3 by 1e-3, first in the file
  changed.at(9, 5, 0) += 5e-2;   // beyond it by 4.9e-2: the worst
  changed.at(12, 6, 0) += 1e-2;  // in between
  DiffTolerance abs;
  abs.abs = 1e-3;
  const TableDiff d = diff_tables(golden, changed, abs);
  const ChannelDiff& a = d.channels[0];
  EXPECT_EQ(a.exceeding, 3u);
  EXPECT_EQ(a.worst, size_t(5 * 16 + 9));
  EXPECT_EQ(a.golden_value, golden.at(9, 5, 0));
  EXPECT_EQ(a.new_value, changed.at(9, 5, 0));
  EXPECT_NE(diff_text(d).find("(texel 9, 5): golden"), std::string::npos) << diff_text(d);
  EXPECT_EQ(diff_json(d)["channels"][0]["worst"]["x"], 9);
  EXPECT_EQ(diff_json(d)["channels"][0]["worst"]["y"], 5);
  // Under a relative tolerance the excess is measured against each value's own allowance.
  Table rel_changed = golden;
  rel_changed.at(2, 1, 1) += 0.2 * golden.at(2, 1, 1);  // 20 % off
  rel_changed.at(3, 1, 1) += 0.9 * golden.at(3, 1, 1);  // 90 % off: the worst
  DiffTolerance rel;
  rel.rel = 0.1;
  EXPECT_EQ(diff_tables(golden, rel_changed, rel).channels[1].worst, size_t(16 + 3));
}

// Regression (issue 11): the default tolerance was the larger of the two files' estimates, so a
// candidate claiming brdfbake:error_estimate = 1e30 passed with any values.
TEST_F(Diff, DefaultToleranceComesFromTheGoldenOnly) {
  const Table golden = dfg();
  Table liar = golden;
  std::fill(liar.values.begin(), liar.values.end(), 0.5);
  std::fill(liar.error.begin(), liar.error.end(), 1e30);
  write_exr(golden, path("golden.exr"));
  write_exr(liar, path("liar.exr"));
  const PathDiff d = diff_paths(path("golden.exr"), path("liar.exr"), {});
  ASSERT_EQ(d.tables.size(), 1u);
  EXPECT_FALSE(d.equal());
  for (int c = 0; c < 2; ++c) {
    // The golden's estimate (as its attribute states it, to 3 digits), never the candidate's 1e30.
    EXPECT_EQ(d.tables[0].channels[c].abs_tolerance, std::stod(format_number(golden.max_error(c), 3))) << c;
    EXPECT_TRUE(d.tables[0].channels[c].rounding);
  }
  EXPECT_NE(diff_text(d).find("DIFFERENT (tolerance from the golden file " + path("golden.exr") + ")"), std::string::npos) << diff_text(d);
  EXPECT_EQ(diff_json(d)["tables"][0]["tolerance"], "from the golden file " + path("golden.exr"));
  // The golden is the reference: its own estimate is trusted, in that direction only.
  EXPECT_TRUE(diff_paths(path("liar.exr"), path("golden.exr"), {}).equal());
  DiffTolerance given;
  given.abs = 1;
  EXPECT_NE(diff_text(diff_paths(path("golden.exr"), path("liar.exr"), given)).find("tolerance given on the command line"), std::string::npos);
}

// Regression (issue 11): a noisy 16-sample Monte Carlo table passed against the quadrature golden,
// on the strength of its own (large) estimate.
TEST_F(Diff, NoisyMonteCarloTableFailsAgainstTheQuadratureGolden) {
  Job s;
  s.kind = &kind_named("dfg");
  s.name = "dfg";
  s.size = {16, 8};
  s.method = Method::mc;
  s.mc.samples = 16;
  s.mc.replicas = 4;
  const Table mc = bake(s);
  write_exr(dfg(), path("golden.exr"));
  write_exr(mc, path("mc.exr"));
  const PathDiff d = diff_paths(path("golden.exr"), path("mc.exr"), {});
  EXPECT_FALSE(d.equal()) << diff_text(d);
  EXPECT_GT(d.tables[0].channels[0].exceeding, 16u) << "noise beyond ~1e-7 nearly everywhere";
  EXPECT_LT(d.tables[0].channels[0].abs_tolerance, 1e-6);
}

// A table with 16-bit half pixels compared with float pixels: one half unit of rounding allowed,
// by the pixels the files really hold.
TEST_F(Diff, StorageRoundingIsThatOfTheCoarserRealPixelType) {
  const Table golden = dfg(16, 8, Precision::half);
  write_exr(golden, path("half.exr"));
  Table float_copy = dfg(16, 8, Precision::float32);
  write_exr(float_copy, path("float.exr"));
  const PathDiff d = diff_paths(path("half.exr"), path("float.exr"), {});
  EXPECT_TRUE(d.equal()) << diff_text(d);
  EXPECT_EQ(d.tables[0].ulp_type, PixelType::half);
  EXPECT_NE(diff_text(d).find("(half)"), std::string::npos);
  EXPECT_EQ(storage_unit(PixelType::half, 0.75), std::ldexp(1.0, -11));
  EXPECT_EQ(storage_unit(PixelType::float32, 0.75), std::ldexp(1.0, -24));
  EXPECT_EQ(storage_unit(PixelType::unorm16, 0.75), 1.0 / 65535);
  EXPECT_EQ(ulp_distance(0.5, 0.5 + 3.0 / 65535, PixelType::unorm16), 3);
  // Rounding is allowed at each golden value's own magnitude, not at the channel's largest.
  EXPECT_EQ(rounding_allowance(PixelType::float32, PixelType::float32, 0.75), std::ldexp(1.0, -23));
  EXPECT_EQ(rounding_allowance(PixelType::half, PixelType::float32, -0.75), std::ldexp(1.0, -10));
  EXPECT_EQ(rounding_allowance(PixelType::half, PixelType::half, 5e-5), std::ldexp(1.0, -23)) << "subnormal half spacing 2^-24";
  // A small golden value moved by 30 % fails although 30 % of it is far below a unit at the channel's maximum.
  Table small = golden, moved = golden;
  small.at(4, 4, 1) = stored_value(5e-5, Precision::half);
  moved.at(4, 4, 1) = stored_value(3.5e-5, Precision::half);
  const TableDiff m = diff_tables(small, moved, {});
  EXPECT_EQ(m.channels[1].exceeding, 1u) << diff_text(m);
  EXPECT_EQ(m.channels[1].worst, size_t(4 * 16 + 4));
}

// Regression (issue 11): two directories without a table between them compared nothing and passed.
TEST_F(Diff, DirectoriesWithNothingToCompareAreAnError) {
  fs::create_directories(dir_ / "g"), fs::create_directories(dir_ / "n");
  std::ofstream(path("g/notes.txt")) << "not a table\n";
  try {
    diff_paths(path("g"), path("n"), {});
    ADD_FAILURE() << "accepted";
  } catch (const ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to compare"), std::string::npos) << e.what();
  }
}

// Regression (issue 11): a third-party LUT (no brdfbake attributes) could not be compared at all.
TEST_F(Diff, IgnoreMetadataComparesAForeignLutByPosition) {
  const Table golden = as_stored(dfg());
  Table foreign = make_table("lut", "", {Axis{"x", "x", Mapping::linear, Grid::texel_center, 16},
                                         Axis{"y", "y", Mapping::linear, Grid::texel_center, 8}},
                             {{"R", ""}, {"G", ""}});
  foreign.values = golden.values;
  DiffTolerance by_position;
  by_position.ignore_metadata = true;
  EXPECT_FALSE(diff_tables(golden, foreign, {}).mismatches.empty()) << "names and axes differ";
  const TableDiff d = diff_tables(golden, foreign, by_position);
  EXPECT_TRUE(d.equal()) << diff_text(d);
  foreign.values[5] += 0.25;
  EXPECT_EQ(diff_tables(golden, foreign, by_position).channels[1].worst, 2u);
  const TableDiff narrower = diff_tables(golden, dfg(8, 8), by_position);
  ASSERT_EQ(narrower.mismatches.size(), 1u);
  EXPECT_EQ(narrower.mismatches[0], "axis x size: golden 16, new 8");
}

// The structure check names model differences both files state.
TEST_F(Diff, ModelDifferencesAreNamed) {
  Job s;
  s.kind = &kind_named("dfg");
  s.name = "dfg";
  s.size = {16, 8};
  s.method = Method::quadrature;
  s.masking = Masking::separable;
  const TableDiff d = diff_tables(dfg(), bake(s), {});
  ASSERT_EQ(d.mismatches.size(), 1u) << diff_text(d);
  EXPECT_EQ(d.mismatches[0], "masking: golden height-correlated, new separable");
  s.masking = Masking::height_correlated;
  s.layout = DfgLayout::filament;
  const TableDiff layout = diff_tables(dfg(), bake(s), {});
  EXPECT_NE(std::find(layout.mismatches.begin(), layout.mismatches.end(), "layout: golden scale-bias, new filament"), layout.mismatches.end())
      << diff_text(layout);
}

// bake --check reads back what the other writers wrote: the values must be the stored ones exactly.
TEST_F(Diff, DataPngsHeadersAndIncFilesReadBackToTheirStoredValues) {
  const Table t = dfg(16, 8, Precision::half);
  PixelType pixels = PixelType::float32;
  const Table header = parse_c_header(c_header(t), "dfg.h", pixels);
  EXPECT_EQ(pixels, PixelType::half);
  ASSERT_EQ(header.values.size(), t.values.size());
  EXPECT_EQ(header.channels[1].name, "B");
  EXPECT_EQ(header.axes[1].mapping_text(), t.axes[1].mapping_text());
  EXPECT_NEAR(header.max_error(0), t.max_error(0), 1e-2 * t.max_error(0)) << "the comment block's estimate";
  const std::vector<double> inc = parse_c_include(c_include(t), "dfg.inc", pixels);
  EXPECT_EQ(pixels, PixelType::half);
  const Table png = decode_data_png(data_png(t), "dfg.png");
  ASSERT_EQ(png.channel_count(), 2);
  ASSERT_EQ(png.values.size(), t.values.size());
  for (size_t i = 0; i < t.values.size(); ++i) {
    EXPECT_EQ(header.values[i], stored_value(t.values[i], Precision::half)) << i;
    EXPECT_EQ(inc[i], header.values[i]) << i;
    EXPECT_EQ(png.values[i], std::round(std::clamp(t.values[i], 0.0, 1.0) * 65535) / 65535) << i;
  }
  EXPECT_EQ(parse_c_include("// t: 2 IEEE binary16 bits\n0x3c00, 0x3800\n", "t.inc", pixels), (std::vector<double>{1.0, 0.5}));
  EXPECT_THROW(parse_c_include("// t: 2 IEEE binary16 bits\n0x3c00, 12\n", "bad.inc", pixels), ReadError) << "12 is not half bits";
  EXPECT_THROW(parse_c_include("// t: 2 float\n0.5f, 0x3c00\n", "bad.inc", pixels), ReadError) << "0x3c00 is not a float literal";
  EXPECT_THROW(decode_data_png(c_header(t), "not.png"), ReadError);
  try {
    require_comparison(PathDiff{}, "golden");
    ADD_FAILURE() << "a check of nothing passed";
  } catch (const ReadError& e) {
    EXPECT_EQ(std::string(e.what()), "golden: nothing to compare");
  }
}

TEST(UlpDistance, CountsRepresentableValues) {
  EXPECT_EQ(ulp_distance(1.0, std::nextafter(1.0f, 2.0f), Precision::float32), 1);
  EXPECT_EQ(ulp_distance(0.0, -0.0, Precision::float32), 0);
  EXPECT_EQ(ulp_distance(std::bit_cast<float>(1u), -std::bit_cast<float>(1u), Precision::float32), 2);
  EXPECT_EQ(ulp_distance(1.0, 1.0 + 1.0 / 1024, Precision::half), 1);
  EXPECT_EQ(ulp_distance(1.0, 2.0, Precision::half), 1024);
}

}  // namespace
}  // namespace brdfbake
