#pragma once
/// @file vehicle_performance.hpp
/// Vehicle-level performance on a soil and slope: loads per running-gear element, resistances,
/// thrust, drawbar pull, the operating point by local force equilibrium (RPAT) and the maximum
/// climbable slope. docs/models.md sections 4 and 8.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terramech/models/bulldozing.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// How the thrust the slope and the resistances need is shared among the driven elements.
enum class Equilibrium {
  /// Every driven element at one slip (wheels of one radius turning at one rate under a rigid
  /// chassis), their thrusts together balancing every resistance. The default.
  common,
  /// RPAT's local force equilibrium: each driven element balances the resistance acting on it
  /// (its own compaction and bulldozing, its share of the slope and of undriven elements), each
  /// at its own slip. Leading wheels carry all the bulldozing, so this is the harsher answer.
  /// Where some element cannot balance alone but the common slip balances the vehicle, every
  /// driven element pushes at the common slip (OperatingPoint::pushed_together), as the
  /// traverse's wheels do: the maximum slope is then the common one, and
  /// MaxSlope::each_balanced the slope up to which every element balances alone.
  local,
};

/// The wheel model of a wheeled vehicle.
enum class WheelModel {
  bekker,      ///< closed form, with multi-pass and bulldozing
  wong_reece,  ///< stress integrals; every wheel on virgin soil, no bulldozing term
  test_data,   ///< measured wheel tests (PerformanceOptions::test_data), pass by pass
};

/// The name of a wheel model as the CLI and the outputs spell it.
[[nodiscard]] inline const char* wheel_model_name(WheelModel model) {
  switch (model) {
    case WheelModel::wong_reece:
      return "wong-reece";
    case WheelModel::test_data:
      return "test-data";
    case WheelModel::bekker:
      break;
  }
  return "bekker";
}

struct TestDataWheel;

/// The project's default wheel model, chosen by agreement with measured wheels (docs/models.md,
/// "The default wheel model": on Ding et al. 2011's smooth wheel the stress integrals give the
/// smaller drawbar-pull and torque errors). Tracks and feet always use their Bekker models.
inline constexpr WheelModel kDefaultWheelModel = WheelModel::wong_reece;

/// How a vehicle is evaluated. A plain aggregate; validate() says which field is wrong.
struct PerformanceOptions {
  double slope = 0.0;          ///< uphill slope [rad], in [0, pi/2)
  std::optional<double> slip;  ///< evaluate every driven element at this slip [-] instead of
                               ///< the operating point (the result is then not an operating
                               ///< point: status forced_slip, with the net force)
  double slip_limit = 0.8;     ///< largest operating slip [-], in (0, 1): an operating point
                               ///< needs a balance at or below it; the maximum slope is where
                               ///< that stops
  BulldozingOnset bulldozing = kDefaultBulldozing;  ///< Bekker wheels' bulldozing onset
  double efficiency = 1.0;  ///< drive efficiency, mechanical to electrical [-], in (0, 1]
  double speed = 0.1;       ///< vehicle speed [m/s], > 0
  bool multipass = true;    ///< following wheels run in the rut of the wheels ahead
  double other_resistance_coefficient = 0.0;  ///< R_other = f W cos(theta) [-], >= 0
  Equilibrium equilibrium = Equilibrium::common;
  WheelModel model = kDefaultWheelModel;  ///< the wheel model; tracks and feet ignore it
  /// The tested wheel of WheelModel::test_data (models/test_data_wheel.hpp).
  std::shared_ptr<const TestDataWheel> test_data = nullptr;
  /// Compose the warnings' text. False leaves VehiclePerformance::warnings empty and changes
  /// no figure or flag: for evaluations whose text nobody reads (a study's designs).
  bool warnings = true;
};

/// @throws InputError naming the field, its allowed range and the value, or for the test-data
///   model without its data
void validate(const PerformanceOptions& options);

/// Whether `vehicle`'s wheels are evaluated slip by slip (Wong-Reece or test data) rather than
/// in closed form.
[[nodiscard]] bool slip_dependent_wheels(const Vehicle& vehicle, const PerformanceOptions& options);

