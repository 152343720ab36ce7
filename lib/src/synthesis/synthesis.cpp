#include "terramech/synthesis/synthesis.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace terramech {
namespace {

// A scaled requirement g is met when g <= kFeasible.
constexpr double kFeasible = 1e-6;

struct Problem {
  Problem(const Study& s, const DesignPlan& d, std::vector<const DesignVariable*> c, Vehicle b)
      : study(s), plan(d), continuous(std::move(c)), base(std::move(b)) {}
  const Study& study;
  const DesignPlan& plan;
  const SynthesisProgress* progress = nullptr;
  std::vector<const DesignVariable*> continuous;
  Vehicle base;  // with the integer variables applied
  int evaluations = 0;
  long vehicle_evaluations = 0;
  // The last evaluated point, so that the objective and each constraint share one evaluation.
  std::vector<double> last_x;
  double last_objective = 0.0;
  std::vector<double> last_g;
  // The point with the least violation seen, for an infeasible study.
  double best_violation = std::numeric_limits<double>::infinity();
  std::vector<double> least_violating_x;
  std::vector<double> scale;  // constraint scales
  // The index of the `operating_margin >= limit` requirement, or past the end without one.
  std::size_t operating_margin = std::numeric_limits<std::size_t>::max();
  double objective_scale = 1.0;
  // Forward-difference derivatives at gradient_x (gradient-based methods only).
  std::vector<double> gradient_x;
  std::vector<double> objective_gradient;
  std::vector<double> constraint_jacobian;  // constraint-major, m x n
  // The first exception of an evaluation inside an NLopt callback, rethrown after the run
  // (NLopt would otherwise turn it into a generic failure).
  std::exception_ptr error;
};

// Runs `f` inside an NLopt callback: an exception is kept for rethrowing and NLopt is stopped.
template <class F>
void guarded(Problem& p, F&& f) {
  try {
    f();
  } catch (...) {
    if (!p.error) p.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

Vehicle design_of(const Problem& p, const std::vector<double>& u) {
  Vehicle v = p.base;
  for (std::size_t k = 0; k < p.continuous.size(); ++k) {
    const auto& var = *p.continuous[k];
    set_design_field(v, var.field, var.min + u[k] * (var.max - var.min));
  }
  return v;
}

void evaluate(Problem& p, const std::vector<double>& u) {
  if (u == p.last_x && !p.last_g.empty()) return;
  ++p.evaluations;
  if (p.progress != nullptr && *p.progress) (*p.progress)();
  // One evaluation of the design on every soil and slope, read by every requirement and the
  // objective.
  const DesignEvaluation e = evaluate_design(p.plan, design_of(p, u));
  p.vehicle_evaluations += e.vehicle_evaluations;
  const auto& obj = p.study.objective;
  const double value = worst_value(p.plan, e, metric(obj.metric), obj.minimize);
  p.last_objective = (obj.minimize ? value : -value) / p.objective_scale;
  p.last_g.clear();
  double violation = 0.0;
  const std::size_t m_count = p.study.constraints.size();
  // The operating-point requirement's violation, which stands for every figure that has no
  // value where there is no operating point (no penalty reaches the optimiser's constraints).
  std::optional<double> without_operating_point;
  if (p.operating_margin < m_count) {
    const auto& c = p.study.constraints[p.operating_margin];
    const double m = worst_value(p.plan, e, metric(c.metric), c.is_max);
    const double g = (c.limit - m) / p.scale[p.operating_margin];
    if (g > 0.0) without_operating_point = g;
  }
  for (std::size_t j = 0; j < m_count; ++j) {
    const auto& c = p.study.constraints[j];
    const double m = worst_value(p.plan, e, metric(c.metric), c.is_max);
    double g = is_penalty(m) && without_operating_point
                   ? *without_operating_point
                   : (c.is_max ? m - c.limit : c.limit - m) / p.scale[j];
    // The operating margin is held by the feasibility tolerance inside its limit, so that a
    // design the solver accepts has its operating point (and every figure of it) exactly.
    if (j == p.operating_margin) g += kFeasible;
    p.last_g.push_back(g);
    violation += std::max(0.0, g);
  }
  p.last_x = u;
  if (violation < p.best_violation) {
    p.best_violation = violation;
    p.least_violating_x = u;
  }
}

// Forward-difference gradients in the scaled coordinates, for the gradient-based methods
// (SLSQP, MMA): the objective's gradient and the constraints' Jacobian at one point, computed
// together and kept until the point changes.
constexpr double kGradientStep = 1e-6;

void differentiate(Problem& p, const std::vector<double>& u) {
  if (u == p.gradient_x) return;
  evaluate(p, u);
  const double f0 = p.last_objective;
  const std::vector<double> g0 = p.last_g;
  const std::size_t n = u.size();
  const std::size_t m = g0.size();
  p.objective_gradient.assign(n, 0.0);
  p.constraint_jacobian.assign(m * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> x = u;
    // Step inward at the upper bound so every point stays in the box.
    const double h = u[k] + kGradientStep <= 1.0 ? kGradientStep : -kGradientStep;
    x[k] += h;
    evaluate(p, x);
    p.objective_gradient[k] = (p.last_objective - f0) / h;
    for (std::size_t j = 0; j < m; ++j)
      p.constraint_jacobian[j * n + k] = (p.last_g[j] - g0[j]) / h;
  }
  evaluate(p, u);  // leave the cache at the point itself
  p.gradient_x = u;
}

double objective_fn(unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<Problem*>(data);
  const std::vector<double> u(x, x + n);
  guarded(p, [&] {
    if (grad != nullptr) {
      differentiate(p, u);
      std::copy(p.objective_gradient.begin(), p.objective_gradient.end(), grad);
    }
    evaluate(p, u);
  });
  return p.last_objective;
}

void constraints_fn(unsigned m, double* result, unsigned n, const double* x, double* grad,
                    void* data) {
  auto& p = *static_cast<Problem*>(data);
  const std::vector<double> u(x, x + n);
  guarded(p, [&] {
    if (grad != nullptr) {
      differentiate(p, u);
      std::copy(p.constraint_jacobian.begin(), p.constraint_jacobian.end(), grad);
    }
    evaluate(p, u);
  });
  std::copy(p.last_g.begin(), p.last_g.begin() + m, result);
}

struct Local {
  std::vector<double> u;
  double objective = std::numeric_limits<double>::infinity();
  bool feasible = false;
  bool stopped = false;
};

// How an NLopt algorithm takes the study's requirements: `native` as inequality constraints;
// `auglag` through NLopt's augmented Lagrangian around the algorithm, which itself sees only
// bounds (BOBYQA and MLSL take no constraints).
enum class Constraints { native, auglag };

struct Method {
  nlopt::algorithm algorithm;
  Constraints constraints;
  nlopt::algorithm local = nlopt::LN_BOBYQA;  // MLSL's local search
};

Local run(Problem& p, const Method& method, const std::vector<double>& start, int max_eval) {
  const auto n = static_cast<unsigned>(p.continuous.size());
  Local best;
  if (n == 0) {
    evaluate(p, {});
    best.objective = p.last_objective;
    best.feasible =
        std::all_of(p.last_g.begin(), p.last_g.end(), [](double g) { return g <= kFeasible; });
    return best;
  }
  const bool auglag = method.constraints == Constraints::auglag;
  nlopt::opt opt(auglag ? nlopt::AUGLAG : method.algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  const auto m = static_cast<unsigned>(p.study.constraints.size());
  opt.set_min_objective(objective_fn, &p);
  if (m > 0) opt.add_inequality_mconstraint(constraints_fn, &p, std::vector<double>(m, 1e-8));
  // MLSL's local search, set on whichever optimiser runs MLSL.
  auto with_local = [&](nlopt::opt& o) {
    if (method.algorithm != nlopt::G_MLSL_LDS) return;
    nlopt::opt local(method.local, n);
    local.set_xtol_rel(1e-6);
    local.set_ftol_rel(1e-9);
    o.set_local_optimizer(local);
  };
  if (auglag) {
    nlopt::opt inner(method.algorithm, n);
    inner.set_lower_bounds(std::vector<double>(n, 0.0));
    inner.set_upper_bounds(std::vector<double>(n, 1.0));
    inner.set_xtol_rel(1e-7);
    inner.set_ftol_rel(1e-10);
    // Several subproblems within the outer budget, so that the multipliers are updated (MLSL
    // runs to its budget, so without this it would use the whole outer budget at once).
    inner.set_maxeval(std::max(50, max_eval / 5));
    with_local(inner);
    opt.set_local_optimizer(inner);
  } else {
    with_local(opt);
  }
  opt.set_xtol_rel(1e-7);
  opt.set_ftol_rel(1e-9);
  opt.set_maxeval(max_eval);
  std::vector<double> x = start;
  double f = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, f);
    best.stopped = r == nlopt::MAXEVAL_REACHED || r == nlopt::MAXTIME_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    // NLopt has left its best point in x; it is judged by the forward model below.
  } catch (const std::exception&) {
    if (p.error) std::rethrow_exception(p.error);
    // A failed start: judged by the point NLopt left, or the start when that is unusable.
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) x = start;
  }
  if (p.error) std::rethrow_exception(p.error);
  evaluate(p, x);
  best.u = x;
  best.objective = p.last_objective;
  best.feasible =
      std::all_of(p.last_g.begin(), p.last_g.end(), [](double g) { return g <= kFeasible; });
  return best;
}

// Halton points in [0, 1]^n for the multi-start.
std::vector<double> halton(std::size_t index, std::size_t n) {
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29};
  std::vector<double> u(n);
  for (std::size_t d = 0; d < n; ++d) {
    double f = 1.0;
    double r = 0.0;
    std::size_t i = index;
    const int b = primes[d % 10];
    while (i > 0) {
      f /= b;
      r += f * static_cast<double>(i % static_cast<std::size_t>(b));
      i /= static_cast<std::size_t>(b);
    }
    u[d] = r;
  }
  return u;
}

