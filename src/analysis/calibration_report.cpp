#include "analysis/calibration_report.h"

#include <cmath>
#include <sstream>

#include "analysis/comparison_report.h"
#include "analysis/diagnosis_report.h"

namespace analysis {

namespace {

std::string bound_text(const FittedParameter& f) {
  return f.at_lower ? "at the lower bound" : f.at_upper ? "at the upper bound" : "";
}

// the 95 % interval, clipped to the bounds (the fit never leaves them)
std::pair<double, double> interval(const FittedParameter& f) {
  return {std::max(f.lower, f.value - 1.96 * f.sigma), std::min(f.upper, f.value + 1.96 * f.sigma)};
}

}  // namespace

scene::Json calibration_json(const CalibrationReportInput& in) {
  const Calibration& c = *in.calibration;
  scene::Json params = scene::Json::array();
  for (const FittedParameter& f : c.parameters) {
    scene::Json j = scene::Json::object();
    j["name"] = f.name;
    j["unit"] = f.unit;
    j["value"] = f.value;
    j["sigma"] = f.sigma;
    if (std::isfinite(f.sigma)) {
      const auto [lo, hi] = interval(f);
      j["interval95"] = scene::Json::array({lo, hi});
    }
    j["start"] = f.start;
    j["lower"] = f.lower;
    j["upper"] = f.upper;
    j["at_lower_bound"] = f.at_lower;
    j["at_upper_bound"] = f.at_upper;
    params.push_back(j);
  }
  scene::Json correlation = scene::Json::array();
  for (const std::vector<double>& row : c.correlation) {
    scene::Json r = scene::Json::array();
    for (double v : row) r.push_back(v);
    correlation.push_back(r);
  }
  scene::Json records = scene::Json::array();
  for (std::size_t k = 0; k < c.records.size(); ++k) {
    const RecordFit& r = c.records[k];
    records.push_back(scene::Json{{"measured", k < in.measured_files.size() ? in.measured_files[k] : r.name},
                                  {"scene", k < in.scenes.size() ? in.scenes[k] : ""},
                                  {"samples", static_cast<std::int64_t>(r.samples)},
                                  {"rmse_start_N", scene::Json{{"fx", r.rmse_start_fx_N}, {"fz", r.rmse_start_fz_N}}},
                                  {"rmse_fit_N", scene::Json{{"fx", r.rmse_fit_fx_N}, {"fz", r.rmse_fit_fz_N}}},
                                  {"residual_lag1_autocorrelation", r.rho},
                                  {"effective_samples", r.effective_samples}});
  }
  scene::Json trials = scene::Json::array();
  for (std::size_t k = 0; k < c.trials.size(); ++k) {
    const CalibrationTrial& t = c.trials[k];
    scene::Json values = scene::Json::object();
    for (std::size_t j = 0; j < t.values.size() && j < c.parameters.size(); ++j)
      values[c.parameters[j].name] = t.values[j];
    scene::Json per_record = scene::Json::array();
    for (double v : t.record_objective) per_record.push_back(v);
    trials.push_back(scene::Json{{"trial", static_cast<std::int64_t>(k + 1)},
                                 {"purpose", t.purpose},
                                 {"values", values},
                                 {"objective_N2", t.objective},
                                 {"record_mean_square_N2", per_record},
                                 {"new_runs", t.new_runs},
                                 {"best", k == c.best_trial}});
  }
  scene::Json overrides = scene::Json::array();  // per scene
  for (std::size_t s = 0; s < c.fitted_overrides.size(); ++s) {
    scene::Json list = scene::Json::array();
    for (const std::string& o : c.fitted_overrides[s]) list.push_back(o);
    overrides.push_back(
        scene::Json{{"scene", s < in.simulator_scenes.size() ? in.simulator_scenes[s] : ""}, {"overrides", list}});
  }
  scene::Json notes = scene::Json::array();
  for (const std::string& n : c.notes) notes.push_back(n);
  return scene::Json{
      {"parameters", params},
      {"correlation", correlation},
      {"objective",
       scene::Json{{"definition", "sum over records of the mean squared fx, fz residual on the aligned grid"},
                   {"unit", "N^2"},
                   {"start", c.objective_start},
                   {"fit", c.objective}}},
      {"records", records},
      {"algorithm", c.algorithm},
      {"stop_reason", c.stop_reason},
      {"converged", c.converged},
      {"runs", c.runs},
      {"max_runs", c.max_runs},
      {"uncertainty",
       "sandwich from a Gauss-Newton J^T J of forward finite-difference residuals, "
       "residual variance inflated by n/n_eff (lag-1 autocorrelation)"},
      {"fitted_overrides", overrides},
      {"notes", notes},
      {"trials", trials}};
}

std::string calibration_markdown(const CalibrationReportInput& in) {
  const Calibration& c = *in.calibration;
  std::ostringstream out;
  out << "# Calibration\n\n";
  out << "Fitted " << c.parameters.size() << " parameter(s) to " << c.records.size()
      << " measured record(s) with " << c.algorithm << ": " << c.runs << " simulation run(s) of at most " << c.max_runs
      << ", " << c.trials.size() << " trial(s). Stop: " << c.stop_reason << ".\n\n";
  out << "## Fit\n\n| parameter | value | sigma | 95 % interval | start | bounds | |\n|---|---|---|---|---|---|---|\n";
  for (const FittedParameter& f : c.parameters) {
    const std::string unit = f.unit.empty() ? "" : " " + f.unit;
    out << "| " << f.name << " | " << format_number(f.value, 5) << unit << " | ";
    if (std::isfinite(f.sigma)) {
      const auto [lo, hi] = interval(f);
      out << format_number(f.sigma, 3) << " | [" << format_number(lo, 4) << ", " << format_number(hi, 4) << "]";
    } else {
      out << "- | -";
    }
    out << " | " << format_number(f.start, 4) << " | [" << format_number(f.lower, 4) << ", " << format_number(f.upper, 4)
        << "] | " << bound_text(f) << " |\n";
  }
  if (c.correlation.size() > 1) {
    out << "\nCorrelation of the estimates:\n\n|";
    for (const FittedParameter& f : c.parameters) out << " | " << f.name;
    out << " |\n|---|";
    for (std::size_t j = 0; j < c.parameters.size(); ++j) out << "---|";
    out << "\n";
    for (std::size_t a = 0; a < c.correlation.size(); ++a) {
      out << "| " << c.parameters[a].name;
      for (double v : c.correlation[a]) out << " | " << format_number(v, 3);
      out << " |\n";
    }
  }
  out << "\nUncertainty: sigma from the curvature of the objective at the fit (Gauss-Newton J^T J of "
         "forward finite-difference residuals, one run per parameter), with the residual variance of each "
         "record inflated by n/n_eff for the time-correlation of DEM residuals (docs/analysis.md).\n";
  out << "\n## Records\n\nObjective (sum over records of the mean squared fx, fz residual): "
      << format_number(c.objective_start, 4) << " N^2 at the start, " << format_number(c.objective, 4)
      << " N^2 at the fit.\n\n";
  out << "| record | scene | samples | RMSE fx start -> fit (N) | RMSE fz start -> fit (N) | n_eff |\n"
         "|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < c.records.size(); ++k) {
    const RecordFit& r = c.records[k];
    out << "| " << (k < in.measured_files.size() ? in.measured_files[k] : r.name) << " | "
        << (k < in.scenes.size() ? in.scenes[k] : "") << " | " << r.samples << " | "
        << format_number(r.rmse_start_fx_N, 4) << " -> " << format_number(r.rmse_fit_fx_N, 4) << " | "
        << format_number(r.rmse_start_fz_N, 4) << " -> " << format_number(r.rmse_fit_fz_N, 4) << " | "
        << format_number(r.effective_samples, 3) << " |\n";
  }
  if (!c.notes.empty()) {
    out << "\n## Notes\n\n";
    for (const std::string& n : c.notes) out << "- " << n << "\n";
  }
  out << "\n## Trials\n\n| # | purpose |";
  for (const FittedParameter& f : c.parameters) out << " " << f.name << " |";
  out << " objective (N^2) | new runs |\n|---|---|";
  for (std::size_t j = 0; j < c.parameters.size(); ++j) out << "---|";
  out << "---|---|\n";
  for (std::size_t k = 0; k < c.trials.size(); ++k) {
    const CalibrationTrial& t = c.trials[k];
    out << "| " << k + 1 << (k == c.best_trial ? " (best)" : "") << " | " << t.purpose << " |";
    for (double v : t.values) out << " " << format_number(v, 5) << " |";
    out << " " << format_number(t.objective, 5) << " | " << t.new_runs << " |\n";
  }
  return out.str();
}

std::string calibrated_scene_text(const std::filesystem::path& base_scene, const std::filesystem::path& written_to,
                                  const Calibration& calibration, std::size_t simulator,
                                  const std::vector<std::string>& base_overrides) {
  std::vector<std::string> overrides = base_overrides;  // the fitted values come last and win
  const std::vector<std::string>& fitted = calibration.fitted_overrides.at(simulator);
  overrides.insert(overrides.end(), fitted.begin(), fitted.end());
  std::string text = extended_scene_text(base_scene, written_to, overrides);
  // the first line names diagnose; this file is calibrate's
  text = text.substr(text.find('\n') + 1);
  return "# Written by bucketdem calibrate: the scene extended with the fitted values (" +
         calibration_summary(calibration) + ").\n" + text;
}

}  // namespace analysis