/// The model `vehicle`'s running gear is evaluated with: `options.model` for wheels, Bekker's
/// for tracks and feet.
[[nodiscard]] inline WheelModel effective_model(const Vehicle& vehicle,
                                                const PerformanceOptions& options) {
  return vehicle.locomotion == Locomotion::wheeled ? options.model : WheelModel::bekker;
}

/// `options` with every setting a vehicle file's `evaluation:` section gives, but its model
/// (which the caller resolves, a test-data model being a file to load): slip limit, multipass,
/// equilibrium, bulldozing, efficiency, speed [m/s] and the other-resistance coefficient. The
/// one place the section overrides the defaults, for every command and study; a command's
/// own options then override it.
void apply_vehicle_evaluation(const VehicleEvaluation& evaluation, PerformanceOptions& options);

/// The kind of a running-gear element.
enum class ElementKind { wheel, track, foot };

/// One wheel, track or foot in stance. Forces [N], lengths [m], angles [rad].
struct ElementResult {
  ElementKind kind = ElementKind::wheel;
  int axle = 0;  ///< 0 is the front (leading) axle; tracks and feet: 0
  int rut = 0;   ///< which line of wheels, or which track or foot
  bool driven = true;
  bool leading = true;                    ///< bulldozes (the first element in its rut)
  double normal_load = 0.0;               ///< [N]
  double sinkage = 0.0;                   ///< [m]
  double entry_angle = 0.0;               ///< wheels only [rad]
  double contact_length = 0.0;            ///< [m]
  double compaction_resistance = 0.0;     ///< [N]; a following wheel's only deepens the rut
  double bulldozing_resistance = 0.0;     ///< [N]
  double gravitational_resistance = 0.0;  ///< its share of W sin(theta), by normal load [N]
  double other_resistance = 0.0;          ///< its share of f W cos(theta) [N]
  double max_soil_thrust = 0.0;           ///< [N]; 0 when not driven
  double soil_thrust = 0.0;               ///< at `slip` [N]
  double drawbar_pull = 0.0;              ///< soil_thrust - compaction - bulldozing [N]
  double required_thrust = 0.0;           ///< thrust that balances the resistance it carries [N]
  double slip = 0.0;                      ///< slip it is evaluated at [-]
  bool has_torque = false;                ///< wheels only
  double torque = 0.0;                    ///< H r_e [N m], r_e = `radius`
  double angular_speed = 0.0;             ///< v / (r_e (1 - i)) [rad/s], wheels only
  double power = 0.0;                     ///< H v / (1 - i) [W]
  bool on_ground = true;                  ///< carries load (an axle lifted off on a slope does not)
  bool power_unbounded = false;           ///< driven at slip 1: the wheel spins, power has no bound
  bool immobilised = false;               ///< sinks to its limit (wheel radius, or the belly)
  bool large_sinkage = false;             ///< sinkage beyond the model's validity
  bool grouser_spacing_exceeds_contact = false;
  // Thrust-slip relation: H(i) = max_soil_thrust * janosi_hanamoto_factor(i, thrust_length, K).
  double thrust_length = 0.0;  ///< [m]
  /// The wheel's effective radius, rim plus grousers (effective_radius()) [m]; 0 for tracks
  /// and feet.
  double radius = 0.0;
  /// The torque its motor gives at `angular_speed` [N m] (motor_torque_limit), for a driven
  /// wheel of a vehicle with `wheels.motor`; empty otherwise.
  std::optional<double> motor_torque;
};

/// The label of an element, the same in every format (text, CSV, HTML, plots, and the JSON's
/// `label`): "wheel axle 1 rut 1" (axles counted from the front, ruts from the left, both from
/// 1), "track 1", "foot 1". `axle` and `rut` are 0-based, as in ElementResult and the JSON's
/// `axle` and `rut`.
[[nodiscard]] std::string element_label(ElementKind kind, int axle, int rut);

/// element_label as a CSV column prefix: its words joined by '_' ("wheel_axle_1_rut_1").
[[nodiscard]] std::string element_column(ElementKind kind, int axle, int rut);

