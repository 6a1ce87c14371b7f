#include "scene/csv_trajectory.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scene/csv_reader.h"
#include "scene/input_error.h"

namespace scene {
namespace {

constexpr std::array<std::string_view, 4> kColumns{"time_s", "x_m", "z_m", "pitch_deg"};

std::string double_quoted(std::string_view cell) {
  std::string out(1, '"');
  out.append(csv_cell_shown(cell)).push_back('"');
  return out;
}

// "file:row:column: name: message"
[[noreturn]] void fail(const std::string& file, size_t row, size_t column, const std::string& message) {
  std::string out = file;
  out += ':';
  out += std::to_string(row);
  if (column > 0) {
    out += ':';
    out += std::to_string(column);
    out += ": ";
    out += kColumns[column - 1];
  }
  out += ": ";
  out += message;
  throw InputError(out);
}

}  // namespace

CsvTrajectory CsvTrajectory::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the trajectory file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

CsvTrajectory CsvTrajectory::parse(std::string_view text, const std::string& file_label) {
  std::istringstream in{std::string(text)};
  CsvReader reader(in, {.comment_lines = true});
  std::vector<Knot> knots;
  bool header_seen = false;
  for (CsvRow row; reader.next(row);) {
    if (row.blank) continue;
    if (!row.error.empty()) fail(file_label, row.line, row.error_cell <= kColumns.size() ? row.error_cell : 0, row.error);
    const std::vector<std::string>& fields = row.cells;
    if (!header_seen) {
      const bool header_ok = fields.size() == kColumns.size() && std::equal(fields.begin(), fields.end(), kColumns.begin());
      if (!header_ok) fail(file_label, row.line, 0, "expected the header row time_s,x_m,z_m,pitch_deg");
      header_seen = true;
      continue;
    }
    if (fields.size() != kColumns.size())
      fail(file_label, row.line, 0,
           "expected 4 values (time_s,x_m,z_m,pitch_deg), got " + std::to_string(fields.size()));
    std::array<double, 4> v{};
    for (size_t c = 0; c < fields.size(); ++c) {
      const auto parsed = std::from_chars(fields[c].data(), fields[c].data() + fields[c].size(), v[c]);
      if (fields[c].empty() || parsed.ec != std::errc() || parsed.ptr != fields[c].data() + fields[c].size() ||
          !std::isfinite(v[c]))
        fail(file_label, row.line, c + 1, "expected a number, got " + double_quoted(fields[c]));
    }
    if (v[2] < 0.0)
      fail(file_label, row.line, 3,
           "the cutting edge at z = " + csv_cell_shown(fields[2]) + " m would lie below the bin's floor (z = 0)");
    if (!knots.empty() && !(v[0] > knots.back().time_s))
      fail(file_label, row.line, 1,
           "times must increase: " + csv_cell_shown(fields[0]) + " follows " + std::to_string(knots.back().time_s));
    knots.push_back({v[0], PlanarPose{v[1], v[2], v[3] * std::numbers::pi / 180.0}});
  }
  if (!header_seen) fail(file_label, 1, 0, "empty file: expected the header row time_s,x_m,z_m,pitch_deg");
  if (knots.empty()) fail(file_label, reader.lines(), 0, "no data rows after the header");
  return CsvTrajectory(std::move(knots));
}

size_t CsvTrajectory::segment_of(double time_s) const {
  // first knot after time_s, minus one
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), time_s,
                                      [](double t, const Knot& k) { return t < k.time_s; });
  return static_cast<size_t>(after - knots_.begin()) - 1;
}

PlanarPose CsvTrajectory::pose_at(double time_s) const {
  if (time_s <= start_time_s()) return knots_.front().pose;
  if (time_s >= end_time_s()) return knots_.back().pose;
  const size_t i = segment_of(time_s);
  const Knot& a = knots_[i];
  const Knot& b = knots_[i + 1];
  const double s = (time_s - a.time_s) / (b.time_s - a.time_s);
  auto lerp = [s](double p, double q) { return p + s * (q - p); };
  return {lerp(a.pose.x_m, b.pose.x_m), lerp(a.pose.z_m, b.pose.z_m), lerp(a.pose.pitch_rad, b.pose.pitch_rad)};
}

PlanarVelocity CsvTrajectory::velocity_at(double time_s) const {
  if (time_s < start_time_s() || time_s >= end_time_s()) return {};
  const size_t i = segment_of(time_s);
  const Knot& a = knots_[i];
  const Knot& b = knots_[i + 1];
  const double dt_s = b.time_s - a.time_s;
  return {(b.pose.x_m - a.pose.x_m) / dt_s, (b.pose.z_m - a.pose.z_m) / dt_s,
          (b.pose.pitch_rad - a.pose.pitch_rad) / dt_s};
}

}  // namespace scene
