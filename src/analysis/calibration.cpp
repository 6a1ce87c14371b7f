#include "analysis/calibration.h"

#include <Eigen/Dense>
#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>

#include "analysis/aligned_comparison.h"
#include "analysis/effect_catalogue.h"
#include "analysis/robust_statistics.h"

namespace analysis {

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

std::string with_unit(double v, const std::string& unit) { return number_text(v) + (unit.empty() ? "" : " " + unit); }

double parse_value(std::string_view spec, std::string_view text, const char* what) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
    throw std::invalid_argument("--param " + std::string(spec) + ": " + what + " '" + std::string(text) +
                                "' is not a number");
  return v;
}

// the two force components fitted (fx, fz): those both records carry
const Component kFitted[] = {Component::horizontal, Component::vertical};

}  // namespace

CalibrationParameter parse_calibration_parameter(std::string_view spec) {
  const std::size_t equals = spec.find('=');
  const std::string name(spec.substr(0, equals));
  const EffectInfo* effect = find_effect(name);
  if (!effect) throw std::invalid_argument("--param " + std::string(spec) + ": " + unknown_effect_message(name));
  if (effect->kind != EffectKind::physical)
    throw std::invalid_argument("--param " + name + ": an instrumental effect acts on the recorded forces, not on the " +
                                "simulation, so re-simulating cannot calibrate it; fit it with `bucketdem diagnose " +
                                "--candidates " + name + "`");
  if (effect->id == Effect::bucket_geometry)
    throw std::invalid_argument("--param " + name + ": a choice between two meshes, not a continuous parameter; " +
                                "compare the two with `bucketdem diagnose --candidates " + name + "`");
  if (!effect->implemented)
    throw std::invalid_argument("--param " + name + ": `bucketdem run` does not read " + effect->scene_key + " yet");
  CalibrationParameter p{name, effect->min, effect->max, effect->baseline};
  if (equals != std::string_view::npos) {
    const std::string_view rest = spec.substr(equals + 1);
    const std::size_t c1 = rest.find(':');
    if (c1 == std::string_view::npos)
      throw std::invalid_argument("--param " + std::string(spec) + ": expected NAME=LO:HI or NAME=LO:HI:START");
    const std::size_t c2 = rest.find(':', c1 + 1);
    p.lower = parse_value(spec, rest.substr(0, c1), "lower bound");
    p.upper = parse_value(spec, rest.substr(c1 + 1, c2 == std::string_view::npos ? std::string_view::npos : c2 - c1 - 1),
                          "upper bound");
    if (c2 != std::string_view::npos) {
      p.start = parse_value(spec, rest.substr(c2 + 1), "start");
      p.start_given = true;
    }
  }
  std::ostringstream range_text;  // a stream: GCC 12 -O3 warns falsely (-Wrestrict) on "[" + std::string
  range_text << "[" << number_text(effect->min) << ", " << number_text(effect->max) << "]"
             << (effect->unit.empty() ? "" : " " + effect->unit);
  const std::string range = range_text.str();
  if (p.lower < effect->min || p.upper > effect->max)
    throw std::invalid_argument("--param " + std::string(spec) + ": the bounds must lie within " + name +
                                "'s catalogue range " + range + " (the range the model is valid in)");
  if (!(p.lower < p.upper))
    throw std::invalid_argument("--param " + std::string(spec) + ": the lower bound must be below the upper one");
  if (p.start_given && (p.start < p.lower || p.start > p.upper))
    throw std::invalid_argument("--param " + std::string(spec) + ": the start must lie within the bounds");
  if (!p.start_given && (p.start < p.lower || p.start > p.upper)) p.start = 0.5 * (p.lower + p.upper);
  return p;
}

namespace {

// One record's fixed comparison: the measurement preprocessed and resampled once,
// on the grid of the first run's alignment; every later run is re-zeroed and put on it.
struct RecordGrid {
  bool ready = false;
  Record measured;  // on the grid
  std::vector<Component> components;
};

struct Evaluation {
  double objective = 0.0;
  std::vector<double> record_objective;
  std::vector<std::vector<double>> residuals;     // per record: fx then fz, on the grid
  std::vector<std::array<double, 2>> rmse_N;      // per record: fx, fz
  int new_runs = 0;
};

class Evaluator {
 public:
  explicit Evaluator(const CalibrationProblem& problem)
      : problem_(problem), grids_(problem.records.size()), cache_(problem.simulators.size()) {}

