// Each class of bad measured data gives a message naming the file, the row
// and the column, and nothing invalid gets through validate_measured.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "analysis/measured_data.h"
#include "csv_editing.h"
#include "synthetic_dig.h"

namespace analysis {
namespace {

using testing::csv_lines;
using testing::join_lines;
using testing::rig_metadata;
using testing::set_cell;

Record dig() { return testing::SyntheticDig{}.make(); }

MeasuredData validate_text(const std::string& text, const MeasuredMetadata& meta = rig_metadata()) {
  std::istringstream in(text);
  return validate_measured(parse_measured_csv(in, "M.csv"), meta);
}

// the message of the ValidationError thrown for this CSV text ("" if none)
std::string error_for(const std::string& text, const MeasuredMetadata& meta = rig_metadata()) {
  try {
    validate_text(text, meta);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

TEST(MeasuredCsv, GoodRecordRoundTripsExactly) {
  const Record original = dig();
  const MeasuredData data = validate_text(join_lines(csv_lines(original)));
  EXPECT_EQ(data.record.time_s, original.time_s);
  EXPECT_EQ(data.record.force(Component::vertical), original.force(Component::vertical));
  EXPECT_EQ(data.record.pitch_deg, original.pitch_deg);
  EXPECT_FALSE(data.record.has(Component::lateral));
  EXPECT_TRUE(data.warnings.empty());
}

TEST(MeasuredCsv, MissingColumnIsNamed) {
  auto lines = csv_lines(dig());
  testing::remove_column(lines, 6);  // pitch_deg
  EXPECT_NE(error_for(join_lines(lines)).find("M.csv row 1: missing column 'pitch'"), std::string::npos)
      << error_for(join_lines(lines));
}

TEST(MeasuredCsv, UnsupportedUnitNamesHeaderCell) {
  auto lines = csv_lines(dig());
  set_cell(lines, 1, 2, "fx_lbf");
  EXPECT_NE(error_for(join_lines(lines)).find("M.csv row 1, column 2 (fx_lbf): unsupported unit 'lbf'"),
            std::string::npos)
      << error_for(join_lines(lines));
}

TEST(MeasuredCsv, ColumnWithoutUnitIsRejected) {
  auto lines = csv_lines(dig());
  set_cell(lines, 1, 1, "time");
  EXPECT_NE(error_for(join_lines(lines)).find("row 1, column 1 (time): no unit"), std::string::npos);
}

TEST(MeasuredCsv, QuotedCellsAreReadAndABrokenQuoteIsNamed) {
  auto lines = csv_lines(dig());
  set_cell(lines, 1, 2, "\"fx_N\"");
  set_cell(lines, 3, 2, "\"" + testing::split_commas(lines[2])[1] + "\"");
  EXPECT_EQ(validate_text(join_lines(lines)).record.force(Component::horizontal),
            dig().force(Component::horizontal));
  set_cell(lines, 5, 3, "\"1\"x");
  EXPECT_NE(error_for(join_lines(lines)).find("M.csv row 5, column 3 (fz_N): text after the closing quote"),
            std::string::npos)
      << error_for(join_lines(lines));
}

TEST(MeasuredCsv, UnknownColumnIsAWarningNotAnError) {
  auto lines = csv_lines(dig());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i] += i == 0 ? ",operator_note" : ",1";
  const MeasuredData data = validate_text(join_lines(lines));
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0].column, 7u);
  EXPECT_EQ(data.warnings[0].column_name, "operator_note");
}

TEST(MeasuredCsv, EmptyCellNamesRowAndColumn) {
  auto lines = csv_lines(dig());
  set_cell(lines, 13, 3, "");
  EXPECT_NE(error_for(join_lines(lines)).find("M.csv row 13, column 3 (fz_N): empty cell"), std::string::npos)
      << error_for(join_lines(lines));
}

TEST(MeasuredCsv, NanCellNamesRowAndColumn) {
  auto lines = csv_lines(dig());
  set_cell(lines, 40, 2, "NaN");
  EXPECT_NE(error_for(join_lines(lines)).find("row 40, column 2 (fx_N): NaN cell"), std::string::npos);
  set_cell(lines, 40, 2, "inf");
  EXPECT_NE(error_for(join_lines(lines)).find("row 40, column 2 (fx_N): infinite value"), std::string::npos);
}

TEST(MeasuredCsv, NonNumericCellNamesRowAndColumn) {
  auto lines = csv_lines(dig());
  set_cell(lines, 7, 4, "0.3m");
  EXPECT_NE(error_for(join_lines(lines)).find("row 7, column 4 (x_m): not a number: '0.3m'"), std::string::npos)
      << error_for(join_lines(lines));
}

TEST(MeasuredCsv, WrongCellCountNamesRow) {
  auto lines = csv_lines(dig());
  lines[20] += ",5";
  EXPECT_NE(error_for(join_lines(lines)).find("row 21: expected 6 cells, found 7"), std::string::npos);
}

TEST(MeasuredCsv, EveryBadCellIsReportedAtOnce) {
  auto lines = csv_lines(dig());
  set_cell(lines, 5, 2, "");
  set_cell(lines, 9, 3, "x");
  set_cell(lines, 11, 6, "nan");
  try {
    validate_text(join_lines(lines));
    FAIL() << "expected a ValidationError";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 3u);
    EXPECT_EQ(e.issues()[1].row, 9u);
    EXPECT_EQ(e.issues()[1].column, 3u);
  }
}

