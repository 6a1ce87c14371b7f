// The metadata file: read back what was written, and reject what is missing,
// misspelt or out of range with the line it is on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/measured_data.h"
#include "csv_editing.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

const char* kGoodYaml = R"(pile_height_m: 0.31
initial_elevation_m: 0.04
gravel: angular
sampling_rate_Hz: 100
sign_conventions:
  horizontal_force_positive: against_motion
  vertical_force_positive: down
slope_angle_deg: 31
bulk_unit_weight_kN_m3: 14.0
notes: rig record 9Aa
synthetic: false
)";

std::string error_for(const std::string& yaml) {
  try {
    parse_measured_metadata(yaml, "M.meta.yaml");
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(MeasuredMetadata, ReadsEveryField) {
  const MeasuredMetadata meta = parse_measured_metadata(kGoodYaml, "M.meta.yaml");
  EXPECT_DOUBLE_EQ(meta.pile_height_m, 0.31);
  EXPECT_DOUBLE_EQ(meta.initial_elevation_m, 0.04);
  EXPECT_EQ(meta.gravel, "angular");
  EXPECT_DOUBLE_EQ(meta.sampling_rate_Hz, 100.0);
  EXPECT_EQ(meta.vertical_sign, VerticalSign::down);
  ASSERT_TRUE(meta.slope_angle_deg.has_value());
  EXPECT_DOUBLE_EQ(*meta.slope_angle_deg, 31.0);
  EXPECT_DOUBLE_EQ(*meta.bulk_unit_weight_kN_m3, 14.0);
  EXPECT_EQ(meta.notes, "rig record 9Aa");
  EXPECT_FALSE(meta.synthetic);
}

TEST(MeasuredMetadata, WriteThenReadIsIdentity) {
  const MeasuredMetadata meta = testing::rig_metadata();
  std::ostringstream out;
  write_measured_metadata(out, meta);
  const MeasuredMetadata back = parse_measured_metadata(out.str(), "written");
  EXPECT_DOUBLE_EQ(back.pile_height_m, meta.pile_height_m);
  EXPECT_EQ(back.gravel, meta.gravel);
  EXPECT_EQ(back.synthetic, meta.synthetic);
  EXPECT_DOUBLE_EQ(*back.bulk_unit_weight_kN_m3, *meta.bulk_unit_weight_kN_m3);
}

TEST(MeasuredMetadata, MissingKeyIsNamed) {
  const std::string message = error_for(replaced(kGoodYaml, "sampling_rate_Hz: 100\n", ""));
  EXPECT_NE(message.find("M.meta.yaml: missing required key 'sampling_rate_Hz'"), std::string::npos) << message;
}

TEST(MeasuredMetadata, MisspeltKeyNamesItsLine) {
  const std::string message = error_for(replaced(kGoodYaml, "slope_angle_deg", "slope_angel_deg"));
  EXPECT_NE(message.find("M.meta.yaml row 8: unknown key 'slope_angel_deg'"), std::string::npos) << message;
}

TEST(MeasuredMetadata, OutOfRangeValueNamesItsLine) {
  const std::string message = error_for(replaced(kGoodYaml, "14.0", "140"));
  EXPECT_NE(message.find("row 9: 'bulk_unit_weight_kN_m3' = 140 is outside (5, 30]"), std::string::npos) << message;
}

TEST(MeasuredMetadata, SignConventionMustBeAKnownWord) {
  const std::string message = error_for(replaced(kGoodYaml, "down", "downward"));
  EXPECT_NE(message.find("row 7: 'sign_conventions.vertical_force_positive' must be down or up"), std::string::npos)
      << message;
}

TEST(MeasuredData, LoadsCsvWithMetadataBesideIt) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bucketdem_analysis_load_test";
  std::filesystem::create_directories(dir);
  const Record original = testing::SyntheticDig{}.make();
  write_measured_csv(dir / "M.csv", original);
  write_measured_metadata(metadata_path_for(dir / "M.csv"), testing::rig_metadata());
  const MeasuredData data = load_measured(dir / "M.csv");
  EXPECT_EQ(data.record.force(Component::horizontal), original.force(Component::horizontal));
  EXPECT_TRUE(data.metadata.synthetic);
  std::filesystem::remove_all(dir);
}

TEST(MeasuredData, MissingFileIsAValidationError) {
  EXPECT_THROW(load_measured("/nonexistent/M.csv"), ValidationError);
}

}  // namespace
}  // namespace analysis