// The algorithms a study may name, with how each is run.
struct AlgorithmChoice {
  Method method;
  int starts = 1;
  int max_eval = 400;
  std::string label;
  bool polish = false;  // a global method's point refined by COBYLA
};

AlgorithmChoice choose_algorithm(const std::string& name) {
  using nlopt::algorithm;
  if (name == "auto" || name == "multistart") {
    return {{nlopt::LN_COBYLA, Constraints::native}, 6, 400, "cobyla, multi-start"};
  }
  if (name == "cobyla") return {{nlopt::LN_COBYLA, Constraints::native}, 1, 400, "cobyla"};
  if (name == "bobyqa") {
    return {{nlopt::LN_BOBYQA, Constraints::auglag},
            6,
            2000,
            "bobyqa (augmented Lagrangian), multi-start"};
  }
  if (name == "slsqp") {
    return {{nlopt::LD_SLSQP, Constraints::native},
            6,
            600,
            "slsqp (forward-difference gradients), multi-start"};
  }
  if (name == "mma") {
    return {{nlopt::LD_MMA, Constraints::native},
            6,
            600,
            "mma (forward-difference gradients), multi-start"};
  }
  if (name == "isres") return {{nlopt::GN_ISRES, Constraints::native}, 1, 6000, "isres", true};
  if (name == "direct-l") {
    return {{nlopt::GN_ORIG_DIRECT_L, Constraints::native}, 1, 3000, "direct-l", true};
  }
  if (name == "mlsl") {
    return {{nlopt::G_MLSL_LDS, Constraints::auglag, nlopt::LN_BOBYQA},
            1,
            1500,
            "mlsl (low-discrepancy starts, bobyqa, augmented Lagrangian)",
            true};
  }
  throw InputError("algorithm \"" + name +
                   "\" is unknown (allowed: auto, multistart, cobyla, bobyqa, slsqp, mma, "
                   "direct-l, isres, mlsl)");
}

