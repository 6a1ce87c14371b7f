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
  if (effect->scene_key == "bucket.mesh")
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

  Evaluation evaluate(const std::vector<double>& theta) {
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

}  // namespace

Calibration calibrate(const CalibrationProblem& problem, const CalibrationOptions& options) {
  if (problem.records.empty()) throw std::invalid_argument("calibrate: no measured record");
  if (problem.parameters.empty()) throw std::invalid_argument("calibrate: no parameter to fit");
  std::vector<CalibrationParameter> parameters = problem.parameters;
  std::set<std::string> names;
  for (CalibrationParameter& p : parameters) {
    // the start: the model's own value (the first scene's), unless given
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
  std::set<std::size_t> simulators_used;
  for (const CalibrationRecord& r : problem.records) {
    if (!r.measured || r.simulator >= problem.simulators.size())
      throw std::invalid_argument("calibrate: record " + r.name + " without measurement or simulator");
    simulators_used.insert(r.simulator);
  }
  const std::size_t p = problem.parameters.size();
  const int per_trial = static_cast<int>(simulators_used.size());
  const int reserved = options.uncertainty ? static_cast<int>(p) * per_trial : 0;
  const int search_budget = options.max_runs - reserved;
  if (search_budget < per_trial)
    throw std::invalid_argument("calibrate: --max-runs " + std::to_string(options.max_runs) + " leaves no run for the " +
                                "search (" + std::to_string(reserved) + " kept for the uncertainty, " +
                                std::to_string(per_trial) + " per trial)");

  Calibration cal;
  cal.max_runs = options.max_runs;
  Evaluator evaluator(problem);
  std::vector<Evaluation> evaluations;  // parallel to cal.trials
  auto record_trial = [&](const std::vector<double>& theta, Evaluation e, const char* purpose) {
    CalibrationTrial t{theta, e.objective, e.record_objective, e.new_runs, purpose};
    cal.trials.push_back(t);
    evaluations.push_back(std::move(e));
    if (options.on_trial) options.on_trial(t);
  };
  if (search_budget < static_cast<int>(2 * p + 1) * per_trial)
    cal.notes.push_back("the search budget (" + std::to_string(search_budget) + " run(s)) is below the " +
                        std::to_string(2 * p + 1) + " trials BOBYQA needs for its first quadratic model: the fit is " +
                        "the best trial, not a converged minimum");

  // the search
  std::vector<double> lower, upper, step, xtol, x;
  for (const CalibrationParameter& q : parameters) {
    lower.push_back(q.lower);
    upper.push_back(q.upper);
    step.push_back(options.initial_step_fraction * (q.upper - q.lower));
    xtol.push_back(options.xtol_fraction * (q.upper - q.lower));
    x.push_back(q.start);
  }
  SearchStop stop;
  std::function<double(const std::vector<double>&)> objective = [&](const std::vector<double>& theta) {
    try {
      if (evaluator.runs() + evaluator.misses(theta) > search_budget) {
        stop.budget = true;
        throw nlopt::forced_stop();
      }
      Evaluation e = evaluator.evaluate(theta);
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
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(p));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_xtol_abs(xtol);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_maxeval(4 * options.max_runs + 10);  // cached trials are free; this only bounds a loop over them
  opt.set_min_objective(
      [](const std::vector<double>& theta, std::vector<double>&, void* data) {
        return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(theta);
      },
      &objective);
  double best_f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, best_f);
    cal.converged = r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS;
    if (r == nlopt::XTOL_REACHED)
      cal.stop_reason = "converged: steps below the parameter tolerance (" + number_text(100 * options.xtol_fraction) +
                        " % of each bound width)";
    else if (r == nlopt::FTOL_REACHED)
      cal.stop_reason = "converged: the objective changed by less than " + number_text(options.ftol_rel) + " (relative)";
    else if (r == nlopt::MAXEVAL_REACHED)
      cal.stop_reason = "trial limit reached";
    else
      cal.stop_reason = "converged";
  } catch (const nlopt::forced_stop&) {
    if (stop.error) std::rethrow_exception(stop.error);
    cal.stop_reason = "run budget spent (--max-runs " + std::to_string(options.max_runs) + ", " +
                      std::to_string(reserved) + " kept for the uncertainty)";
  } catch (const nlopt::roundoff_limited&) {
    cal.stop_reason = "stopped: the objective is flat to rounding";
  } catch (const std::runtime_error& e) {
    if (stop.error) std::rethrow_exception(stop.error);
    cal.stop_reason = std::string("optimiser stopped: ") + e.what();
  }
  if (stop.error) std::rethrow_exception(stop.error);
  if (cal.trials.empty()) throw std::logic_error("calibrate: the optimiser made no trial");
  for (std::size_t k = 1; k < cal.trials.size(); ++k)
    if (cal.trials[k].objective < cal.trials[cal.best_trial].objective) cal.best_trial = k;
  const std::size_t best = cal.best_trial;
  const std::vector<double> theta = cal.trials[best].values;
  cal.objective = cal.trials[best].objective;
  cal.objective_start = cal.trials.front().objective;

  for (std::size_t j = 0; j < p; ++j) {
    const CalibrationParameter& q = parameters[j];
    FittedParameter f;
    f.name = q.name;
    f.unit = find_effect(q.name)->unit;
    f.value = theta[j];
    f.start = q.start;
    f.lower = q.lower;
    f.upper = q.upper;
    const double near = options.bound_fraction * (q.upper - q.lower);
    f.at_lower = theta[j] <= q.lower + near;
    f.at_upper = theta[j] >= q.upper - near;
    if (f.at_lower || f.at_upper) {
      const EffectInfo& effect = *find_effect(q.name);
      const bool catalogue_limit = f.at_lower ? q.lower <= effect.min : q.upper >= effect.max;
      cal.notes.push_back(q.name + " sits at its " + (f.at_lower ? "lower" : "upper") + " bound (" +
                          with_unit(f.at_lower ? q.lower : q.upper, f.unit) + "): the records want a value " +
                          (f.at_lower ? "below" : "above") + " it; " +
                          (catalogue_limit ? std::string("that is the catalogue's limit, beyond the model's range: "
                                                         "look for another cause (bucketdem diagnose)")
                                           : "widen the bound (catalogue range [" + number_text(effect.min) + ", " +
                                                 number_text(effect.max) + "]) or look for another cause") +
                          ". Its sigma is one-sided.");
    }
    cal.parameters.push_back(f);
  }
  for (std::size_t s = 0; s < problem.simulators.size(); ++s) cal.fitted_overrides.push_back(evaluator.overrides(theta, s));

  // the uncertainty: forward differences at the optimum, towards the interior
  std::vector<std::size_t> probes;  // trial index per parameter
  if (options.uncertainty) {
    for (std::size_t j = 0; j < p; ++j) {
      const CalibrationParameter& q = parameters[j];
      std::vector<double> probe = theta;
      const double h = options.fd_step_fraction * (q.upper - q.lower);
      probe[j] = theta[j] + h <= q.upper ? theta[j] + h : theta[j] - h;
      if (evaluator.runs() + evaluator.misses(probe) > options.max_runs) break;
      record_trial(probe, evaluator.evaluate(probe), "uncertainty");
      probes.push_back(cal.trials.size() - 1);
    }
    if (probes.size() < p)
      cal.notes.push_back("no uncertainty: the run budget was spent before the finite-difference runs");
    for (std::size_t k : probes)
      if (cal.trials[k].objective < cal.objective)
        cal.notes.push_back("an uncertainty probe fitted better than the search's best (objective " +
                            number_text(cal.trials[k].objective) + " < " + number_text(cal.objective) +
                            " N^2): the search had not converged; raise --max-runs");
  }
  const Evaluation& at = evaluations[best];
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  Eigen::MatrixXd B = A;
  for (std::size_t k = 0; k < problem.records.size(); ++k) {
    const std::vector<double>& e0 = at.residuals[k];
    const std::size_t components = evaluator.grid(k).components.size();
    RecordFit fit;
    fit.name = problem.records[k].name;
    fit.samples = evaluator.grid(k).measured.size();
    fit.rmse_start_fx_N = evaluations.front().rmse_N[k][0];
    fit.rmse_start_fz_N = evaluations.front().rmse_N[k][1];
    fit.rmse_fit_fx_N = at.rmse_N[k][0];
    fit.rmse_fit_fz_N = at.rmse_N[k][1];
    fit.rho = residual_rho(e0, components);
    const double n = static_cast<double>(e0.size());
    fit.effective_samples = std::max(2.0, n * (1.0 - fit.rho) / (1.0 + fit.rho));
    cal.records.push_back(fit);
    if (probes.size() < p) continue;
    Eigen::MatrixXd J(static_cast<Eigen::Index>(e0.size()), static_cast<Eigen::Index>(p));
    for (std::size_t j = 0; j < p; ++j) {
      const std::vector<double>& e1 = evaluations[probes[j]].residuals[k];
      const double dtheta = cal.trials[probes[j]].values[j] - theta[j];
      for (std::size_t i = 0; i < e0.size(); ++i)
        J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (e1[i] - e0[i]) / dtheta;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const double w = 1.0 / n;
    const double s2 = at.record_objective[k];  // RSS / n
    A += w * JtJ;
    B += w * w * s2 * (n / fit.effective_samples) * JtJ;
  }
  if (probes.size() == p) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
    const double largest = eig.eigenvalues().maxCoeff();
    if (!(largest > 0.0) || eig.eigenvalues().minCoeff() <= 1e-12 * largest) {
      for (std::size_t j = 0; j < p; ++j)
        if (!(A(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) > 1e-12 * std::max(largest, 1e-300)))
          cal.notes.push_back(problem.parameters[j].name + " does not change the simulated fx, fz of these records: " +
                              "not identifiable from them");
      cal.notes.push_back("no uncertainty: the parameters are not separately identifiable (singular curvature)");
    } else {
      const Eigen::MatrixXd Ainv = A.inverse();
      const Eigen::MatrixXd cov = Ainv * B * Ainv;
      for (std::size_t j = 0; j < p; ++j)
        cal.parameters[j].sigma = std::sqrt(std::max(0.0, cov(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j))));
      cal.correlation.assign(p, std::vector<double>(p, 0.0));
      for (std::size_t a = 0; a < p; ++a)
        for (std::size_t b = 0; b < p; ++b) {
          const double d = cal.parameters[a].sigma * cal.parameters[b].sigma;
          cal.correlation[a][b] =
              d > 0.0 ? cov(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) / d : (a == b ? 1.0 : 0.0);
        }
    }
  }
  cal.runs = evaluator.runs();
  return cal;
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