TEST(MeasuredCsv, TimeNotIncreasingNamesRow) {
  auto lines = csv_lines(dig());
  set_cell(lines, 30, 1, "0.2");  // sample 28 (t = 0.28 s) goes back in time
  const std::string message = error_for(join_lines(lines));
  EXPECT_NE(message.find("row 30, column 1 (time_s): time not strictly increasing: 0.2 s after 0.27 s in row 29"),
            std::string::npos)
      << message;
}

TEST(MeasuredCsv, DuplicatedRowNamesBoth) {
  auto lines = csv_lines(dig());
  lines.insert(lines.begin() + 50, lines[49]);  // row 50 repeated as row 51
  const std::string message = error_for(join_lines(lines));
  EXPECT_NE(message.find("row 51: duplicate of row 50"), std::string::npos) << message;
  EXPECT_EQ(message.find("not strictly increasing"), std::string::npos) << "one message per problem";
}

TEST(MeasuredCsv, GapNamesRowAfterIt) {
  auto lines = csv_lines(dig());
  lines.erase(lines.begin() + 100, lines.begin() + 103);  // rows 101-103 lost: 0.04 s step into row 101
  const std::string message = error_for(join_lines(lines));
  EXPECT_NE(message.find("row 101, column 1 (time_s): gap of 0.04 s since row 100"), std::string::npos) << message;
}

TEST(MeasuredCsv, SamplingRateFarFromMetadata) {
  MeasuredMetadata meta = rig_metadata();
  meta.sampling_rate_Hz = 50.0;  // data are at 100 Hz
  const std::string message = error_for(join_lines(csv_lines(dig())), meta);
  EXPECT_NE(message.find("sampling rate 100 Hz"), std::string::npos) << message;
  meta.sampling_rate_Hz = 95.0;  // within 10 %
  EXPECT_EQ(error_for(join_lines(csv_lines(dig())), meta), "");
}

TEST(MeasuredCsv, KilonewtonsWrittenAsNewtons) {
  Record r = dig();
  for (Component c : r.components())
    for (double& f : r.force(c)) f *= 1e-3;
  const std::string message = error_for(join_lines(csv_lines(r)));
  EXPECT_NE(message.find("column 2 (fx_N, fz_N): largest |force| is 0.2 N"), std::string::npos) << message;
  EXPECT_NE(message.find("kN rather than N"), std::string::npos);
}