// Local optima whose objectives differ by more than this (relative) make `auto` search
// globally.
constexpr double kDisagreement = 0.01;

}  // namespace

const std::vector<std::string>& synthesis_algorithms() {
  static const std::vector<std::string> names = {"auto", "multistart", "cobyla", "bobyqa", "slsqp",
                                                 "mma",  "direct-l",   "isres",  "mlsl"};
  return names;
}

const char* status_name(SynthesisStatus status) {
  switch (status) {
    case SynthesisStatus::optimal:
      return "optimal";
    case SynthesisStatus::unbounded:
      return "unbounded";
    case SynthesisStatus::stopped:
      return "stopped";
    case SynthesisStatus::infeasible:
      break;
  }
  return "infeasible";
}

SynthesisResult solve_study(const Study& study, bool with_sensitivities,
                            const SynthesisProgress& progress) {
  SynthesisResult result;
  const DesignPlan plan = plan_design(study);
  const AlgorithmChoice choice = choose_algorithm(study.algorithm);
  const bool is_auto = study.algorithm == "auto";
  bool went_global = false;
  result.algorithm = choice.label;
  // Integer variables are enumerated; the continuous ones are optimised for each combination.
  std::vector<const DesignVariable*> integers;
  std::vector<const DesignVariable*> continuous;
  for (const auto& v : study.variables)
    (v.integer ? integers : continuous).push_back(&v);
  std::vector<std::vector<double>> combinations{{}};
  for (const auto* v : integers) {
    std::vector<std::vector<double>> next;
    for (const auto& c : combinations) {
      for (long k = std::lround(std::ceil(v->min)); k <= std::lround(std::floor(v->max)); ++k) {
        auto e = c;
        e.push_back(static_cast<double>(k));
        next.push_back(e);
      }
    }
    combinations = next;
  }
  bool found = false;
  double best_objective = std::numeric_limits<double>::infinity();
  Vehicle best_vehicle = study.vehicle;
  bool stopped = false;
  bool best_stopped = false;
  Vehicle least_violating = study.vehicle;
  double least_violation = std::numeric_limits<double>::infinity();
  // Each requirement is scaled by its limit, or, for a zero limit (a margin), by its value at
  // the centre of the box with the first integer combination (1 in SI when that is zero or a
  // penalty). The same scales judge the optimiser's feasibility and the reported result.
  const std::vector<double> centre(continuous.size(), 0.5);
  std::vector<double> scales;
  {
    Problem first(study, plan, continuous, study.vehicle);
    for (std::size_t k = 0; k < integers.size(); ++k) {
      set_design_field(first.base, integers[k]->field, combinations.front()[k]);
    }
    std::optional<DesignEvaluation> at_centre;  // evaluated once, when a limit is zero
    for (const auto& c : study.constraints) {
      double scale = std::abs(c.limit);
      // An operating margin is a force on the vehicle: scaled by its weight.
      if (c.metric == "operating_margin") scale = std::max(scale, weight(study.vehicle));
      if (scale < 1e-12) {
        if (!at_centre) {
          at_centre = evaluate_design(plan, design_of(first, centre));
          result.vehicle_evaluations += at_centre->vehicle_evaluations;
        }
        scale = std::abs(metric_value(plan, *at_centre, metric(c.metric), c.is_max).value);
        if (!(scale > 1e-12 && scale < 1e6)) scale = 1.0;
      }
      scales.push_back(scale);
    }
  }
  for (const auto& combo : combinations) {
    Problem p(study, plan, continuous, study.vehicle);
    p.progress = &progress;
    for (std::size_t k = 0; k < integers.size(); ++k) {
      set_design_field(p.base, integers[k]->field, combo[k]);
    }
    p.scale = scales;
    for (std::size_t j = 0; j < study.constraints.size(); ++j) {
      const auto& c = study.constraints[j];
      if (c.metric == "operating_margin" && !c.is_max) p.operating_margin = j;
    }
    // Scale the objective by its value at the centre of the box (1 when that is a penalty).
    evaluate(p, centre);
    const double at_centre = std::abs(p.last_objective);
    p.objective_scale = at_centre > 1e-12 && at_centre < 1e8 ? at_centre : 1.0;
    p.last_g.clear();
    std::vector<Local> locals;
    for (int s = 0; s < choice.starts; ++s) {
      const std::vector<double> start =
          s == 0 ? centre : halton(static_cast<std::size_t>(s), continuous.size());
      locals.push_back(run(p, choice.method, start, choice.max_eval));
      // A global method ends at its evaluation budget by design.
      if (choice.polish) locals.back().stopped = false;
    }
    if (choice.polish && !continuous.empty()) {
      locals.push_back(run(p, {nlopt::LN_COBYLA, Constraints::native}, locals.back().u, 400));
    }
    if (is_auto && !continuous.empty()) {
      // `auto`: a global search when the local starts disagree or none is feasible, polished
      // by a local run from its point.
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const auto& l : locals) {
        if (!l.feasible) continue;
        lo = std::min(lo, l.objective);
        hi = std::max(hi, l.objective);
      }
      if (!(lo <= hi) || hi - lo > kDisagreement * std::max(std::abs(lo), 1e-12)) {
        went_global = true;
        Local g = run(p, {nlopt::GN_ORIG_DIRECT_L, Constraints::native}, centre, 3000);
        g.stopped = false;  // a global method ends at its budget by design
        locals.push_back(g);
        locals.push_back(run(p, choice.method, g.u, choice.max_eval));
      }
    }
    for (const auto& l : locals) {
      stopped = stopped || l.stopped;
      if (l.feasible && l.objective * p.objective_scale < best_objective) {
        best_stopped = l.stopped;
        best_objective = l.objective * p.objective_scale;
        best_vehicle = design_of(p, l.u);
        found = true;
      }
    }
    result.evaluations += p.evaluations;
    result.vehicle_evaluations += p.vehicle_evaluations;
    if (p.best_violation < least_violation && !p.least_violating_x.empty()) {
      least_violation = p.best_violation;
      least_violating = design_of(p, p.least_violating_x);
    }
  }
  if (choice.polish) result.algorithm += ", polished by cobyla";
  if (went_global) result.algorithm += " + direct-l (the local starts disagreed)";
  result.vehicle = found ? best_vehicle : least_violating;
  // A variable within round-off of a bound is put on it (0.05 m, not 0.0500000000115 m).
  for (const auto& v : study.variables) {
    if (v.integer) continue;
    const double value = design_field(result.vehicle, v.field);
    const double roundoff = 1e-9 * (v.max - v.min);
    if (std::abs(value - v.min) <= roundoff) set_design_field(result.vehicle, v.field, v.min);
    if (std::abs(value - v.max) <= roundoff) set_design_field(result.vehicle, v.field, v.max);
  }
  result.status = found ? SynthesisStatus::optimal : SynthesisStatus::infeasible;
  if (found && stopped) result.message = "some starts stopped at their evaluation budget";
  if (found && best_stopped) {
    result.status = SynthesisStatus::stopped;
    result.message =
        "the best design was reached when its run ran out of evaluations; it meets "
        "every requirement but may not be the optimum";
  }
  // The design and every figure, re-evaluated by the forward model.
  for (const auto& v : study.variables) {
    const double value = design_field(result.vehicle, v.field);
    result.design[v.field] = value;
    const double tol = 1e-6 * (v.max - v.min);
    if (value <= v.min + tol) result.at_bound[v.field] = "min";
    if (value >= v.max - tol) result.at_bound[v.field] = "max";
  }
  const auto& obj = study.objective;
  const DesignEvaluation final_evaluation = evaluate_design(plan, result.vehicle);
  result.vehicle_evaluations += final_evaluation.vehicle_evaluations;
  result.objective = metric_value(plan, final_evaluation, metric(obj.metric), obj.minimize).value;
  std::string unmet;
  for (std::size_t j = 0; j < study.constraints.size(); ++j) {
    const auto& c = study.constraints[j];
    const MetricValue m = metric_value(plan, final_evaluation, metric(c.metric), c.is_max);
    ConstraintResult r;
    r.constraint = c;
    r.value = m.value;
    r.slack = c.is_max ? c.limit - m.value : m.value - c.limit;
    r.scale = scales[j];
    const double scale = scales[j];
    r.satisfied = r.slack >= -1e-6 * scale;
    r.active = std::abs(r.slack) <= 1e-3 * scale;
    r.soil = m.soil;
    r.slope = m.slope;
    if (!r.satisfied) {
      const Metric& info = metric(c.metric);
      const std::string unit(display_unit(info));
      auto shown = [&](double x) {
        return format_number(to_display(info, x), 6) + (unit == "-" ? "" : " " + unit);
      };
      unmet += (unmet.empty() ? "" : "; ") + c.metric + " is " + shown(m.value) +
               " against the limit " + shown(c.limit);
    }
    result.constraints.push_back(r);
  }
  if (!found)
    result.message = "no design meets every requirement; at the least violating: " + unmet;
  const bool none_binds = std::none_of(result.constraints.begin(), result.constraints.end(),
                                       [](const ConstraintResult& c) { return c.active; });
  // The variables at a bound where the objective still improves outward: a step of 0.1 % of
  // the range inward makes it strictly worse.
  std::map<std::string, std::string> stopping_bounds;
  if (result.status == SynthesisStatus::optimal && none_binds) {
    for (const auto& [field, side] : result.at_bound) {
      // A structured binding cannot be captured by a lambda before clang 16.
      const std::string& name = field;
      const auto var = std::find_if(study.variables.begin(), study.variables.end(),
                                    [&](const DesignVariable& v) { return v.field == name; });
      Vehicle inward = result.vehicle;
      const double step = (var->integer ? 1.0 : 1e-3 * (var->max - var->min));
      set_design_field(inward, field, design_field(inward, field) + (side == "min" ? step : -step));
      const DesignEvaluation e = evaluate_design(plan, inward);
      result.vehicle_evaluations += e.vehicle_evaluations;
      const double there = metric_value(plan, e, metric(obj.metric), obj.minimize).value;
      if (obj.minimize ? there > result.objective : there < result.objective) {
        stopping_bounds[field] = side;
      }
    }
  }
  if (!stopping_bounds.empty()) {
    // Only the box stops the objective: the study is unbounded within its requirements.
    result.status = SynthesisStatus::unbounded;
    std::string limits;
    for (const auto& [field, side] : stopping_bounds)
      limits += (limits.empty() ? "" : ", ") + field + " at its " + side;
    result.message =
        "no requirement binds; the objective is limited only by the variable bounds (" + limits +
        "): widen them or add a requirement";
  }
  if (found && with_sensitivities) {
    for (std::size_t j = 0; j < result.constraints.size(); ++j) {
      if (!result.constraints[j].active) continue;
      const DesignConstraint& c = study.constraints[j];
      // 1 % of the limit (its scale), relaxed; an operating margin is tightened instead, since
      // below zero there is no operating point and its figures do not exist.
      const double delta = (c.metric == "operating_margin" ? -0.01 : 0.01) *
                           result.constraints[j].scale * (c.is_max ? 1.0 : -1.0);
      // The objective re-solved with the limit moved by `step`: its difference quotient.
      auto quotient = [&](double step) -> std::optional<double> {
        Study moved_study = study;
        moved_study.constraints[j].limit += step;
        const SynthesisResult moved = solve_study(moved_study, false, progress);
        result.evaluations += moved.evaluations;
        if (moved.status == SynthesisStatus::infeasible) return std::nullopt;
        return (moved.objective - result.objective) / step;
      };
      // d objective / d limit in SI: the one-sided quotients at delta and delta / 2, combined
      // by Richardson extrapolation (2 q(h/2) - q(h)), which cancels their first-order error.
      const std::optional<double> full = quotient(delta);
      const std::optional<double> half = full ? quotient(0.5 * delta) : std::nullopt;
      if (full && half) result.sensitivities[c.metric] = 2.0 * *half - *full;
    }
  }
  return result;
}

