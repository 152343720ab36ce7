#include "terramech/validation/fit.hpp"

#include <nlopt.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <exception>
#include <random>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/soil/soil_parameters.hpp"
#include "terramech/soil/soil_schema.hpp"
#include "terramech/validation/compare.hpp"

namespace terramech {
namespace {

// The scaled residual of a measured value at a point the model cannot carry (immobilised, or
// no finite prediction): far above any fitted residual, so that no optimum is made of such
// points (docs/fit.md).
constexpr double kImmobilisedResidual = 100.0;
// Finite-difference step of the Jacobian, in the parameters scaled to [0, 1].
constexpr double kStep = 1e-5;
// J^T J scaled to a unit diagonal is near-singular below this eigenvalue (docs/fit.md).
constexpr double kSingular = 1e-6;
// A scaled parameter this close to 0 or 1 is at its bound.
constexpr double kAtBound = 1e-6;

struct Residuals {
  std::vector<double> r;
  std::vector<bool> immobilised;  // per residual
  int immobilised_points = 0;
  [[nodiscard]] double chi_square() const {
    double s = 0.0;
    for (const double v : r)
      s += v * v;
    return s;
  }
};

struct FitProblem {
  const Soil& start;
  const WheelTests& tests;
  const FitOptions& options;
  std::vector<const SoilParameter*> params;
  std::vector<double> u_lo, u_hi;  // bounds on the search scale
  std::array<double, 3> errors{};
  int evaluations = 0;
  std::exception_ptr error;
};

double to_scale(const SoilParameter& p, double x) {
  return p.logarithmic ? std::log(x + p.log_offset) : x;
}

double from_scale(const SoilParameter& p, double u) {
  return p.logarithmic ? std::exp(u) - p.log_offset : u;
}

// The SI value of parameter k at scaled coordinate t in [0, 1].
double value_at(const FitProblem& pr, std::size_t k, double t) {
  const double x = from_scale(*pr.params[k], pr.u_lo[k] + t * (pr.u_hi[k] - pr.u_lo[k]));
  return std::clamp(x, pr.params[k]->lower, pr.params[k]->upper);
}

double scaled_parameter(const FitProblem& pr, std::size_t k, double x) {
  return std::clamp((to_scale(*pr.params[k], x) - pr.u_lo[k]) / (pr.u_hi[k] - pr.u_lo[k]), 0.0,
                    1.0);
}

Soil soil_at(const FitProblem& pr, const std::vector<double>& t) {
  Soil s = pr.start;
  for (std::size_t k = 0; k < pr.params.size(); ++k)
    set_soil_parameter(s, pr.params[k]->key, value_at(pr, k, t[k]));
  return s;
}

Residuals residuals(FitProblem& pr, const Soil& soil) {
  Residuals out;
  ++pr.evaluations;
  for (const auto& p : pr.tests.points) {
    const WheelPrediction w = predict_wheel(soil, pr.options.model, pr.options.bulldozing, p);
    bool lost = w.immobilised;
    for (std::size_t q = 0; q < 3; ++q)
      lost = lost || !std::isfinite(predicted_quantity(w, q));
    if (lost) ++out.immobilised_points;
    for (std::size_t q = 0; q < 3; ++q) {
      const auto m = measured_quantity(p, q);
      if (!m) continue;
      out.r.push_back(lost ? kImmobilisedResidual : (predicted_quantity(w, q) - *m) / pr.errors[q]);
      out.immobilised.push_back(lost);
    }
  }
  return out;
}

double objective(unsigned n, const double* t, double* /*grad*/, void* data) {
  auto& pr = *static_cast<FitProblem*>(data);
  try {
    return residuals(pr, soil_at(pr, std::vector<double>(t, t + n))).chi_square();
  } catch (...) {
    if (!pr.error) pr.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// One bounded local search from `t`; returns the point reached and its chi-square.
std::pair<std::vector<double>, double> local_search(FitProblem& pr, std::vector<double> t,
                                                    double initial_step) {
  const auto n = static_cast<unsigned>(t.size());
  // BOBYQA needs two or more variables; one is searched by Subplex.
  nlopt::opt opt(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective, &pr);
  opt.set_xtol_abs(1e-8);
  opt.set_ftol_rel(1e-12);
  opt.set_maxeval(pr.options.max_evaluations);
  opt.set_initial_step(std::vector<double>(n, initial_step));
  double f = 0.0;
  try {
    (void)opt.optimize(t, f);
  } catch (const nlopt::roundoff_limited&) {
    // NLopt leaves its best point in t.
  } catch (const std::exception&) {
    if (pr.error) std::rethrow_exception(pr.error);
  }
  return {t, residuals(pr, soil_at(pr, t)).chi_square()};
}

// Point k >= 1 of the Halton sequence in [0, 1]^n (bases 2, 3, 5, ...): deterministic starts
// that fill the box.
std::vector<double> halton_start(int k, std::size_t n) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};
  std::vector<double> t(n);
  for (std::size_t d = 0; d < n; ++d) {
    const int base = kPrimes[d % std::size(kPrimes)];
    double f = 1.0, x = 0.0;
    for (int i = k; i > 0; i /= base) {
      f /= base;
      x += f * (i % base);
    }
    t[d] = x;
  }
  return t;
}

// Jacobian of the scaled residuals in the scaled parameters at `t`, the rows of points
// immobilised at `t` left out.
Eigen::MatrixXd jacobian(FitProblem& pr, const std::vector<double>& t, const Residuals& at) {
  const std::size_t p = t.size();
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < at.r.size(); ++i) {
    if (!at.immobilised[i]) rows.push_back(i);
  }
  Eigen::MatrixXd J(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(p));
  for (std::size_t k = 0; k < p; ++k) {
    const double lo = std::max(0.0, t[k] - kStep);
    const double hi = std::min(1.0, t[k] + kStep);
    std::vector<double> a = t, b = t;
    a[k] = lo;
    b[k] = hi;
    const Residuals ra = residuals(pr, soil_at(pr, a));
    const Residuals rb = residuals(pr, soil_at(pr, b));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          (rb.r[rows[i]] - ra.r[rows[i]]) / (hi - lo);
    }
  }
  return J;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " and " : ", ";
    out += words[i];
  }
  return out;
}

