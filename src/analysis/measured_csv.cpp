#include "analysis/measured_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <numbers>
#include <ostream>

#include "scene/atomic_file.h"
#include "scene/csv_reader.h"

namespace analysis {

namespace {

struct UnitChoice {
  const char* unit;
  double to_si;
};

// accepted units per quantity; the first is the SI (storage) unit
const std::array<std::vector<UnitChoice>, kQuantityCount> kUnits = {{
    {{"s", 1.0}, {"ms", 1e-3}},
    {{"N", 1.0}, {"kN", 1e3}},
    {{"N", 1.0}, {"kN", 1e3}},
    {{"N", 1.0}, {"kN", 1e3}},
    {{"m", 1.0}, {"mm", 1e-3}},
    {{"m", 1.0}, {"mm", 1e-3}},
    {{"deg", 1.0}, {"rad", 180.0 / std::numbers::pi}},
}};

constexpr std::array<const char*, kQuantityCount> kNames = {"time", "fx", "fz", "fy", "x", "z", "pitch"};

std::string accepted_units(Quantity q) {
  std::string list;
  for (const UnitChoice& u : kUnits[static_cast<std::size_t>(q)])
    list += (list.empty() ? "" : ", ") + std::string(kNames[static_cast<std::size_t>(q)]) + "_" + u.unit;
  return list;
}

std::optional<Quantity> quantity_from_name(const std::string& name) {
  for (std::size_t q = 0; q < kQuantityCount; ++q)
    if (name == kNames[q]) return static_cast<Quantity>(q);
  return std::nullopt;
}

// Parses the header; returns, per file column, the quantity it holds (or none
// for an ignored extra column).
std::vector<std::optional<Quantity>> parse_header(const std::vector<std::string>& cells, MeasuredCsv& csv,
                                                  IssueList& issues, const CsvReadOptions& options) {
  std::vector<std::optional<Quantity>> layout(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& header = cells[i];
    const std::size_t column = i + 1;
    const std::size_t underscore = header.rfind('_');
    const std::string name = underscore == std::string::npos ? header : header.substr(0, underscore);
    const std::optional<Quantity> q = quantity_from_name(name);
    if (!q) {
      if (std::find(options.known_extra_columns.begin(), options.known_extra_columns.end(), header) !=
          options.known_extra_columns.end())
        continue;
      issues.warning(1, column, header, "unknown column, ignored (known: time, fx, fz, fy, x, z, pitch)");
      continue;
    }
    const std::size_t qi = static_cast<std::size_t>(*q);
    if (underscore == std::string::npos) {
      issues.error(1, column, header, "no unit in the header; expected one of " + accepted_units(*q));
      continue;
    }
    const std::string unit = header.substr(underscore + 1);
    const UnitChoice* choice = nullptr;
    for (const UnitChoice& u : kUnits[qi])
      if (unit == u.unit) choice = &u;
    if (!choice) {
      issues.error(1, column, header, "unsupported unit '" + unit + "'; expected one of " + accepted_units(*q));
      continue;
    }
    if (csv.columns[qi]) {
      issues.error(1, column, header, "duplicate column for '" + name + "' (also column " +
                                          std::to_string(csv.columns[qi]->column) + ")");
      continue;
    }
    csv.columns[qi] = CsvColumn{column, header, unit, choice->to_si};
    layout[i] = q;
  }
  for (std::size_t qi = 0; qi < kQuantityCount; ++qi) {
    const auto q = static_cast<Quantity>(qi);
    const bool trajectory = q == Quantity::x || q == Quantity::z || q == Quantity::pitch;
    const bool required = q != Quantity::fy && (!trajectory || options.require_trajectory);
    if (required && !csv.columns[qi]) issues.error(1, 0, "", "missing column '" + std::string(kNames[qi]) +
                                                                 "' (expected one of " + accepted_units(q) + ")");
  }
  return layout;
}

std::string quoted_cell(const std::string& cell) {
  std::string out(1, '\'');
  out.append(scene::csv_cell_shown(cell)).push_back('\'');
  return out;
}

// a finite number or an explanation of why the cell is not one
std::optional<double> parse_number(const std::string& cell, std::string& why) {
  if (cell.empty()) {
    why = "empty cell";
    return std::nullopt;
  }
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    why = "number out of range: " + quoted_cell(cell);
    return std::nullopt;
  }
  if (ec != std::errc() || ptr != end) {
    why = "not a number: " + quoted_cell(cell);
    return std::nullopt;
  }
  if (std::isnan(value)) {
    why = "NaN cell";
    return std::nullopt;
  }
  if (std::isinf(value)) {
    why = "infinite value: " + quoted_cell(cell);
    return std::nullopt;
  }
  return value;
}

std::vector<double>* series_for(Record& record, Quantity q) {
  switch (q) {
    case Quantity::time: return &record.time_s;
    case Quantity::fx: return &record.force(Component::horizontal);
    case Quantity::fz: return &record.force(Component::vertical);
    case Quantity::fy: return &record.force(Component::lateral);
    case Quantity::x: return &record.x_m;
    case Quantity::z: return &record.z_m;
    case Quantity::pitch: return &record.pitch_deg;
  }
  return nullptr;
}

}  // namespace

