#include "analysis/preprocessing.h"

#include <sstream>

#include "analysis/resampling.h"
#include "analysis/robust_statistics.h"

namespace analysis {

std::string PreprocessLog::to_string() const {
  std::ostringstream out;
  for (const PreprocessStep& step : steps)
    out << step.name << ": " << step.description << " (" << step.samples_affected << " samples)\n";
  return out.str();
}

PreprocessResult preprocess(const Record& input, const PreprocessOptions& options,
                            std::optional<std::span<const double>> target_times_s) {
  check_consistent(input);
  PreprocessResult result;
  result.record = input;
  Record& record = result.record;

  if (options.remove_spikes) {
    std::ostringstream description;
    std::size_t replaced = 0;
    for (Component c : record.components()) {
      HampelResult filtered = hampel_filter(record.force(c), options.hampel);
      description << component_column(c) << ": " << filtered.replaced.size() << " replaced; ";
      replaced += filtered.replaced.size();
      record.force(c) = std::move(filtered.values);
    }
    description << "Hampel filter, +-" << options.hampel.half_window << " samples, " << options.hampel.threshold_sigmas
                << " sigma";
    result.log.steps.push_back({"spike removal", description.str(), replaced});
  }

  for (Component c : record.components())
    result.noise_sigma_N[static_cast<std::size_t>(c)] = noise_sigma_from_differences(record.force(c));

  if (options.shift_time_to_contact) {
    const FirstContact contact = find_first_contact(record, options.contact);
    for (double& t : record.time_s) t -= contact.time_s;
    std::ostringstream description;
    description << "first contact at " << contact.time_s << " s of the original clock (threshold "
                << contact.threshold_N << " N above a noise level of " << contact.noise_level_N
                << " N); all times shifted by " << -contact.time_s << " s";
    result.log.steps.push_back({"time zero at first contact", description.str(), record.size()});
    result.contact = contact;
  }

  if (target_times_s) {
    const std::vector<double> inside = times_within(record, *target_times_s);
    const std::size_t dropped = target_times_s->size() - inside.size();
    const std::size_t original = record.size();
    record = resample_linear(record, inside);
    std::ostringstream description;
    description << original << " samples interpolated linearly onto " << inside.size() << " target times";
    if (dropped > 0) description << "; " << dropped << " targets outside the measured time range left out";
    result.log.steps.push_back({"resampling", description.str(), inside.size()});
  }
  return result;
}

}  // namespace analysis