// Standard errors and correlations from s^2 (J^T J)^-1, or the warnings that say why not.
void covariance(FitProblem& pr, const std::vector<double>& t, const Residuals& at, SoilFit& fit) {
  const std::size_t p = t.size();
  const int m = fit.residuals;
  if (m <= static_cast<int>(p)) {
    fit.identifiable = false;
    fit.warnings.push_back(std::to_string(m) + " measured values cannot identify " +
                           std::to_string(p) +
                           " parameters: give more tests or fit fewer parameters");
    return;
  }
  const Eigen::MatrixXd J = jacobian(pr, t, at);
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::VectorXd diag = JtJ.diagonal();
  std::vector<std::string> without_effect;
  for (std::size_t k = 0; k < p; ++k) {
    if (!(diag(static_cast<Eigen::Index>(k)) > 0.0)) {
      without_effect.emplace_back(pr.params[k]->key);
    }
  }
  if (!without_effect.empty()) {
    fit.identifiable = false;
    fit.warnings.push_back("the data cannot identify " + joined(without_effect) +
                           ": no measured quantity changes with " +
                           (without_effect.size() == 1 ? "it" : "them") + " at the optimum; fix " +
                           (without_effect.size() == 1 ? "it" : "them") +
                           " (leave it out of the fitted keys)");
    return;
  }
  const Eigen::VectorXd d = diag.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = d.asDiagonal() * JtJ * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  const double smallest = eig.eigenvalues()(0);
  if (!(smallest > kSingular)) {
    fit.identifiable = false;
    const Eigen::VectorXd v = eig.eigenvectors().col(0);
    std::vector<std::string> names;
    for (std::size_t k = 0; k < p; ++k) {
      if (std::abs(v(static_cast<Eigen::Index>(k))) >= 0.3) names.emplace_back(pr.params[k]->key);
    }
    fit.warnings.push_back(
        "the data cannot identify " + joined(names) + (names.size() > 1 ? " separately" : "") +
        ": J^T J is near-singular (smallest eigenvalue " +
        format_number(std::max(0.0, smallest), 2) + " of its unit-diagonal form, limit " +
        format_number(kSingular, 2) + "); fix " + (names.size() > 1 ? "one of them" : "it") +
        " (leave it out of the fitted keys), or add tests that separate them (other loads, widths "
        "or slips)");
    return;
  }
  // In the given measurement errors, (J^T J)^-1; else scaled by the residuals' variance.
  const double s2 = fit.errors_from_measurement ? 1.0 : fit.residual_variance;
  const Eigen::MatrixXd cov_t = s2 * JtJ.inverse();
  Eigen::VectorXd dxdt(static_cast<Eigen::Index>(p));
  for (std::size_t k = 0; k < p; ++k) {
    const auto& par = *pr.params[k];
    const double range = pr.u_hi[k] - pr.u_lo[k];
    dxdt(static_cast<Eigen::Index>(k)) =
        range * (par.logarithmic ? fit.parameters[k].value + par.log_offset : 1.0);
  }
  const Eigen::MatrixXd cov = dxdt.asDiagonal() * cov_t * dxdt.asDiagonal();
  fit.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t i = 0; i < p; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    fit.parameters[i].standard_error = std::sqrt(cov(ii, ii));
    for (std::size_t j = 0; j < p; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      fit.correlation[i][j] = i == j ? 1.0 : cov(ii, jj) / std::sqrt(cov(ii, ii) * cov(jj, jj));
    }
  }
}