std::vector<ParetoPoint> pareto_front(const Study& study, const DesignObjective& second, int points,
                                      const SynthesisProgress& progress) {
  (void)metric(second.metric);  // an unknown metric fails here, with the nearest name
  if (points < 2 || points > 200) {
    throw InputError("a Pareto front needs from 2 to 200 points, got " + std::to_string(points));
  }
  const DesignPlan plan = plan_design(study, {second.metric});
  auto second_value = [&](const Vehicle& v) {
    return metric_value(plan, evaluate_design(plan, v), *plan.metrics.front(), second.minimize)
        .value;
  };
  // The two ends: the study's optimum, and the second objective's own optimum.
  const SynthesisResult first = solve_study(study, false, progress);
  Study alone = study;
  alone.objective = second;
  const SynthesisResult other = solve_study(alone, false, progress);
  std::vector<ParetoPoint> front;
  if (first.status == SynthesisStatus::infeasible || other.status == SynthesisStatus::infeasible)
    return front;
  const double a = second_value(first.vehicle);
  const double b = second_value(other.vehicle);
  for (int k = 0; k < points; ++k) {
    const double level = a + (b - a) * k / (points - 1);
    Study s = study;
    s.constraints.push_back({second.metric, second.minimize, level});
    const SynthesisResult r = solve_study(s, false, progress);
    if (r.status == SynthesisStatus::infeasible) continue;
    front.push_back({r.objective, second_value(r.vehicle), r.design});
  }
  // Keep the non-dominated designs (both objectives in their own sense).
  auto better = [&](const ParetoPoint& x, const ParetoPoint& y) {
    const double f1x = study.objective.minimize ? x.objective : -x.objective;
    const double f1y = study.objective.minimize ? y.objective : -y.objective;
    const double f2x = second.minimize ? x.second : -x.second;
    const double f2y = second.minimize ? y.second : -y.second;
    return f1x <= f1y && f2x <= f2y && (f1x < f1y || f2x < f2y);
  };
  std::vector<ParetoPoint> kept;
  for (const auto& p : front) {
    const bool dominated =
        std::any_of(front.begin(), front.end(), [&](const auto& q) { return better(q, p); });
    if (!dominated) kept.push_back(p);
  }
  return kept;
}

