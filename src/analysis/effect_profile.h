// A physical effect's fit profile on one record (or series) of a campaign
// (campaign_diagnosis.h): the record's model refitted with the effect's parameter held at any
// value, its own instrumental terms fitted again at each (a rig may re-zero its cells between
// records). The profile is the record's RSS scaled to a chi-square that rises by 1 one sigma
// from the record's own best value (the mean of both sides), sigma the record's full
// uncertainty (the fit's, the pile scatter and the response scatter: diagnosis.h, step 3), so
// that records of different scenes, noise and scatter add: sum_r chi2_r(theta) is the
// campaign's joint misfit.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/aligned_comparison.h"
#include "analysis/effect_model_fit.h"
#include "analysis/physical_response.h"
#include "analysis/sample_weights.h"

namespace analysis {

// What fit_effect_model needs of one record, owned, so that fits outlive the record's
// diagnosis. `aligned` is the caller's and must outlive the model.
class RecordModel {
 public:
  RecordModel(const AlignedComparison& aligned, Record centre, SampleWeights weights, ChaosProfile chaos,
              std::map<std::string, PhysicalResponse> responses, const ModelContext& settings);
  RecordModel(const RecordModel&) = delete;
  RecordModel& operator=(const RecordModel&) = delete;

  ModelFit fit(const std::vector<std::string>& terms) const;
  // `terms` fitted with the physical `effect` held at `value`
  ModelFit fit_at(const std::string& effect, double value, const std::vector<std::string>& terms) const;
  const AlignedComparison& aligned() const { return aligned_; }
  const ChaosProfile& chaos() const { return chaos_; }

 private:
  const AlignedComparison& aligned_;
  const Record centre_;
  const SampleWeights weights_;
  const ChaosProfile chaos_;
  const std::map<std::string, PhysicalResponse> responses_;
  ModelContext context_;
};

struct EffectProfile {
  std::string effect;
  std::vector<std::string> nuisance_terms;  // the record's instrumental terms, refitted at each value
  ParameterEstimate alone;                  // the record's own fit of the parameter (full sigma)
  double min_rss = 0.0;                     // RSS at alone.value
  double scale = 0.0;                       // chi2 per unit RSS; 0: the record does not constrain it
  std::shared_ptr<const RecordModel> model;
  // (rss(theta) - min_rss) * scale; can be negative where the record's RSS has a lower minimum
  double chi2_at(double theta) const;
  ModelFit fit_at(double theta) const;
};

// The profile of `effect` on `model`, from the record's own fit `alone` (value and full sigma)
EffectProfile make_profile(std::shared_ptr<const RecordModel> model, const std::string& effect,
                           std::vector<std::string> nuisance_terms, const ParameterEstimate& alone);

}  // namespace analysis