// The refit of the points `points` of the file from the scaled point `t`: one local search.
std::vector<double> refit(FitProblem& pr, const std::vector<std::size_t>& points,
                          const std::vector<double>& t) {
  WheelTests subset = pr.tests;
  subset.points.clear();
  for (const std::size_t i : points)
    subset.points.push_back(pr.tests.points[i]);
  FitProblem q{pr.start, subset, pr.options, pr.params, pr.u_lo, pr.u_hi, pr.errors, 0, nullptr};
  std::vector<double> end = local_search(q, t, 0.05).first;
  pr.evaluations += q.evaluations;
  return end;
}

// Standard errors and correlations from refitted parameter sets (SI): `factor` times their
// scatter matrix about their mean ((g - 1)/g for the jackknife, 1/(B - 1) for the bootstrap).
void from_refits(FitProblem& pr, const std::vector<std::vector<double>>& sets, double factor,
                 SoilFit& fit) {
  const std::size_t p = pr.params.size();
  std::vector<double> mean(p, 0.0);
  for (const auto& x : sets) {
    for (std::size_t k = 0; k < p; ++k)
      mean[k] += x[k] / static_cast<double>(sets.size());
  }
  Eigen::MatrixXd cov =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  for (const auto& x : sets) {
    for (std::size_t i = 0; i < p; ++i) {
      for (std::size_t j = 0; j < p; ++j) {
        cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) +=
            factor * (x[i] - mean[i]) * (x[j] - mean[j]);
      }
    }
  }
  fit.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t i = 0; i < p; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    fit.parameters[i].standard_error = std::sqrt(cov(ii, ii));
    for (std::size_t j = 0; j < p; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      const double d = std::sqrt(cov(ii, ii) * cov(jj, jj));
      fit.correlation[i][j] = i == j ? 1.0 : d > 0.0 ? cov(ii, jj) / d : 0.0;
    }
  }
}

// The SI parameter values at the scaled point `t`.
std::vector<double> values_at(const FitProblem& pr, const std::vector<double>& t) {
  std::vector<double> x(t.size());
  for (std::size_t k = 0; k < t.size(); ++k)
    x[k] = value_at(pr, k, t[k]);
  return x;
}

// Leave-one-slip-out jackknife errors: the points of each tested slip left out in turn.
void jackknife(FitProblem& pr, const std::vector<double>& t, SoilFit& fit) {
  std::vector<double> slips;
  for (const auto& p : pr.tests.points) {
    if (std::none_of(slips.begin(), slips.end(),
                     [&](double s) { return std::abs(s - p.slip) <= 1e-9; })) {
      slips.push_back(p.slip);
    }
  }
  if (slips.size() < 3) {
    throw InputError(pr.tests.origin +
                     ": --errors jackknife leaves one tested slip out at a time "
                     "and needs at least 3 slips, the file has " +
                     std::to_string(slips.size()));
  }
  std::vector<std::vector<double>> sets;
  for (const double slip : slips) {
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < pr.tests.points.size(); ++i) {
      if (std::abs(pr.tests.points[i].slip - slip) > 1e-9) kept.push_back(i);
    }
    sets.push_back(values_at(pr, refit(pr, kept, t)));
  }
  const double g = static_cast<double>(sets.size());
  from_refits(pr, sets, (g - 1.0) / g, fit);
  fit.resamples = static_cast<int>(sets.size());
}

// Bootstrap errors: the tested points resampled with replacement (case resampling), each
// resample refitted from the optimum.
void bootstrap(FitProblem& pr, const std::vector<double>& t, SoilFit& fit) {
  const std::size_t n = pr.tests.points.size();
  const int samples = std::max(2, pr.options.bootstrap_samples);
  std::mt19937_64 engine(pr.options.seed);
  std::vector<std::vector<double>> sets;
  std::vector<std::size_t> pick(n);
  for (int b = 0; b < samples; ++b) {
    for (auto& i : pick)
      i = static_cast<std::size_t>((engine() >> 11) % n);
    sets.push_back(values_at(pr, refit(pr, pick, t)));
  }
  from_refits(pr, sets, 1.0 / (static_cast<double>(samples) - 1.0), fit);
  fit.resamples = samples;
}

}  // namespace

