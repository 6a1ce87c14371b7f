#include "analysis/comparison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/prediction_band.h"

namespace analysis {

Record ScatterBand::centre_record() const {
  Record r;
  r.time_s = time_s;
  r.force_N = centre_N;
  return r;
}

ScatterBand band_from_replicates(std::span<const Record> replicates, BandKind kind, double k, std::size_t new_draws) {
  if (replicates.empty()) throw std::invalid_argument("band: no replicate records");
  if (kind != BandKind::min_max && replicates.size() < 2)
    throw std::invalid_argument("band: mean +- k std needs at least two replicates");
  const double std_factor = kind == BandKind::prediction ? prediction_factor(replicates.size(), gaussian_coverage(k), new_draws) : k;
  std::vector<Component> components = replicates.front().components();
  for (const Record& r : replicates) {
    const std::vector<Component> both = common_components(replicates.front(), r);
    components.erase(std::remove_if(components.begin(), components.end(),
                                    [&](Component c) { return std::find(both.begin(), both.end(), c) == both.end(); }),
                     components.end());
  }
  ScatterBand band;
  band.time_s = replicates.front().time_s;
  band.replicates = replicates.size();
  band.members.assign(replicates.begin(), replicates.end());
  band.new_draws = new_draws;
  if (kind == BandKind::prediction) band.coverage = gaussian_coverage(k);
  const std::size_t n = band.time_s.size();
  const auto count = static_cast<double>(replicates.size());
  for (Component c : components) {
    const auto ci = static_cast<std::size_t>(c);
    band.centre_N[ci].resize(n);
    band.half_width_N[ci].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0, lo = replicates.front().force(c)[i], hi = lo;
      for (const Record& r : replicates) {
        sum += r.force(c)[i];
        lo = std::min(lo, r.force(c)[i]);
        hi = std::max(hi, r.force(c)[i]);
      }
      if (kind == BandKind::min_max) {
        band.centre_N[ci][i] = 0.5 * (lo + hi);
        band.half_width_N[ci][i] = 0.5 * (hi - lo);
      } else {
        const double m = sum / count;
        double squares = 0.0;
        for (const Record& r : replicates) squares += (r.force(c)[i] - m) * (r.force(c)[i] - m);
        band.centre_N[ci][i] = m;
        band.half_width_N[ci][i] = std_factor * std::sqrt(squares / (count - 1.0));
      }
    }
  }
  return band;
}

ScatterBand band_from_single(const Record& simulated) {
  check_consistent(simulated);
  ScatterBand band;
  band.time_s = simulated.time_s;
  band.replicates = 1;
  for (Component c : simulated.components()) {
    band.centre_N[static_cast<std::size_t>(c)] = simulated.force(c);
    band.half_width_N[static_cast<std::size_t>(c)].assign(simulated.size(), 0.0);
  }
  return band;
}

const ComponentComparison* Comparison::find(std::optional<Phase> phase, Component c) const {
  for (const ComponentComparison& cc : components)
    if (cc.phase == phase && cc.component == c) return &cc;
  return nullptr;
}

namespace {

// the mean of each record's force c over [begin, end)
std::vector<double> phase_means(std::span<const Record> records, Component c, std::size_t begin, std::size_t end) {
  std::vector<double> means;
  for (const Record& r : records) {
    double sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) sum += r.force(c)[i];
    means.push_back(sum / static_cast<double>(end - begin));
  }
  return means;
}

// T of the phase-mean rule over [begin, end) (comparison.h); 0 with fewer than two members
double phase_mean_tolerance_N(const ScatterBand& band, std::span<const Record> measured_series, Component c,
                              std::size_t begin, std::size_t end, double noise_width_N, double cell_coverage) {
  if (band.members.size() < 2) return 0.0;
  const double scatter_N =
      mean_difference_half_width(phase_means(band.members, c, begin, end),
                                 phase_means(measured_series, c, begin, end), band.new_draws, cell_coverage);
  return std::sqrt(scatter_N * scatter_N + noise_width_N * noise_width_N);
}

