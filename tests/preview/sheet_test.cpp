// SPDX-License-Identifier: MIT
// Sheets (NAME.sheet.png) and diff heatmaps read back with libpng and checked against their layout
// (sheet_layout, with the module's font measures), against the colour map's own values (the
// module's colour_map, and viridis' published ends) and against the tables they show: the size,
// ink inside every label box and none in the margins, the colour bar's ends, the stated ranges,
// roughness upward (also for a flipped axis), one labelled slice per IOR, a 1-D strip, the
// heatmap's panels, marks and chunks. Value scales: which one a distribution gets, and ticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <sstream>
#include <unistd.h>

#include "brdfbake/io/diff.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/kind.h"
#include "io/plot_order.h"
#include "io/sheet.h"
#include "io/value_scale.h"
#include "platform/image_module.h"
#include "png_reader.h"

namespace fs = std::filesystem;
using namespace brdfbake;
using test::Png;
using Pixel = test::Rgb;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("brdfbake_sheet_" + std::to_string(getpid()) + "_" +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Png written_sheet(const Table& t) {
  const fs::path dir = temp_dir(), path = dir / (t.name + ".sheet.png");
  write_sheet(t, path.string(), {});
  std::optional<Png> png = test::read_png(path);
  EXPECT_TRUE(png);
  fs::remove_all(dir);
  return png ? *png : Png{};
}

Table baked(const std::string& kind, std::vector<int> size) {
  Job spec;
  spec.kind = &kind_named(kind);
  spec.name = kind;
  spec.size = size;
  return bake(spec);
}

bool is_dark(const Pixel& p) { return p[0] < 128 && p[1] < 128 && p[2] < 128; }
bool is_white(const Pixel& p) { return p == Pixel{255, 255, 255}; }

int count_in(const Png& png, const Box& b, bool (*test)(const Pixel&)) {
  int n = 0;
  for (int y = std::max(0, b.y0); y < std::min(png.height, b.y1); ++y) {
    for (int x = std::max(0, b.x0); x < std::min(png.width, b.x1); ++x) n += test(png.at(x, y));
  }
  return n;
}

/// The sRGB OETF (IEC 61966-2-1) to 8 bits.
int srgb_8bit(double v) { return int(std::lround(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055))); }

/// The module's colour map at `position` (linear), as 8-bit sRGB: what the sheet must show.
Pixel map_colour(const std::string& name, double position) {
  const float p = float(position);
  float rgb[3];
  call_module("test colour map", image_module("the sheet test").colour_map, name.c_str(), &p, size_t(1), rgb);
  return {srgb_8bit(rgb[0]), srgb_8bit(rgb[1]), srgb_8bit(rgb[2])};
}

void expect_near(const Pixel& got, const Pixel& want, const std::string& where) {
  for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(got[c] - want[c]), 1) << where << " channel " << c;
}

std::pair<double, double> two_numbers(const std::string& s) {
  std::istringstream in(s);
  double a = NAN, b = NAN;
  in >> a >> b;
  return {a, b};
}

SheetLayout layout_of(const Table& t) { return sheet_layout(table_sheet(t), text_box); }

/// The pixel at the centre of sample (x, y) of the panel, in plot order (y from the bottom).
Pixel panel_pixel(const Png& png, const SheetLayout& l, const SheetPanel& p, int kx, int ky) {
  return png.at(p.plot.x0 + kx * l.block_x + l.block_x / 2, p.plot.y1 - 1 - ky * l.block_y - l.block_y / 2);
}

}  // namespace

