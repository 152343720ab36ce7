#pragma once
/// @file vehicle.hpp
/// A vehicle as a value type: mass, gravity and running gear. SI units throughout.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "terramech/vehicle/motor.hpp"

namespace terramech {

/// Standard gravity of the bodies a vehicle may be on [m/s^2].
namespace gravity {
inline constexpr double earth = 9.80665;  ///< standard gravity (CGPM 1901)
inline constexpr double mars = 3.71;      ///< NASA Mars fact sheet, equatorial surface gravity
inline constexpr double moon = 1.62;      ///< NASA Moon fact sheet, surface gravity
}  // namespace gravity

/// The effective radius [m] of a wheel of diameter `diameter` [m] with grousers of height
/// `grouser_height` [m] (0 for a smooth rim): the rim radius plus the grouser height, the radius
/// at which the soil shears (Ishigami et al. 2007). Every wheel model takes its torque `T = H r_e`
/// and its slip `i = 1 - v/(r_e omega)` at this one radius (docs/models.md, "Effective radius").
[[nodiscard]] inline double effective_radius(double diameter, double grouser_height) {
  return 0.5 * diameter + (grouser_height > 0.0 ? grouser_height : 0.0);
}

/// Grousers (lugs) on a wheel rim or a track.
struct Grousers {
  int count = 0;        ///< grousers around the rim, or along one track [-]
  double height = 0.0;  ///< height above the rim or track plate [m]
};

/// How a vehicle moves.
enum class Locomotion { wheeled, tracked, legged };

/// The wheels of a wheeled vehicle, all alike.
struct WheelSet {
  int count = 0;          ///< wheels [-]
  double diameter = 0.0;  ///< [m]
  double width = 0.0;     ///< [m]
  int driven = 0;         ///< driven wheels [-], <= count
  Grousers grousers;
  int per_rut = 1;  ///< wheels running in one rut, one behind the other [-]
  /// Each driven wheel's motor at the wheel (`wheels.motor`); empty: no motor limit.
  std::optional<MotorEnvelope> motor;
};

/// The tracks of a tracked vehicle, all alike.
struct TrackSet {
  int count = 0;                ///< tracks [-]
  double contact_length = 0.0;  ///< length of track on the ground [m]
  double width = 0.0;           ///< [m]
  Grousers grousers;
};

/// The legs of a legged vehicle, all alike. A foot is round (diameter) or rectangular.
struct LegSet {
  int count = 0;                        ///< legs [-]
  int in_stance = 0;                    ///< legs on the ground at once [-], <= count
  std::optional<double> foot_diameter;  ///< round foot [m]
  std::optional<double> foot_length;    ///< rectangular foot, along the direction of travel [m]
  std::optional<double> foot_width;     ///< rectangular foot [m]
  double stride = 0.0;                  ///< distance the body advances per step of one leg [m]
};

/// Overall geometry; every field is optional because not every source gives it.
struct VehicleGeometry {
  std::optional<double> wheelbase;         ///< front to rear axle [m]
  std::optional<double> track_width;       ///< between left and right wheel centres [m]
  std::optional<double> cg_height;         ///< centre of gravity above ground [m]
  std::optional<double> ground_clearance;  ///< belly above ground [m]
  std::optional<double> length;            ///< overall [m]
  std::optional<double> width;             ///< overall [m]
};

/// How a vehicle steers (docs/models.md section 11).
enum class SteeringKind {
  skid,        ///< by driving the two sides at different speeds (tracks, skid-steer wheels)
  ackermann,   ///< front wheels steered, inner and outer angles per cot(d_o) - cot(d_i) = B/L
  four_wheel,  ///< front and rear wheels steered symmetrically in opposite directions
};

/// Steering inputs; which fields are needed depends on the kind.
struct Steering {
  SteeringKind kind = SteeringKind::skid;
  /// Largest road-wheel angle of the inner front wheel [rad]; Ackermann and four-wheel.
  std::optional<double> max_steer_angle;
  /// Wong's coefficient of lateral resistance mu_t at the sharpest skid turn (turning about a
  /// locked inner side) [-]; skid steering. A property of the running gear on the terrain.
  std::optional<double> lateral_resistance_coefficient;
};

/// The chassis of a wheeled rover, for the traverse (docs/traverse.md, docs/vehicles.md).
struct Chassis {
  enum class Suspension {
    rigid,         ///< the body rests on the least-squares plane of the axles
    rocker_bogie,  ///< six wheels: per side a rocker (front wheel, bogie pivot) and a bogie
                   ///< (middle and rear wheels), the two rockers joined by a differential
  };
  Suspension suspension = Suspension::rigid;
  /// Wheel centres in plan [m], body frame: x forward from mid-wheelbase, y left; in the
  /// report's order (rut by rut, front first). Empty: from the wheelbase and track width.
  std::vector<std::array<double, 2>> wheel_positions;
  /// Rocker-bogie pivots along x [m]; by default the bogie's is midway between the middle and
  /// rear wheels and the rocker's where the front wheel carries a third of its side.
  std::optional<double> rocker_pivot;
  std::optional<double> bogie_pivot;
  /// Which of these values are assumed, in words (the older form of a `provenance:` entry; the
  /// shipped files use provenance).
  std::string assumed;
};

/// Where a value of a vehicle file comes from (docs/vehicles.md, "Provenance").
enum class ProvenanceKind {
  stated,   ///< a source gives the number: `stated: SOURCE`
  derived,  ///< computed from stated numbers: `derived: HOW`
  assumed,  ///< no source gives it; chosen: `assumed: WHY`
};

/// One entry of a vehicle file's `provenance:` section.
struct ProvenanceEntry {
  std::string key;  ///< dotted key of the value (`wheels.width`, `chassis.bogie_pivot`)
  ProvenanceKind kind = ProvenanceKind::stated;
  std::string text;   ///< the source, the derivation or the reason
  std::string value;  ///< the value as the file writes it (`33 cm`); empty for a list
};

/// The `provenance:` section of a vehicle file, and the values its sources do not give.
struct VehicleProvenance {
  bool given = false;                    ///< the file has a `provenance:` section
  std::vector<ProvenanceEntry> entries;  ///< in the file's order
  /// Values the file leaves out though it gives their section, because no source gives them:
  /// `wheels.grousers.height` for grousers given by their count alone (the models then take
  /// the wheel as smooth).
  std::vector<std::string> unknown;
};

/// How the vehicle is to be evaluated (the `evaluation:` section of its file, which
/// `terramech synth -o` writes from the study's options so that `terramech report` of the
/// design gives the study's figures): each value is the report's default, and a command-line
/// option overrides it. Words as the CLI spells them; numbers in SI.
struct VehicleEvaluation {
  std::optional<std::string> model;        ///< bekker, wong-reece or test-data:FILE (resolved)
  std::optional<double> slip_limit;        ///< [-], in (0, 1)
  std::optional<bool> multipass;           ///< following wheels in the ruts ahead
  std::optional<std::string> equilibrium;  ///< common or local
  std::optional<std::string> bulldozing;   ///< onset, threshold, none or full
  std::optional<double> efficiency;        ///< [-], in (0, 1]
  std::optional<double> speed;             ///< [m/s]
  std::optional<double> other_resistance;  ///< coefficient f [-], in [0, 1)
  std::string study;                       ///< the id of the study that wrote it, if any
};

/// A vehicle of the library.
struct Vehicle {
  std::string id;
  std::string name;
  std::string source;
  std::string body = "earth";       ///< earth, mars, moon, or custom
  double gravity = gravity::earth;  ///< [m/s^2]
  double mass = 0.0;                ///< [kg]
  Locomotion locomotion = Locomotion::wheeled;
  std::optional<WheelSet> wheels;
  std::optional<TrackSet> tracks;
  std::optional<LegSet> legs;
  VehicleGeometry geometry;
  std::optional<Steering> steering;
  std::optional<Chassis> chassis;  ///< wheeled vehicles only
  /// Measured tests of the wheels (`wheels: test_data:` in the file, resolved against the
  /// file's directory): the wheel model unless another is asked for.
  std::optional<std::string> wheel_test_data;
  std::optional<VehicleEvaluation> evaluation;  ///< `evaluation:`, when the file has one
  VehicleProvenance provenance;                 ///< where each value comes from
  std::string notes;
};

/// The weight `m g` [N].
[[nodiscard]] inline double weight(const Vehicle& v) {
  return v.mass * v.gravity;
}

}  // namespace terramech