  // the --set overrides of simulator s at theta
  std::vector<std::string> overrides(const std::vector<double>& theta, std::size_t s) const {
    std::vector<std::string> out;
    const std::span<const std::pair<std::string, double>> values =
        s < problem_.scene_values.size() ? std::span<const std::pair<std::string, double>>(problem_.scene_values[s])
                                         : std::span<const std::pair<std::string, double>>();
    for (std::size_t j = 0; j < theta.size(); ++j) {
      const EffectInfo& effect = *find_effect(problem_.parameters[j].name);
      out.push_back(scene_override(effect, theta[j], effect.relative ? scene_key_value(effect, values) : 1.0));
    }
    return out;
  }

  // simulator calls evaluating theta would need
  int misses(const std::vector<double>& theta) const {
    std::set<std::size_t> needed;
    for (const CalibrationRecord& r : problem_.records)
      if (!cache_[r.simulator].contains(overrides(theta, r.simulator))) needed.insert(r.simulator);
    return static_cast<int>(needed.size());
  }

  // has the runs that evaluating these thetas needs made at once (problem.prepare_runs)
  void prepare(const std::vector<std::vector<double>>& thetas) const {
    if (!problem_.prepare_runs) return;
    std::vector<std::pair<std::size_t, std::vector<std::string>>> needed;
    for (const std::vector<double>& theta : thetas)
      for (const CalibrationRecord& r : problem_.records) {
        std::pair<std::size_t, std::vector<std::string>> run{r.simulator, overrides(theta, r.simulator)};
        if (!cache_[r.simulator].contains(run.second) && std::find(needed.begin(), needed.end(), run) == needed.end())
          needed.push_back(std::move(run));
      }
    if (!needed.empty()) problem_.prepare_runs(needed);
  }

  Evaluation evaluate(const std::vector<double>& theta) {
    prepare({theta});
    Evaluation e;
    for (std::size_t k = 0; k < problem_.records.size(); ++k) {
      const CalibrationRecord& r = problem_.records[k];
      const std::vector<std::string> key = overrides(theta, r.simulator);
      auto& runs = cache_[r.simulator];
      auto it = runs.find(key);
      if (it == runs.end()) {
        it = runs.emplace(key, problem_.simulators[r.simulator](key)).first;
        ++e.new_runs;
        ++runs_;
      }
      const std::vector<double> residual = residuals(k, it->second);
      const std::size_t n = grids_[k].measured.size();
      std::array<double, 2> rmse{0.0, 0.0};
      double rss = 0.0;
      for (std::size_t c = 0; c < grids_[k].components.size(); ++c) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += residual[c * n + i] * residual[c * n + i];
        rss += sum;
        rmse[grids_[k].components[c] == Component::horizontal ? 0 : 1] = std::sqrt(sum / static_cast<double>(n));
      }
      const double mean_square = rss / static_cast<double>(residual.size());
      e.objective += mean_square;
      e.record_objective.push_back(mean_square);
      e.residuals.push_back(residual);
      e.rmse_N.push_back(rmse);
    }
    return e;
  }

  int runs() const { return runs_; }
  const RecordGrid& grid(std::size_t record) const { return grids_[record]; }

 private:
  std::vector<double> residuals(std::size_t k, const Record& simulated) {
    RecordGrid& g = grids_[k];
    const AlignmentOptions alignment;
    if (!g.ready) {
      const AlignedComparison aligned =
          align_for_comparison(*problem_.records[k].measured, std::span<const Record>(&simulated, 1), alignment);
      g.measured = aligned.measured;
      for (Component c : kFitted)
        if (g.measured.has(c) && simulated.has(c)) g.components.push_back(c);
      if (g.components.empty())
        throw std::invalid_argument(problem_.records[k].name + ": neither fx nor fz in both the record and the run");
      g.ready = true;
    }
    const Record run = on_grid(align_simulation(g.measured, simulated, alignment).record, g.measured.time_s);
    std::vector<double> out;
    out.reserve(g.components.size() * g.measured.size());
    for (Component c : g.components) {
      if (!run.has(c)) throw std::invalid_argument(problem_.records[k].name + ": a run lacks " +
                                                   std::string(component_column(c)));
      for (std::size_t i = 0; i < g.measured.size(); ++i) out.push_back(run.force(c)[i] - g.measured.force(c)[i]);
    }
    return out;
  }