TEST(MeasuredCsv, KilonewtonHeaderIsConvertedAndNewtonsLabelledKilonewtonAreCaught) {
  Record r = dig();
  for (Component c : r.components())
    for (double& f : r.force(c)) f *= 1e-3;
  auto lines = csv_lines(r);
  set_cell(lines, 1, 2, "fx_kN");
  set_cell(lines, 1, 3, "fz_kN");
  const MeasuredData data = validate_text(join_lines(lines));
  EXPECT_NEAR(data.record.force(Component::horizontal)[800], dig().force(Component::horizontal)[800], 1e-9);
  EXPECT_EQ(data.conversions.size(), 2u);

  auto newtons = csv_lines(dig());
  set_cell(newtons, 1, 2, "fx_kN");
  EXPECT_NE(error_for(join_lines(newtons)).find("column 2 (fx_kN): largest |force| is 200000 N"), std::string::npos)
      << error_for(join_lines(newtons));
}

TEST(MeasuredCsv, MillimetresWrittenAsMetres) {
  Record r = dig();
  for (double& x : r.x_m) x *= 1e3;
  const std::string message = error_for(join_lines(csv_lines(r)));
  EXPECT_NE(message.find("column 4 (x_m): largest |position| is 300 m"), std::string::npos) << message;
  EXPECT_NE(message.find("mm rather than m"), std::string::npos);
}

TEST(MeasuredCsv, RadiansWrittenAsDegrees) {
  Record r = dig();
  for (double& p : r.pitch_deg) p *= std::numbers::pi / 180.0;
  const std::string message = error_for(join_lines(csv_lines(r)));
  EXPECT_NE(message.find("column 6 (pitch_deg): pitch stays within +-2 pi"), std::string::npos) << message;
  // the same numbers declared as radians are accepted and converted
  auto lines = csv_lines(r);
  set_cell(lines, 1, 6, "pitch_rad");
  EXPECT_NEAR(validate_text(join_lines(lines)).record.pitch_deg.back(), 60.0, 1e-9);
}

TEST(MeasuredCsv, SignConventionsAreBroughtToThePapers) {
  MeasuredMetadata meta = rig_metadata();
  meta.vertical_sign = VerticalSign::up;
  Record r = dig();
  for (double& f : r.force(Component::vertical)) f = -f;
  const MeasuredData data = validate_text(join_lines(csv_lines(r)), meta);
  EXPECT_EQ(data.record.force(Component::vertical), dig().force(Component::vertical));
  ASSERT_EQ(data.conversions.size(), 1u);
  EXPECT_NE(data.conversions[0].find("vertical"), std::string::npos);
}

}  // namespace
}  // namespace analysis

namespace analysis {
namespace {

// every issue of a file of millions of bad cells was kept (3.2 GB for 50 MB): the list
// keeps the first kMaxStoredIssues and counts the rest, which the message still reports
TEST(IssueList, KeepsTheFirstIssuesAndCountsTheRest) {
  IssueList issues("M.csv");
  for (std::size_t row = 1; row <= 3 * IssueList::kMaxStoredIssues; ++row) issues.warning(row, 2, "fx_N", "odd");
  EXPECT_FALSE(issues.has_errors());
  issues.error(7, 2, "fx_N", "not a number");
  EXPECT_TRUE(issues.has_errors());
  EXPECT_EQ(issues.issues().size(), IssueList::kMaxStoredIssues / 2 + 1) << "the error is kept";
  try {
    issues.throw_if_errors();
    ADD_FAILURE() << "no error thrown";
  } catch (const ValidationError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("M.csv: invalid data (1 error)", 0), 0u) << message.substr(0, 200);
    EXPECT_NE(message.find("... and " + std::to_string(3 * IssueList::kMaxStoredIssues + 1 - 20) + " more"),
              std::string::npos)
        << message.substr(message.size() - 200);
  }
}

}  // namespace
}  // namespace analysis
