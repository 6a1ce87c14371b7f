// The report of `bucketdem diagnose-campaign`: JSON for machines (the verdict, the shared
// effect fitted jointly with each record's own value, every candidate's joint fit, the
// confirmation on each record's new piles, and each record's own diagnosis), Markdown for
// people. Formats: docs/analysis.md, "A campaign of several series".
#pragma once

#include <string>
#include <vector>

#include "analysis/campaign_diagnosis.h"
#include "analysis/diagnosis_report.h"

namespace analysis {

// `records`: each record's report input (its files, runs, alignment and diagnosis), in the
// campaign's order
scene::Json campaign_json(const CampaignDiagnosis& d, const std::vector<DiagnosisReportInput>& records);
std::string campaign_markdown(const CampaignDiagnosis& d, const std::vector<DiagnosisReportInput>& records);
// the terminal's lines: the verdict, the shared effect, each record's verdict
std::string campaign_summary(const CampaignDiagnosis& d);

}  // namespace analysis
