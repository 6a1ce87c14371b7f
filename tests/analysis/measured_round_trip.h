// A synthesized measurement through the files a lab would hand over (CSV and metadata written,
// then loaded with their validation), as the diagnosis and campaign tests read them.
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

#include "analysis/measured_csv.h"
#include "analysis/measured_data.h"
#include "analysis/synthesis.h"

namespace analysis::testing {

// `tag` keeps concurrent tests' folders apart
inline MeasuredData through_files(const Record& record, const MeasuredMetadata& metadata, const std::string& tag) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bucketdem-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_measured_csv(dir / "m.csv", record);
  write_measured_metadata(dir / "m.meta.yaml", metadata);
  MeasuredData data = load_measured(dir / "m.csv");
  std::filesystem::remove_all(dir);
  return data;
}

}  // namespace analysis::testing
