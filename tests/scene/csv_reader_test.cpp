#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "scene/csv_reader.h"

namespace {

std::vector<scene::CsvRow> rows_of(const std::string& text, scene::CsvSyntax syntax = {}) {
  std::istringstream in(text);
  scene::CsvReader reader(in, syntax);
  std::vector<scene::CsvRow> rows;
  for (scene::CsvRow row; reader.next(row);) rows.push_back(row);
  return rows;
}

TEST(CsvReader, SplitsTrimsAndUnquotesCells) {
  const auto rows = rows_of("time_s, x_m ,z_m\r\n\"1,5\",\"say \"\"hi\"\"\" , 2\n\n");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].cells, (std::vector<std::string>{"time_s", "x_m", "z_m"}));
  EXPECT_EQ(rows[1].cells, (std::vector<std::string>{"1,5", "say \"hi\"", "2"}));
  EXPECT_EQ(rows[1].line, 2u);
  EXPECT_TRUE(rows[1].error.empty());
  EXPECT_TRUE(rows[2].blank);
  EXPECT_EQ(rows[2].line, 3u);
  // a trailing comma is one more, empty, cell
  EXPECT_EQ(rows_of("a,b,\n")[0].cells, (std::vector<std::string>{"a", "b", ""}));
}

TEST(CsvReader, AQuotedCellMaySpanLines) {
  const auto rows = rows_of("a,\"two\nlines\"\nb,c\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].cells[1], "two\nlines");
  EXPECT_EQ(rows[1].line, 3u);
}

TEST(CsvReader, SkipsCommentLinesOnlyWhereTheFormatHasThem) {
  const std::string text = "# a comment\n  # another\ntime_s\n";
  const auto with = rows_of(text, {.comment_lines = true});
  ASSERT_EQ(with.size(), 1u);
  EXPECT_EQ(with[0].line, 3u);
  EXPECT_EQ(rows_of(text).size(), 3u);
}

TEST(CsvReader, ReportsBrokenQuotesByLineAndCell) {
  const auto unclosed = rows_of("a,b\n1,\"2\n3,4\n");
  ASSERT_EQ(unclosed.size(), 2u);
  EXPECT_EQ(unclosed[1].line, 2u);
  EXPECT_EQ(unclosed[1].error_cell, 2u);
  EXPECT_NE(unclosed[1].error.find("not closed"), std::string::npos);
  const auto junk = rows_of("\"1\"x,2\n");
  ASSERT_EQ(junk.size(), 1u);
  EXPECT_EQ(junk[0].error_cell, 1u);
  EXPECT_NE(junk[0].error.find("after the closing quote"), std::string::npos);
  EXPECT_EQ(junk[0].cells.size(), 2u);
}

TEST(CsvReader, ShowsAtMostFortyCharactersOfACell) {
  EXPECT_EQ(scene::csv_cell_shown("1.5"), "1.5");
  EXPECT_EQ(scene::csv_cell_shown(std::string(100, 'x')), std::string(40, 'x') + "... (100 characters)");
}

}  // namespace