TEST(SheetLayout, SizeLabelsInkAndEmptyMargins) {
  const Table t = baked("dfg", {32, 32});
  const SheetLayout l = layout_of(t);
  const Png png = written_sheet(t);
  EXPECT_EQ(png.width, l.width);
  EXPECT_EQ(png.height, l.height);
  EXPECT_EQ(png.bit_depth, 8);
  EXPECT_TRUE(png.srgb);
  ASSERT_EQ(l.panels.size(), 2u);  // A and B
  ASSERT_GT(l.labels.size(), 20u);
  for (const std::string role : {"title", "note", "channel", "meaning", "x_tick", "y_tick", "x_name", "y_name", "bar_tick", "bar_name"}) {
    EXPECT_TRUE(std::any_of(l.labels.begin(), l.labels.end(), [&](const SheetLabel& s) { return s.role == role; })) << role;
  }
  for (const SheetLabel& s : l.labels) {
    EXPECT_GT(count_in(png, s.box, is_dark), 0) << s.role << " '" << s.text << "' at " << box_text(s.box);
    for (const Box& p : {l.panels[0].plot, l.panels[1].plot}) {
      const bool overlaps = s.box.x0 < p.x1 && p.x0 < s.box.x1 && s.box.y0 < p.y1 && p.y0 < s.box.y1;
      EXPECT_FALSE(overlaps) << s.text;
    }
  }
  for (size_t i = 0; i < l.labels.size(); ++i) {
    for (size_t j = i + 1; j < l.labels.size(); ++j) {
      const Box &a = l.labels[i].box, &b = l.labels[j].box;
      EXPECT_FALSE(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) << l.labels[i].text << " / " << l.labels[j].text;
    }
  }
  ASSERT_EQ(l.margins.size(), 4u);
  for (const Box& m : l.margins) EXPECT_EQ(count_in(png, m, is_white), m.width() * m.height()) << box_text(m);
}

TEST(SheetLayout, ColourBarEndsAreTheColourMapsEndsAndRangesTheTables) {
  const Table t = baked("dfg", {32, 32});
  const SheetLayout l = layout_of(t);
  const Png png = written_sheet(t);
  // viridis' published ends (matplotlib's _viridis_data[0] and [-1]), 8-bit: an independent check
  // of the module too.
  expect_near(map_colour("viridis", 0), {68, 1, 84}, "viridis(0)");
  expect_near(map_colour("viridis", 1), {253, 231, 37}, "viridis(1)");
  for (const SheetBar& b : l.bars) {
    const int x = (b.bar.x0 + b.bar.x1) / 2;
    expect_near(png.at(x, b.bar.y0), map_colour("viridis", 1), "bar top");
    expect_near(png.at(x, b.bar.y1 - 1), map_colour("viridis", 0), "bar bottom");
    const std::string name = t.channels[b.channel].name;
    const std::vector<double> v = channel_values(t, b.channel);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    // A spans its range (linear: min..max); B, mostly small, is log from the 1st percentile of
    // its positive values (nearest rank) to its max.
    const std::string scale = png.text.at("brdfbake:sheet.channel." + name + ".scale");
    const auto [shown_lo, shown_hi] = two_numbers(png.text.at("brdfbake:sheet.channel." + name + ".range"));
    EXPECT_DOUBLE_EQ(shown_hi, *hi) << name;
    if (name == "A") {
      EXPECT_EQ(scale.rfind("linear: ", 0), 0u) << scale;
      EXPECT_DOUBLE_EQ(shown_lo, *lo) << name;
    } else {
      EXPECT_EQ(scale.rfind("log: ", 0), 0u) << scale;
      std::vector<double> positive;
      std::copy_if(v.begin(), v.end(), std::back_inserter(positive), [](double x) { return x > 0; });
      std::sort(positive.begin(), positive.end());
      EXPECT_DOUBLE_EQ(shown_lo, positive[size_t(std::lround(0.01 * double(positive.size() - 1)))]) << name;
    }
    EXPECT_EQ(png.text.at("brdfbake:sheet.channel." + name + ".bar").rfind(box_text(b.bar), 0), 0u);
  }
  EXPECT_EQ(png.text.at("brdfbake:sheet.channel.A.panel"), box_text(l.panels[0].plot));
  EXPECT_EQ(png.text.at("brdfbake:table"), "dfg");  // the table's self-description
  EXPECT_EQ(png.text.at("brdfbake:sheet"), "a sheet, not data");
}

