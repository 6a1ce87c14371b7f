// How far a simulated force record is from the measured one, per phase and
// per force component. Both records must be on the same times (resample
// first); signs as in record.h.
//
//   rmse_N           sqrt(mean((sim - meas)^2))
//   bias_N           mean(sim - meas): positive = the simulation is larger
//   peak_*_N         the sample of largest |value| within the phase, with its sign
//   peak_ratio       peak_simulated_N / peak_measured_N (NaN if the measured peak is 0)
//   peak_shift_s     time of the simulated peak - time of the measured peak
//   payload          mean vertical force over the record's last window_s (the
//                    weight of the gravel in the bucket once separated)
#pragma once

#include <optional>
#include <vector>

#include "analysis/phases.h"
#include "analysis/record.h"

namespace analysis {

struct ComponentMetrics {
  Component component;
  std::size_t samples = 0;
  double rmse_N = 0.0;
  double bias_N = 0.0;
  double peak_measured_N = 0.0;
  double peak_simulated_N = 0.0;
  double peak_ratio = 0.0;
  double peak_time_measured_s = 0.0;
  double peak_time_simulated_s = 0.0;
  double peak_shift_s = 0.0;
};

struct PhaseMetrics {
  std::optional<Phase> phase;  // nullopt: the whole record
  std::vector<ComponentMetrics> components;
  const ComponentMetrics* find(Component c) const;
};

struct PayloadMetrics {
  double window_s = 1.0;
  double measured_N = 0.0;
  double simulated_N = 0.0;
  double difference_N = 0.0;  // simulated - measured
};

struct MetricsTable {
  PhaseMetrics whole;
  std::vector<PhaseMetrics> phases;  // one per non-empty phase, in time order
  PayloadMetrics payload;
  const PhaseMetrics* find(Phase phase) const;
};

// Metrics of one component over samples [begin, end).
ComponentMetrics component_metrics(const Record& measured, const Record& simulated, Component c, std::size_t begin,
                                   std::size_t end);

// Throws std::invalid_argument if the records' times differ (by more than 1e-9 s)
// or the segmentation does not match their length. Components: those in both.
MetricsTable compute_metrics(const Record& measured, const Record& simulated, const PhaseSegmentation& phases,
                             double payload_window_s = 1.0);

// Checks that two records share their times (1e-9 s) and returns the components both carry.
std::vector<Component> common_components(const Record& a, const Record& b);

}  // namespace analysis
