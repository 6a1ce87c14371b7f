#include "analysis/measured_data.h"

#include <stdexcept>

namespace analysis {

MeasuredData validate_measured(MeasuredCsv csv, const MeasuredMetadata& metadata, const RecordCheckOptions& options) {
  IssueList issues(csv.file);
  for (const ValidationIssue& w : csv.warnings) issues.warning(w.row, w.column, w.column_name, w.message);
  check_measured_record(csv, &metadata, issues, options);
  issues.throw_if_errors();

  MeasuredData data;
  data.metadata = metadata;
  data.warnings = issues.warnings();
  for (const std::optional<CsvColumn>& column : csv.columns)
    if (column && column->to_si != 1.0)
      data.conversions.push_back(column->header + ": " + column->unit + " converted to SI");
  // bring the forces to the paper's convention, so every later step has one meaning of sign
  if (metadata.horizontal_sign == HorizontalSign::along_motion) {
    for (double& f : csv.record.force(Component::horizontal)) f = -f;
    data.conversions.push_back("horizontal force negated (file: positive along the motion)");
  }
  if (metadata.vertical_sign == VerticalSign::up) {
    for (double& f : csv.record.force(Component::vertical)) f = -f;
    data.conversions.push_back("vertical force negated (file: positive up)");
  }
  data.record = std::move(csv.record);
  return data;
}

MeasuredData load_measured(const std::filesystem::path& csv_path, const std::filesystem::path& metadata_path,
                           const RecordCheckOptions& options) {
  // a missing record is named as such, not as its missing metadata
  if (!std::filesystem::exists(csv_path)) (void)read_measured_csv(csv_path);
  const MeasuredMetadata metadata =
      read_measured_metadata(metadata_path.empty() ? metadata_path_for(csv_path) : metadata_path);
  return validate_measured(read_measured_csv(csv_path), metadata, options);
}

MeasuredMetadata series_metadata(std::span<const MeasuredData> series) {
  if (series.empty()) throw std::invalid_argument("measured series: no records");
  MeasuredMetadata out = series.front().metadata;
  auto mean = [&](std::optional<double> MeasuredMetadata::*field) -> std::optional<double> {
    double sum = 0.0;
    for (const MeasuredData& m : series) {
      if (!(m.metadata.*field)) return std::nullopt;
      sum += *(m.metadata.*field);
    }
    return sum / static_cast<double>(series.size());
  };
  out.bulk_unit_weight_kN_m3 = mean(&MeasuredMetadata::bulk_unit_weight_kN_m3);
  out.slope_angle_deg = mean(&MeasuredMetadata::slope_angle_deg);
  return out;
}

}  // namespace analysis
