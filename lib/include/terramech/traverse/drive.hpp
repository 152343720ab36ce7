#pragma once
/// @file drive.hpp
/// A quasi-static rover traverse over a DEM (RPAT, seed 000; docs/traverse.md). Each step:
/// 1. every wheel is placed on the terrain (RPAT eqs. 5-6: the maximum of terrain plus wheel
///    profile over its footprint), giving its axle height, contact angle and soil;
/// 2. the body attitude is the least-squares plane through the axle points (a rigid chassis):
///    pitch along the heading, roll across it;
/// 3. the normal loads are the report's at that pitch (docs/models.md section 8: the axle loads
///    with load transfer and lift-off), each wheel's vertical share `W_k = N_k / cos(pitch)`;
/// 4. each wheel, at the pass number of the cell under it (the pass map: 1 + the wheels that
///    ran over it before, this traverse or earlier ones), on its own contact incline gamma_k,
///    carries `W_k cos(gamma_k)` and must pull
///    `W_k sin(gamma_k)` plus its own resistance and its share of what undriven wheels cost
///    (RPAT eq. 3, local equilibrium; on a uniform slope this is the report's local
///    equilibrium exactly). When a wheel alone cannot balance (a step edge), the driven wheels
///    push together at one common slip, and the step says so; with neither the rover is stuck;
/// 4b. across a side slope the wheels' lateral forces (Ishigami et al. 2007) hold the weight's
///    lateral component at a common slip angle, and the rover slides down at that angle;
/// 5. every wheel moves over the ground at the commanded speed (plus or minus half the skid
///    difference on the right and left), spinning at `v / (r (1 - i))`; Horn's absolute
///    orientation of the wheel positions before and after gives the body's translation and yaw.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/traverse/pass_map.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

struct DriveOptions {
  double start_x = 0.0;            ///< [m], map coordinates
  double start_y = 0.0;            ///< [m]
  double heading = 0.0;            ///< [rad], counter-clockwise from +x
  std::optional<double> distance;  ///< stop after this path length [m]
  std::optional<double> duration;  ///< stop after this simulated time [s]
  /// Follow these points [m] in order (skid steering by pure pursuit, docs/traverse.md) and
  /// stop at the last; a point counts as reached within `waypoint_tolerance`.
  std::vector<std::array<double, 2>> waypoints;
  double waypoint_tolerance = 0.5;  ///< [m]
  /// Follow `waypoints` as one path (a planned route) by pure pursuit with this lookahead [m]:
  /// steer at the path's point this far along it beyond the rover's nearest point (Coulter
  /// 1992, CMU-RI-TR-92-01), and arrive within `waypoint_tolerance` of the last point. Empty:
  /// pursue each waypoint in turn.
  std::optional<double> lookahead;
  /// The planned electrical energy [J] of the route the waypoints come from (`drive --route`),
  /// reported beside the driven energy; empty for waypoints that are not a planned route.
  std::optional<double> planned_energy;
  double skid_difference = 0.0;  ///< right minus left wheel ground speed [m/s]
  double dt = 0.1;               ///< time step [s]
  /// The traction policy `optimal` (`drive --equilibrium optimal`; docs/traverse.md,
  /// "Traction"): at each step the driven wheels' slips that need the least power for the
  /// balance within the motors, never more than `performance.equilibrium`'s local or common
  /// answer. False: `performance.equilibrium`'s. Skid-turn steps keep the equilibrium's.
  bool optimal_traction = false;
  /// The evaluation settings, the same as every command's (performance/evaluation_document.hpp):
  /// the commanded ground speed (`speed` [m/s], > 0), the equilibrium, model, slip limit,
  /// bulldozing, multipass and efficiency.
  PerformanceOptions performance;
  /// Called after each step with that step's time [s] (DriveStep::t; a progress line); it does
  /// not change the drive.
  std::function<void(double)> on_step{};
  /// The most steps a drive may take: every step is kept in DriveResult::steps (about 0.7 kB
  /// each for six wheels) and the CLI writes them all (about 10 kB each at the peak while the
  /// JSON is written, 2.4 kB in the file), so a drive
  /// whose distance or duration over `dt` (waypoints: three times the path over the speed)
  /// implies more is refused before it starts (docs/traverse.md, "Limits").
  std::size_t max_steps = 200'000;
  /// Wong-Reece wheels from a table per soil, built at the start over 0.2 to 3 times the
  /// static wheel load and slips -1 to 1 (PCHIP; docs/traverse.md); false: the stress
  /// integrals at every step. Loads outside the table always use the integrals.
  bool tabulate_wong_reece = true;
  /// Passes per DEM cell of earlier traverses (row-major, the DEM's grid; empty: none).
  std::vector<std::uint16_t> prior_passes;
  /// The rover drove to its start along its heading, so its following wheels start in the
  /// ruts of the wheels ahead of them (false: every wheel starts on virgin soil).
  bool arrived_in_ruts = true;
};