const char* fit_error_method_name(FitErrorMethod method) {
  switch (method) {
    case FitErrorMethod::jackknife:
      return "jackknife";
    case FitErrorMethod::bootstrap:
      return "bootstrap";
    case FitErrorMethod::gauss_newton:
      break;
  }
  return "gauss-newton";
}

std::string fit_restriction(const Soil& soil, WheelModel model, std::string_view key) {
  if (model == WheelModel::test_data) return "the test-data model has no soil parameters";
  const bool wong = model == WheelModel::wong_reece;
  const std::string k(key);
  if (key.starts_with("shear.")) return "";
  if (key == soil_field(SoilKey::density).key) {
    if (!wong) return "";
    if (soil.reece && soil.reece->k_phi_prime) return "";
    return "the Wong-Reece wheel does not use the density of this soil (only through "
           "reece.k_phi_prime); fit it with the Bekker wheel model";
  }
  if (key.starts_with("bekker.")) {
    if (!wong || !soil.reece) return "";
    return "the Wong-Reece wheel takes this soil's pressure-sinkage from its reece section; "
           "fit reece.* keys, or the Bekker wheel model";
  }
  if (key.starts_with("reece.")) {
    if (!wong) {
      return "the Bekker closed form does not use the reece section; fit bekker.* keys, or use "
             "the Wong-Reece wheel model";
    }
    if (!soil_parameter_value(soil, key)) return "the soil \"" + soil.id + "\" has no " + k;
    return "";
  }
  if (key.starts_with("wong_reece.")) {
    if (wong) return "";
    return "a coefficient of the Wong-Reece stress distribution, which the Bekker closed form "
           "does not use; use the Wong-Reece wheel model";
  }
  if (key == soil_field(SoilKey::slip_sinkage_n1).key) {
    if (wong) return "";
    return "the slip-sinkage of the Wong-Reece stress integrals; the Bekker closed form has no "
           "slip-sinkage; use the Wong-Reece wheel model";
  }
  return "not a soil parameter";
}

std::array<double, 3> default_measurement_errors(const WheelTests& tests) {
  std::array<double, 3> out{};
  for (std::size_t q = 0; q < 3; ++q) {
    std::vector<double> v;
    for (const auto& p : tests.points) {
      if (const auto m = measured_quantity(p, q)) v.push_back(*m);
    }
    if (v.empty()) continue;
    double mean = 0.0;
    for (const double x : v)
      mean += x;
    mean /= static_cast<double>(v.size());
    double ss = 0.0;
    for (const double x : v)
      ss += (x - mean) * (x - mean);
    const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
    if (!(sd > 0.0)) {
      throw InputError(tests.origin + ": " + std::string(kFitQuantities[q]) +
                       ": its measured values do not spread (" + std::to_string(v.size()) +
                       " values), so no default measurement error; give FitOptions::errors " +
                       std::string(kFitQuantities[q]) + "=VALUE");
    }
    out[q] = sd;
  }
  return out;
}

