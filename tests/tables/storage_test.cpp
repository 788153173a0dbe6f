// SPDX-License-Identifier: MIT
// The storage engines upload: unorm16 / unorm8 tables state an error that bounds what they hold
// (against a closed form and against a float bake), values outside [0, 1] are never clipped
// silently, the quantum is in size = "auto"'s lookup error and in the default diff tolerance, and
// flip_y stores the rows in reverse, bit for bit, in EXR and KTX2, with every reader following.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "bake_support.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/io/reader.h"
#include "io/c_header.h"
#include "io/check.h"
#include "io/data_png.h"
#include "io/description.h"
#include "io/exr.h"
#include "io/ktx2.h"
#include "tables/auto_size.h"

namespace brdfbake {
namespace {

namespace fs = std::filesystem;

/// The table as a file states it: written as KTX2 and read back (values, error_bound attribute).
Table through_ktx2(const Table& t) { return decode_ktx2(encode_ktx2(t), t.name + ".ktx2"); }

/// The stated total error of a table read back from its file.
double stated_bound(const Table& file) { return std::stod(file.attribute("error_bound")); }

double quantum(Precision p) { return 1 / unorm_scale(p); }

// GGX, height-correlated, alpha = 1 (D = 1/pi): E(mu) = 1 - mu ln(1 + 1/mu) in closed form
// (tests/data/oracles.csv: 0.450693855665945 at mu = 0.5), E(0) = 1. The node grid's last row
// is alpha = 1 exactly.
TEST(Storage, UnormErrorBoundHoldsAgainstAClosedForm) {
  for (Precision p : {Precision::unorm16, Precision::unorm8}) {
    SCOPED_TRACE(name(p));
    Job s = test::node_spec("energy", {33, 5});
    s.method = Method::automatic;
    s.precision = p;
    const Table file = through_ktx2(bake(s));
    double measured = 0;
    for (int i = 0; i < 33; ++i) {
      const double mu = i / 32.0, exact = mu == 0 ? 1 : 1 - mu * std::log1p(1 / mu);
      measured = std::max(measured, std::abs(file.at(i, 4, 0) - exact));
    }
    EXPECT_LE(measured, stated_bound(file));
    EXPECT_GT(measured, 0.25 * quantum(p)) << "33 values round by up to half a quantum";
    EXPECT_LE(stated_bound(file), quantum(p)) << "estimate + rounding: not absurdly loose";
  }
}

// The whole table against the float bake of the same job at the production quadrature (error
// ~1e-10): the measured error is the quantisation (and the bake's own error), within the bound.
TEST(Storage, UnormErrorBoundHoldsAgainstAFloatBake) {
  Job ref_spec = test::node_spec("dfg", {32, 32});
  ref_spec.grid = Grid::texel_center, ref_spec.roughness = Mapping::squared;
  const Table reference = bake(ref_spec);
  for (Precision p : {Precision::unorm16, Precision::unorm8}) {
    SCOPED_TRACE(name(p));
    Job s = ref_spec;
    s.method = Method::automatic;
    s.precision = p;
    const Table file = through_ktx2(bake(s));
    ASSERT_EQ(file.storage, p);
    for (int c = 0; c < 2; ++c) {
      double measured = 0;
      for (size_t i = c; i < reference.values.size(); i += 2) measured = std::max(measured, std::abs(file.values[i] - reference.values[i]));
      const double stated = std::stod(file.attribute(std::string("error_bound.") + (c ? "G" : "R")));
      EXPECT_LE(measured, stated) << "channel " << c;
      EXPECT_GT(measured, 0.45 * quantum(p)) << "1024 values: some round by nearly half a quantum";
      EXPECT_LE(stated, 0.5 * quantum(p) + s.effective_tolerance()) << "the bound is the half quantum and the estimate";
      std::printf("[ measured ] dfg 32x32 %s channel %c: max |stored - float bake| %.3g, stated error_bound %.3g, quantum %.3g\n",
                  name(p).c_str(), c ? 'G' : 'R', measured, stated, quantum(p));
    }
  }
}

TEST(Storage, UnormClampsOnlyWithinTheErrorEstimateAndSaysSo) {
  Table t = make_table("t", "dfg", {mu_axis(3, Grid::texel_center)}, {{"A", "scale"}});
  t.storage = Precision::unorm16;
  t.values = {1 + 1e-9, -2e-9, 0.5};
  t.error = {1e-8, 1e-8, 1e-8};
  const std::string note = unorm_clamp_note(t);
  EXPECT_NE(note.find("2 values outside [0, 1]"), std::string::npos) << note;
  EXPECT_EQ(stored_value(t.values[0], t.storage), 1.0);
  EXPECT_EQ(stored_value(t.values[1], t.storage), 0.0);
  t.values[2] = 1.01;
  try {
    unorm_clamp_note(t);
    ADD_FAILURE() << "1.01 with an estimate of 1e-8 was accepted";
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("table 't': channel A at texel (2) is 1.01"), std::string::npos) << m;
    EXPECT_NE(m.find("\"unorm16\" cannot store it"), std::string::npos) << m;
    EXPECT_EQ(e.exit_code(), 2);
  }
  t.storage = Precision::half;
  EXPECT_EQ(unorm_clamp_note(t), "") << "half holds 1.01";
}

// size = "auto" measures the lookup error of the stored values: unorm8's quantum is in it. At
// the table's own texel centres the bilinear lookup returns the stored texels, so against the
// table itself the float lookup errs by float rounding only and the unorm8 one by its rounding.
TEST(Storage, AutoSizeLookupErrorIncludesTheUnormQuantum) {
  Job s = test::node_spec("dfg", {16, 16});
  s.grid = Grid::texel_center, s.roughness = Mapping::squared;
  const Table t = bake(s);
  const LookupError as_float = lookup_error(t, t, Precision::float32, 0.02);
  const LookupError as_unorm8 = lookup_error(t, t, Precision::unorm8, 0.02);
  EXPECT_LT(as_float.everywhere, 1e-7);
  EXPECT_LE(as_unorm8.everywhere, 0.5 * quantum(Precision::unorm8) + 1e-12);
  EXPECT_GT(as_unorm8.inside, 0.4 * quantum(Precision::unorm8)) << "512 values: some round by nearly half a quantum";
}

// The search itself: with precision = "unorm8" the lookup error it states and meets is that of
// the quantised values (recomputed here at the size it chose).
TEST(Storage, AutoSizeMeetsItsToleranceWithTheQuantisedValues) {
  Job s = test::node_spec("energy", {0, 0});
  s.grid = Grid::texel_center, s.roughness = Mapping::squared, s.method = Method::automatic;
  s.auto_size = true, s.precision = Precision::unorm8, s.lookup_tolerance = 1e-2;
  const Table t = bake(s);
  EXPECT_EQ(t.storage, Precision::unorm8);
  EXPECT_LE(t.lookup_error, 1e-2);
  Job fixed = s;
  fixed.auto_size = false, fixed.size = {t.width(), t.height()};
  Job truth_spec = fixed;
  truth_spec.size = {4 * t.width() + 1, 4 * t.height() + 1}, truth_spec.grid = Grid::node;
  fixed.tolerance = truth_spec.tolerance = std::min(s.effective_tolerance(), s.lookup_tolerance / 100);  // as the search bakes
  const Table again = bake(fixed), truth = bake(truth_spec);
  EXPECT_EQ(format_number(lookup_error(again, truth, Precision::unorm8, s.lookup_min_nov).inside, 3), t.attribute("lookup_error"));
  EXPECT_NE(format_number(lookup_error(again, truth, Precision::float32, s.lookup_min_nov).inside, 3), t.attribute("lookup_error"))
      << "the float lookups would state another error";
}

// The default tolerance of diff / bake --check: the golden's estimate plus two units of the
// coarser pixel type, for unorm8 2 / 255.
TEST(Storage, DefaultDiffToleranceAllowsTwoUnormQuanta) {
  Table golden = make_table("t", "dfg", {mu_axis(4, Grid::texel_center)}, {{"A", "scale"}});
  golden.storage = Precision::unorm8;
  golden.values = {0, 10 / 255.0, 100 / 255.0, 1};
  Table two = golden, three = golden;
  two.values[1] += 2 / 255.0;
  three.values[2] += 3 / 255.0;
  EXPECT_TRUE(diff_tables(golden, two, {}).equal()) << diff_text(diff_tables(golden, two, {}));
  EXPECT_FALSE(diff_tables(golden, three, {}).equal());
  EXPECT_EQ(storage_unit(PixelType::unorm8, 0.5), 1 / 255.0);
  EXPECT_EQ(ulp_distance(0.5, 0.5 + 3 / 255.0, PixelType::unorm8), 3);
  EXPECT_EQ(coarser(PixelType::unorm8, PixelType::unorm16), PixelType::unorm8);
}

// The other writers and their readers: the data PNG is 8-bit for unorm8 (16-bit otherwise), the
// C header holds the integers k with unorm_scale, the EXR the quantised values as float.
TEST(Storage, PngHeaderAndExrHoldTheSameQuantisedValues) {
  Job s = test::node_spec("dfg", {8, 6});
  for (Precision p : {Precision::unorm16, Precision::unorm8}) {
    SCOPED_TRACE(name(p));
    s.precision = p;
    const Table t = bake(s);
    const Table ktx = through_ktx2(t);
    const Table png = decode_data_png(data_png(t), "t.png");
    EXPECT_EQ(png.storage, p) << "the bit depth";
    PixelType pixels{};
    const Table header = parse_c_header(c_header(t), "t.h", pixels);
    EXPECT_EQ(pixels, pixel_type(p));
    EXPECT_NE(c_header(t).find("inline constexpr std::uint" + std::string(p == Precision::unorm16 ? "16" : "8") + "_t data["),
              std::string::npos);
    const std::vector<double> inc = parse_c_include(c_include(t), "t.inc", pixels);
    EXPECT_EQ(pixels, pixel_type(p));
    const fs::path exr = fs::temp_directory_path() / ("brdfbake_storage_" + name(p) + ".exr");
    write_exr(t, exr.string());
    ReadFacts facts;
    const Table from_exr = read_table(exr.string(), &facts);
    fs::remove(exr);
    EXPECT_EQ(facts.pixels, Precision::float32) << "EXR has no unorm type";
    EXPECT_EQ(from_exr.storage, p) << "its attributes say what the floats are";
    EXPECT_NE(from_exr.attribute("exr_pixels").find("k / " + format_number(unorm_scale(p))), std::string::npos);
    for (size_t i = 0; i < t.values.size(); ++i) {
      const double v = stored_value(t.values[i], p);
      ASSERT_EQ(ktx.values[i], v) << i;
      ASSERT_EQ(png.values[i], v) << i;
      ASSERT_EQ(header.values[i], v) << i;
      ASSERT_EQ(inc[i], v) << i;
      ASSERT_EQ(from_exr.values[i], v) << i << ": the EXR's float reads back as the exact k / (2^bits - 1)";
    }
  }
}

/// The rows of a table's level data in a KTX2 file (one level, 2-D): row j's bytes.
std::vector<std::vector<uint8_t>> ktx2_rows(const std::vector<uint8_t>& b, int rows) {
  uint64_t offset, length;
  std::memcpy(&offset, b.data() + 80, 8);  // §3.9.7 level 0 byteOffset, byteLength
  std::memcpy(&length, b.data() + 88, 8);
  std::vector<std::vector<uint8_t>> out;
  const uint64_t row = length / rows;
  for (int j = 0; j < rows; ++j) out.emplace_back(b.begin() + offset + j * row, b.begin() + offset + (j + 1) * row);
  return out;
}

TEST(Storage, FlipYStoresTheRowsReversedBitForBit) {
  Job s = test::node_spec("dfg", {8, 6});
  s.grid = Grid::texel_center, s.roughness = Mapping::squared, s.precision = Precision::half;
  Job f = s;
  f.flip_y = true;
  const Table plain = bake(s), flipped = bake(f);
  ASSERT_TRUE(flipped.axes[1].flipped);
  const auto plain_rows = ktx2_rows(encode_ktx2(plain), 6), flipped_rows = ktx2_rows(encode_ktx2(flipped), 6);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(flipped_rows[j], plain_rows[5 - j]) << "KTX2 row " << j;
  const fs::path dir = fs::temp_directory_path() / "brdfbake_storage_flip";
  fs::create_directories(dir);
  write_exr(plain, (dir / "plain.exr").string());
  write_exr(flipped, (dir / "flipped.exr").string());
  const Table a = read_table((dir / "plain.exr").string()), b = read_table((dir / "flipped.exr").string());
  fs::remove_all(dir);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 8; ++i) {
      for (int c = 0; c < 2; ++c) {
        const float x = static_cast<float>(a.at(i, 5 - j, c)), y = static_cast<float>(b.at(i, j, c));
        EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << "EXR texel " << i << ", " << j;
      }
    }
  }
  // The readers follow: the axis reads back flipped, row 0 is the highest roughness, and the
  // file's text says so.
  ASSERT_TRUE(b.axes[1].flipped);
  EXPECT_EQ(b.axes[1].parameter_at(0), a.axes[1].parameter_at(5));
  EXPECT_DOUBLE_EQ(b.axes[1].parameter_at(0), std::pow(5.5 / 6, 2)) << "alpha = r^2 at r = 5.5 / 6";
  const auto kv = describe(flipped);
  const auto axis_y = std::find_if(kv.begin(), kv.end(), [](const auto& e) { return e.first == "brdfbake:axis.y"; });
  ASSERT_NE(axis_y, kv.end());
  EXPECT_NE(axis_y->second.find("holds the highest roughness"), std::string::npos) << axis_y->second;
  EXPECT_NE(axis_y->second.find("stored in reverse"), std::string::npos) << axis_y->second;
  EXPECT_NE(c_header(flipped).find("row 0 = the highest roughness"), std::string::npos);
  // A flipped and a plain table are different tables to diff.
  EXPECT_FALSE(diff_tables(a, b, {}).mismatches.empty());
  // auto_size's bilinear lookup at the same (NoV, roughness) reads the same value.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    const double x = u(rng), y = u(rng);
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(lookup(flipped, c, x, y, Precision::half), lookup(plain, c, x, y, Precision::half), 1e-12);
  }
}

}  // namespace
}  // namespace brdfbake