/// One wheel at one step. Forces [N], torque [N m], lengths [m], angles [rad].
struct DriveWheel {
  double x = 0.0, y = 0.0;     ///< plan position of the wheel centre [m]
  double normal_load = 0.0;    ///< across its contact [N]
  double drawbar_pull = 0.0;   ///< [N]
  double slip = 0.0;           ///< [-]
  double torque = 0.0;         ///< [N m]
  double sinkage = 0.0;        ///< [m]
  double contact_angle = 0.0;  ///< [rad]
  double power = 0.0;          ///< mechanical [W], < 0 when the wheel brakes
  double angular_speed =
      0.0;  ///< its spin [rad/s]: v / (r_e (1 - i)) driven, v (1 + i) / r_e braked
  /// The torque its motor gives at `angular_speed` [N m] (`wheels.motor`; driven wheels on the
  /// ground only).
  std::optional<double> motor_torque;
  int soil = 0;  ///< index into the soil map's soils
  int pass = 1;  ///< 1 for a leading wheel, 2, 3, ... in the rut behind it
  bool driven = true;
};

struct DriveStep {
  double t = 0.0;                             ///< [s]
  double x = 0.0, y = 0.0, z = 0.0;           ///< body reference (mid-wheelbase) [m]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< [rad]; pitch > 0 nose up, roll > 0 left up
  double speed = 0.0;                         ///< ground speed over the step [m/s]
  double slip = 0.0;                          ///< largest over the driven wheels [-]
  double power = 0.0;   ///< electrical [W]: the driving wheels' over the efficiency, never < 0
  double energy = 0.0;  ///< since the start [J]
  bool common = false;  ///< the wheels pushed together (no local balance)
  /// The slip angle at which the rover slides down a side slope [rad], with the sign of the
  /// roll (it moves towards the low side); 0 on level ground across.
  double drift = 0.0;
  /// A skid turn's scrub: the moment of the wheels' lateral forces against the yaw [N m], which
  /// the driven wheels' drawbar pulls carry as a couple (0 driving straight or steered).
  double scrub_moment = 0.0;
  std::vector<DriveWheel> wheels;
};

/// How a drive ended: at its goal (its distance, duration or last waypoint), or where it could
/// not go on: stuck, tipped over, at the edge of the map, or at a hole in the DEM (nodata).
enum class DriveStatus { arrived, stuck, tipped_over, left_map, nodata };

[[nodiscard]] const char* drive_status_name(DriveStatus s);

/// The exit status of a drive that ended with `s` (docs/traverse.md): 0 arrived, 4 stuck (so a
/// script can tell it from the others), 1 tipped over, left the map or reached nodata. (2 is
/// bad input and 3 an internal error, for every command.)
[[nodiscard]] constexpr int drive_exit_status(DriveStatus s) {
  return s == DriveStatus::arrived ? 0 : s == DriveStatus::stuck ? 4 : 1;
}

/// Where a drive that did not arrive stopped: the pose it could not go on from.
struct DriveStop {
  double x = 0.0, y = 0.0;         ///< body reference [m]
  double t = 0.0;                  ///< [s]
  double distance = 0.0;           ///< along the ground from the start [m]
  double pitch = 0.0, roll = 0.0;  ///< [rad]
  std::string soil;                ///< the soil under the first wheel
  std::string wheel;               ///< the wheel that stopped it ("wheel axle 1 rut 1"), or ""
  /// What a stuck rover is stuck against: "soil thrust" (no slip up to the limit balances the
  /// load), "motor torque" (the soil balances, a motor cannot give its wheel's torque), "side
  /// slope" (it slides down across), "sinkage" (a wheel sinks to its limit) or "path" (a route
  /// or waypoint not reached in the steps allowed); "" for the other stops.
  std::string against;
};

struct DriveResult {
  DriveStatus status = DriveStatus::arrived;
  std::string reason;             ///< why it stopped, in words; where, when it did not arrive
  std::optional<DriveStop> stop;  ///< set when it did not arrive
  std::vector<DriveStep> steps;
  double distance = 0.0;             ///< path length of the body reference along the ground [m]
  double horizontal_distance = 0.0;  ///< the same path's plan length [m]
  double duration = 0.0;             ///< simulated [s]
  double energy = 0.0;               ///< electrical [J]
  double mean_power = 0.0;           ///< [W]
  double mean_slip = 0.0;            ///< [-]
  std::vector<double> max_torque;    ///< per wheel [N m]
  std::size_t common_steps = 0;      ///< steps at which the wheels pushed together
  bool turn_shortfall = false;       ///< some skid turn's couple was not carried (a warning)
  double wall_time = 0.0;            ///< [s] the simulation took
  double track_width = 0.0;          ///< [m]
  bool track_width_assumed = false;  ///< from the overall width less a wheel width
  std::vector<std::string> warnings;
  /// The pass map at the end, earlier traverses included (pass_counts gives every cell).
  PassMap passes;
};

/// The wheels' plan positions in the body frame [m] (x forward, y left), in the report's wheel
/// order (rut by rut, front axle first): axles evenly along the wheelbase, ruts evenly across
/// the track width. `assumed` is set when the track comes from the overall width.
/// @throws InputError for a vehicle without wheels, wheelbase (with more than one axle), or a
///   track width or overall width (with more than one rut)
[[nodiscard]] std::vector<std::array<double, 2>> wheel_positions(const Vehicle& vehicle,
                                                                 double& track, bool& assumed);

/// Drives `vehicle` over `dem` with the soils of `soil_map` (`soils[k]` is soil k loaded).
/// @throws InputError for bad options, a vehicle that is not wheeled or lacks geometry, a
///   start whose wheels are off the map, or a soil map of another grid
[[nodiscard]] DriveResult simulate_drive(const Vehicle& vehicle, const HeightGrid& dem,
                                         const SoilMap& soil_map, const std::vector<Soil>& soils,
                                         const DriveOptions& options);

}  // namespace terramech