std::string design_vehicle_yaml(const Study& study, const SynthesisResult& result,
                                const std::string& id) {
  auto number = [](double x, const char* unit) { return format_number(x, 12) + unit; };
  std::vector<std::pair<std::string, std::string>> values = {
      {"name", study.vehicle.name + " (design of study " + study.id + ")"}};
  const Vehicle& v = result.vehicle;
  for (const auto& [field, value] : result.design) {
    if (field == "wheels.count") {
      values.emplace_back("wheels.count", std::to_string(v.wheels->count));
      values.emplace_back("wheels.per_rut", std::to_string(v.wheels->per_rut));
      values.emplace_back("wheels.driven", std::to_string(v.wheels->driven));
    } else {
      values.emplace_back(field, number(value, " m"));
    }
  }
  // The study's evaluation options, which `terramech report` of the design reads, so that the
  // report gives the study's figures without restating them.
  const PerformanceOptions& o = study.options;
  std::string model = wheel_model_name(o.model);
  if (o.model == WheelModel::test_data && o.test_data) {
    model =
        "test-data:" + std::filesystem::absolute(o.test_data->origin).lexically_normal().string();
  }
  const char* bulldozing = o.bulldozing == BulldozingOnset::threshold ? "threshold"
                           : o.bulldozing == BulldozingOnset::none    ? "none"
                           : o.bulldozing == BulldozingOnset::full    ? "full"
                                                                      : "onset";
  const std::vector<std::pair<std::string, std::string>> evaluation = {
      {"study", study.id},
      {"model", model},
      {"slip_limit", number(o.slip_limit, "")},
      {"multipass", o.multipass ? "true" : "false"},
      {"equilibrium", o.equilibrium == Equilibrium::local ? "local" : "common"},
      {"bulldozing", bulldozing},
      {"efficiency", number(o.efficiency, "")},
      {"speed", number(o.speed, " m/s")},
      {"other_resistance", number(o.other_resistance_coefficient, "")}};
  for (const auto& [key, value] : evaluation)
    values.emplace_back("evaluation." + key, value);
  return edit_vehicle_file(study.vehicle_file, id, values,
                           "the design of study " + study.id + " (terramech synth)");
}

}  // namespace terramech