  const CalibrationProblem& problem_;
  std::vector<RecordGrid> grids_;
  std::vector<std::map<std::vector<std::string>, Record>> cache_;
  int runs_ = 0;
};

// lag-1 autocorrelation of a record's residuals, per component, averaged; in [0, 0.999]
double residual_rho(const std::vector<double>& residual, std::size_t components) {
  const std::size_t n = residual.size() / components;
  double rho = 0.0;
  for (std::size_t c = 0; c < components; ++c)
    rho += lag1_autocorrelation(std::span<const double>(residual.data() + c * n, n)) / static_cast<double>(components);
  return std::clamp(rho, 0.0, 0.999);
}

struct SearchStop {
  bool budget = false;
  std::exception_ptr error;
};

// The parameters to fit, each checked, with its start (the model's own value in the first
// scene unless given)
std::vector<CalibrationParameter> checked_parameters(const CalibrationProblem& problem) {
  if (problem.records.empty()) throw std::invalid_argument("calibrate: no measured record");
  if (problem.parameters.empty()) throw std::invalid_argument("calibrate: no parameter to fit");
  std::vector<CalibrationParameter> parameters = problem.parameters;
  std::set<std::string> names;
  for (CalibrationParameter& p : parameters) {
    if (!p.start_given && find_effect(p.name) && !problem.scene_values.empty()) {
      p.start = model_value(*find_effect(p.name), problem.scene_values.front());
      if (p.start < p.lower || p.start > p.upper) p.start = 0.5 * (p.lower + p.upper);
    }
    if (!find_effect(p.name) || find_effect(p.name)->kind != EffectKind::physical)
      throw std::invalid_argument("calibrate: " + p.name + " is not a physical catalogue effect");
    if (!names.insert(p.name).second) throw std::invalid_argument("calibrate: " + p.name + " given twice");
    if (!(p.lower < p.upper) || p.start < p.lower || p.start > p.upper)
      throw std::invalid_argument("calibrate: " + p.name + ": bounds or start out of order");
  }
  return parameters;
}

// how the --max-runs budget splits between the search and the uncertainty's probes
struct RunBudget {
  int per_trial = 0;  // runs per trial: one per simulator the records use
  int reserved = 0;   // kept for the finite differences
  int search = 0;
};

RunBudget run_budget(const CalibrationProblem& problem, const CalibrationOptions& options) {
  std::set<std::size_t> simulators_used;
  for (const CalibrationRecord& r : problem.records) {
    if (!r.measured || r.simulator >= problem.simulators.size())
      throw std::invalid_argument("calibrate: record " + r.name + " without measurement or simulator");
    simulators_used.insert(r.simulator);
  }
  RunBudget b;
  b.per_trial = static_cast<int>(simulators_used.size());
  b.reserved = options.uncertainty ? static_cast<int>(problem.parameters.size()) * b.per_trial : 0;
  b.search = options.max_runs - b.reserved;
  if (b.search < b.per_trial)
    throw std::invalid_argument("calibrate: --max-runs " + std::to_string(options.max_runs) + " leaves no run for the " +
                                "search (" + std::to_string(b.reserved) + " kept for the uncertainty, " +
                                std::to_string(b.per_trial) + " per trial)");
  return b;
}

// The calibration's stages on what they share: the checked parameters, the budget, the
// evaluator (with its cache of runs), every trial's evaluation and the Calibration being filled in
class CalibrationStages {
 public:
  CalibrationStages(const CalibrationProblem& problem, const CalibrationOptions& options)
      : problem_(problem),
        options_(options),
        parameters_(checked_parameters(problem)),
        budget_(run_budget(problem, options)),
        p_(problem.parameters.size()),
        evaluator_(problem) {}

