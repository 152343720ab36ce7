#pragma once
/// @file curve_document.hpp
/// The documents of a wheel's curves over slip (`terramech curve`, docs/json.md): drawbar pull,
/// torque and sinkage against slip for several loads, as JSON, CSV, text and an HTML page.

#include <string>
#include <vector>

#include "terramech/io/json.hpp"

namespace terramech {

/// One point of a wheel's curve, at one slip.
struct SlipPoint {
  double slip = 0.0;          ///< [-]
  double drawbar_pull = 0.0;  ///< [N]
  double torque = 0.0;        ///< [N m]
  double sinkage = 0.0;       ///< [m]
  bool valid = true;          ///< false: no value (immobilised, or outside the tested slips)
};

/// The curve of the wheel at one load.
struct WheelCurve {
  double load = 0.0;  ///< [N]
  std::vector<SlipPoint> points;
};

/// The curves of one wheel on one soil.
struct WheelCurves {
  std::string model;  ///< the model's name, as wheel_model_name gives it
  /// The wheel as the title names it: "closed-form Bekker", "Wong-Reece", "measured (ORIGIN)".
  std::string wheel;
  std::string soil;       ///< the soil's id
  double diameter = 0.0;  ///< [m]
  double width = 0.0;     ///< [m]
  std::vector<WheelCurve> curves;
};

/// "WHEEL wheel, D = ... m, b = ... m, on SOIL": the title of the text and the HTML page.
[[nodiscard]] std::string curve_title(const WheelCurves& curves);

/// The curves as JSON: model, soil, diameter and width [m], and per load [N] its points (slip,
/// drawbar pull [N], torque [N m], sinkage [m]; null where a point has no value).
[[nodiscard]] json::Value curve_json(const WheelCurves& curves);

/// One row per load and slip, `load_N,slip,drawbar_pull_N,torque_N_m,sinkage_m`, numbers that
/// round-trip; empty cells where a point has no value.
[[nodiscard]] std::string curve_csv(const WheelCurves& curves);

/// The curves as text: a table per load, "immobilised" where a point has no value.
/// @throws InputError for a non-finite value
[[nodiscard]] std::string curve_text(const WheelCurves& curves);

/// A standalone HTML page with plots of drawbar pull, torque and sinkage against slip, a
/// series per load.
[[nodiscard]] std::string curve_html(const WheelCurves& curves);

}  // namespace terramech
