// CSV tables for recorders (forces.csv, ...): a header row whose column names carry
// their units (time_s, fx_N, ...), optional '#' comment lines above it, numbers in the
// shortest text that reads back exactly. The table is kept in memory and written whole
// and atomically by save(): call it periodically and at the end, and a crash leaves the
// last saved table, never half a row.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace scene {

class CsvWriter {
 public:
  // columns: names with a unit suffix, e.g. "time_s", "fz_N"; comments: lines above the header
  CsvWriter(std::filesystem::path file, std::vector<std::string> columns, std::vector<std::string> comments = {});

  // one value per column; throws std::invalid_argument otherwise
  void row(std::span<const double> values);
  void row(std::initializer_list<double> values) { row(std::span<const double>(values.begin(), values.size())); }

  // Writes everything so far (atomically). Throws OutputError.
  void save() const;

  size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& text() const { return text_; }

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::string text_;
  size_t rows_ = 0;
};

}  // namespace scene
