#pragma once
/// @file calculator_document.hpp
/// The documents of the wheel and track calculators (`terramech wheel`, `terramech track`,
/// docs/json.md): text, JSON and CSV of their figures at one slip or over a range of slips. The
/// results are computed by the models; this only lays them out.

#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/models/track.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// One output figure of a calculator.
struct CalculatorFigure {
  std::string key;          ///< JSON key, snake_case
  std::string label;        ///< text label
  double value = 0.0;       ///< SI
  std::string unit;         ///< text unit
  double text_scale = 1.0;  ///< multiplies value for the text output (rad to deg)
  bool per_slip = false;    ///< depends on slip
  bool absent = false;      ///< not part of the model: null in JSON, "-" in text
};

/// One evaluated point of a calculator.
struct CalculatorPoint {
  double slip = 0.0;  ///< [-]
  std::vector<CalculatorFigure> figures;
};

/// A Wong-Reece wheel's stresses around the rim at one slip (the HTML page draws them).
struct CalculatorStresses {
  double slip = 0.0;  ///< [-]
  WongReeceAngles angles;
  std::vector<RimStress> stresses;  ///< wong_reece_rim_stresses
};

/// Everything a calculator prints.
struct CalculatorOutput {
  std::string model;                     ///< "bekker"
  std::string title;                     ///< first line of the text output
  json::Object inputs;                   ///< the inputs in SI
  std::vector<std::string> input_lines;  ///< the inputs, for text
  bool slip_range = false;               ///< the slip is a range: a point per slip
  bool slip_given = false;               ///< false: the one point is at slip 0 (towed)
  std::vector<CalculatorPoint> points;   ///< one per slip (one point at slip 0 without a slip)
  bool valid = true;
  bool immobilised = false;
  std::vector<std::string> warnings;
  /// Wong-Reece wheels: the stresses around the rim at each slip with a valid result.
  std::vector<CalculatorStresses> stresses;
};

/// The figures of the closed-form Bekker wheel of diameter `diameter` [m] with grousers of
/// height `grouser_height` [m] at one slip: sinkage [m], entry angle [rad, deg in text], contact
/// length [m], resistances and thrusts [N], drawbar pull [N] and torque [N m] (the soil thrust
/// times the effective radius, effective_radius()).
[[nodiscard]] std::vector<CalculatorFigure> bekker_wheel_figures(const BekkerWheelResult& r,
                                                                 double diameter,
                                                                 double grouser_height);

/// The figures of the Wong-Reece wheel of diameter `diameter` [m] with grousers `grouser_height`
/// [m] high at one slip: sinkage [m], the entry, max-stress and exit angles [rad, deg in text],
/// the contact length (D/2 + h) (sin theta_1 - sin theta_2) [m], forces [N], torque [N m],
/// tractive efficiency and the vertical force residual [-]; bulldozing resistance and max soil
/// thrust are not part of the model (absent).
[[nodiscard]] std::vector<CalculatorFigure> wong_reece_wheel_figures(const WongReeceResult& r,
                                                                     double diameter,
                                                                     double grouser_height);

/// The figures of a measured wheel at one slip: sinkage [m] (absent when not measured), towed
/// resistance and drawbar pull [N], torque [N m].
[[nodiscard]] std::vector<CalculatorFigure> test_data_wheel_figures(const TestDataPoint& p);

/// The figures of a Bekker track at one slip: ground pressure [Pa], sinkage and contact length
/// [m], resistances, thrusts and drawbar pull [N].
[[nodiscard]] std::vector<CalculatorFigure> track_figures(const TrackResult& r);

/// The soil's parameters on one line, for the text output: n, k_c [N/m^(n+1)], k_phi
/// [N/m^(n+2)], c [Pa], phi [deg], K [m] and rho [kg/m^3].
[[nodiscard]] std::string calculator_soil_line(const Soil& soil);

/// The JSON contract of the calculators: model, inputs, the figures that do not depend on slip,
/// the points over a slip range, validity, status and warnings. SI units and radians.
[[nodiscard]] json::Value calculator_json(const CalculatorOutput& out);

/// The readable text table (angles in degrees).
[[nodiscard]] std::string calculator_text(const CalculatorOutput& out);

/// The most slips whose rim stresses the HTML page draws (one qualitative colour each); with
/// more, it draws this many, evenly spread from the first to the last, and says so.
inline constexpr std::size_t kMaxStressCurves = 12;

/// One self-contained page: the title, the warnings under it, the inputs, the figures (a table
/// per slip over a range, and drawbar pull, torque and sinkage against slip); for a Wong-Reece
/// wheel the normal and shear stress around the rim against the angle from the vertical [deg],
/// one curve per slip (at most kMaxStressCurves), with the exit, maximum-stress and entry angles
/// marked [kPa].
[[nodiscard]] std::string calculator_html(const CalculatorOutput& out);

/// One rectangular CSV table: `#` lines with the title, inputs, status and warnings, a header
/// with each figure's key and SI unit, and a row per slip; every number round-trips (the shortest
/// decimal that reads back exactly); empty cells for figures the model does not give; angles
/// in degrees.
[[nodiscard]] std::string calculator_csv(const CalculatorOutput& out);

}  // namespace terramech
