#include "analysis/record_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace analysis {

namespace {

// data sample i sits on spreadsheet row i + 2 (row 1 is the header)
std::size_t row_of(std::size_t sample) { return sample + 2; }

std::string format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

const std::vector<double>& series(const Record& r, Quantity q) {
  switch (q) {
    case Quantity::time: return r.time_s;
    case Quantity::fx: return r.force(Component::horizontal);
    case Quantity::fz: return r.force(Component::vertical);
    case Quantity::fy: return r.force(Component::lateral);
    case Quantity::x: return r.x_m;
    case Quantity::z: return r.z_m;
    case Quantity::pitch: return r.pitch_deg;
  }
  return r.time_s;
}

bool same_row(const MeasuredCsv& csv, std::size_t a, std::size_t b) {
  for (std::size_t q = 0; q < kQuantityCount; ++q)
    if (csv.columns[q] && series(csv.record, static_cast<Quantity>(q))[a] != series(csv.record, static_cast<Quantity>(q))[b])
      return false;
  return true;
}

void check_time_order(const MeasuredCsv& csv, IssueList& issues) {
  const CsvColumn& column = *csv.column(Quantity::time);
  const std::vector<double>& t = csv.record.time_s;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (same_row(csv, i, i - 1))
      issues.error(row_of(i), 0, "", "duplicate of row " + std::to_string(row_of(i - 1)));
    else if (!(t[i] > t[i - 1]))
      issues.error(row_of(i), column.column, column.header,
                   "time not strictly increasing: " + format(t[i]) + " s after " + format(t[i - 1]) + " s in row " +
                       std::to_string(row_of(i - 1)));
  }
}

void check_sampling(const MeasuredCsv& csv, const MeasuredMetadata* metadata, IssueList& issues,
                    const RecordCheckOptions& options) {
  const std::vector<double>& t = csv.record.time_s;
  if (t.size() < 3) {
    issues.error(0, 0, "", "too few samples (" + std::to_string(t.size()) + ") to check the sampling");
    return;
  }
  const CsvColumn& column = *csv.column(Quantity::time);
  const double median_step_s = median_time_step_s(csv.record);
  double nominal_step_s = median_step_s;
  if (metadata && metadata->sampling_rate_Hz > 0.0) {
    nominal_step_s = 1.0 / metadata->sampling_rate_Hz;
    const double rate_Hz = 1.0 / median_step_s;
    if (std::abs(rate_Hz - metadata->sampling_rate_Hz) > options.sampling_rate_tolerance * metadata->sampling_rate_Hz)
      issues.error(0, column.column, column.header,
                   "sampling rate " + format(rate_Hz) + " Hz (from the median time step) differs by more than " +
                       format(100.0 * options.sampling_rate_tolerance) + "% from the metadata's " +
                       format(metadata->sampling_rate_Hz) + " Hz");
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step_s = t[i] - t[i - 1];
    if (step_s > options.gap_factor * nominal_step_s)
      issues.error(row_of(i), column.column, column.header,
                   "gap of " + format(step_s) + " s since row " + std::to_string(row_of(i - 1)) + " (nominal step " +
                       format(nominal_step_s) + " s)");
  }
}

double largest_magnitude(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, std::abs(v));
  return largest;
}

void check_force_units(const MeasuredCsv& csv, IssueList& issues, const RecordCheckOptions& options) {
  for (Quantity q : {Quantity::fx, Quantity::fz, Quantity::fy}) {
    if (!csv.column(q)) continue;
    const CsvColumn& column = *csv.column(q);
    const double largest_N = largest_magnitude(series(csv.record, q));
    if (largest_N > options.max_plausible_force_N)
      issues.error(0, column.column, column.header,
                   "largest |force| is " + format(largest_N) + " N, beyond the " +
                       format(options.max_plausible_force_N) + " N a 1/12-scale bucket sees" +
                       (column.unit == "kN" ? "; are the values in N rather than kN?" : "; check the unit"));
  }
  // a dig loads the horizontal or the vertical cell; both tiny means the wrong unit
  const auto& fx = *csv.column(Quantity::fx);
  const auto& fz = *csv.column(Quantity::fz);
  const double peak_N = std::max(largest_magnitude(csv.record.force(Component::horizontal)),
                                 largest_magnitude(csv.record.force(Component::vertical)));
  if (peak_N < options.min_plausible_peak_force_N)
    issues.error(0, fx.column, fx.header + ", " + fz.header,
                 "largest |force| is " + format(peak_N) + " N, far below the tens to hundreds of N of a dig" +
                     (fx.unit == "N" ? "; are the values in kN rather than N?" : "; check the unit"));
}

void check_position_units(const MeasuredCsv& csv, IssueList& issues, const RecordCheckOptions& options) {
  for (Quantity q : {Quantity::x, Quantity::z}) {
    if (!csv.column(q)) continue;
    const CsvColumn& column = *csv.column(q);
    const std::vector<double>& p = series(csv.record, q);
    const double largest_m = largest_magnitude(p);
    if (largest_m > options.max_plausible_position_m)
      issues.error(0, column.column, column.header,
                   "largest |position| is " + format(largest_m) + " m, beyond the " +
                       format(options.max_plausible_position_m) + " m of a soil bin" +
                       (column.unit == "m" ? "; are the values in mm rather than m?" : "; check the unit"));
    const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
    if (column.unit == "mm" && *hi - *lo < options.min_plausible_motion_m)
      issues.error(0, column.column, column.header,
                   "the bucket moves only " + format(1e3 * (*hi - *lo)) +
                       " mm; are the values in m rather than mm?");
  }
}

void check_pitch_units(const MeasuredCsv& csv, IssueList& issues, const RecordCheckOptions& options) {
  if (!options.check_pitch_units || !csv.column(Quantity::pitch)) return;
  const CsvColumn& column = *csv.column(Quantity::pitch);
  const std::vector<double>& pitch_deg = csv.record.pitch_deg;
  const double two_pi = 2.0 * std::numbers::pi;
  const auto [lo, hi] = std::minmax_element(pitch_deg.begin(), pitch_deg.end());
  if (column.unit == "deg") {
    const double largest = largest_magnitude(pitch_deg);
    if (largest <= two_pi && *hi - *lo >= options.min_radian_like_pitch_range)
      issues.error(0, column.column, column.header,
                   "pitch stays within +-2 pi (" + format(*lo) + " to " + format(*hi) +
                       ") while it changes: the values look like radians, not degrees");
  } else {
    // stored in degrees; the file's values are radians
    const double largest_file_value = largest_magnitude(pitch_deg) / column.to_si;
    if (largest_file_value > two_pi)
      issues.error(0, column.column, column.header,
                   "pitch reaches " + format(largest_file_value) + " rad, beyond 2 pi: the values look like degrees");
  }
}

}  // namespace

void check_measured_record(const MeasuredCsv& csv, const MeasuredMetadata* metadata, IssueList& issues,
                           const RecordCheckOptions& options) {
  check_time_order(csv, issues);
  check_sampling(csv, metadata, issues, options);
  check_force_units(csv, issues, options);
  check_position_units(csv, issues, options);
  check_pitch_units(csv, issues, options);
}

}  // namespace analysis