SoilFit fit_soil(const Soil& start, const WheelTests& tests, const FitOptions& options) {
  if (options.keys.empty()) throw InputError("no parameter to fit: name at least one key");
  FitProblem pr{start, tests, options, {}, {}, {}, {}, 0, nullptr};
  SoilFit fit;
  const auto defaults = default_measurement_errors(tests);
  for (std::size_t q = 0; q < 3; ++q) {
    fit.errors_given[q] = options.errors[q].has_value();
    pr.errors[q] = options.errors[q].value_or(defaults[q]);
    fit.errors[q] = pr.errors[q];
  }
  for (const auto& key : options.keys) {
    const SoilParameter* par = find_soil_parameter(key);
    if (par == nullptr) {
      throw InputError(key + ": not a soil parameter (allowed: " + soil_parameter_list() + ")");
    }
    const std::string why = fit_restriction(start, options.model, key);
    if (!why.empty()) throw InputError(key + ": cannot be fitted: " + why);
    if (std::find(pr.params.begin(), pr.params.end(), par) != pr.params.end()) {
      throw InputError(key + ": named twice");
    }
    pr.params.push_back(par);
    pr.u_lo.push_back(to_scale(*par, par->lower));
    pr.u_hi.push_back(to_scale(*par, par->upper));
    FittedParameter f;
    f.key = key;
    f.start = *soil_parameter_value(start, key);
    f.lower = par->lower;
    f.upper = par->upper;
    if (f.start < par->lower || f.start > par->upper) {
      fit.warnings.push_back(key + ": the start value " + format_number(f.start) +
                             " (SI) is outside the fit's bounds [" + format_number(par->lower) +
                             ", " + format_number(par->upper) + "]; starting from the nearest");
    }
    fit.parameters.push_back(f);
  }
  const std::size_t p = pr.params.size();
  std::vector<double> t0(p);
  for (std::size_t k = 0; k < p; ++k)
    t0[k] = scaled_parameter(pr, k, fit.parameters[k].start);
  // Braked slips with the Bekker model, and any other bad point, fail here, before the search.
  try {
    (void)residuals(pr, start);
  } catch (const InputError& e) {
    throw InputError(tests.origin + ":" + e.what());
  }
  std::vector<std::pair<std::vector<double>, double>> ends;
  const int starts = std::max(1, options.starts);
  for (int s = 0; s < starts; ++s) {
    ends.push_back(local_search(pr, s == 0 ? t0 : halton_start(s, p), 0.1));
    if (options.progress) options.progress(s + 1, starts + 1);
  }
  auto best = *std::min_element(ends.begin(), ends.end(),
                                [](const auto& a, const auto& b) { return a.second < b.second; });
  // A final search from the best end with small steps, to settle it.
  const auto polished = local_search(pr, best.first, 1e-3);
  if (options.progress) options.progress(starts + 1, starts + 1);
  if (polished.second <= best.second) best = polished;
  fit.starts = starts;
  for (const auto& e : ends) {
    if (e.second <= best.second * (1.0 + 1e-6) + 1e-12) ++fit.starts_at_optimum;
  }
  const std::vector<double>& t = best.first;
  fit.soil = soil_at(pr, t);
  const Residuals at = residuals(pr, fit.soil);
  fit.immobilised = at.immobilised_points;
  for (std::size_t i = 0; i < at.r.size(); ++i) {
    if (at.immobilised[i]) continue;
    ++fit.residuals;
    fit.chi_square += at.r[i] * at.r[i];
  }
  for (std::size_t k = 0; k < p; ++k) {
    auto& f = fit.parameters[k];
    f.value = value_at(pr, k, t[k]);
    f.at_bound = t[k] < kAtBound || t[k] > 1.0 - kAtBound;
    if (f.at_bound) {
      const bool low = t[k] < kAtBound;
      fit.warnings.push_back(f.key + ": at its " + (low ? "lower" : "upper") + " bound " +
                             format_number(low ? f.lower : f.upper) +
                             " (SI); the data push it out of its physical range, and its "
                             "standard error assumes an interior optimum");
    }
  }
  if (fit.immobilised > 0) {
    fit.warnings.push_back(std::to_string(fit.immobilised) +
                           " points are immobilised at the optimum and left out, as compare does");
  }
  const int dof = fit.residuals - static_cast<int>(p);
  fit.residual_variance = dof > 0 ? fit.chi_square / dof : 0.0;
  // The errors are the measurement's when every measured quantity's was given.
  fit.errors_from_measurement = true;
  for (std::size_t q = 0; q < 3; ++q) {
    const bool measured_here =
        std::any_of(tests.points.begin(), tests.points.end(),
                    [&](const WheelTestPoint& x) { return measured_quantity(x, q); });
    if (measured_here && !fit.errors_given[q]) fit.errors_from_measurement = false;
  }
  if (fit.errors_from_measurement && dof > 0) {
    const boost::math::chi_squared chi2(dof);
    fit.misfit_probability = boost::math::cdf(boost::math::complement(chi2, fit.chi_square));
    if (*fit.misfit_probability < 0.01) {
      fit.warnings.push_back(
          "the misfit is " + format_number(fit.residual_variance, 3) +
          " times what the given measurement errors allow (reduced chi-square; P(chi^2 >= " +
          format_number(fit.chi_square, 4) + ") = " + format_number(*fit.misfit_probability, 2) +
          " for " + std::to_string(dof) +
          " degrees of freedom): the model does not fit these tests to their accuracy, so the "
          "standard errors measure model error rather than soil scatter");
    }
  }
  fit.error_method = options.error_method;
  covariance(pr, t, at, fit);
  if (fit.identifiable && options.error_method == FitErrorMethod::jackknife) jackknife(pr, t, fit);
  if (fit.identifiable && options.error_method == FitErrorMethod::bootstrap) bootstrap(pr, t, fit);
  fit.evaluations = pr.evaluations;
  return fit;
}

}  // namespace terramech
