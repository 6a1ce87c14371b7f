// The entry point for measured data: CSV + metadata, parsed, checked and
// brought to the paper's sign convention. Nothing downstream sees a record that
// has not passed through here (or through validate_measured for in-memory data).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"
#include "analysis/record.h"
#include "analysis/record_checks.h"
#include "analysis/validation_error.h"

namespace analysis {

struct MeasuredData {
  Record record;  // SI units; horizontal positive against the push, vertical positive down
  MeasuredMetadata metadata;
  std::vector<ValidationIssue> warnings;
  std::vector<std::string> conversions;  // e.g. "fz_kN: kN -> N", "vertical force sign flipped (file: up)"
};

// Checks a parsed CSV against its metadata and converts signs. Throws
// ValidationError with every problem found.
MeasuredData validate_measured(MeasuredCsv csv, const MeasuredMetadata& metadata,
                               const RecordCheckOptions& options = {});

// Reads M.csv and its metadata (default: metadata_path_for(csv_path)).
MeasuredData load_measured(const std::filesystem::path& csv_path, const std::filesystem::path& metadata_path = {},
                           const RecordCheckOptions& options = {});

// The metadata of a series of records of one dig (each on its own pile): the first
// record's, with the mean of the measured pile figures (slope, bulk unit weight), each only
// when every record has it (a mean of some of the piles is not the mean of the piles dug).
// Throws std::invalid_argument for an empty series.
MeasuredMetadata series_metadata(std::span<const MeasuredData> series);

}  // namespace analysis
