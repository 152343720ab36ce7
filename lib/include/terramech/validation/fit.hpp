#pragma once
/// @file fit.hpp
/// Soil parameters fitted to measured single-wheel tests (docs/models.md section 13,
/// docs/fit.md): weighted least squares over every measured drawbar pull, torque and sinkage,
/// each residual divided by its quantity's measurement error; bounded derivative-free local
/// searches (NLopt BOBYQA) from several deterministic starts; standard errors and correlations
/// from the Gauss-Newton covariance `s^2 (J^T J)^-1` of the scaled residuals.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/io/wheel_tests.hpp"
#include "terramech/models/bulldozing.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// The measured quantities of a test file, in the order of every per-quantity array below.
inline constexpr std::array<std::string_view, 3> kFitQuantities = {"drawbar_pull", "torque",
                                                                   "sinkage"};

/// The SI unit of each measured quantity, in the order of kFitQuantities.
inline constexpr std::array<std::string_view, 3> kFitQuantityUnits = {"N", "N m", "m"};

/// How the standard errors and correlations of a fit are estimated (docs/fit.md, "Standard
/// errors").
enum class FitErrorMethod {
  gauss_newton,  ///< the covariance (J^T J)^-1 at the optimum (times s^2 unless every error is
                 ///< given)
  jackknife,     ///< leave-one-slip-out: refitted without each tested slip in turn
  bootstrap,     ///< the tests resampled with replacement and refitted
};

/// The method's name as the outputs and `--errors` spell it: "gauss-newton", "jackknife",
/// "bootstrap".
[[nodiscard]] const char* fit_error_method_name(FitErrorMethod method);

/// What to fit and how.
struct FitOptions {
  WheelModel model = kDefaultWheelModel;
  BulldozingOnset bulldozing = kDefaultBulldozing;  ///< the Bekker wheel's bulldozing
  std::vector<std::string> keys;                    ///< dotted soil keys to fit
  /// The measurement error of drawbar pull [N], torque [N m] and sinkage [m]; an empty one is
  /// default_measurement_errors().
  std::array<std::optional<double>, 3> errors;
  FitErrorMethod error_method = FitErrorMethod::gauss_newton;
  int bootstrap_samples = 200;  ///< resamples of `bootstrap`
  std::uint64_t seed = 1;       ///< of `bootstrap`'s resampling
  int starts = 8;             ///< local searches: the start soil, then Halton points in the bounds
  int max_evaluations = 400;  ///< per local search
  /// Called with the local searches done and their total (starts + 1, the final polish
  /// included) after each one, on the calling thread: for a progress display.
  std::function<void(int done, int total)> progress;
};

/// One fitted parameter, SI.
struct FittedParameter {
  std::string key;
  double value = 0.0;                    ///< the optimum [SI]
  double start = 0.0;                    ///< the start soil's value [SI]
  std::optional<double> standard_error;  ///< [SI]; empty when the data cannot identify it
  double lower = 0.0;                    ///< its physical bounds [SI]
  double upper = 0.0;
  bool at_bound = false;  ///< the optimum is on a bound
};

/// The result of fit_soil.
struct SoilFit {
  Soil soil;  ///< the start soil with the fitted values
  std::vector<FittedParameter> parameters;
  /// Correlations of the parameters, in their order; empty when not identifiable.
  std::vector<std::vector<double>> correlation;
  std::array<double, 3> errors{};      ///< the measurement error used per quantity [N, N m, m]
  std::array<bool, 3> errors_given{};  ///< given (true) or the default (false)
  int residuals = 0;                   ///< measured values predicted at the optimum
  int immobilised = 0;                 ///< points immobilised at the optimum (left out)
  double chi_square = 0.0;             ///< sum of squared scaled residuals [-]
  /// s^2 = chi_square / (residuals - parameters) [-], the reduced chi-square: about 1 when the
  /// model fits the data to their measurement errors.
  double residual_variance = 0.0;
  /// Every measured quantity's error was given: the Gauss-Newton errors are (J^T J)^-1 in those
  /// errors, and a reduced chi-square far above 1 is warned of (the misfit is model error).
  /// Otherwise the errors are scaled by s^2, from the residuals.
  bool errors_from_measurement = false;
  /// P(chi^2 >= chi_square) for the residuals' degrees of freedom when the errors are given
  /// (the chi-square distribution's upper tail); empty otherwise.
  std::optional<double> misfit_probability;
  FitErrorMethod error_method = FitErrorMethod::gauss_newton;
  int resamples = 0;                  ///< refits behind jackknife or bootstrap errors
  bool identifiable = true;           ///< J^T J is well conditioned (docs/fit.md)
  std::vector<std::string> warnings;  ///< one line each: unidentifiable or bounded parameters
  int evaluations = 0;                ///< wheel-model evaluations of the whole file
  int starts = 0;                     ///< local searches run
  int starts_at_optimum = 0;          ///< of them, those that ended at the optimum
};

/// Empty when `key` (a key of soil_parameters()) can be fitted with `model` on `soil`; else why
/// not (the model does not use it for this soil, or the soil has no such value).
[[nodiscard]] std::string fit_restriction(const Soil& soil, WheelModel model, std::string_view key);

/// The default measurement error of each quantity the file measures: the sample standard
/// deviation of its measured values (docs/fit.md); 0 for a quantity not measured.
/// @throws InputError naming the quantity when it is measured but its values do not spread
[[nodiscard]] std::array<double, 3> default_measurement_errors(const WheelTests& tests);

/// Fits the parameters `options.keys` of `start` to `tests`.
/// @throws InputError for a key that cannot be fitted (fit_restriction), a repeated key, no
///   key, a braked slip with the Bekker model, or a quantity whose spread is zero
[[nodiscard]] SoilFit fit_soil(const Soil& start, const WheelTests& tests,
                               const FitOptions& options);

}  // namespace terramech
