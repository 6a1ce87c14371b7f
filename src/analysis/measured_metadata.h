// The metadata file beside a measured CSV: what pile, which gravel, how it was
// sampled and which way the forces point. Format: docs/measured-data.md.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace analysis {

// which way a positive horizontal force points, relative to the bucket's push
enum class HorizontalSign { against_motion, along_motion };
// which way a positive vertical force points
enum class VerticalSign { down, up };

struct MeasuredMetadata {
  double pile_height_m = 0.0;          // H
  double initial_elevation_m = 0.0;    // h, of the bucket tip above the floor
  std::string gravel;                  // label, e.g. "angular", "sub-rounded"
  double sampling_rate_Hz = 0.0;       // nominal
  HorizontalSign horizontal_sign = HorizontalSign::against_motion;  // paper: against_motion
  VerticalSign vertical_sign = VerticalSign::down;                  // paper: down
  std::string lateral_sign;            // free text; not converted
  std::optional<double> slope_angle_deg;         // measured pile slope, when known
  std::optional<double> bulk_unit_weight_kN_m3;  // measured, when known
  std::string series;                  // optional label, e.g. "9A"
  std::string notes;
  bool synthetic = false;              // made by `bucketdem synthesize`, not by a rig
};

// Reads and validates a metadata file: required keys present, values in range,
// unknown keys rejected (a misspelt optional key would otherwise be silently
// lost). Throws ValidationError naming the file and the line (as "row").
MeasuredMetadata read_measured_metadata(const std::filesystem::path& path);
// same, from text; `file_label` names it in messages
MeasuredMetadata parse_measured_metadata(const std::string& yaml_text, const std::string& file_label);

void write_measured_metadata(std::ostream& out, const MeasuredMetadata& metadata);
// atomically (temp file, then rename)
void write_measured_metadata(const std::filesystem::path& path, const MeasuredMetadata& metadata);

// the conventional metadata path beside a CSV: M.csv -> M.meta.yaml
std::filesystem::path metadata_path_for(const std::filesystem::path& csv_path);

}  // namespace analysis