  Calibration run();

 private:
  void record_trial(const std::vector<double>& theta, Evaluation e, const char* purpose);
  void search();
  void fitted_parameters(const std::vector<double>& theta);
  std::vector<std::size_t> uncertainty_probes(const std::vector<double>& theta);
  void uncertainty(const std::vector<double>& theta, const std::vector<std::size_t>& probes);

  const CalibrationProblem& problem_;
  const CalibrationOptions& options_;
  const std::vector<CalibrationParameter> parameters_;
  const RunBudget budget_;
  const std::size_t p_;  // parameters
  Evaluator evaluator_;
  std::vector<Evaluation> evaluations_;  // parallel to cal_.trials
  Calibration cal_;
};

void CalibrationStages::record_trial(const std::vector<double>& theta, Evaluation e, const char* purpose) {
  CalibrationTrial t{theta, e.objective, e.record_objective, e.new_runs, purpose};
  cal_.trials.push_back(t);
  evaluations_.push_back(std::move(e));
  if (options_.on_trial) options_.on_trial(t);
}

// BOBYQA within the bounds until it converges or the search budget is spent; cal_.stop_reason
// says which. A simulation's error is rethrown.
void CalibrationStages::search() {
  std::vector<double> lower, upper, step, xtol, x;
  for (const CalibrationParameter& q : parameters_) {
    lower.push_back(q.lower);
    upper.push_back(q.upper);
    step.push_back(options_.initial_step_fraction * (q.upper - q.lower));
    xtol.push_back(options_.xtol_fraction * (q.upper - q.lower));
    x.push_back(q.start);
  }
  SearchStop stop;
  std::function<double(const std::vector<double>&)> objective = [&](const std::vector<double>& theta) {
    try {
      if (evaluator_.runs() + evaluator_.misses(theta) > budget_.search) {
        stop.budget = true;
        throw nlopt::forced_stop();
      }
      Evaluation e = evaluator_.evaluate(theta);
      const double f = e.objective;
      record_trial(theta, std::move(e), "search");
      return f;
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      stop.error = std::current_exception();  // NLopt would replace it by "nlopt failure"
      throw nlopt::forced_stop();
    }
  };
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(p_));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_xtol_abs(xtol);
  opt.set_ftol_rel(options_.ftol_rel);
  opt.set_maxeval(4 * options_.max_runs + 10);  // cached trials are free; this only bounds a loop over them
  opt.set_min_objective(
      [](const std::vector<double>& theta, std::vector<double>&, void* data) {
        return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(theta);
      },
      &objective);
  double best_f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, best_f);
    cal_.converged = r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS;
    if (r == nlopt::XTOL_REACHED)
      cal_.stop_reason = "converged: steps below the parameter tolerance (" + number_text(100 * options_.xtol_fraction) +
                         " % of each bound width)";
    else if (r == nlopt::FTOL_REACHED)
      cal_.stop_reason = "converged: the objective changed by less than " + number_text(options_.ftol_rel) + " (relative)";
    else if (r == nlopt::MAXEVAL_REACHED)
      cal_.stop_reason = "trial limit reached";
    else
      cal_.stop_reason = "converged";
  } catch (const nlopt::forced_stop&) {
    if (stop.error) std::rethrow_exception(stop.error);
    cal_.stop_reason = "run budget spent (--max-runs " + std::to_string(options_.max_runs) + ", " +
                       std::to_string(budget_.reserved) + " kept for the uncertainty)";
  } catch (const nlopt::roundoff_limited&) {
    cal_.stop_reason = "stopped: the objective is flat to rounding";
  } catch (const std::runtime_error& e) {
    if (stop.error) std::rethrow_exception(stop.error);
    cal_.stop_reason = std::string("optimiser stopped: ") + e.what();
  }
  if (stop.error) std::rethrow_exception(stop.error);
}

