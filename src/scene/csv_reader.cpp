#include "scene/csv_reader.h"

#include <algorithm>

namespace scene {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

bool CsvReader::next_line(std::string& line) {
  if (!std::getline(in_, line)) return false;
  ++line_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool CsvReader::next(CsvRow& row) {
  std::string line;
  do {
    if (!next_line(line)) return false;
  } while (syntax_.comment_lines && trimmed(line).starts_with('#'));
  row.line = line_;
  row.cells.assign(1, std::string());
  row.error.clear();
  row.error_cell = 0;
  row.blank = trimmed(line).empty();
  if (row.blank) return true;
  auto fail = [&](const char* message) {
    if (row.error.empty()) {
      row.error = message;
      row.error_cell = row.cells.size();
    }
  };
  std::size_t i = 0;
  while (true) {
    std::string& cell = row.cells.back();
    while (i < line.size() && is_space(line[i])) ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {  // inside the quotes: up to a quote that is not doubled, across line ends
        const std::size_t quote = line.find('"', i);
        if (quote == std::string::npos) {
          cell.append(line, i);
          if (!next_line(line)) {
            fail("a quoted cell is not closed (a \" is missing)");
            return true;
          }
          cell += '\n';
          i = 0;
          continue;
        }
        cell.append(line, i, quote - i);
        i = quote + 1;
        if (i < line.size() && line[i] == '"') {
          cell += '"';
          ++i;
          continue;
        }
        break;
      }
      while (i < line.size() && is_space(line[i])) ++i;
      if (i < line.size() && line[i] != ',') fail("text after the closing quote of a quoted cell");
    } else {
      const std::size_t comma = std::min(line.find(',', i), line.size());
      cell.assign(trimmed(std::string_view(line).substr(i, comma - i)));
      i = comma;
    }
    const std::size_t comma = line.find(',', i);
    if (comma == std::string::npos) return true;
    i = comma + 1;
    row.cells.emplace_back();
  }
}

std::string csv_cell_shown(std::string_view cell) {
  constexpr std::size_t kShown = 40;
  if (cell.size() <= kShown) return std::string(cell);
  return std::string(cell.substr(0, kShown)) + "... (" + std::to_string(cell.size()) + " characters)";
}

}  // namespace scene
