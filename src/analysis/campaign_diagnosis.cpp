#include "analysis/campaign_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/tools/minima.hpp>

#include "analysis/chi2_interval.h"
#include "analysis/metrics.h"

namespace analysis {

double SharedEffectFit::significance() const {
  return sigma > 0.0 && std::isfinite(sigma) ? std::abs(value - baseline) / sigma : 0.0;
}

double SharedEffectFit::consistency_p() const {
  if (records < 2) return 1.0;
  const boost::math::chi_squared chi2(static_cast<double>(records - 1));
  return boost::math::cdf(boost::math::complement(chi2, std::max(0.0, chi2_at_value)));
}

namespace {

std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// the campaign's profiles of one effect, one per record that screened it
struct JointProfile {
  std::string effect;
  std::vector<std::pair<std::size_t, const EffectProfile*>> profiles;  // record index, profile
  double chi2_at(double theta) const {
    double sum = 0.0;
    for (const auto& [record, profile] : profiles) sum += profile->chi2_at(theta);
    return sum;
  }
};

std::map<std::string, JointProfile> joint_profiles(const std::vector<Diagnosis>& records) {
  std::map<std::string, JointProfile> out;
  for (std::size_t r = 0; r < records.size(); ++r)
    for (const EffectProfile& p : records[r].profiles) {
      JointProfile& j = out[p.effect];
      j.effect = p.effect;
      j.profiles.emplace_back(r, &p);
    }
  return out;
}

// the joint value: a grid over the catalogue's range and the records' own values, then Brent
// between the best point's neighbours
SharedEffectFit fit_jointly(const JointProfile& joint, const std::vector<std::string>& names) {
  const EffectInfo& info = *find_effect(joint.effect);
  SharedEffectFit f;
  f.effect = joint.effect;
  f.unit = info.unit;
  f.baseline = joint.profiles.front().second->alone.baseline;
  std::vector<double> grid;
  const int points = 61;
  for (int g = 0; g < points; ++g) grid.push_back(info.min + (info.max - info.min) * g / (points - 1));
  for (const auto& [record, profile] : joint.profiles) {
    if (profile->alone.baseline != f.baseline) f.baselines_differ = true;
    f.per_record.emplace_back(names[record], profile->alone);
    if (profile->scale > 0.0) ++f.records;
    grid.push_back(std::clamp(profile->alone.value, info.min, info.max));
  }
  grid.push_back(f.baseline);
  std::sort(grid.begin(), grid.end());
  std::size_t best = 0;
  std::vector<double> chi2;
  for (double theta : grid) chi2.push_back(joint.chi2_at(theta));
  for (std::size_t k = 1; k < grid.size(); ++k)
    if (chi2[k] < chi2[best]) best = k;
  const double lo = grid[best > 0 ? best - 1 : 0], hi = grid[std::min(best + 1, grid.size() - 1)];
  std::uintmax_t iterations = 100;
  const auto refined = boost::math::tools::brent_find_minima([&](double t) { return joint.chi2_at(t); }, lo, hi,
                                                             std::numeric_limits<double>::digits / 2, iterations);
  f.value = refined.second < chi2[best] ? refined.first : grid[best];
  f.chi2_at_value = std::min(refined.second, chi2[best]);
  f.delta_chi2 = joint.chi2_at(f.baseline) - f.chi2_at_value;
  f.sigma = chi2_interval_half_width([&](double t) { return joint.chi2_at(t); }, f.value, info.min, info.max);
  // records that disagree beyond their sigmas (p < 0.05; each sigma is itself estimated from a
  // few replicates): the sigma and the evidence scaled by the Birge ratio chi2 / (records - 1)
  const double ratio = f.records > 1 ? f.chi2_at_value / static_cast<double>(f.records - 1) : 0.0;
  if (ratio > 1.0 && f.consistency_p() < 0.05) {
    f.scale_factor = std::sqrt(ratio);
    f.sigma *= f.scale_factor;
    f.delta_chi2 /= ratio;
  }
  return f;
}

// the record's cell whose error the effect lowers most, on the record's own grid
std::pair<std::optional<Phase>, Component> named_cell(const AlignedComparison& a, const ModelFit& without,
                                                      const ModelFit& with) {
  const MetricsTable before = compute_metrics(a.measured, without.prediction, a.phases);
  const MetricsTable after = compute_metrics(a.measured, with.prediction, a.phases);
  std::pair<std::optional<Phase>, Component> best{std::nullopt, Component::horizontal};
  double best_drop = -std::numeric_limits<double>::infinity();
  auto scan = [&](const PhaseMetrics& b, const PhaseMetrics& e) {
    for (std::size_t c = 0; c < b.components.size() && c < e.components.size(); ++c) {
      const double drop = b.components[c].rmse_N - e.components[c].rmse_N;
      if (drop > best_drop) best_drop = drop, best = {b.phase, b.components[c].component};
    }
  };
  scan(before.whole, after.whole);
  for (std::size_t p = 0; p < before.phases.size() && p < after.phases.size(); ++p) scan(before.phases[p], after.phases[p]);
  return best;
}

class CampaignStages {
 public:
  CampaignStages(const std::vector<CampaignRecord>& records, const DiagnosisOptions& options)
      : records_(records), options_(options) {}
  CampaignDiagnosis run();