// the parameters at the best trial, with a note for each that sits at a bound
void CalibrationStages::fitted_parameters(const std::vector<double>& theta) {
  for (std::size_t j = 0; j < p_; ++j) {
    const CalibrationParameter& q = parameters_[j];
    FittedParameter f;
    f.name = q.name;
    f.unit = find_effect(q.name)->unit;
    f.value = theta[j];
    f.start = q.start;
    f.lower = q.lower;
    f.upper = q.upper;
    const double near = options_.bound_fraction * (q.upper - q.lower);
    f.at_lower = theta[j] <= q.lower + near;
    f.at_upper = theta[j] >= q.upper - near;
    if (f.at_lower || f.at_upper) {
      const EffectInfo& effect = *find_effect(q.name);
      const bool catalogue_limit = f.at_lower ? q.lower <= effect.min : q.upper >= effect.max;
      cal_.notes.push_back(q.name + " sits at its " + (f.at_lower ? "lower" : "upper") + " bound (" +
                           with_unit(f.at_lower ? q.lower : q.upper, f.unit) + "): the records want a value " +
                           (f.at_lower ? "below" : "above") + " it; " +
                           (catalogue_limit ? std::string("that is the catalogue's limit, beyond the model's range: "
                                                          "look for another cause (bucketdem diagnose)")
                                            : "widen the bound (catalogue range [" + number_text(effect.min) + ", " +
                                                  number_text(effect.max) + "]) or look for another cause") +
                           ". Its sigma is one-sided.");
    }
    cal_.parameters.push_back(f);
  }
  for (std::size_t s = 0; s < problem_.simulators.size(); ++s)
    cal_.fitted_overrides.push_back(evaluator_.overrides(theta, s));
}

// forward differences at the optimum, towards the interior: the trial index per parameter
// (fewer than the parameters when the budget ran out)
std::vector<std::size_t> CalibrationStages::uncertainty_probes(const std::vector<double>& theta) {
  std::vector<std::size_t> probes;
  if (!options_.uncertainty) return probes;
  std::vector<std::vector<double>> planned;  // the probes within the budget, made at once
  int runs = evaluator_.runs();
  for (std::size_t j = 0; j < p_; ++j) {
    const CalibrationParameter& q = parameters_[j];
    std::vector<double> probe = theta;
    const double h = options_.fd_step_fraction * (q.upper - q.lower);
    probe[j] = theta[j] + h <= q.upper ? theta[j] + h : theta[j] - h;
    runs += evaluator_.misses(probe);
    if (runs > options_.max_runs) break;
    planned.push_back(probe);
  }
  evaluator_.prepare(planned);
  for (const std::vector<double>& probe : planned) {
    record_trial(probe, evaluator_.evaluate(probe), "uncertainty");
    probes.push_back(cal_.trials.size() - 1);
  }
  if (probes.size() < p_) cal_.notes.push_back("no uncertainty: the run budget was spent before the finite-difference runs");
  for (std::size_t k : probes)
    if (cal_.trials[k].objective < cal_.objective)
      cal_.notes.push_back("an uncertainty probe fitted better than the search's best (objective " +
                           number_text(cal_.trials[k].objective) + " < " + number_text(cal_.objective) +
                           " N^2): the search had not converged; raise --max-runs");
  return probes;
}

