#include "analysis/confirmation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/instrumental_effects.h"
#include "analysis/metrics.h"

namespace analysis {

namespace {

// one cell's RMSE of a prediction against the measurement
struct CellError {
  std::optional<Phase> phase;  // empty: the whole record
  Component component;
  double rmse_N;
};

// every cell's RMSE of `prediction` against the measurement: the whole record, then each phase
std::vector<CellError> cell_errors(const Record& measured, const Record& prediction, const PhaseSegmentation& phases) {
  const MetricsTable t = compute_metrics(measured, prediction, phases);
  std::vector<CellError> cells;
  auto add = [&](const PhaseMetrics& p) {
    for (const ComponentMetrics& m : p.components) cells.push_back({p.phase, m.component, m.rmse_N});
  };
  add(t.whole);
  for (const PhaseMetrics& p : t.phases) add(p);
  return cells;
}

// RMS over the cell of the chaos profile's standard deviation (0 where it has none)
double cell_scatter_N(const ChaosProfile& chaos, const PhaseSegmentation& phases, const ConfirmedCell& cell,
                      std::size_t samples) {
  const std::vector<double>& var = chaos.variance[static_cast<std::size_t>(cell.component)];
  if (var.size() != samples) return 0.0;
  std::size_t begin = 0, end = samples;
  if (cell.phase) {
    const PhaseInterval* interval = phases.find(*cell.phase);
    if (!interval) return 0.0;
    begin = interval->begin;
    end = interval->end;
  }
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += var[i];
  return end > begin ? std::sqrt(sum / static_cast<double>(end - begin)) : 0.0;
}

std::string cell_name(const ConfirmedCell& c) {
  return std::string(c.phase ? phase_name(*c.phase) : "whole record") + " " + std::string(component_name(c.component));
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

Confirmation confirm_on_piles(const Record& measured, const std::vector<PilePredictions>& piles,
                              const PhaseSegmentation& phases, const ChaosProfile& chaos,
                              std::optional<Phase> named_phase, Component named_component,
                              const ConfirmationOptions& options) {
  if (piles.empty()) throw std::invalid_argument("confirmation: no piles");
  Confirmation out;
  out.piles = piles.size();
  const auto k = static_cast<double>(piles.size());
  std::vector<std::vector<double>> changes;  // per cell, one per pile
  for (const PilePredictions& pile : piles) {
    const std::vector<CellError> without = cell_errors(measured, pile.without, phases);
    const std::vector<CellError> with = cell_errors(measured, pile.with, phases);
    if (out.cells.empty()) {
      for (const CellError& e : without) out.cells.push_back({e.phase, e.component});
      changes.resize(out.cells.size());
    }
    for (std::size_t i = 0; i < out.cells.size() && i < without.size() && i < with.size(); ++i) {
      out.cells[i].rmse_without_N += without[i].rmse_N / k;
      out.cells[i].rmse_with_N += with[i].rmse_N / k;
      changes[i].push_back(with[i].rmse_N - without[i].rmse_N);
    }
  }
  for (std::size_t i = 0; i < out.cells.size(); ++i) {
    ConfirmedCell& c = out.cells[i];
    double var = 0.0;
    for (double d : changes[i]) var += (d - c.change_N()) * (d - c.change_N());
    c.change_sigma_N = changes[i].size() > 1 ? std::sqrt(var / (k - 1.0) / k) : 0.0;
    c.scatter_N = cell_scatter_N(chaos, phases, c, measured.size());
    c.worse = c.change_N() > options.worse_sigmas * c.change_sigma_N &&
              c.change_N() > options.floor_fraction * c.rmse_without_N && c.change_N() > c.scatter_N;
  }
  for (const ConfirmedCell& c : out.cells)
    if (c.phase == named_phase && c.component == named_component) out.lowers_named_error = c.change_N() < 0.0;
  std::ostringstream why;
  if (!out.lowers_named_error) why << "it does not lower the error it was named for on these piles";
  for (const ConfirmedCell& c : out.cells)
    if (c.worse)
      why << (why.tellp() > 0 ? "; " : "") << "it makes the " << cell_name(c) << " error worse (" << fmt(c.rmse_without_N)
          << " -> " << fmt(c.rmse_with_N) << " N, the change +- " << fmt(c.change_sigma_N) << " N, a pile's scatter there "
          << fmt(c.scatter_N) << " N)";
  out.reason = why.str();
  out.confirmed = out.reason.empty();
  return out;
}

Record with_instrumental_terms(const Record& record, const ModelFit& fit) {
  Record out = record;
  PerComponent offset{};
  bool any_offset = false;
  for (const ParameterEstimate& p : fit.parameters)
    if (p.name == "time_lag") out = instrumental::time_lag(out, p.value);
  for (const ParameterEstimate& p : fit.parameters)
    if (p.name == "sensor_gain") out = instrumental::sensor_gain(out, p.value);
  for (const ParameterEstimate& p : fit.parameters)
    for (Component c : kAllComponents)
      if (p.name == "sensor_offset." + std::string(component_column(c))) {
        offset[static_cast<std::size_t>(c)] = p.value;
        any_offset = true;
      }
  return any_offset ? instrumental::sensor_offset(out, offset) : out;
}

}  // namespace analysis