TEST(SheetLayout, RoughnessRunsUpwardAndFlippedAxesInIncreasingOrder) {
  Table t = baked("dfg", {16, 16});
  for (bool flipped : {false, true}) {
    if (flipped) {  // the same values stored in reverse: the picture must not change
      Table f = t;
      f.axes[1].flipped = true;
      for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
          for (int c = 0; c < 2; ++c) f.at(x, y, c) = t.at(x, 15 - y, c);
        }
      }
      t = f;
    }
    const SheetLayout l = layout_of(t);
    const Png png = written_sheet(t);
    const ValueScale s = choose_scale(channel_values(t, 0));
    const int first_row = flipped ? 15 : 0, last_row = flipped ? 0 : 15;  // the lowest, highest roughness
    for (int x : {0, 7, 15}) {
      expect_near(panel_pixel(png, l, l.panels[0], x, 0), map_colour("viridis", s.position(t.at(x, first_row, 0))), "bottom row");
      expect_near(panel_pixel(png, l, l.panels[0], x, 15), map_colour("viridis", s.position(t.at(x, last_row, 0))), "top row");
    }
    // A (the scale of F0) falls with roughness at NoV = 1: the top is darker than the bottom.
    EXPECT_LT(panel_pixel(png, l, l.panels[0], 15, 15)[1], panel_pixel(png, l, l.panels[0], 15, 0)[1]);
    const std::string where = flipped ? "top" : "bottom";
    EXPECT_NE(png.text.at("brdfbake:sheet.orientation").find("file row 0 = r " + format_number(named_value(t.axes[1], 0), 4) +
                                                              ", drawn at the " + where),
              std::string::npos)
        << png.text.at("brdfbake:sheet.orientation");
  }
}

// Cycles stores roughness along x: every picture still draws roughness upward, so the sheet and
// the preview of the transposed table show the same pixels as those of the table itself.
TEST(SheetLayout, TableStoringRoughnessAlongXIsDrawnTransposed) {
  const Table t = baked("dfg", {16, 12});  // not square: a swapped index shows
  const Table c = transposed(t);
  ASSERT_EQ(c.axes[0].name, "roughness");
  const SheetLayout lt = layout_of(t), lc = layout_of(c);
  const Png pt = written_sheet(t), pc = written_sheet(c);
  for (int ky = 0; ky < 12; ++ky) {
    for (int kx = 0; kx < 16; ++kx) {
      ASSERT_EQ(panel_pixel(pc, lc, lc.panels[1], kx, ky), panel_pixel(pt, lt, lt.panels[1], kx, ky)) << kx << ", " << ky;
    }
  }
  const std::string orientation = pc.text.at("brdfbake:sheet.orientation");
  EXPECT_NE(orientation.find("file column 0 = r " + format_number(named_value(c.axes[0], 0), 4) + ", drawn at the bottom"),
            std::string::npos) << orientation;
  EXPECT_NE(orientation.find("drawn transposed"), std::string::npos) << orientation;
  const fs::path dir = temp_dir();
  write_preview(t, (dir / "t.preview.png").string(), {});
  write_preview(c, (dir / "c.preview.png").string(), {});
  const std::optional<Png> vt = test::read_png(dir / "t.preview.png"), vc = test::read_png(dir / "c.preview.png");
  fs::remove_all(dir);
  ASSERT_TRUE(vt && vc);
  EXPECT_EQ(vc->width, vt->width);
  EXPECT_EQ(vc->rgb, vt->rgb);
  EXPECT_NE(vc->text.at("brdfbake:image.transposed").find("roughness along x"), std::string::npos);
}

TEST(SheetLayout, LambdaGetsALogScaleWithItsClippedEndMarked) {
  const Table t = baked("g1", {32, 32});
  const SheetLayout l = layout_of(t);
  const Png png = written_sheet(t);
  const std::string scale = png.text.at("brdfbake:sheet.channel.Lambda.scale");
  EXPECT_EQ(scale.rfind("log: log10 from ", 0), 0u) << scale;
  const std::vector<double> v = channel_values(t, 0);
  const auto [shown_lo, shown_hi] = two_numbers(png.text.at("brdfbake:sheet.channel.Lambda.range"));
  EXPECT_DOUBLE_EQ(shown_hi, *std::max_element(v.begin(), v.end()));
  EXPECT_GT(shown_lo, 0);
  EXPECT_TRUE(std::any_of(v.begin(), v.end(), [lo = shown_lo](double x) { return x < lo; }));
  ASSERT_GT(l.bars[0].clip_low.height(), 0);  // values below the bar: a triangle in its bottom colour
  EXPECT_GT(count_in(png, l.bars[0].clip_low, [](const Pixel& p) { return !is_white(p); }), 10);
  EXPECT_EQ(l.bars[0].clip_high.height(), 0);
  EXPECT_TRUE(std::any_of(l.labels.begin(), l.labels.end(), [](const SheetLabel& s) { return s.text.rfind("<= ", 0) == 0; }));
}