// Each record's fit figures, and with every probe made, the parameters' sandwich covariance
// (sigmas and correlations) from the records' Jacobians, each record's residuals counted by
// their effective samples
void CalibrationStages::uncertainty(const std::vector<double>& theta, const std::vector<std::size_t>& probes) {
  const std::size_t p = p_;
  const Evaluation& at = evaluations_[cal_.best_trial];
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  Eigen::MatrixXd B = A;
  for (std::size_t k = 0; k < problem_.records.size(); ++k) {
    const std::vector<double>& e0 = at.residuals[k];
    const std::size_t components = evaluator_.grid(k).components.size();
    RecordFit fit;
    fit.name = problem_.records[k].name;
    fit.samples = evaluator_.grid(k).measured.size();
    fit.rmse_start_fx_N = evaluations_.front().rmse_N[k][0];
    fit.rmse_start_fz_N = evaluations_.front().rmse_N[k][1];
    fit.rmse_fit_fx_N = at.rmse_N[k][0];
    fit.rmse_fit_fz_N = at.rmse_N[k][1];
    fit.rho = residual_rho(e0, components);
    const double n = static_cast<double>(e0.size());
    fit.effective_samples = std::max(2.0, n * (1.0 - fit.rho) / (1.0 + fit.rho));
    cal_.records.push_back(fit);
    if (probes.size() < p) continue;
    Eigen::MatrixXd J(static_cast<Eigen::Index>(e0.size()), static_cast<Eigen::Index>(p));
    for (std::size_t j = 0; j < p; ++j) {
      const std::vector<double>& e1 = evaluations_[probes[j]].residuals[k];
      const double dtheta = cal_.trials[probes[j]].values[j] - theta[j];
      for (std::size_t i = 0; i < e0.size(); ++i)
        J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (e1[i] - e0[i]) / dtheta;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const double w = 1.0 / n;
    const double s2 = at.record_objective[k];  // RSS / n
    A += w * JtJ;
    B += w * w * s2 * (n / fit.effective_samples) * JtJ;
  }
  if (probes.size() != p) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
  const double largest = eig.eigenvalues().maxCoeff();
  if (!(largest > 0.0) || eig.eigenvalues().minCoeff() <= 1e-12 * largest) {
    for (std::size_t j = 0; j < p; ++j)
      if (!(A(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) > 1e-12 * std::max(largest, 1e-300)))
        cal_.notes.push_back(problem_.parameters[j].name + " does not change the simulated fx, fz of these records: " +
                             "not identifiable from them");
    cal_.notes.push_back("no uncertainty: the parameters are not separately identifiable (singular curvature)");
    return;
  }
  const Eigen::MatrixXd Ainv = A.inverse();
  const Eigen::MatrixXd cov = Ainv * B * Ainv;
  for (std::size_t j = 0; j < p; ++j)
    cal_.parameters[j].sigma = std::sqrt(std::max(0.0, cov(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j))));
  cal_.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t a = 0; a < p; ++a)
    for (std::size_t b = 0; b < p; ++b) {
      const double d = cal_.parameters[a].sigma * cal_.parameters[b].sigma;
      cal_.correlation[a][b] =
          d > 0.0 ? cov(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) / d : (a == b ? 1.0 : 0.0);
    }
}

Calibration CalibrationStages::run() {
  cal_.max_runs = options_.max_runs;
  if (budget_.search < static_cast<int>(2 * p_ + 1) * budget_.per_trial)
    cal_.notes.push_back("the search budget (" + std::to_string(budget_.search) + " run(s)) is below the " +
                         std::to_string(2 * p_ + 1) + " trials BOBYQA needs for its first quadratic model: the fit is " +
                         "the best trial, not a converged minimum");
  search();
  if (cal_.trials.empty()) throw std::logic_error("calibrate: the optimiser made no trial");
  for (std::size_t k = 1; k < cal_.trials.size(); ++k)
    if (cal_.trials[k].objective < cal_.trials[cal_.best_trial].objective) cal_.best_trial = k;
  const std::vector<double> theta = cal_.trials[cal_.best_trial].values;
  cal_.objective = cal_.trials[cal_.best_trial].objective;
  cal_.objective_start = cal_.trials.front().objective;
  fitted_parameters(theta);
  uncertainty(theta, uncertainty_probes(theta));
  cal_.runs = evaluator_.runs();
  return std::move(cal_);
}

}  // namespace

Calibration calibrate(const CalibrationProblem& problem, const CalibrationOptions& options) {
  CalibrationStages stages(problem, options);
  return stages.run();
}

std::string calibration_summary(const Calibration& c) {
  std::ostringstream out;
  for (std::size_t j = 0; j < c.parameters.size(); ++j) {
    const FittedParameter& f = c.parameters[j];
    out << (j ? "; " : "") << f.name << " = " << number_text(f.value);
    if (std::isfinite(f.sigma)) out << " +- " << number_text(f.sigma);
    if (!f.unit.empty()) out << " " << f.unit;
    if (f.at_lower) out << " (at the lower bound)";
    if (f.at_upper) out << " (at the upper bound)";
  }
  out << "; objective " << number_text(c.objective_start) << " -> " << number_text(c.objective) << " N^2 over "
      << c.records.size() << " record(s), " << c.runs << " run(s); " << c.stop_reason;
  return out.str();
}

}  // namespace analysis