std::string_view quantity_name(Quantity q) { return kNames[static_cast<std::size_t>(q)]; }
std::string_view quantity_si_unit(Quantity q) { return kUnits[static_cast<std::size_t>(q)].front().unit; }

MeasuredCsv parse_measured_csv(std::istream& in, const std::string& file_label, const CsvReadOptions& options) {
  MeasuredCsv csv;
  csv.file = file_label;
  IssueList issues(file_label);
  scene::CsvReader reader(in);  // no comment lines in this format (docs/measured-data.md)
  scene::CsvRow row;
  if (!reader.next(row) || row.blank) {
    issues.error(1, 0, "", "no header row (expected e.g. time_s,fx_N,fz_N,x_m,z_m,pitch_deg)");
    issues.throw_if_errors();
  }
  const std::vector<std::string> header = row.cells;
  // a syntax error names the cell by its column's header
  auto syntax_error = [&](const scene::CsvRow& bad) {
    issues.error(bad.line, bad.error_cell, bad.error_cell <= header.size() ? header[bad.error_cell - 1] : "", bad.error);
  };
  if (!row.error.empty()) syntax_error(row);
  const std::vector<std::optional<Quantity>> layout = parse_header(header, csv, issues, options);
  issues.throw_if_errors();  // cells cannot be read against a broken header

  std::size_t blank_row = 0;  // a blank row is only allowed at the end of the file
  while (reader.next(row)) {
    if (row.blank) {
      if (blank_row == 0) blank_row = row.line;
      continue;
    }
    if (blank_row != 0) {
      issues.error(blank_row, 0, "", "empty row");
      blank_row = 0;
    }
    if (!row.error.empty()) {
      syntax_error(row);
      continue;
    }
    const std::vector<std::string>& cells = row.cells;
    if (cells.size() != layout.size()) {
      issues.error(row.line, 0, "", "expected " + std::to_string(layout.size()) + " cells, found " +
                                        std::to_string(cells.size()));
      continue;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!layout[i]) continue;
      const CsvColumn& column = *csv.columns[static_cast<std::size_t>(*layout[i])];
      std::string why;
      const std::optional<double> value = parse_number(cells[i], why);
      if (!value) issues.error(row.line, column.column, column.header, why);
      series_for(csv.record, *layout[i])->push_back(value.value_or(0.0) * column.to_si);
    }
  }
  if (csv.record.size() == 0) issues.error(0, 0, "", "no data rows");
  issues.throw_if_errors();
  csv.warnings = issues.warnings();
  return csv;
}

MeasuredCsv read_measured_csv(const std::filesystem::path& path, const CsvReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw ValidationError({{path.string(), 0, 0, "", "cannot open the file", ValidationIssue::Severity::error}});
  return parse_measured_csv(in, path.string(), options);
}

void write_measured_csv(std::ostream& out, const Record& record) {
  check_consistent(record);
  const bool lateral = record.has(Component::lateral);
  out << "time_s,fx_N,fz_N" << (lateral ? ",fy_N" : "") << (record.has_trajectory() ? ",x_m,z_m,pitch_deg" : "")
      << "\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (std::size_t i = 0; i < record.size(); ++i) {
    out << record.time_s[i] << ',' << record.force(Component::horizontal)[i] << ','
        << record.force(Component::vertical)[i];
    if (lateral) out << ',' << record.force(Component::lateral)[i];
    if (record.has_trajectory()) out << ',' << record.x_m[i] << ',' << record.z_m[i] << ',' << record.pitch_deg[i];
    out << "\n";
  }
}

void write_measured_csv(const std::filesystem::path& path, const Record& record) {
  scene::AtomicFile file(path);
  write_measured_csv(file.stream(), record);
  file.commit();
}

}  // namespace analysis
