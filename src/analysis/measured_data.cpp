#include "analysis/measured_data.h"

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
  const MeasuredMetadata metadata =
      read_measured_metadata(metadata_path.empty() ? metadata_path_for(csv_path) : metadata_path);
  return validate_measured(read_measured_csv(csv_path), metadata, options);
}

}  // namespace analysis
