// The report of `bucketdem diagnose`: JSON for machines (named effects with
// fitted values and uncertainties, baseline and extended error per phase and
// component, the verdict, runs spent), Markdown for people, and one PNG per
// component (measured, baseline, extended), and the extended scene file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/diagnosis.h"
#include "scene/json_file.h"

namespace analysis {

struct DiagnosisReportInput {
  std::string measured_file;  // or the files of a series, joined by ", "
  std::vector<std::string> run_dirs;
  const AlignedComparison* aligned = nullptr;
  const Diagnosis* diagnosis = nullptr;
};

scene::Json diagnosis_json(const DiagnosisReportInput& input);
std::string diagnosis_markdown(const DiagnosisReportInput& input, const std::vector<std::string>& plot_files);
std::vector<std::string> write_diagnosis_plots(const DiagnosisReportInput& input, const std::filesystem::path& dir);
// a scene that extends `base_scene` with the overrides ("a.b.c=value" -> nested keys)
std::string extended_scene_text(const std::filesystem::path& base_scene, const std::filesystem::path& written_to,
                                const std::vector<std::string>& overrides);
// pieces of the JSON, shared with the campaign's report (campaign_report.h)
scene::Json parameter_json(const ParameterEstimate& p);
scene::Json confirmation_json(const Confirmation& c);
// "whole record" or the phase's name
std::string phase_label(std::optional<Phase> p);
// one line for the terminal: the verdict and the named effects
std::string diagnosis_summary(const Diagnosis& diagnosis);

}  // namespace analysis