// The factor that takes a prediction band's half-width from its own coverage to the cell's
// (the family's share of each cell; 1 for other bands or without the family rule). A pile's
// chaos is partly a level that lasts a phase (the payload it holds): then one cell's samples
// lie outside the band together, and a cell at the band's own 95 % is a 5 % test of its own.
// On the small dig 12 of 20 null records had a cell judged so out of its 15 (8 of them the
// held payload's vertical force); the family's coverage is asked of every rule.
double family_widening(const ScatterBand& band, double cell_coverage) {
  if (band.coverage <= 0.0 || cell_coverage <= band.coverage || band.replicates < 2) return 1.0;
  return prediction_factor(band.replicates, cell_coverage, band.new_draws) /
         prediction_factor(band.replicates, band.coverage, band.new_draws);
}

ComponentComparison judge(const Record& measured, std::span<const Record> measured_series, const ScatterBand& band,
                          Component c, std::size_t begin, std::size_t end, double noise_sigma_N, double cell_coverage,
                          const SignificanceOptions& options) {
  ComponentComparison out;
  out.component = c;
  out.samples = end - begin;
  const auto ci = static_cast<std::size_t>(c);
  const double noise_width_N = options.noise_sigmas * noise_sigma_N;
  const double widening = family_widening(band, cell_coverage);
  double residual_sum = 0.0, tolerance_sum = 0.0;
  std::size_t outside = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const double r = measured.force(c)[i] - band.centre_N[ci][i];
    const double h = widening * band.half_width_N[ci][i];
    const double tau = std::sqrt(h * h + noise_width_N * noise_width_N);
    residual_sum += r;
    tolerance_sum += tau;
    if (std::abs(r) > tau) ++outside;
  }
  const auto n = static_cast<double>(out.samples);
  out.mean_residual_N = residual_sum / n;
  out.mean_tolerance_N = tolerance_sum / n;
  out.outside_fraction = static_cast<double>(outside) / n;
  if (options.mean_family_sigmas > 0.0)
    out.phase_mean_tolerance_N = phase_mean_tolerance_N(band, measured_series, c, begin, end, noise_width_N, cell_coverage);
  const bool offset = std::abs(out.mean_residual_N) > out.mean_tolerance_N ||
                      (out.phase_mean_tolerance_N > 0.0 && std::abs(out.mean_residual_N) > out.phase_mean_tolerance_N);
  const bool shape = out.outside_fraction > options.max_outside_fraction;
  out.significant = offset || shape;
  out.reason = offset && shape ? "offset and shape" : offset ? "offset" : shape ? "shape" : "";
  return out;
}

}  // namespace

Comparison compare(const Record& measured, const ScatterBand& band, const PhaseSegmentation& phases,
                   const PerComponent& noise_sigma_N, const SignificanceOptions& options,
                   std::span<const Record> measured_series) {
  const Record centre = band.centre_record();
  Comparison result;
  result.metrics = compute_metrics(measured, centre, phases);
  const std::vector<Component> components = common_components(measured, centre);
  auto check_samples = [&](std::span<const Record> records, const char* what) {
    for (const Record& r : records)
      for (Component c : components)
        if (r.force(c).size() != band.time_s.size())
          throw std::invalid_argument(std::string("comparison: ") + what + " lacks samples of the " +
                                      std::string(component_name(c)) + " force");
  };
  check_samples(band.members, "a replicate of the band");
  check_samples(measured_series, "a record of the measured series");
  const double cells = static_cast<double>(components.size() * (phases.intervals.size() + 1));
  const double cell_coverage =
      options.mean_family_sigmas > 0.0 ? 1.0 - (1.0 - gaussian_coverage(options.mean_family_sigmas)) / cells : 0.0;
  auto add = [&](std::optional<Phase> phase, std::size_t begin, std::size_t end) {
    for (Component c : components) {
      ComponentComparison cc =
          judge(measured, measured_series, band, c, begin, end, noise_sigma_N[static_cast<std::size_t>(c)], cell_coverage, options);
      cc.phase = phase;
      result.any_significant = result.any_significant || cc.significant;
      result.components.push_back(std::move(cc));
    }
  };
  add(std::nullopt, 0, measured.size());
  for (const PhaseInterval& interval : phases.intervals) add(interval.phase, interval.begin, interval.end);
  return result;
}

}  // namespace analysis
