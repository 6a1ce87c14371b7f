#include "scene/csv_writer.h"

#include <stdexcept>

#include "scene/atomic_file.h"
#include "scene/config_range.h"

namespace scene {

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> columns, std::vector<std::string> comments)
    : file_(std::move(file)), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter: no columns");
  for (const std::string& c : comments) {
    text_ += "# ";
    text_ += c;
    text_ += '\n';
  }
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].find_first_of(",\"\n") != std::string::npos)
      throw std::invalid_argument("CsvWriter: column name '" + columns_[i] + "' holds a comma, quote or newline");
    if (i) text_ += ',';
    text_ += columns_[i];
  }
  text_ += '\n';
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvWriter " + file_.string() + ": a row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) text_ += ',';
    text_ += format_number(values[i]);
  }
  text_ += '\n';
  ++rows_;
}

void CsvWriter::save() const { write_file_atomically(file_, text_); }

}  // namespace scene
