// Reading and writing the measured-data CSV (docs/measured-data.md).
//
// The header names each column as <quantity>_<unit>: time_s, fx_N, fz_N, fy_N
// (optional), x_m, z_m, pitch_deg. A few other units of the same quantity are
// accepted and converted to SI on reading (ms, kN, mm, rad); anything else is
// an error, as is any cell that is empty, NaN/inf or not a number.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "analysis/record.h"
#include "analysis/validation_error.h"

namespace analysis {

enum class Quantity { time = 0, fx, fz, fy, x, z, pitch };
inline constexpr std::size_t kQuantityCount = 7;

// the header name of a quantity without its unit: time, fx, ...
std::string_view quantity_name(Quantity q);
// the SI (storage) unit of a quantity: s, N, m, deg
std::string_view quantity_si_unit(Quantity q);

struct CsvColumn {
  std::size_t column = 0;  // 1-based
  std::string header;      // e.g. "fz_kN"
  std::string unit;        // as declared, e.g. "kN"
  double to_si = 1.0;      // factor applied on reading
};

struct MeasuredCsv {
  Record record;                                             // SI units, file's signs
  std::array<std::optional<CsvColumn>, kQuantityCount> columns;  // indexed by Quantity
  std::vector<ValidationIssue> warnings;                     // e.g. ignored extra columns
  std::string file;                                          // label used in messages

  const std::optional<CsvColumn>& column(Quantity q) const { return columns[static_cast<std::size_t>(q)]; }
};

struct CsvReadOptions {
  // the bucket trajectory (x, z, pitch) must be present: true for measured data;
  // a force-only record (e.g. a simulation's forces) may leave it out
  bool require_trajectory = true;
  // extra columns this reader knows and skips without a warning (by full header,
  // e.g. "payload_kg": a simulation's forces.csv carries these, docs/run-output.md)
  std::vector<std::string> known_extra_columns;
};

// Parses the CSV text: header, units, every cell. Throws ValidationError listing
// each bad cell by row and column. Checks across rows (time order, gaps, units
// that look wrong) are in record_checks.h.
MeasuredCsv parse_measured_csv(std::istream& in, const std::string& file_label, const CsvReadOptions& options = {});
MeasuredCsv read_measured_csv(const std::filesystem::path& path, const CsvReadOptions& options = {});

// Writes time_s, fx_N, fz_N, [fy_N,] [x_m, z_m, pitch_deg] with full precision.
void write_measured_csv(std::ostream& out, const Record& record);
// atomically (temp file, then rename)
void write_measured_csv(const std::filesystem::path& path, const Record& record);

}  // namespace analysis
