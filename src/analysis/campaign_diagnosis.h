// A campaign (docs/analysis.md, "A campaign of several series"): records of several scenes
// (series that differ in the pile height H, the start height h, the trajectory), each with
// its own baseline runs and simulator, diagnosed together.
//
//   1. Each record alone: its own diagnosis (diagnosis.h), which names what it can see on its
//      own, instrumental effects included: those are the record's (a rig may re-zero its cells
//      between runs) and stay its nuisance terms below. Every physical candidate is screened on
//      every record, whether or not it stands out there (DiagnosisOptions::profiles).
//   2. Shared physical effects, fitted jointly: each candidate's profiles (effect_profile.h)
//      are summed, chi2(theta) = sum_r chi2_r(theta), each record's own instrumental terms
//      refitted at every theta. The joint value minimises it; its sigma is the half-width
//      of the interval where chi2 lies within 1 of its minimum (chi2_interval.h); its
//      evidence is the drop chi2(model's value) - chi2(joint value).
//      Records that disagree beyond their sigmas (chi2 at the joint value beyond its 95 %
//      point for records - 1 degrees of freedom) widen it: sigma times the root of the Birge
//      ratio chi2 / (records - 1), the drop over the ratio.
//      The best candidate is named when that drop exceeds selection_delta_bic, its value lies
//      min_significance sigma from the model's and no rival's drop comes within
//      ambiguity_delta_bic (a tie is reported, nothing named). One shared effect at most.
//   3. Confirmation on new piles of every record's scene (confirmation.h): with the joint
//      value held, each record's prediction there, without and with the effect, against its
//      measurement: no cell of any record may get worse beyond its scatter, and the records'
//      named errors (each record's cell the effect lowers most) must fall in sum. Otherwise
//      the effect is a suspect and the verdict "unexplained residual".
// The records' consistency: chi2 at the joint value against its degrees of freedom (records
// - 1) says whether the records agree on one value; a disagreement is noted, not hidden.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/confirmation.h"
#include "analysis/diagnosis.h"

namespace analysis {

struct CampaignRecord {
  std::string name;      // the report's label, e.g. "series-1"
  DiagnosisInput input;  // its measurement(s), baselines, simulator, probe and confirmation piles
};

struct SharedEffectFit {
  std::string effect;
  std::string unit;
  double baseline = 0.0;     // the model's value
  double value = 0.0;        // the joint value
  double sigma = 0.0;
  double delta_chi2 = 0.0;   // chi2(baseline) - chi2(value): the joint evidence
  double chi2_at_value = 0.0;
  std::size_t records = 0;   // records that constrain it (a profile with a finite sigma)
  bool baselines_differ = false;  // the records' scenes hold different model values of it
  // sqrt(chi2_at_value / (records - 1)) when the records disagree (consistency_p < 0.05):
  // sigma and delta_chi2 are scaled by it
  double scale_factor = 1.0;
  std::vector<std::pair<std::string, ParameterEstimate>> per_record;  // each record alone
  double significance() const;
  // the probability of a chi2 this large at the joint value if the records shared one value
  double consistency_p() const;
};

struct RecordConfirmation {
  std::string record;
  Confirmation confirmation;
  std::optional<Phase> named_phase;  // the record's cell the effect lowers most
  Component named_component = Component::horizontal;
};

struct CampaignDiagnosis {
  std::vector<std::string> names;
  std::vector<Diagnosis> records;         // each record's own diagnosis
  std::vector<SharedEffectFit> shared;    // every physical candidate, largest evidence first
  std::optional<SharedEffectFit> named;   // the shared effect found and confirmed
  std::optional<SharedEffectFit> suspect; // chosen by the joint fit but not confirmed
  std::vector<RecordConfirmation> confirmations;
  std::optional<Ambiguity> ambiguity;
  Verdict verdict = Verdict::no_significant_discrepancy;
  std::vector<std::string> messages;
  int runs_spent = 0;                     // the records' diagnoses and the confirmation's
};

// Throws std::invalid_argument without records.
CampaignDiagnosis diagnose_campaign(const std::vector<CampaignRecord>& records, const DiagnosisOptions& options = {});

}  // namespace analysis
