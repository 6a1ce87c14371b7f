#include "analysis/calibration_report.h"

#include <cmath>
#include <sstream>

#include "analysis/comparison_report.h"
#include "analysis/diagnosis_report.h"

namespace analysis {

namespace {

scene::JsonValue number(double v) { return std::isfinite(v) ? scene::JsonValue(v) : scene::JsonValue(); }

std::string bound_text(const FittedParameter& f) {
  return f.at_lower ? "at the lower bound" : f.at_upper ? "at the upper bound" : "";
}

// the 95 % interval, clipped to the bounds (the fit never leaves them)
std::pair<double, double> interval(const FittedParameter& f) {
  return {std::max(f.lower, f.value - 1.96 * f.sigma), std::min(f.upper, f.value + 1.96 * f.sigma)};
}

}  // namespace

scene::JsonValue calibration_json(const CalibrationReportInput& in) {
  const Calibration& c = *in.calibration;
  scene::JsonValue params = scene::JsonValue::array();
  for (const FittedParameter& f : c.parameters) {
    scene::JsonValue j = scene::JsonValue::object();
    j.set("name", f.name).set("unit", f.unit).set("value", number(f.value)).set("sigma", number(f.sigma));
    if (std::isfinite(f.sigma)) {
      const auto [lo, hi] = interval(f);
      j.set("interval95", scene::JsonValue::array({number(lo), number(hi)}));
    }
    j.set("start", number(f.start))
        .set("lower", number(f.lower))
        .set("upper", number(f.upper))
        .set("at_lower_bound", f.at_lower)
        .set("at_upper_bound", f.at_upper);
    params.push(j);
  }
  scene::JsonValue correlation = scene::JsonValue::array();
  for (const std::vector<double>& row : c.correlation) {
    scene::JsonValue r = scene::JsonValue::array();
    for (double v : row) r.push(number(v));
    correlation.push(r);
  }
  scene::JsonValue records = scene::JsonValue::array();
  for (std::size_t k = 0; k < c.records.size(); ++k) {
    const RecordFit& r = c.records[k];
    records.push(scene::JsonValue::object()
                     .set("measured", k < in.measured_files.size() ? in.measured_files[k] : r.name)
                     .set("scene", k < in.scenes.size() ? in.scenes[k] : "")
                     .set("samples", static_cast<std::int64_t>(r.samples))
                     .set("rmse_start_N", scene::JsonValue::object()
                                              .set("fx", number(r.rmse_start_fx_N))
                                              .set("fz", number(r.rmse_start_fz_N)))
                     .set("rmse_fit_N",
                          scene::JsonValue::object().set("fx", number(r.rmse_fit_fx_N)).set("fz", number(r.rmse_fit_fz_N)))
                     .set("residual_lag1_autocorrelation", number(r.rho))
                     .set("effective_samples", number(r.effective_samples)));
  }
  scene::JsonValue trials = scene::JsonValue::array();
  for (std::size_t k = 0; k < c.trials.size(); ++k) {
    const CalibrationTrial& t = c.trials[k];
    scene::JsonValue values = scene::JsonValue::object();
    for (std::size_t j = 0; j < t.values.size() && j < c.parameters.size(); ++j)
      values.set(c.parameters[j].name, number(t.values[j]));
    scene::JsonValue per_record = scene::JsonValue::array();
    for (double v : t.record_objective) per_record.push(number(v));
    trials.push(scene::JsonValue::object()
                    .set("trial", static_cast<std::int64_t>(k + 1))
                    .set("purpose", t.purpose)
                    .set("values", values)
                    .set("objective_N2", number(t.objective))
                    .set("record_mean_square_N2", per_record)
                    .set("new_runs", t.new_runs)
                    .set("best", k == c.best_trial));
  }
  scene::JsonValue overrides = scene::JsonValue::array();  // per scene
  for (std::size_t s = 0; s < c.fitted_overrides.size(); ++s) {
    scene::JsonValue list = scene::JsonValue::array();
    for (const std::string& o : c.fitted_overrides[s]) list.push(o);
    overrides.push(scene::JsonValue::object()
                       .set("scene", s < in.simulator_scenes.size() ? in.simulator_scenes[s] : "")
                       .set("overrides", list));
  }
  scene::JsonValue notes = scene::JsonValue::array();
  for (const std::string& n : c.notes) notes.push(n);
  return scene::JsonValue::object()
      .set("parameters", params)
      .set("correlation", correlation)
      .set("objective", scene::JsonValue::object()
                            .set("definition", "sum over records of the mean squared fx, fz residual on the aligned grid")
                            .set("unit", "N^2")
                            .set("start", number(c.objective_start))
                            .set("fit", number(c.objective)))
      .set("records", records)
      .set("algorithm", c.algorithm)
      .set("stop_reason", c.stop_reason)
      .set("converged", c.converged)
      .set("runs", c.runs)
      .set("max_runs", c.max_runs)
      .set("uncertainty",
           "sandwich from a Gauss-Newton J^T J of forward finite-difference residuals, "
           "residual variance inflated by n/n_eff (lag-1 autocorrelation)")
      .set("fitted_overrides", overrides)
      .set("notes", notes)
      .set("trials", trials);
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
