// What `bucketdem diagnose` and `bucketdem diagnose-campaign` prepare for one record (or series
// of records of one dig): the measurements, the baseline runs aligned with them, and the
// diagnosis input: the band, the probe and confirmation piles, and the re-simulations of the
// scene (in this process or through an executor), each run in RUNS_DIR/run-HASH.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/diagnosis.h"
#include "analysis/measured_data.h"
#include "app/executor_options.h"

namespace app {

struct DiagnosisSetup {
  std::vector<std::string> measured, runs;  // files and run directories
  std::string scene;                        // empty: no re-simulation (physical candidates skipped)
  std::filesystem::path runs_dir;           // the re-simulations
  std::string cache = "output/cache";
  int threads = 0;
  long long probe_piles = 3, confirm_piles = 3;
  std::vector<std::string> candidates;
  ExecutorOptions run_on;
};

// Owns what the input points into: not copied or moved once made.
struct PreparedDiagnosis {
  std::vector<analysis::MeasuredData> series;
  analysis::AlignedComparison aligned;
  analysis::DiagnosisInput input;
  PreparedDiagnosis() = default;
  PreparedDiagnosis(const PreparedDiagnosis&) = delete;
  PreparedDiagnosis& operator=(const PreparedDiagnosis&) = delete;
};

// "a,b,c" as catalogue names; an unknown one is a usage error (exit 2) naming --candidates
std::vector<std::string> split_candidates(const std::string& text);

// Throws scene::InputError for a file that cannot be read (naming it, its row and column).
std::unique_ptr<PreparedDiagnosis> prepare_diagnosis(const DiagnosisSetup& setup);

}  // namespace app
