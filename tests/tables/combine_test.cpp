// SPDX-License-Identifier: MIT
// Multi-channel tables: the channels are the single-kind tables' channels bit for bit, with their
// error estimates and provenance, and bad combinations are one-line errors naming file and line.
#include "bake/combine.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "brdfbake/io/reader.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"

namespace brdfbake {
namespace {

const char* recipe_text = R"([[table]]
name = "packed"
size = [16, 8]
precision = "float"
formats = ["exr", "ktx2", "header", "inc", "png", "png16"]

[[table.channel]]
kind = "dfg"
channel = "B"

[[table.channel]]
kind = "energy"
channel = "E"

[[table.channel]]
kind = "dfg"
channel = "A"
masking = "schlick-k"
name = "A_k"

[[table]]
name = "dfg"
kind = "dfg"
size = [16, 8]

[[table]]
name = "dfg_k"
kind = "dfg"
masking = "schlick-k"
size = [16, 8]

[[table]]
name = "energy"
kind = "energy"
size = [16, 8]
)";

class Combine : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Recipe r = parse_recipe(recipe_text, "combine.toml");
    for (const TableJob& s : r.tables) tables_.push_back(bake(s));
    specs_ = r.tables;
  }
  static std::vector<Table> tables_;
  static std::vector<TableJob> specs_;
};
std::vector<Table> Combine::tables_;
std::vector<TableJob> Combine::specs_;

TEST_F(Combine, ChannelsAndErrorsAreTheSingleKindTablesBitForBit) {
  const Table& packed = tables_[0];
  ASSERT_EQ(packed.channel_count(), 3);
  EXPECT_EQ(packed.kind, "combined");
  EXPECT_EQ(packed.channels[0].name, "B");
  EXPECT_EQ(packed.channels[1].name, "E");
  EXPECT_EQ(packed.channels[2].name, "A_k");
  const struct {
    const Table& from;
    int channel;
  } expected[] = {{tables_[1], 1}, {tables_[3], 0}, {tables_[2], 0}};
  for (int c = 0; c < 3; ++c) {
    const Table& s = expected[c].from;
    ASSERT_EQ(s.axes, packed.axes);
    for (int y = 0; y < packed.height(); ++y) {
      for (int x = 0; x < packed.width(); ++x) {
        EXPECT_EQ(packed.at(x, y, c), s.at(x, y, expected[c].channel)) << c << " " << x << " " << y;
        EXPECT_EQ(packed.error[packed.index(x, y, 0, c)], s.error[s.index(x, y, 0, expected[c].channel)]);
      }
    }
  }
  EXPECT_EQ(packed.max_error(2), tables_[2].max_error(0));
}

TEST_F(Combine, AttributesSayWhichKindOptionsAndMethodMadeEachChannel) {
  const Table& packed = tables_[0];
  EXPECT_NE(packed.attribute("source.B").find("kind dfg"), std::string::npos) << packed.attribute("source.B");
  EXPECT_NE(packed.attribute("source.E").find("kind energy"), std::string::npos);
  EXPECT_NE(packed.attribute("source.A_k").find("masking schlick-k"), std::string::npos) << packed.attribute("source.A_k");
  EXPECT_EQ(packed.attribute("source.A_k.masking"), "schlick-k");
  EXPECT_EQ(packed.attribute("source.B.method"), tables_[1].attribute("method"));
  EXPECT_FALSE(packed.attribute("method").empty());
  EXPECT_NE(packed.attribute("recipe_entry").find("[[channel]]"), std::string::npos) << packed.attribute("recipe_entry");
}

TEST_F(Combine, EveryWriterTakesItAndTheExrComesBackWhole) {
  const auto dir = std::filesystem::temp_directory_path() / "brdfbake_combine_test";
  std::filesystem::remove_all(dir);
  const auto written = write_table(tables_[0], output_of(specs_[0]), dir.string());
  ASSERT_EQ(written.size(), 6u);
  for (const std::string& path : written) EXPECT_GT(std::filesystem::file_size(path), 100u) << path;
  const Table back = read_table((dir / "packed.exr").string());
  EXPECT_EQ(back.kind, "combined");
  ASSERT_EQ(back.channel_count(), 3);
  EXPECT_EQ(back.channels[2].name, "A_k");
  for (size_t i = 0; i < back.values.size(); ++i) EXPECT_EQ(back.values[i], static_cast<double>(static_cast<float>(tables_[0].values[i])));
  EXPECT_EQ(back.attribute("source.A_k.masking"), "schlick-k");
  const Table ktx = read_table((dir / "packed.ktx2").string());
  EXPECT_EQ(ktx.channel_count(), 3);  // stored as RGBA, padding said
  EXPECT_TRUE(std::filesystem::exists(dir / "packed.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "packed.preview.png"));
}

TEST_F(Combine, SharedSourcesAreBakedOnce) {
  const CombinedJob& s = std::get<CombinedJob>(specs_[0]);
  EXPECT_TRUE(same_values(s.channels[0].job, std::get<Job>(specs_[1])));
  EXPECT_FALSE(same_values(s.channels[0].job, s.channels[2].job));
  EXPECT_FALSE(same_values(s.channels[0].job, s.channels[1].job));
}

struct BadCombo {
  const char* text;
  const char* message;  ///< a fragment of the one-line error, after "bad.toml:LINE: "
  int line;
};

class CombineErrors : public ::testing::TestWithParam<BadCombo> {};

TEST_P(CombineErrors, AreOneLineWithFileAndLine) {
  try {
    parse_recipe(GetParam().text, "bad.toml");
    FAIL() << "accepted";
  } catch (const RecipeError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("bad.toml:" + std::to_string(GetParam().line) + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(GetParam().message), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Recipes, CombineErrors,
    ::testing::Values(
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"E\"\n",
                 "kind dfg has channels A or B", 6},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"A\"\n"
                 "[[table.channel]]\nkind = \"eavg\"\nchannel = \"E_avg\"\n",
                 "the channels of a table share its axes", 8},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"A\"\n"
                 "[[table.channel]]\nkind = \"dfg\"\nchannel = \"B\"\n[[table.channel]]\nkind = \"energy\"\nchannel = \"E\"\n"
                 "[[table.channel]]\nkind = \"g1\"\nchannel = \"G1\"\n[[table.channel]]\nkind = \"g1\"\nchannel = \"Lambda\"\n",
                 "at most 4", 16},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"B\"\n"
                 "[[table.channel]]\nkind = \"dfg\"\nlayout = \"filament\"\nchannel = \"B\"\n",
                 "two channels named 'B'", 10},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nsize = [4, 4]\nchannel = \"A\"\n",
                 "belongs to the table", 6},
        BadCombo{"[[table]]\nname = \"t\"\nkind = \"dfg\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"A\"\n",
                 "takes its kinds from them", 3},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\n[[table.channel]]\nkind = \"dfg\"\nchannnel = \"A\"\n",
                 "did you mean 'channel'", 6},
        BadCombo{"[[table]]\nname = \"t\"\nsize = [8, 8]\nmethod = \"fast\"\n[[table.channel]]\nkind = \"dfg\"\nchannel = \"A\"\n",
                 "key 'method' in channel #1 of table 't' is 'fast'", 4}));

}  // namespace
}  // namespace brdfbake
