#include "analysis/diagnosis_report.h"

#include <cmath>
#include <sstream>

#include "analysis/comparison_report.h"
#include "analysis/report_figure.h"

#include <yaml-cpp/yaml.h>

namespace analysis {

std::string phase_label(std::optional<Phase> p) { return p ? std::string(phase_name(*p)) : "whole record"; }

scene::Json parameter_json(const ParameterEstimate& p) {
  return scene::Json{{"name", p.name},         {"value", p.value}, {"sigma", p.sigma},
                     {"baseline", p.baseline}, {"unit", p.unit},   {"extrapolated", p.extrapolated}};
}

scene::Json confirmation_json(const Confirmation& c) {
  scene::Json cells = scene::Json::array();
  for (const ConfirmedCell& cell : c.cells)
    cells.push_back(scene::Json{{"phase", phase_label(cell.phase)},
                                {"component", std::string(component_name(cell.component))},
                                {"rmse_without_N", cell.rmse_without_N},
                                {"rmse_with_N", cell.rmse_with_N},
                                {"change_sigma_N", cell.change_sigma_N},
                                {"scatter_N", cell.scatter_N},
                                {"worse", cell.worse}});
  return scene::Json{{"effect", c.effect},     {"term", c.term},   {"method", c.method},
                     {"piles", c.piles},       {"confirmed", c.confirmed},
                     {"lowers_named_error", c.lowers_named_error}, {"reason", c.reason},
                     {"cells", cells}};
}

namespace {

// the detection limit: the parameter must lie this far from its baseline value to be named
double named_beyond(const ParameterEstimate& p, double min_significance) { return min_significance * p.sigma; }

scene::Json screened_parameter_json(const ParameterEstimate& p, double min_significance) {
  scene::Json j = parameter_json(p);
  j["named_beyond"] = named_beyond(p, min_significance);
  return j;
}

std::string sign_text(double mean_residual_N) {
  return mean_residual_N > 0 ? "the simulation is too low (measured larger)" : "the simulation is too high (measured smaller)";
}

std::string parameter_text(const ParameterEstimate& p) {
  return p.name + " = " + format_number(p.value, 4) + " +- " + format_number(p.sigma, 2) +
         (p.unit.empty() ? "" : " " + p.unit) + " (model: " + format_number(p.baseline, 4) + ")" +
         (p.extrapolated ? ", extrapolated beyond the probe runs" : "");
}

scene::Json effect_json(const NamedEffect& n) {
  scene::Json params = scene::Json::array();
  for (const ParameterEstimate& p : n.parameters) params.push_back(parameter_json(p));
  return scene::Json{{"effect", n.effect},
                     {"kind", n.kind == EffectKind::physical ? "physical" : "instrumental"},
                     {"parameters", params},
                     {"delta_bic", n.delta_bic},
                     {"ambiguous", n.decided_by == "ambiguous"},
                     {"decided_by", n.decided_by},
                     {"evidence",
                      scene::Json{{"phase", phase_label(n.evidence.phase)},
                                  {"component", std::string(component_name(n.evidence.component))},
                                  {"mean_residual_N", n.evidence.mean_residual_N},
                                  {"sign", n.evidence.mean_residual_N > 0 ? "simulation too low" : "simulation too high"},
                                  {"rmse_before_N", n.evidence.rmse_baseline_N},
                                  {"rmse_after_N", n.evidence.rmse_extended_N}}}};
}

// each chosen effect against the model before it, on piles the fit never saw
void confirmation_markdown(std::ostringstream& md, const Diagnosis& d) {
  for (const Confirmation& c : d.confirmations) {
    md << "\n## Confirmation of " << c.term << " on " << c.method << ": "
       << (c.confirmed ? "confirmed" : "not confirmed (" + c.reason + ")")
       << "\n\nRMSE against the measurement, mean over the piles, without and with the effect (its "
          "parameters fixed at the fitted values); a cell is worse when the change exceeds twice its "
          "standard error, 5 % of the error and a pile's scatter there.\n\n"
          "| phase | component | without (N) | with (N) | change (N) | a pile's scatter (N) | worse |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const ConfirmedCell& cell : c.cells)
      md << "| " << phase_label(cell.phase) << " | " << component_name(cell.component) << " | "
         << format_number(cell.rmse_without_N, 3) << " | " << format_number(cell.rmse_with_N, 3) << " | "
         << format_number(cell.change_N(), 3) << " +- " << format_number(cell.change_sigma_N, 2) << " | "
         << format_number(cell.scatter_N, 3) << " | " << (cell.worse ? "yes" : "") << " |\n";
  }
}

// "time_lag within 0.18 s of <of>0"; a fit at a bound of its range has an unbounded sigma,
// and so no limit to print
std::string limit_text(const DetectionLimit& l, const std::string& of) {
  if (!std::isfinite(l.limit))
    return l.parameter + ": no value in the range a fit may take can be told (the fits lie at a bound of the range, "
                         "so their sigma is unbounded)";
  return l.parameter + " within " + format_number(l.limit, 3) + (l.unit.empty() ? "" : " " + l.unit) + " of " + of +
         format_number(l.model_value, 4) + (l.whole_range ? ": no value in the range a fit may take can be told" : "");
}

// what these runs and this many records cannot tell from the pile scatter and the noise
void detection_limits_markdown(std::ostringstream& md, const Diagnosis& d, std::size_t records) {
  if (d.detection_limits.empty() && d.limits_missing.empty()) return;
  md << "\n## Detection limits\n\nWith " << records << " record" << (records == 1 ? "" : "s")
     << " of this scene and these baseline runs, an effect smaller than its limit cannot be told from the "
        "pile scatter and the noise (the limit: "
     << format_number(d.min_significance, 2)
     << " sigma of the parameter's fit, its sigma at least the scatter of the same fit with each baseline run as "
        "the measurement against the others' mean, and the response's). Naming also asks a BIC gain, an RMS drop "
        "and the confirmation on new piles, so an effect at its limit may still go unnamed.\n\n";
  for (const DetectionLimit& l : d.detection_limits) md << "- " << limit_text(l, "the model's ") << "\n";
  for (const std::string& m : d.limits_missing) md << "- no limit for " << m << "\n";
}

}  // namespace

std::string diagnosis_summary(const Diagnosis& d) {
  std::ostringstream out;
  out << "verdict: " << verdict_name(d.verdict);
  for (const NamedEffect& n : d.effects) {
    out << "\n  " << n.effect;
    for (const ParameterEstimate& p : n.parameters) out << "; " << parameter_text(p);
    if (!n.decided_by.empty()) out << " [" << n.decided_by << "]";
  }
  if (d.ambiguity) out << "\n  " << d.ambiguity->message;
  for (const NamedEffect& n : d.suspects) {
    out << "\n  suspect, not confirmed on new piles: " << n.effect;
    for (const ParameterEstimate& p : n.parameters) out << "; " << parameter_text(p);
  }
  if (!d.messages.empty() && d.messages.front().find("not examined") != std::string::npos)
    out << "\n  note: " << d.messages.front();
  for (const std::string& m : d.messages)
    if (m.find("but not named") != std::string::npos) out << "\n  note: " << m;
  for (const DetectionLimit& l : d.detection_limits) out << "\n  detection limit: " << limit_text(l, "");
  out << "\n  simulation runs spent: " << d.runs_spent;
  return out.str();
}

scene::Json diagnosis_json(const DiagnosisReportInput& in) {
  const Diagnosis& d = *in.diagnosis;
  scene::Json effects = scene::Json::array();
  for (const NamedEffect& n : d.effects) effects.push_back(effect_json(n));
  scene::Json suspects = scene::Json::array();
  for (const NamedEffect& n : d.suspects) suspects.push_back(effect_json(n));
  scene::Json confirmations = scene::Json::array();
  for (const Confirmation& c : d.confirmations) confirmations.push_back(confirmation_json(c));
  scene::Json limits = scene::Json::array();
  for (const DetectionLimit& l : d.detection_limits)
    limits.push_back(scene::Json{{"effect", l.effect},
                                 {"parameter", l.parameter},
                                 {"unit", l.unit},
                                 {"model_value", l.model_value},
                                 {"limit", l.limit},
                                 {"whole_range", l.whole_range}});
  scene::Json missing = scene::Json::array();
  for (const std::string& m : d.limits_missing) missing.push_back(m);
  scene::Json screening = scene::Json::array();
  for (const CandidateResult& c : d.screening) {
    scene::Json j = scene::Json::object();
    j["effect"] = c.effect;
    j["status"] = c.status;
    j["runs"] = c.runs;
    if (c.fit) {
      scene::Json params = scene::Json::array();
      for (const ParameterEstimate& p : c.fit->parameters)
        params.push_back(screened_parameter_json(p, d.min_significance));
      j["delta_bic"] = c.delta_bic;
      j["rms_N"] = c.fit->rms_N();
      j["parameters"] = params;
    }
    screening.push_back(j);
  }
  scene::Json errors = scene::Json::array();
  for (const ErrorCell& e : d.errors)
    errors.push_back(scene::Json{{"phase", phase_label(e.phase)},
                                 {"component", std::string(component_name(e.component))},
                                 {"baseline_rmse_N", e.baseline_rmse_N},
                                 {"extended_rmse_N", e.extended_rmse_N},
                                 {"gain_percent", e.gain_percent()}});
  scene::Json overrides = scene::Json::array();
  for (const std::string& o : d.extended_overrides) overrides.push_back(o);
  scene::Json messages = scene::Json::array();
  for (const std::string& m : d.messages) messages.push_back(m);
  scene::Json runs = scene::Json::array();
  for (const std::string& r : in.run_dirs) runs.push_back(r);
  scene::Json j = scene::Json::object();
  j["measured"] = in.measured_file;
  j["measured_records"] = static_cast<std::int64_t>(in.aligned ? in.aligned->measured_records : 1);
  j["baseline_runs"] = runs;
  j["verdict"] = verdict_name(d.verdict);
  j["effects"] = effects;
  j["ambiguity"] = d.ambiguity ? scene::Json(d.ambiguity->message) : scene::Json();
  j["suspects"] = suspects;
  j["confirmations"] = confirmations;
  j["detection_limits"] = limits;
  j["detection_limits_missing"] = missing;
  j["screening"] = screening;
  j["errors"] = errors;
  j["extended_overrides"] = overrides;
  j["baseline_significant"] = d.baseline_comparison.any_significant;
  j["extended_significant"] =
      d.extended_comparison ? scene::Json(d.extended_comparison->any_significant) : scene::Json();
  j["simulation_runs"] = d.runs_spent;
  j["messages"] = messages;
  return j;
}

std::string diagnosis_markdown(const DiagnosisReportInput& in, const std::vector<std::string>& plot_files) {
  const Diagnosis& d = *in.diagnosis;
  std::ostringstream md;
  md << "# Diagnosis: " << in.measured_file << "\n\n**Verdict: " << verdict_name(d.verdict)
     << "** (simulation runs spent: " << d.runs_spent << ")\n\n";
  if (in.aligned && in.aligned->measured_records > 1) {
    md << "The measurement is the mean of a series of " << in.aligned->measured_records
       << " records (each on its own pile, on the first one's clock): the band, the weights and the sigmas count "
          "the chaos of that many piles averaged";
    if (in.aligned->measured_series.size() >= 3)
      md << "; the sigmas of the instrumental effects also count the records' own scatter (each record against "
            "the others, where the rig's effects cancel; docs/analysis.md, \"A series of records\")";
    md << ".\n\n";
  }
  for (const NamedEffect& n : d.effects) {
    md << "- **" << n.effect << "**";
    for (const ParameterEstimate& p : n.parameters) md << ": " << parameter_text(p);
    if (!is_effect(n.effect, Effect::spikes))
      md << "; strongest in the " << component_name(n.evidence.component) << " force during "
         << phase_label(n.evidence.phase) << ", where " << sign_text(n.evidence.mean_residual_N) << " by "
         << format_number(std::abs(n.evidence.mean_residual_N), 3) << " N on average; RMSE there "
         << format_number(n.evidence.rmse_baseline_N, 3) << " -> " << format_number(n.evidence.rmse_extended_N, 3)
         << " N; BIC lower by " << format_number(n.delta_bic, 3);
    if (!n.decided_by.empty()) md << " (" << n.decided_by << ")";
    md << "\n";
  }
  if (d.ambiguity) md << "\n" << d.ambiguity->message << "\n";
  for (const NamedEffect& n : d.suspects) {
    md << "- suspect, not confirmed on new piles: **" << n.effect << "**";
    for (const ParameterEstimate& p : n.parameters) md << ": " << parameter_text(p);
    md << "\n";
  }
  confirmation_markdown(md, d);
  detection_limits_markdown(md, d, in.aligned ? in.aligned->measured_records : 1);
  md << "\n## Candidates (each alone against the baseline)\n\nA parameter is named only when it lies more than "
     << format_number(d.min_significance, 2)
     << " sigma from the model's value; sigma comes from the runs' scatter and the noise, so `named beyond` is "
        "the smallest effect this measurement and these runs can show.\n\n"
        "| effect | status | runs | BIC gain | RMS (N) | fitted | named beyond |\n|---|---|---|---|---|---|---|\n";
  for (const CandidateResult& c : d.screening) {
    md << "| " << c.effect << " | " << c.status << " | " << c.runs << " | "
       << (c.fit ? format_number(c.delta_bic, 4) : "") << " | " << (c.fit ? format_number(c.fit->rms_N(), 3) : "")
       << " | ";
    if (c.fit)
      for (const ParameterEstimate& p : c.fit->parameters) md << parameter_text(p) << "<br>";
    md << " | ";
    if (c.fit)
      for (const ParameterEstimate& p : c.fit->parameters)
        md << p.name << ": " << format_number(p.baseline, 4) << " +- " << format_number(named_beyond(p, d.min_significance), 2)
           << "<br>";
    md << " |\n";
  }
  md << "\n## Error per phase and component: baseline vs extended model\n\n| phase | component | baseline RMSE (N) | "
        "extended RMSE (N) | gain |\n|---|---|---|---|---|\n";
  for (const ErrorCell& e : d.errors)
    md << "| " << phase_label(e.phase) << " | " << component_name(e.component) << " | "
       << format_number(e.baseline_rmse_N, 3) << " | " << format_number(e.extended_rmse_N, 3) << " | "
       << format_number(e.gain_percent(), 3) << " % |\n";
  if (!d.extended_overrides.empty()) {
    md << "\nThe extended model: `bucketdem run SCENE";
    for (const std::string& o : d.extended_overrides) md << " --set " << o;
    md << "` (written as `extended.yaml` when --scene is given).\n";
  }
  if (!d.messages.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& m : d.messages) md << "- " << m << "\n";
  }
  md << "\n## Plots\n\n";
  for (const std::string& f : plot_files) md << "![" << f << "](" << f << ")\n\n";
  return md.str();
}

