#pragma once
/// @file compare.hpp
/// The wheel models against measured single-wheel tests: each model's prediction at every
/// measured point, and per quantity the number of points, bias, rmse and largest error.

#include <cstddef>
#include <optional>
#include <vector>

#include "terramech/io/wheel_tests.hpp"
#include "terramech/models/bulldozing.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// What a wheel model predicts at one test point. Forces [N], torque [N m], sinkage [m].
struct WheelPrediction {
  double drawbar_pull = 0.0;
  double torque = 0.0;  ///< closed form: H r_e (effective_radius()); Wong-Reece: r_e^2 b Int(tau)
  double sinkage = 0.0;
  bool immobilised = false;  ///< no figures: the wheel sinks to its axle
  /// Within the model's validity, as `terramech wheel` says it: false where the wheel is
  /// immobilised, sinks beyond the model's limit, or (Bekker) bulldozes more than its load.
  bool valid = true;
  /// The warnings `terramech wheel` gives for the same wheel, load and slip (warnings() of
  /// models/rigid_wheel.hpp, warnings() and soil_warnings() of models/wong_reece.hpp, and the
  /// Bekker moduli's width).
  std::vector<std::string> warnings;
};

/// The prediction of `model` for the point `p` on `soil` under the point's gravity: the same
/// library calls as `terramech wheel` (Bekker: leading wheel, bulldozing by `bulldozing`;
/// Wong-Reece: no slip-dependent exponent). Braked slips (< 0) need the Wong-Reece model.
/// @throws InputError for a braked slip with the Bekker model
[[nodiscard]] WheelPrediction predict_wheel(const Soil& soil, WheelModel model,
                                            BulldozingOnset bulldozing, const WheelTestPoint& p);

/// Errors of predicted against measured values of one quantity, predicted minus measured.
struct ErrorStats {
  int n = 0;                   ///< points where it was measured and predicted
  double bias = 0.0;           ///< mean error
  double rmse = 0.0;           ///< root mean square error
  double max_abs_error = 0.0;  ///< largest |error|
};

/// One model over every point.
struct ModelComparison {
  WheelModel model = WheelModel::bekker;
  ErrorStats drawbar_pull;                   ///< [N]
  ErrorStats torque;                         ///< [N m]
  ErrorStats sinkage;                        ///< [m]
  std::vector<WheelPrediction> predictions;  ///< one per test point, in file order
  int immobilised = 0;                       ///< points left out of the statistics: no prediction
};

/// Quantity `q` of a measured point, in the order of kFitQuantities (validation/fit.hpp): 0 the
/// drawbar pull [N], 1 the torque [N m], 2 the sinkage [m]; empty where it was not measured.
[[nodiscard]] inline std::optional<double> measured_quantity(const WheelTestPoint& p,
                                                             std::size_t q) {
  return q == 0 ? p.drawbar_pull : q == 1 ? p.torque : p.sinkage;
}

/// Quantity `q` of a prediction, in the order of measured_quantity().
[[nodiscard]] inline double predicted_quantity(const WheelPrediction& w, std::size_t q) {
  return q == 0 ? w.drawbar_pull : q == 1 ? w.torque : w.sinkage;
}

/// The errors of quantity `q`, in the order of measured_quantity().
[[nodiscard]] inline const ErrorStats& error_stats(const ModelComparison& c, std::size_t q) {
  return q == 0 ? c.drawbar_pull : q == 1 ? c.torque : c.sinkage;
}

/// Every model of `models` on every point of `tests`.
[[nodiscard]] std::vector<ModelComparison> compare_models(const Soil& soil, const WheelTests& tests,
                                                          const std::vector<WheelModel>& models,
                                                          BulldozingOnset bulldozing);

}  // namespace terramech
