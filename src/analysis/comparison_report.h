// The report of `bucketdem compare`: DIR/report.md (metrics and significance per
// phase and component, what preprocessing did), DIR/report.json (the same for
// machines) and one PNG per force component (measured vs the simulated band,
// the residual against its tolerance, the phases shaded).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/comparison.h"
#include "scene/json_file.h"

namespace analysis {

struct ComparisonReportInput {
  std::string measured_file;
  std::vector<std::string> run_dirs;
  const AlignedComparison* aligned = nullptr;
  const Comparison* comparison = nullptr;
  SignificanceOptions significance;
};

scene::Json comparison_json(const ComparisonReportInput& input);
std::string comparison_markdown(const ComparisonReportInput& input, const std::vector<std::string>& plot_files);
// one figure per component: top, measured with the band and its centre; bottom,
// measured - centre with +-tau. Returns the file names written (relative to dir).
std::vector<std::string> write_comparison_plots(const ComparisonReportInput& input, const std::filesystem::path& dir);
// report.md, report.json and the plots; returns the files written
std::vector<std::filesystem::path> write_comparison_report(const ComparisonReportInput& input,
                                                           const std::filesystem::path& dir);

// JSON of one metrics table / one comparison row, shared with the diagnosis report
scene::Json metrics_json(const MetricsTable& table);
std::string format_number(double value, int significant = 4);

}  // namespace analysis
