#include "analysis/instrumental_effects.h"

#include <algorithm>

#include "analysis/resampling.h"
#include "analysis/seeded_random.h"

namespace analysis::instrumental {

Record sensor_offset(const Record& record, const PerComponent& offset_N) {
  check_consistent(record);
  Record out = record;
  for (Component c : out.components())
    for (double& f : out.force(c)) f += offset_N[static_cast<std::size_t>(c)];
  return out;
}

Record sensor_gain(const Record& record, double gain) {
  check_consistent(record);
  Record out = record;
  for (Component c : out.components())
    for (double& f : out.force(c)) f *= gain;
  return out;
}

Record time_lag(const Record& record, double lag_s) {
  check_consistent(record);
  Record out = record;
  for (Component c : out.components())
    for (std::size_t i = 0; i < out.size(); ++i)
      out.force(c)[i] = interpolate_linear(record.time_s, record.force(c), record.time_s[i] - lag_s);
  return out;
}

Record spikes(const Record& record, const SpikeOptions& options, std::vector<std::size_t>* positions) {
  check_consistent(record);
  Record out = record;
  const std::vector<Component> components = out.components();
  if (out.size() < options.width_samples || components.empty()) return out;
  SeededRandom random(options.seed);
  for (std::size_t k = 0; k < options.count; ++k) {
    const std::size_t start = random.index(out.size() - options.width_samples + 1);
    const Component c = components[random.index(components.size())];
    const double size_N = random.sign() * options.amplitude_N * random.uniform(0.5, 1.0);
    for (std::size_t i = start; i < start + options.width_samples; ++i) out.force(c)[i] += size_N;
    if (positions) positions->push_back(start);
  }
  return out;
}

Record sensor_noise(const Record& record, double sigma_N, std::uint64_t seed) {
  check_consistent(record);
  Record out = record;
  SeededRandom random(seed);
  for (Component c : out.components())
    for (double& f : out.force(c)) f += sigma_N * random.normal();
  return out;
}

}  // namespace analysis::instrumental