/// Sums over the elements, and the vehicle's figures of merit.
struct PerformanceTotals {
  double compaction_resistance = 0.0;     ///< [N]
  double bulldozing_resistance = 0.0;     ///< [N]
  double gravitational_resistance = 0.0;  ///< W sin(theta) [N]
  double other_resistance = 0.0;          ///< f W cos(theta) [N]
  double soil_thrust = 0.0;               ///< [N]
  double drawbar_pull = 0.0;              ///< H - R_c - R_b - R_g - R_other [N]
  double drawbar_pull_to_weight = 0.0;    ///< DP / W [-]
  double max_drawbar_pull = 0.0;  ///< the best DP with every driven element at one slip at or
                                  ///< below the slip limit [N] (at the limit for Bekker wheels)
  double max_drawbar_pull_to_weight = 0.0;  ///< [-]
};

/// The operating point: each driven element supplies the thrust that balances the resistance
/// acting on it (RPAT's local force equilibrium).
struct OperatingPoint {
  /// The forces balance with every driven element at a slip at or below the slip limit, no
  /// element immobilised and the vehicle not tipped over.
  bool feasible = false;
  /// The operating margin [N] (operating_margin's definition, computed with it): >= 0 exactly
  /// when `feasible`, and continuous in the design where the elements stay on the ground: how
  /// much drawbar pull is left at the slip limit, or (negative) missing.
  double margin = 0.0;
  /// The slip was forced (PerformanceOptions::slip): the figures below are at that slip and
  /// are not an operating point unless `net_force` is zero.
  bool forced = false;
  double net_force = 0.0;  ///< forced slip: total drawbar pull less every resistance [N]
  std::string reason;      ///< why not, when not feasible
  double slip = 0.0;       ///< the largest slip over the driven elements [-]
  std::optional<double> torque_per_driven_wheel;  ///< the largest [N m]; wheels only
  double mechanical_power = 0.0;                  ///< sum of T omega [W]
  double electrical_power = 0.0;                  ///< mechanical / efficiency [W]
  double energy_per_metre = 0.0;                  ///< electrical power / speed [J/m]
  bool power_unbounded = false;  ///< some driven wheel at slip 1: power and energy unbounded
  double shortfall = 0.0;        ///< drawbar pull missing at the slip limit [N]; 0 when feasible
  /// When no balance exists at or below the slip limit but one does below slip 1: that slip.
  std::optional<double> slip_needed;
  /// With local equilibrium, whether a common slip would balance the vehicle, and at which.
  bool common_slip_feasible = false;
  double common_slip = 0.0;  ///< [-]
  /// With local equilibrium: some driven element cannot balance the resistance acting on it,
  /// so the driven elements push together at the common slip (as the traverse does; the
  /// figures are then the common equilibrium's). The operating point is feasible when that
  /// common slip is.
  bool pushed_together = false;
  /// The soil balances, but some driven wheel needs more torque than its motor gives at its
  /// speed (`reason` names it; docs/models.md, "Motor limits").
  bool motor_limited = false;
};

/// A vehicle evaluated on one soil and slope.
struct VehiclePerformance {
  double weight = 0.0;  ///< m g [N]
  double slope = 0.0;   ///< [rad]
  std::vector<ElementResult> elements;
  PerformanceTotals totals;
  OperatingPoint operating_point;
  bool immobilised = false;  ///< some element sinks to its limit
  bool tipped = false;       ///< the vehicle tips over backwards on this slope
  bool valid = true;         ///< every element within its model's validity, not tipped over
  std::vector<std::string> warnings;
};

/// True where `p` has operating figures (slip, torque, power, energy): at a feasible operating
/// point or a forced slip, with no element immobilised. Every report format shows them by it.
[[nodiscard]] inline bool has_operating_figures(const VehiclePerformance& p) {
  return (p.operating_point.feasible || p.operating_point.forced) && !p.immobilised;
}

/// Evaluates `vehicle` on a soil whose model was made for the vehicle's gravity
/// (make_soil_model(soil, vehicle.gravity)).
/// @throws InputError when the options are invalid
[[nodiscard]] VehiclePerformance evaluate_vehicle(const Vehicle& vehicle, const SoilModel& soil,
                                                  const PerformanceOptions& options);