TEST(SheetLayout, ThreeDimensionalTableHasOneLabelledSlicePerIor) {
  const Axis ior = ior_axis(4, Grid::texel_center, Mapping::linear, 1.0, 2.0);
  Table t = make_table("glass_cube", "test",
                       {mu_axis(8, Grid::texel_center), roughness_axis(8, Grid::texel_center, Mapping::squared), ior},
                       {{"R", "reflected"}, {"T", "transmitted"}});
  for (size_t i = 0; i < t.values.size(); ++i) t.values[i] = double(i % 97) / 97.0;
  const SheetLayout l = layout_of(t);
  const Png png = written_sheet(t);
  EXPECT_EQ(png.width, l.width);
  ASSERT_EQ(l.panels.size(), 8u);  // 2 channels x 4 slices
  ASSERT_EQ(l.bars.size(), 2u);    // one colour bar per channel, shared by its slices
  for (int z = 0; z < 4; ++z) {
    const std::string text = "IOR " + format_number(ior.parameter_at(z), 4);
    const auto s = std::find_if(l.labels.begin(), l.labels.end(), [&](const SheetLabel& s) { return s.role == "slice" && s.text == text; });
    ASSERT_NE(s, l.labels.end()) << text;
    EXPECT_EQ(std::count_if(l.labels.begin(), l.labels.end(), [&](const SheetLabel& s) { return s.text == text; }), 2);
    EXPECT_GT(count_in(png, s->box, is_dark), 0) << text;
    EXPECT_EQ(png.text.at("brdfbake:sheet.channel.R.panel." + std::to_string(z)), box_text(l.panels[z].plot));
  }
}

TEST(SheetLayout, OneDimensionalTableIsALinePlot) {
  const Table t = baked("eavg", {32});
  const SheetLayout l = layout_of(t);
  const Png png = written_sheet(t);
  EXPECT_EQ(png.width, l.width);
  EXPECT_EQ(png.height, l.height);
  ASSERT_EQ(l.panels.size(), 1u);
  EXPECT_TRUE(l.bars.empty());  // the value axis is the scale
  const Box& p = l.panels[0].plot;
  EXPECT_EQ(p.height(), 200);
  EXPECT_EQ(p.width(), 32 * l.block_x);
  EXPECT_NE(png.text.at("brdfbake:sheet.channel.E_avg.line").find("line plot"), std::string::npos);
  const ValueScale s = choose_scale(channel_values(t, 0));
  // E_avg falls with roughness: the line at the first sample's centre is high, at the last low,
  // each where the scale puts the value (within the line's width), and white far from it.
  for (int x : {0, 15, 31}) {
    const int column = p.x0 + x * l.block_x + l.block_x / 2;
    const int want = p.y1 - 1 - int(std::lround(s.position(t.values[x]) * (p.height() - 1)));
    EXPECT_GT(count_in(png, {column, want - 2, column + 1, want + 3}, [](const Pixel& q) { return !is_white(q); }), 0) << x;
    const int far = want > (p.y0 + p.y1) / 2 ? p.y0 + 5 : p.y1 - 5;
    EXPECT_TRUE(is_white(png.at(column, far))) << x;
  }
  EXPECT_LT(p.y1 - 1 - int(std::lround(s.position(t.values[0]) * 199)), p.y0 + 10);  // the largest value at the top
}

TEST(SheetLayout, BytesAreDeterministic) {
  const Table t = baked("dfg", {16, 16});
  EXPECT_EQ(sheet_png(t, {}), sheet_png(t, {}));
}

