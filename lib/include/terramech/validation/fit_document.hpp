#pragma once
/// @file fit_document.hpp
/// The documents of a soil fitted to measured single-wheel tests (docs/json.md, `fit`): JSON
/// and text, with the fitted parameters, their standard errors and correlations, and the root
/// mean square errors before and after.

#include <string>

#include "terramech/io/json.hpp"
#include "terramech/io/wheel_tests.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/validation/compare.hpp"
#include "terramech/validation/fit.hpp"

namespace terramech {

/// A fit and everything its report needs.
struct FitRun {
  Soil start;
  WheelTests tests;
  WheelModel model = kDefaultWheelModel;
  SoilFit fit;
  ModelComparison before, after;  ///< the statistics of the start soil and the fitted file
  std::string fitted_text;        ///< the fitted soil file
  std::string written;            ///< the file it was written to, when it was
};

/// The fit as JSON: each parameter's value, standard error (null when not identifiable),
/// start and bounds, the correlation matrix (null without one), the RMSEs before and after per
/// quantity, the measurement errors and the search's figures. SI units and radians.
[[nodiscard]] json::Value fit_json(const FitRun& run);

/// The fit as text: the parameters with start, fitted value and standard error (angles in
/// degrees, the rest SI), their correlations, the RMSEs before and after per quantity, and the
/// fit's warnings.
[[nodiscard]] std::string fit_text(const FitRun& run);

}  // namespace terramech
