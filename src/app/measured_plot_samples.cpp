#include "app/measured_plot_samples.h"

#include "analysis/measured_data.h"
#include "analysis/preprocessing.h"

namespace app {

std::vector<render::ForceSample> measured_plot_samples(const std::filesystem::path& file) {
  const analysis::MeasuredData measured = analysis::load_measured(file);
  const analysis::PreprocessResult pre = analysis::preprocess(measured.record);
  const analysis::Record& r = pre.record;
  std::vector<render::ForceSample> samples;
  for (std::size_t i = 0; i < r.size(); ++i)
    samples.push_back({r.time_s[i], r.force(analysis::Component::horizontal)[i],
                       r.force(analysis::Component::vertical)[i]});
  return samples;
}

}  // namespace app