 private:
  void diagnose_records();
  void fit_shared();
  bool confirm(const SharedEffectFit& f);
  Record simulate(const CampaignRecord& record, const std::vector<std::string>& overrides);
  void conclude();

  const std::vector<CampaignRecord>& records_;
  const DiagnosisOptions& options_;
  CampaignDiagnosis d_;
};

void CampaignStages::diagnose_records() {
  DiagnosisOptions each = options_;
  each.profiles = true;
  for (const CampaignRecord& r : records_) {
    d_.names.push_back(r.name);
    d_.records.push_back(diagnose(r.input, each));
    d_.runs_spent += d_.records.back().runs_spent;
  }
}

void CampaignStages::fit_shared() {
  for (const auto& [effect, joint] : joint_profiles(d_.records)) d_.shared.push_back(fit_jointly(joint, d_.names));
  std::sort(d_.shared.begin(), d_.shared.end(),
            [](const SharedEffectFit& a, const SharedEffectFit& b) { return a.delta_chi2 > b.delta_chi2; });
  if (d_.shared.empty()) {
    d_.messages.push_back("no physical candidate was screened on any record: nothing is fitted jointly");
    return;
  }
  const SharedEffectFit& best = d_.shared.front();
  // said whether or not it is named: records that disagree are a finding of their own
  if (best.consistency_p() < 0.01)
    d_.messages.push_back("the records disagree on " + best.effect + ": chi2 " + fmt(best.chi2_at_value) + " at the joint value for " +
                          std::to_string(best.records - 1) + " degrees of freedom (p = " + fmt(best.consistency_p(), 2) +
                          "); one value does not explain them all");
  if (!(best.delta_chi2 > options_.selection_delta_bic && best.significance() > options_.min_significance)) {
    d_.messages.push_back("no shared physical effect: the best, " + best.effect + " at " + fmt(best.value, 4) + " ± " +
                          fmt(best.sigma, 2) + " " + best.unit + ", lowers the joint chi2 by " + fmt(best.delta_chi2) +
                          " (" + fmt(best.significance(), 2) + " sigma)");
    return;
  }
  std::vector<std::string> tied{best.effect};
  for (std::size_t k = 1; k < d_.shared.size(); ++k)
    if (best.delta_chi2 - d_.shared[k].delta_chi2 < options_.ambiguity_delta_bic) tied.push_back(d_.shared[k].effect);
  if (tied.size() > 1) {
    Ambiguity a;
    a.effects = tied;
    for (const std::string& e : tied) a.separating_measurements.push_back(separating_measurement(e));
    a.message = "the campaign's joint fit cannot tell these shared effects apart (their evidence within " +
                fmt(options_.ambiguity_delta_bic) + " of each other)";
    d_.ambiguity = a;
    return;
  }
  if (best.baselines_differ)
    d_.messages.push_back("the records' scenes hold different model values of " + best.effect +
                          ": the joint value is one absolute value for all, its significance against the first's");
  if (!options_.confirm_on_new_piles || confirm(best)) d_.named = best;
  else d_.suspect = best;
}

Record CampaignStages::simulate(const CampaignRecord& record, const std::vector<std::string>& overrides) {
  ++d_.runs_spent;
  const AlignedComparison& a = *record.input.aligned;
  return on_grid(align_simulation(a.measured, record.input.simulator(overrides), record.input.alignment).record,
                 a.measured.time_s);
}

// the joint value held, on every record's new piles: no cell worse, the named errors lower in sum
bool CampaignStages::confirm(const SharedEffectFit& f) {
  const EffectInfo& info = *find_effect(f.effect);
  double named_change_N = 0.0;
  std::vector<std::string> worse;
  for (std::size_t r = 0; r < records_.size(); ++r) {
    const DiagnosisInput& in = records_[r].input;
    const auto profile = std::find_if(d_.records[r].profiles.begin(), d_.records[r].profiles.end(),
                                      [&](const EffectProfile& p) { return p.effect == f.effect; });
    if (!in.simulator || in.confirmation_piles.empty() || profile == d_.records[r].profiles.end()) {
      d_.messages.push_back(d_.names[r] + ": no confirmation of " + f.effect + " (no simulator, piles or profile)");
      continue;
    }
    const ModelFit without = profile->model->fit(profile->nuisance_terms);
    const ModelFit with = profile->fit_at(f.value);
    const auto [phase, component] = named_cell(*in.aligned, without, with);
    const std::string set = scene_override(info, f.value, scene_key_value(info, in.scene_values));
    if (in.prepare_runs) {
      std::vector<std::vector<std::string>> batch;
      for (const auto& pile : in.confirmation_piles) {
        batch.push_back(pile);
        batch.push_back(pile);
        batch.back().push_back(set);
      }
      in.prepare_runs(batch);
    }
    std::vector<PilePredictions> piles;
    for (const auto& pile : in.confirmation_piles) {
      std::vector<std::string> changed = pile;
      changed.push_back(set);
      piles.push_back({with_instrumental_terms(simulate(records_[r], pile), without),
                       with_instrumental_terms(simulate(records_[r], changed), with)});
    }
    RecordConfirmation c{d_.names[r],
                         confirm_on_piles(in.aligned->measured, piles, in.aligned->phases, profile->model->chaos(), phase,
                                          component, options_.confirmation),
                         phase, component};
    c.confirmation.effect = c.confirmation.term = f.effect;
    c.confirmation.method = std::to_string(piles.size()) + " new piles of " + d_.names[r];
    for (const ConfirmedCell& cell : c.confirmation.cells) {
      if (cell.phase == phase && cell.component == component) named_change_N += cell.change_N();
      if (cell.worse) worse.push_back(d_.names[r] + ": " + c.confirmation.reason);
    }
    d_.confirmations.push_back(std::move(c));
  }
  if (d_.confirmations.empty()) {
    d_.messages.push_back(f.effect + " was not confirmed on new piles: no record had confirmation piles");
    return true;
  }
  if (named_change_N >= 0.0)
    d_.messages.push_back(f.effect + " at " + fmt(f.value, 4) + " does not lower the records' named errors on new piles "
                          "(summed change +" + fmt(named_change_N) + " N)");
  for (const std::string& w : worse) d_.messages.push_back(f.effect + " makes an error worse on " + w);
  const bool confirmed = named_change_N < 0.0 && worse.empty();
  if (!confirmed) d_.messages.push_back(f.effect + " is a suspect, not a cause");
  return confirmed;
}

void CampaignStages::conclude() {
  const bool record_cause = std::any_of(d_.records.begin(), d_.records.end(),
                                        [](const Diagnosis& r) { return r.verdict == Verdict::cause_found; });
  const bool discrepancy = std::any_of(d_.records.begin(), d_.records.end(), [](const Diagnosis& r) {
    return r.verdict != Verdict::no_significant_discrepancy;
  });
  if (d_.named || record_cause) d_.verdict = Verdict::cause_found;
  else if (discrepancy || d_.suspect || d_.ambiguity) d_.verdict = Verdict::unexplained_residual;
  else d_.verdict = Verdict::no_significant_discrepancy;
}

CampaignDiagnosis CampaignStages::run() {
  if (records_.empty()) throw std::invalid_argument("campaign: no records");
  diagnose_records();
  fit_shared();
  conclude();
  return std::move(d_);
}

}  // namespace

CampaignDiagnosis diagnose_campaign(const std::vector<CampaignRecord>& records, const DiagnosisOptions& options) {
  CampaignStages stages(records, options);
  return stages.run();
}

}  // namespace analysis