/// Convenience: makes the soil model for the vehicle's gravity.
[[nodiscard]] VehiclePerformance evaluate_vehicle(const Vehicle& vehicle, const Soil& soil,
                                                  const PerformanceOptions& options);

/// The vehicle's drawbar pull [N] with every driven element at the common slip `slip` [-] on
/// the slope of `options` (the drawbar pull-slip curve).
[[nodiscard]] double drawbar_pull_at_slip(const Vehicle& vehicle, const SoilModel& soil,
                                          const PerformanceOptions& options, double slip);

/// The ground-contact area [m^2] of one element of `vehicle`: a wheel's or track's contact
/// length at its sinkage times its width, a foot's area.
[[nodiscard]] double footprint_area(const Vehicle& vehicle, const ElementResult& element);

/// The figures of a vehicle evaluation that need no operating point: the same element loads,
/// sinkages, resistances and thrusts as evaluate_vehicle (one code path), without the root
/// solve, the per-element results or the warnings. For design sweeps over millions of points.
struct ClosedFormFigures {
  double max_sinkage = 0.0;                 ///< largest sinkage of any element [m]
  double max_sinkage_to_diameter = 0.0;     ///< largest z/D of any wheel [-]; 0 without wheels
  double compaction_resistance = 0.0;       ///< total [N]
  double bulldozing_resistance = 0.0;       ///< total [N]
  double max_drawbar_pull = 0.0;            ///< every driven element at the slip limit [N]
  double max_drawbar_pull_to_weight = 0.0;  ///< [-]
  double footprint_area = 0.0;  ///< contact length times width of each wheel and track, each
                                ///< foot's area [m^2]
  bool immobilised = false;
  bool valid = true;  ///< every element within its model's validity, not tipped over
};

/// The closed-form figures of `vehicle` (Bekker wheels, tracks or feet) on a soil whose model
/// was made for the vehicle's gravity, on the slope of `options`. Equal to the corresponding
/// totals of evaluate_vehicle.
/// @throws InputError when the options are invalid or ask for the Wong-Reece wheel
[[nodiscard]] ClosedFormFigures evaluate_closed_form(const Vehicle& vehicle, const SoilModel& soil,
                                                     const PerformanceOptions& options);

/// The margin of the operating point on the slope of `options` [N]: >= 0 exactly when
/// evaluate_vehicle finds it feasible. `common`: the best total drawbar pull at one slip at or
/// below the slip limit; `local`: the larger of that and the smallest, over the driven
/// elements, of the best pull at or below the limit less the resistance the element must carry
/// (the elements push together where one alone cannot balance); -weight when an element is
/// immobilised or the vehicle tips over. With `wheels.motor`, where that is >= 0, the smaller of
/// it and the tightest driven wheel's motor margin at the operating point, (T_m - T) / r_e.
[[nodiscard]] double operating_margin(const Vehicle& vehicle, const SoilModel& soil,
                                      const PerformanceOptions& options);

/// Local equilibrium's own margin [N]: the smallest, over the driven elements, of the best pull
/// at or below the slip limit less the resistance the element must carry (>= 0 when every
/// driven element balances what acts on it alone, RPAT's local equilibrium); -weight when an
/// element is immobilised or the vehicle tips over. The equilibrium of `options` is ignored.
[[nodiscard]] double each_element_margin(const Vehicle& vehicle, const SoilModel& soil,
                                         const PerformanceOptions& options);

/// The maximum climbable slope: where the operating margin (the same that decides
/// feasibility) falls to zero, so every slope below it is feasible and none above.
struct MaxSlope {
  double slope = 0.0;     ///< [rad]; 0 when the vehicle cannot move on level ground
  bool level_ok = false;  ///< a feasible operating point on level ground
  bool bounded = true;    ///< false when drawbar pull stays positive to 80 deg
  int evaluations = 0;
  /// Local equilibrium: the largest slope on which every driven element balances what acts on
  /// it alone (RPAT's local maximum slope; above it, up to `slope`, they push together) [rad].
  std::optional<double> each_balanced;
};
[[nodiscard]] MaxSlope max_climbable_slope(const Vehicle& vehicle, const SoilModel& soil,
                                           const PerformanceOptions& options);

}  // namespace terramech
