#include "analysis/campaign_report.h"

#include <sstream>

#include "analysis/comparison_report.h"

namespace analysis {

namespace {


scene::Json shared_json(const SharedEffectFit& f) {
  scene::Json per_record = scene::Json::array();
  for (const auto& [record, p] : f.per_record) {
    scene::Json j = parameter_json(p);
    j["record"] = record;
    per_record.push_back(j);
  }
  return scene::Json{{"effect", f.effect},
                     {"value", f.value},
                     {"sigma", f.sigma},
                     {"baseline", f.baseline},
                     {"unit", f.unit},
                     {"significance", f.significance()},
                     {"delta_chi2", f.delta_chi2},
                     {"chi2_at_value", f.chi2_at_value},
                     {"records_constraining", f.records},
                     {"consistency_p", f.consistency_p()},
                     {"per_record", per_record}};
}

std::string value_text(const SharedEffectFit& f) {
  return format_number(f.value, 4) + " ± " + format_number(f.sigma, 2) + (f.unit.empty() ? "" : " " + f.unit) +
         " (model " + format_number(f.baseline, 4) + ", " + format_number(f.significance(), 2) + " sigma)";
}

}  // namespace

std::string campaign_summary(const CampaignDiagnosis& d) {
  std::ostringstream out;
  out << "verdict: " << verdict_name(d.verdict);
  if (d.named) out << "\n  shared: " << d.named->effect << " = " << value_text(*d.named);
  if (d.suspect) out << "\n  suspect, not confirmed on new piles: " << d.suspect->effect << " = " << value_text(*d.suspect);
  if (d.ambiguity) out << "\n  " << d.ambiguity->message;
  for (std::size_t r = 0; r < d.records.size(); ++r) {
    out << "\n  " << d.names[r] << ": " << verdict_name(d.records[r].verdict);
    for (const NamedEffect& n : d.records[r].effects) out << "; " << n.effect;
  }
  for (const std::string& m : d.messages) out << "\n  note: " << m;
  out << "\n  simulation runs spent: " << d.runs_spent;
  return out.str();
}

scene::Json campaign_json(const CampaignDiagnosis& d, const std::vector<DiagnosisReportInput>& records) {
  scene::Json shared = scene::Json::array();
  for (const SharedEffectFit& f : d.shared) shared.push_back(shared_json(f));
  scene::Json confirmations = scene::Json::array();
  for (const RecordConfirmation& c : d.confirmations) {
    scene::Json j = confirmation_json(c.confirmation);
    j["record"] = c.record;
    j["named_cell"] = scene::Json{{"phase", phase_label(c.named_phase)}, {"component", std::string(component_name(c.named_component))}};
    confirmations.push_back(j);
  }
  scene::Json each = scene::Json::array();
  for (std::size_t r = 0; r < records.size(); ++r) {
    scene::Json j = diagnosis_json(records[r]);
    j["record"] = d.names[r];
    each.push_back(j);
  }
  return scene::Json{{"verdict", verdict_name(d.verdict)},
                     {"named", d.named ? shared_json(*d.named) : scene::Json()},
                     {"suspect", d.suspect ? shared_json(*d.suspect) : scene::Json()},
                     {"ambiguity", d.ambiguity ? scene::Json{{"effects", d.ambiguity->effects}, {"message", d.ambiguity->message}}
                                               : scene::Json()},
                     {"shared_candidates", shared},
                     {"confirmations", confirmations},
                     {"messages", d.messages},
                     {"runs_spent", d.runs_spent},
                     {"records", each}};
}

std::string campaign_markdown(const CampaignDiagnosis& d, const std::vector<DiagnosisReportInput>& records) {
  std::ostringstream md;
  md << "# Campaign diagnosis\n\n**Verdict: " << verdict_name(d.verdict) << "**";
  if (d.named) md << ": the records share **" << d.named->effect << " = " << value_text(*d.named) << "**";
  md << "\n\n";
  if (d.suspect)
    md << "Suspect, not a cause (not confirmed on new piles): " << d.suspect->effect << " = " << value_text(*d.suspect) << "\n\n";
  if (d.ambiguity) md << d.ambiguity->message << ": " << [&] {
    std::string s;
    for (const std::string& e : d.ambiguity->effects) s += (s.empty() ? "" : ", ") + e;
    return s;
  }() << "\n\n";
  md << "## Shared physical effects, fitted jointly\n\nEach record's profile of the parameter (its own instrumental "
        "terms refitted at every value) as a chi-square with its full uncertainty, summed over the records; named "
        "when the drop from the model's value exceeds the selection threshold and the value lies beyond the "
        "significance threshold, then confirmed on each record's new piles.\n\n"
        "| effect | joint value | chi² drop | records constraining | consistency p | each record alone |\n"
        "|---|---|---|---|---|---|\n";
  for (const SharedEffectFit& f : d.shared) {
    std::string alone;
    for (const auto& [record, p] : f.per_record)
      alone += (alone.empty() ? "" : "; ") + record + ": " + format_number(p.value, 4) + " ± " + format_number(p.sigma, 2);
    md << "| " << f.effect << " | " << value_text(f) << " | " << format_number(f.delta_chi2, 3) << " | " << f.records
       << " | " << format_number(f.consistency_p(), 2) << " | " << alone << " |\n";
  }
  for (const RecordConfirmation& c : d.confirmations) {
    md << "\n### Confirmation on " << c.confirmation.method << " (named cell: " << phase_label(c.named_phase) << " "
       << component_name(c.named_component) << ")\n\n| phase | component | without (N) | with (N) | change (N) | worse |\n"
          "|---|---|---|---|---|---|\n";
    for (const ConfirmedCell& cell : c.confirmation.cells)
      md << "| " << phase_label(cell.phase) << " | " << component_name(cell.component) << " | "
         << format_number(cell.rmse_without_N, 3) << " | " << format_number(cell.rmse_with_N, 3) << " | "
         << format_number(cell.change_N(), 3) << " ± " << format_number(cell.change_sigma_N, 2) << " | "
         << (cell.worse ? "yes" : "") << " |\n";
  }
  md << "\n## Each record alone\n\n";
  for (std::size_t r = 0; r < records.size(); ++r)
    md << "- **" << d.names[r] << "** (" << records[r].measured_file << "): "
       << diagnosis_summary(d.records[r]) << "\n";
  if (!d.messages.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& m : d.messages) md << "- " << m << "\n";
  }
  return md.str();
}

}  // namespace analysis
