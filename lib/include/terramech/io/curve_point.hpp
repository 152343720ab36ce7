#pragma once
/// @file curve_point.hpp
/// A point of a plotted curve, shared by the report's curves and the SVG plots.

namespace terramech {

/// A point of a curve; `valid` is false where the figure does not exist (no equilibrium).
struct CurvePoint {
  double x = 0.0;
  double y = 0.0;
  bool valid = true;
};

}  // namespace terramech
