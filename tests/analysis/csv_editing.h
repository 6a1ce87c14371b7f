// Text surgery on CSV files for validation tests: write a good record, then
// break exactly one cell, row or header and check the message names it.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"

namespace analysis::testing {

inline std::vector<std::string> csv_lines(const Record& record) {
  std::ostringstream out;
  write_measured_csv(out, record);
  std::vector<std::string> lines;
  std::istringstream in(out.str());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

inline std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

inline std::string join_commas(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line;
}

// replaces the cell at spreadsheet row `row` (1 = header), 1-based column
inline void set_cell(std::vector<std::string>& lines, std::size_t row, std::size_t column, const std::string& text) {
  std::vector<std::string> cells = split_commas(lines[row - 1]);
  cells[column - 1] = text;
  lines[row - 1] = join_commas(cells);
}

inline void remove_column(std::vector<std::string>& lines, std::size_t column) {
  for (std::string& line : lines) {
    std::vector<std::string> cells = split_commas(line);
    cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(column - 1));
    line = join_commas(cells);
  }
}

inline MeasuredMetadata rig_metadata() {
  MeasuredMetadata meta;
  meta.pile_height_m = 0.31;
  meta.initial_elevation_m = 0.04;
  meta.gravel = "angular";
  meta.sampling_rate_Hz = 100.0;
  meta.slope_angle_deg = 31.0;
  meta.bulk_unit_weight_kN_m3 = 14.0;
  meta.synthetic = true;
  return meta;
}

}  // namespace analysis::testing
