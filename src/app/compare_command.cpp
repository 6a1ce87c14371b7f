// bucketdem compare: a measured record against replicate simulation runs, with
// the runs' scatter as a band; writes DIR/report.md, DIR/report.json and plots.
#include <cstdio>
#include <filesystem>
#include <string>

#include "analysis/aligned_comparison.h"
#include "analysis/comparison_report.h"
#include "analysis/measured_data.h"
#include "app/analysis_command_support.h"
#include "app/commands.h"
#include "app/cli.h"
#include "render/font.h"
#include "render/png_io.h"
#include "scene/json_file.h"
#include "scene/atomic_file.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Compares a measured load-cell record with simulation runs of the same dig. The
measurement is validated (docs/measured-data.md) and preprocessed (spikes removed,
time 0 at first contact, resampled onto the runs' 100 Hz times); replicate runs
with different pile seeds give the simulation's scatter band (a prediction band for one
more pile: mean +- t x sqrt(1 + 1/n) x std, as wide as +-2 sigma of a Gaussian, i.e.
5.2 std for 3 runs, 2.9 for 6; use 5 or more, or nothing small will stand out). Per phase (approach,
penetration, rotate and lift, separated) and force component: RMSE, bias, peak
ratio, peak timing, the final vertical force (payload), and whether the difference
stands out of the band and the measurement noise.
)";

constexpr const char* kFooter = R"(Exit codes: 0 report written (a discrepancy is a result, see its verdict), 2 bad
command line, 3 bad input file (the message names the file, row and column).
)";

struct CompareCommandLine {
  std::vector<std::string> measured, runs;
  std::string out;
  bool json = false;
};

void add_options(CLI::App& app, CompareCommandLine& c) {
  app.add_option("RUN_DIR", c.runs, "`bucketdem run` output directories (forces.csv, run.json)")
      ->required()
      ->type_name("");
  add_repeatable(app, "--measured", c.measured, "M.csv",
                 "the measured record; its metadata M.meta.yaml beside it. Given more than once: a series of "
                 "records of the same dig, each on its own pile, compared as their mean (records 2.. on the first "
                 "one's clock by the path), with the band of a mean of that many piles (docs/analysis.md)")
      ->required();
  add_text(app, "--out", c.out, "DIR",
           "where report.md, report.json and force_fx.png, force_fz.png, ... go (default output/compare/<name of "
           "M>)");
  add_flag(app, "--json", c.json, "print report.json on stdout instead of the summary");
}

void print_summary(const analysis::Comparison& comparison, const std::string& measured_text, std::size_t runs,
                   const std::filesystem::path& out_dir) {
  std::printf("compare: %s against %zu run(s): %s\n", measured_text.c_str(), runs,
              comparison.any_significant ? "differences beyond the scatter and the noise"
                                         : "no significant discrepancy");
  for (const analysis::ComponentComparison& c : comparison.components)
    if (c.significant)
      std::printf("  %s, %s: mean measured - simulated %.3g N against a tolerance of %.3g N (phase mean: %.3g N), "
                  "%.0f%% of samples outside (%s)\n",
                  c.phase ? std::string(analysis::phase_name(*c.phase)).c_str() : "whole record",
                  std::string(analysis::component_name(c.component)).c_str(), c.mean_residual_N,
                  c.mean_tolerance_N, c.phase_mean_tolerance_N, 100.0 * c.outside_fraction, c.reason.c_str());
  std::printf("  report: %s\n", (out_dir / "report.md").string().c_str());
}

}  // namespace

int compare_command(const Args& args) {
  CompareCommandLine c;
  CLI::App app(kDescription, "bucketdem compare");
  set_up_command(app, kFooter);
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  const std::filesystem::path out_dir = out_dir_or_default(c.out, "compare", c.measured.front());
  std::vector<analysis::MeasuredData> series;
  for (const std::string& m : c.measured) series.push_back(analysis::load_measured(m));
  const std::string measured_text = joined(c.measured);
  std::vector<analysis::Record> records;
  for (const std::string& r : c.runs) records.push_back(analysis::load_run(r).record);
  const analysis::AlignedComparison aligned = analysis::align_for_comparison(series, records);
  analysis::ComparisonReportInput input;
  input.measured_file = measured_text;
  input.run_dirs = c.runs;
  input.aligned = &aligned;
  const analysis::Comparison comparison =
      analysis::compare(aligned.measured, aligned.band, aligned.phases, aligned.noise_sigma_N, input.significance,
                        aligned.measured_series);
  input.comparison = &comparison;
  analysis::write_comparison_report(input, out_dir);
  if (c.json)
    std::printf("%s\n", scene::json_text(analysis::comparison_json(input)).c_str());
  else
    print_summary(comparison, measured_text, c.runs.size(), out_dir);
  return kExitOk;
}

}  // namespace app
