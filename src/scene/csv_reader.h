// The tokenizer every CSV reader of the tool shares (measured records and a run's
// forces.csv, trajectories, render's forces table): RFC 4180 rows of comma-separated
// cells, a cell in double quotes may hold commas, line breaks and doubled quotes ("");
// spaces and tabs around a cell are dropped, CR-LF and LF line ends both end a row, and,
// where the format allows them, lines starting with '#' are comments. What a column
// means, and the message for a bad value, stay with each reader.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace scene {

struct CsvSyntax {
  bool comment_lines = false;  // a line whose first non-blank character is '#' is skipped
};

struct CsvRow {
  std::size_t line = 0;            // 1-based line of the row's first character
  std::vector<std::string> cells;  // quotes removed
  bool blank = false;              // nothing but spaces (cells then holds one empty cell)
  // a row that breaks the syntax: what is wrong, and the 1-based cell where (cells holds what was read)
  std::string error;
  std::size_t error_cell = 0;
};

class CsvReader {
 public:
  explicit CsvReader(std::istream& in, CsvSyntax syntax = {}) : in_(in), syntax_(syntax) {}
  // the next row (comment lines skipped); false at the end of the input
  bool next(CsvRow& row);
  // lines read so far, comments and blank lines included
  std::size_t lines() const { return line_; }

 private:
  bool next_line(std::string& line);

  std::istream& in_;
  CsvSyntax syntax_;
  std::size_t line_ = 0;
};

// a cell as shown in a message: at most 40 characters, so that a huge cell is not echoed whole
std::string csv_cell_shown(std::string_view cell);

}  // namespace scene