std::vector<std::string> write_diagnosis_plots(const DiagnosisReportInput& in, const std::filesystem::path& dir) {
  const AlignedComparison& a = *in.aligned;
  const Diagnosis& d = *in.diagnosis;
  std::vector<std::string> files;
  for (Component k : a.measured.components()) {
    const auto ki = static_cast<std::size_t>(k);
    if (a.band.centre_N[ki].empty() || d.extended.force(k).empty()) continue;
    const std::vector<double>& t = a.measured.time_s;
    std::vector<double> lo(t.size()), hi(t.size()), rb(t.size()), re(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      lo[i] = a.band.centre_N[ki][i] - a.band.half_width_N[ki][i];
      hi[i] = a.band.centre_N[ki][i] + a.band.half_width_N[ki][i];
      rb[i] = a.measured.force(k)[i] - a.band.centre_N[ki][i];
      re[i] = a.measured.force(k)[i] - d.extended.force(k)[i];
    }
    plot::Figure f;
    f.title = std::string(component_name(k)) + " force: measured, baseline and extended model (" +
              verdict_name(d.verdict) + ")";
    f.phases = plot::phase_shades(a.phases, t);
    plot::Panel top;
    top.y_title = std::string(component_name(k)) + " force (N)";
    top.height_weight = 2.0;
    top.zero_line = true;
    top.bands.push_back({"baseline scatter", t, lo, hi, plot::kSimulatedColour, 0.25});
    top.lines.push_back({"measured", t, a.measured.force(k), plot::kMeasuredColour, 1.2, 0.0});
    top.lines.push_back({"baseline", t, a.band.centre_N[ki], plot::kSimulatedColour, 2.0, 0.0});
    top.lines.push_back({"extended", t, d.extended.force(k), plot::kExtendedColour, 2.0, 8.0});
    plot::Panel bottom;
    bottom.y_title = "measured - model (N)";
    bottom.zero_line = true;
    bottom.lines.push_back({"baseline", t, rb, plot::kSimulatedColour, 1.2, 0.0});
    bottom.lines.push_back({"extended", t, re, plot::kExtendedColour, 1.2, 0.0});
    f.panels = {top, bottom};
    const std::string name = "diagnosis_" + std::string(component_column(k)) + ".png";
    plot::draw_figure(f, (dir / name).string());
    files.push_back(name);
  }
  return files;
}

std::string extended_scene_text(const std::filesystem::path& base_scene, const std::filesystem::path& written_to,
                                const std::vector<std::string>& overrides) {
  std::ostringstream out;
  std::filesystem::path base = std::filesystem::absolute(base_scene);
  const std::filesystem::path relative = base.lexically_relative(std::filesystem::absolute(written_to).parent_path());
  out << "# Written by bucketdem diagnose: the baseline scene extended with the effects found.\n";
  out << "extends: " << (relative.empty() ? base : relative).generic_string() << "\n";
  // a tree, so that two keys under one section share it (YAML forbids a repeated key)
  YAML::Node tree(YAML::NodeType::Map);
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    const std::string key = o.substr(0, eq);
    std::vector<YAML::Node> path{tree};
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (dot == std::string::npos) {
        path.back()[part] = YAML::Load(o.substr(eq + 1));
        break;
      }
      path.push_back(path.back()[part]);
      start = dot + 1;
    }
  }
  if (tree.size() > 0) {
    YAML::Emitter emitter;
    emitter << tree;
    out << emitter.c_str() << "\n";
  }
  return out.str();
}

}  // namespace analysis