TEST(DiffHeatmap, PanelsPerChannelMarksBeyondToleranceAndItsOwnChunks) {
  const Table golden = baked("dfg", {16, 16});
  Table candidate = golden;
  candidate.at(3, 2, 0) += 0.01;   // A beyond any tolerance at (3, 2)
  candidate.at(5, 9, 1) += 1e-7;   // B within
  DiffTolerance tol;
  tol.abs = 1e-5;
  TableDiff d = diff_tables(golden, candidate, tol);
  d.golden = "golden.exr", d.candidate = "new.exr";
  const fs::path dir = temp_dir(), path = dir / "heat.png";
  write_diff_heatmap(d, path.string());
  const std::optional<Png> png = test::read_png(path);
  ASSERT_TRUE(png);
  fs::remove_all(dir);
  const auto& m = png->text;
  EXPECT_EQ(m.count("brdfbake:preview"), 0u);
  EXPECT_EQ(m.at("brdfbake:heatmap.golden"), "golden.exr");
  EXPECT_EQ(m.at("brdfbake:heatmap.new"), "new.exr");
  EXPECT_EQ(m.at("brdfbake:heatmap.channel.A.beyond"), "1");
  EXPECT_EQ(m.at("brdfbake:heatmap.channel.B.beyond"), "0");
  EXPECT_NEAR(std::stod(m.at("brdfbake:heatmap.channel.A.max")), 0.01, 1e-9);
  EXPECT_EQ(m.at("brdfbake:heatmap.channel.A.tolerance"), "1e-05");
  EXPECT_EQ(m.at("brdfbake:heatmap.channel.A.scale").rfind("log: log10 from 1e-08 to 1e-05", 0), 0u) << m.at("brdfbake:heatmap.channel.A.scale");
  // Its panels where its chunks say, the marked texel cyan, the equal ones magma's bottom.
  std::istringstream box(m.at("brdfbake:heatmap.channel.A.panel"));
  Box a;
  box >> a.x0 >> a.y0 >> a.x1 >> a.y1;
  const int block = a.width() / 16;
  ASSERT_EQ(a.height(), 16 * block);
  auto at = [&](int x, int y) { return png->at(a.x0 + x * block + block / 2, a.y1 - 1 - y * block - block / 2); };
  EXPECT_EQ(at(3, 2), (Pixel{0, 255, 255}));  // beyond tolerance, roughness row 2 from the bottom
  expect_near(at(4, 2), map_colour("magma", 0), "an equal value");
  EXPECT_TRUE(m.count("brdfbake:heatmap.channel.B.panel"));
  EXPECT_NE(m.at("brdfbake:heatmap.legend").find("beyond tolerance (1 values)"), std::string::npos);
}

TEST(ValueScale, ChoosesLinearLogOrPercentile) {
  std::vector<double> uniform, lambda_like, outliers;
  for (int i = 0; i < 1000; ++i) {
    uniform.push_back(i / 999.0);
    lambda_like.push_back(i == 999 ? 62.5 : i == 0 ? 0 : 1e-3 * std::pow(1000.0, i / 999.0));  // decades, a far end
    outliers.push_back(i < 5 ? -50 : i > 994 ? 50 : i / 999.0);
  }
  const ValueScale u = choose_scale(uniform), g = choose_scale(lambda_like), o = choose_scale(outliers);
  EXPECT_EQ(u.kind, ScaleKind::linear);
  EXPECT_DOUBLE_EQ(u.lo, 0);
  EXPECT_DOUBLE_EQ(u.hi, 1);
  EXPECT_FALSE(u.clipped_low || u.clipped_high);
  EXPECT_DOUBLE_EQ(u.position(0.25), 0.25);
  EXPECT_EQ(g.kind, ScaleKind::log);
  EXPECT_DOUBLE_EQ(g.hi, 62.5);
  EXPECT_TRUE(g.clipped_low);
  EXPECT_NEAR(g.position(std::sqrt(g.lo * g.hi)), 0.5, 1e-12);
  EXPECT_EQ(o.kind, ScaleKind::percentile);
  EXPECT_TRUE(o.clipped_low && o.clipped_high);
  EXPECT_EQ(o.position(-50), 0);
  EXPECT_EQ(o.position(50), 1);
  const std::vector<double> t = ticks(u, 5);
  ASSERT_EQ(t.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(t[k], 0.2 * k, 1e-12);
  const ValueScale l = log_scale({1e-3, 62.5}, 1e-3, 62.5);
  EXPECT_EQ(ticks(l, 5), (std::vector<double>{1e-3, 1e-2, 1e-1, 1, 10}));
  EXPECT_EQ(tick_label(1e-3), "0.001");
  EXPECT_EQ(tick_label(2e-5), "2e-05");
  EXPECT_EQ(tick_label(62.5), "62.5");
}
