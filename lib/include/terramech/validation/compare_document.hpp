#pragma once
/// @file compare_document.hpp
/// The documents of a comparison of the wheel models with measured single-wheel tests
/// (docs/json.md, `compare`): JSON, CSV, text and the HTML page with each model's curves over
/// the measured points.

#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/io/wheel_tests.hpp"
#include "terramech/models/bulldozing.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/validation/compare.hpp"

namespace terramech {

/// The comparison as JSON: the soil, the data's origin and comments, each model's error
/// statistics (`n`, `bias`, `rmse`, `max_abs_error`; null when nothing was compared) and every
/// point measured and predicted. SI units: forces [N], torque [N m], sinkage [m].
[[nodiscard]] json::Value compare_json(const Soil& soil, const WheelTests& tests,
                                       const std::vector<ModelComparison>& comparisons);

/// One row per test point: its geometry, load and slip, the measured drawbar pull [N], torque
/// [N m] and sinkage [m], then each model's predictions (empty where it is immobilised or
/// nothing was measured), after `#` lines naming the soil and the data.
[[nodiscard]] std::string compare_csv(const Soil& soil, const WheelTests& tests,
                                      const std::vector<ModelComparison>& comparisons);

/// The error statistics per model and quantity and every measured value beside the models'
/// predictions, as text.
[[nodiscard]] std::string compare_text(const Soil& soil, const WheelTests& tests,
                                       const std::vector<ModelComparison>& comparisons);

/// One self-contained page: the error statistics, then for each wheel geometry and load of the
/// file the measured points of each quantity over each model's curve against slip, predicted on
/// `soil` with the Bekker wheels' `bulldozing`.
[[nodiscard]] std::string compare_html(const Soil& soil, const WheelTests& tests,
                                       const std::vector<ModelComparison>& comparisons,
                                       BulldozingOnset bulldozing);

}  // namespace terramech
