#include "analysis/comparison_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/report_figure.h"
#include "scene/atomic_file.h"
#include "scene/output_folder.h"

namespace analysis {

std::string format_number(double value, int significant) {
  if (std::isnan(value)) return "n/a";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

namespace {

std::string phase_label(std::optional<Phase> p) { return p ? std::string(phase_name(*p)) : "whole record"; }

scene::Json component_metrics_json(const ComponentMetrics& m) {
  scene::Json j = scene::Json::object();
  j["component"] = std::string(component_name(m.component));
  j["samples"] = static_cast<std::int64_t>(m.samples);
  j["rmse_N"] = m.rmse_N;
  j["bias_N"] = m.bias_N;
  j["peak_measured_N"] = m.peak_measured_N;
  j["peak_simulated_N"] = m.peak_simulated_N;
  j["peak_ratio"] = m.peak_ratio;
  j["peak_time_measured_s"] = m.peak_time_measured_s;
  j["peak_time_simulated_s"] = m.peak_time_simulated_s;
  j["peak_shift_s"] = m.peak_shift_s;
  return j;
}

scene::Json phase_metrics_json(const PhaseMetrics& pm) {
  scene::Json j = scene::Json::object();
  j["phase"] = phase_label(pm.phase);
  scene::Json components = scene::Json::array();
  for (const ComponentMetrics& m : pm.components) components.push_back(component_metrics_json(m));
  j["components"] = components;
  return j;
}

}  // namespace

scene::Json metrics_json(const MetricsTable& table) {
  scene::Json phases = scene::Json::array();
  phases.push_back(phase_metrics_json(table.whole));
  for (const PhaseMetrics& pm : table.phases) phases.push_back(phase_metrics_json(pm));
  scene::Json payload = scene::Json::object();
  payload["window_s"] = table.payload.window_s;
  payload["measured_N"] = table.payload.measured_N;
  payload["simulated_N"] = table.payload.simulated_N;
  payload["difference_N"] = table.payload.difference_N;
  scene::Json j = scene::Json::object();
  j["phases"] = phases;
  j["payload"] = payload;
  return j;
}

scene::Json comparison_json(const ComparisonReportInput& in) {
  const AlignedComparison& a = *in.aligned;
  const Comparison& c = *in.comparison;
  scene::Json runs = scene::Json::array();
  for (const std::string& r : in.run_dirs) runs.push_back(r);
  scene::Json log = scene::Json::array();
  for (const PreprocessStep& s : a.log.steps) log.push_back(s.name + ": " + s.description);
  for (const std::string& n : a.notes) log.push_back(n);
  scene::Json noise = scene::Json::object();
  for (Component k : a.measured.components())
    noise[std::string(component_column(k))] = a.noise_sigma_N[static_cast<std::size_t>(k)];
  scene::Json phases = scene::Json::array();
  for (const PhaseInterval& p : a.phases.intervals)
    phases.push_back(
        scene::Json{{"phase", std::string(phase_name(p.phase))}, {"begin_s", p.begin_s}, {"end_s", p.end_s}});
  scene::Json significance = scene::Json::array();
  for (const ComponentComparison& cc : c.components)
    significance.push_back(scene::Json{{"phase", phase_label(cc.phase)},
                                       {"component", std::string(component_name(cc.component))},
                                       {"samples", static_cast<std::int64_t>(cc.samples)},
                                       {"mean_residual_N", cc.mean_residual_N},
                                       {"mean_tolerance_N", cc.mean_tolerance_N},
                                       {"phase_mean_tolerance_N", cc.phase_mean_tolerance_N},
                                       {"outside_fraction", cc.outside_fraction},
                                       {"significant", cc.significant},
                                       {"reason", cc.reason}});
  scene::Json j = scene::Json::object();
  j["measured"] = in.measured_file;
  j["measured_records"] = static_cast<std::int64_t>(a.measured_records);
  j["runs"] = runs;
  j["replicates"] = static_cast<std::int64_t>(a.band.replicates);
  j["samples"] = static_cast<std::int64_t>(a.measured.size());
  j["noise_sigma_N"] = noise;
  j["preprocessing"] = log;
  j["phases"] = phases;
  j["metrics"] = metrics_json(c.metrics);
  j["significance"] = significance;
  j["any_significant"] = c.any_significant;
  return j;
}

std::string comparison_markdown(const ComparisonReportInput& in, const std::vector<std::string>& plot_files) {
  const AlignedComparison& a = *in.aligned;
  const Comparison& c = *in.comparison;
  std::ostringstream md;
  md << "# Comparison: " << in.measured_file << "\n\n";
  md << "Simulation runs (" << in.run_dirs.size() << "):";
  for (const std::string& r : in.run_dirs) md << " `" << r << "`";
  md << "\n\n";
  if (a.measured_records > 1)
    md << "The measurement is the mean of a series of " << a.measured_records
       << " records (each on its own pile, on the first one's clock); the band holds the mean of that many "
          "piles.\n\n";
  md << "**Verdict:** "
     << (c.any_significant ? "the simulation differs from the measurement beyond its scatter and the noise"
                           : "no significant discrepancy: the measurement lies within the simulation's scatter and "
                             "the noise")
     << ".\n\n## Preprocessing\n\n";
  for (const PreprocessStep& s : a.log.steps) md << "- " << s.name << ": " << s.description << "\n";
  for (const std::string& n : a.notes) md << "- " << n << "\n";
  md << "- measurement noise (white, from first differences):";
  for (Component k : a.measured.components())
    md << " " << component_column(k) << " " << format_number(a.noise_sigma_N[static_cast<std::size_t>(k)], 3) << " N";
  md << "\n\n## Phases\n\n| phase | from (s) | to (s) | samples |\n|---|---|---|---|\n";
  for (const PhaseInterval& p : a.phases.intervals)
    md << "| " << phase_name(p.phase) << " | " << format_number(p.begin_s) << " | " << format_number(p.end_s)
       << " | " << p.end - p.begin << " |\n";
  md << "\n## Metrics (simulated = the band's centre)\n\n"
        "| phase | component | RMSE (N) | bias sim-meas (N) | peak meas (N) | peak sim (N) | peak ratio | peak shift (s) "
        "| mean meas-sim (N) | tolerance (N) | phase-mean tolerance (N) | outside | significant |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto rows = [&](const PhaseMetrics& pm) {
    for (const ComponentMetrics& m : pm.components) {
      const ComponentComparison* cc = c.find(pm.phase, m.component);
      md << "| " << phase_label(pm.phase) << " | " << component_name(m.component) << " | " << format_number(m.rmse_N, 3)
         << " | " << format_number(m.bias_N, 3) << " | " << format_number(m.peak_measured_N, 4) << " | "
         << format_number(m.peak_simulated_N, 4) << " | " << format_number(m.peak_ratio, 3) << " | "
         << format_number(m.peak_shift_s, 3) << " | " << (cc ? format_number(cc->mean_residual_N, 3) : "") << " | "
         << (cc ? format_number(cc->mean_tolerance_N, 3) : "") << " | "
         << (cc && cc->phase_mean_tolerance_N > 0.0 ? format_number(cc->phase_mean_tolerance_N, 3) : "") << " | "
         << (cc ? format_number(100.0 * cc->outside_fraction, 3) + " %" : "") << " | "
         << (cc && cc->significant ? "**yes** (" + cc->reason + ")" : "no") << " |\n";
    }
  };
  rows(c.metrics.whole);
  for (const PhaseMetrics& pm : c.metrics.phases) rows(pm);
  const PayloadMetrics& p = c.metrics.payload;
  md << "\nFinal vertical force (payload, mean over the last " << format_number(p.window_s) << " s): measured "
     << format_number(p.measured_N) << " N, simulated " << format_number(p.simulated_N) << " N, difference "
     << format_number(p.difference_N) << " N.\n\n";
  md << "A difference is significant when the phase-mean residual exceeds the mean tolerance tau = sqrt(h^2 + ("
     << format_number(in.significance.noise_sigmas) << " sigma_n)^2) (offset), or more than "
     << format_number(100.0 * in.significance.max_outside_fraction) << " % of the samples lie outside tau (shape); h "
        "is the band's half-width, widened to each cell's share of the family's coverage, sigma_n the measurement "
        "noise. With two or more runs the phase mean is also judged against the scatter of the runs' own phase "
        "means (phase-mean tolerance). All the cells together pass a measurement within the scatter as often as +-"
     << format_number(in.significance.mean_family_sigmas)
     << " sigma hold a Gaussian draw (docs/measured-data.md).\n\n## Plots\n\n";
  for (const std::string& f : plot_files) md << "![" << f << "](" << f << ")\n\n";
  return md.str();
}

std::vector<std::string> write_comparison_plots(const ComparisonReportInput& in, const std::filesystem::path& dir) {
  const AlignedComparison& a = *in.aligned;
  std::vector<std::string> files;
  const std::vector<plot::PhaseShade> shades = plot::phase_shades(a.phases, a.measured.time_s);
  for (Component k : a.measured.components()) {
    const auto ki = static_cast<std::size_t>(k);
    if (a.band.centre_N[ki].empty()) continue;
    const std::vector<double>& t = a.measured.time_s;
    const std::vector<double>& centre = a.band.centre_N[ki];
    const std::vector<double>& half = a.band.half_width_N[ki];
    std::vector<double> lo(t.size()), hi(t.size()), residual(t.size()), tau_lo(t.size()), tau_hi(t.size());
    const double noise_width = in.significance.noise_sigmas * a.noise_sigma_N[ki];
    for (std::size_t i = 0; i < t.size(); ++i) {
      lo[i] = centre[i] - half[i];
      hi[i] = centre[i] + half[i];
      residual[i] = a.measured.force(k)[i] - centre[i];
      const double tau = std::sqrt(half[i] * half[i] + noise_width * noise_width);
      tau_lo[i] = -tau;
      tau_hi[i] = tau;
    }
    plot::Figure f;
    f.title = std::string(component_name(k)) + " force: measured vs simulated (" + std::to_string(a.band.replicates) +
              " run" + (a.band.replicates == 1 ? "" : "s") + ")";
    f.phases = shades;
    plot::Panel top;
    top.y_title = std::string(component_name(k)) + " force (N)";
    top.height_weight = 2.0;
    top.zero_line = true;
    top.bands.push_back({a.band.replicates >= 2 ? "simulated scatter (mean +- 2 std)" : "", t, lo, hi,
                         plot::kSimulatedColour, 0.25});
    top.lines.push_back({"measured (preprocessed)", t, a.measured.force(k), plot::kMeasuredColour, 1.2, 0.0});
    top.lines.push_back({"simulated (mean)", t, centre, plot::kSimulatedColour, 2.0, 0.0});
    plot::Panel bottom;
    bottom.y_title = "measured - simulated (N)";
    bottom.zero_line = true;
    bottom.bands.push_back({"tolerance tau", t, tau_lo, tau_hi, {0.5, 0.5, 0.5}, 0.25});
    bottom.lines.push_back({"residual", t, residual, plot::kResidualColour, 1.2, 0.0});
    f.panels = {top, bottom};
    const std::string name = "force_" + std::string(component_column(k)) + ".png";
    plot::draw_figure(f, (dir / name).string());
    files.push_back(name);
  }
  return files;
}

std::vector<std::filesystem::path> write_comparison_report(const ComparisonReportInput& in,
                                                           const std::filesystem::path& dir) {
  scene::create_output_folder(dir);
  std::vector<std::filesystem::path> written;
  const std::vector<std::string> plots = write_comparison_plots(in, dir);
  for (const std::string& p : plots) written.push_back(dir / p);
  scene::write_file_atomically(dir / "report.md", comparison_markdown(in, plots));
  scene::write_file_atomically(dir / "report.json", scene::json_text(comparison_json(in)) + "\n");
  written.push_back(dir / "report.md");
  written.push_back(dir / "report.json");
  return written;
}

}  // namespace analysis
