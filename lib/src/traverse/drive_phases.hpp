#pragma once
// The phases of one traverse step (docs/traverse.md, "One step"), each a function of its inputs
// that gives a struct, so that each can be tested alone: the wheels' placement and the body's
// attitude, the wheel loads, the wheel solve (each contact's soil, pass and forces, then the
// equilibrium), the odometry and the accounting of the step. simulate_drive (drive.cpp) is the
// loop that calls them. Internal to the traverse. SI units: forces [N], lengths [m], angles
// [rad], speeds [m/s], power [W].

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "terramech/models/bulldozing.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/traverse/pass_map.hpp"
#include "terramech/traverse/wheel_placement.hpp"
#include "terramech/vehicle/vehicle.hpp"
#include "traverse/side_slip.hpp"
#include "traverse/slip_wheels.hpp"
#include "vehicle/wheel_layout.hpp"

namespace terramech::detail {

/// Plan positions in the body frame [m]: x forward, y left, one per wheel.
using BodyPoints = std::vector<std::array<double, 2>>;

/// The soils of the map as the closed-form wheel uses them: `bekker[k]` is the map's soil k.
struct SoilModels {
  std::vector<SoilModel> bekker;
};

/// One wheel's forces at a step, before its slip is known.
struct DriveContact {
  WheelSlot slot;
  int soil = 0;
  double gamma = 0.0;        ///< contact incline [rad]
  double load = 0.0;         ///< across the contact [N]
  double slope_need = 0.0;   ///< W_k sin(gamma) [N]
  BekkerWheelResult bekker;  ///< at zero slip (closed form only)
  double own = 0.0;          ///< resistance it carries itself [N] (closed form: R_c + R_b + R_g)
  double turn = 0.0;         ///< its share of a skid turn's couple, > 0 on the outer side [N]
  int pass = 1;              ///< from the pass map
  double rut = 0.0;          ///< rut depth under it [m] (closed form, pass > 1)
  std::array<double, 2> range{-1.0, 1.0};  ///< slips [-] its model is defined at
};

// ---------------------------------------------------------------------------------------------
// 1. Placement and attitude

/// The wheels resting on the terrain.
struct Placement {
  std::vector<WheelContact> wheels;  ///< place_wheel's, in the order of `body`
  bool on_map = true;                ///< every wheel's footprint lies on the raster
  bool on_data = true;               ///< no wheel's footprint has a hole (nodata) in the DEM
};

/// Places the wheels at `body` [m] of a rover whose reference is at (`x`, `y`) [m] heading
/// `yaw` [rad], wheels of radius `radius` [m] and width `width` [m], on `dem` (place_wheel:
/// RPAT eqs. 5-6). `dem_has_holes`: whether `dem` has a nodata cell (place_wheel).
[[nodiscard]] Placement place_wheels(const HeightGrid& dem, const BodyPoints& body, double x,
                                     double y, double yaw, double radius, double width,
                                     bool dem_has_holes = true);

/// The body's attitude: `pitch` [rad] > 0 nose up, `roll` [rad] > 0 left side up, and the
/// height `z` [m] of the reference (mid-wheelbase) point.
struct Attitude {
  double pitch = 0.0;
  double roll = 0.0;
  double z = 0.0;
};

/// A rigid chassis's attitude: the least-squares plane `z = a + p x_b + q y_b` through the axle
/// points of `placed` at `body` [m]; pitch `atan p`, roll the Euler angle about the pitched x
/// axis, `atan(q / sqrt(1 + p^2))`, z = a [m]. One line of wheels across (no track) has no
/// roll.
[[nodiscard]] Attitude plane_attitude(const BodyPoints& body,
                                      const std::vector<WheelContact>& placed);

/// The attitude of a rocker-bogie and the vertical loads of its wheels (docs/traverse.md): per
/// side the bogie pivot lies on the line of the middle and rear axles, the rocker pivot on the
/// line of the front axle and the bogie pivot; the differential sets the body's pitch to the
/// mean of the two rockers' and its roll (the Euler angle, as plane_attitude's) from the rocker
/// pivots' heights. The loads are the
/// rocker's and bogie's moment balances at that pitch (rocker_bogie_loads), each side carrying
/// half the weight less the roll's moment `W h tan(roll)` over the pivots' spacing when the CG
/// height is known.
struct RockerBogie {
  Attitude attitude;
  std::vector<double> vertical;  ///< each wheel's vertical load [N]
  bool lifts = false;            ///< a wheel's share would be negative: the rover tips over
};

/// The rocker-bogie of six-wheeled `v` (wheels at `body` [m], two sides of front, middle and
/// rear) on the axle heights of `placed`.
[[nodiscard]] RockerBogie rocker_bogie(const Vehicle& v, const BodyPoints& body,
                                       const std::vector<WheelContact>& placed);

// ---------------------------------------------------------------------------------------------
// 2. Loads

/// The wheels' normal loads at a step.
struct WheelLoads {
  std::vector<WheelSlot> slots;  ///< normal_load: N_k [N], normal to the body at its pitch
  bool tipped = false;           ///< the pitch tips the rover over (or a rocker-bogie lifts)
};

/// The normal loads of `v`'s wheels at `pitch` and `roll` [rad] (docs/traverse.md, step 3):
/// the report's (wheel_layout with `W cos(pitch)` across and `W sin(pitch)` along, load
/// transfer and lift-off when the CG height is known), or, with `rocker_bogie` given, every
/// wheel on the ground with its lever-arm share `vertical_k cos(pitch)`. A rigid chassis with a
/// CG height h moves load across too: each wheel at lateral offset `y_k` (`body` [m]) carries
/// `N_k (1 + kappa (y_k - c))`, c the loads' centre across (0 when symmetric) and
/// `kappa = -W h tan(roll) cos(pitch) / sum(N_j (y_j - c) y_j)`, so that the loads keep their sum
/// and `sum N_k y_k` gains `-W h tan(roll) cos(pitch)`, the side-slope balance. On a plane the
/// loads sum to `W cos(pitch)`.
[[nodiscard]] WheelLoads wheel_loads(const Vehicle& v, double pitch, double roll,
                                     const BodyPoints& body, const RockerBogie* rocker_bogie);

// ---------------------------------------------------------------------------------------------
// 3. Wheel solve

/// Every wheel's contact at a step.
struct Contacts {
  std::vector<DriveContact> wheels;
  bool immobilised = false;  ///< some closed-form wheel sinks to its limit
};

/// The wheel models of a drive: closed-form on `bekker` with `wheel`, or the slip wheels.
struct WheelModels {
  const SoilModels* bekker = nullptr;  ///< the closed form's soils
  RigidWheel wheel;                    ///< the closed form's wheel
  const SlipWheels* slip = nullptr;    ///< Wong-Reece or measured wheels; null: closed form
  BulldozingOnset bulldozing = kDefaultBulldozing;  ///< the closed form's
};

/// Each wheel on its own contact (docs/traverse.md, step 4): its soil the map's cell under
/// its contact point, its vertical share `W_k = N_k / cos(pitch)` [N] (`loads`, `pitch`
/// [rad]), carried across the contact as `W_k cos(gamma_k) cos(psi_k)` and pulled along it as
/// `W_k sin(gamma_k)`; its pass number from `passes` (null: every wheel on virgin soil, pass 1);
/// then the slip wheels' slip range, or the closed form at zero slip, in the rut of the wheels
/// before it compacting only the soil below the rut, with its own resistance
/// `R_c + R_b + W_k sin(gamma_k)`.
[[nodiscard]] Contacts wheel_contacts(const std::vector<WheelSlot>& loads,
                                      const std::vector<WheelContact>& placed, double pitch,
                                      const SoilMap& soil_map, const PassMap* passes,
                                      const WheelModels& models);

/// The closed-form thrust [N] of contact `c` at `slip` [-]:
/// `H_max (1 - K/(i l) (1 - exp(-i l / K)))` (Janosi-Hanamoto).
[[nodiscard]] double bekker_thrust(const DriveContact& c, const SoilModels& m, double slip);

/// The wheels' slips at a step.
struct WheelSlips {
  std::vector<double> slip;  ///< per wheel [-]; 0 for a wheel off the ground or undriven
  std::vector<double> need;  ///< local equilibrium: what each wheel must pull [N] (else 0)
  bool common = false;       ///< the driven wheels push together at one slip
  bool stuck = false;        ///< no slip up to the limit balances the rover
  std::string reason;        ///< when stuck
};

/// The slips of the closed-form wheels `cs` (docs/traverse.md, step 4). Under local
/// equilibrium each driven wheel on the ground balances its need, its own resistance plus its
/// share by load of the undriven wheels' plus its turn share; when some wheel cannot at or
/// below the slip limit, or under common equilibrium, the driven wheels push together at one
/// slip where their thrusts balance every resistance. Each balance is detail::balance_of of
/// a rising pull (performance/equilibrium.hpp).
[[nodiscard]] WheelSlips solve_bekker(const std::vector<DriveContact>& cs, const SoilModels& m,
                                      const PerformanceOptions& o);

/// The slips of the slip wheels `cs` (every wheel driven): local, each wheel's drawbar pull
/// balancing `W_k sin(gamma_k)` plus its turn share over its model's slips from their lowest
/// (below 0 for a measured wheel tested braking) up to the slip limit; else common, the sum of
/// the pulls balancing the sum of the slope shares over the slips every wheel has. Each balance
/// is detail::balance_of of a peaked pull with detail::peaked_root.
[[nodiscard]] WheelSlips solve_slip_wheels(const SlipWheels& wheels,
                                           const std::vector<DriveContact>& cs,
                                           const PerformanceOptions& o);

/// solve_slip_wheels with `models.slip`, else solve_bekker.
[[nodiscard]] WheelSlips solve_wheels(const std::vector<DriveContact>& cs,
                                      const WheelModels& models, const PerformanceOptions& o);

/// A skid turn at yaw rate `yaw_rate` [rad/s] about the body's mid-wheelbase line
/// (docs/traverse.md, "Skid turns"): each wheel at `body` [m] with velocity `velocity` [m/s]
/// (body frame) scrubs sideways at `yaw_rate * x_k`, so it runs at the slip angle
/// atan(yaw_rate x_k / v_k), and its lateral force (the Ishigami wheel of the side slopes, at
/// its `slip`) resists the turn with the moment |F_y| |x_k|. The driven wheels carry the couple
/// of the sum, M / B a side (`track_width` B [m]), the outer (faster) side pulling more and the
/// inner less, shared by load within a side. Sets each contact's `turn` [N]; returns M [N m].
double skid_couple(std::vector<DriveContact>& cs, const BodyPoints& body,
                   const BodyPoints& velocity, double yaw_rate, const std::vector<double>& slip,
                   double track_width, SideSlip& side);

/// How the wheels hold the rover across a side slope.
struct SideHold {
  bool holds = true;
  double drift = 0.0;  ///< the slip angle it slides down at, with the roll's sign [rad]
  std::string reason;  ///< when it does not hold
};

/// Across the slope (docs/traverse.md, "Side slopes"): the weight's component along the body's
/// lateral axis, `sum W_k sin(roll)` [N] at `pitch` and `roll` [rad], held by the wheels'
/// lateral forces at a common slip angle, each wheel at its `slip`. No drift when
/// |sin(roll)| <= 1e-3.
[[nodiscard]] SideHold hold_across(const std::vector<DriveContact>& cs,
                                   const std::vector<double>& slip, double pitch, double roll,
                                   SideSlip& side);

// ---------------------------------------------------------------------------------------------
// 4. Odometry

/// The turning geometry of a vehicle with steered wheels (docs/traverse.md, "Steering"):
/// Ackermann turns about a point on the rear axle's line, four-wheel steering (front and rear
/// axles steered oppositely) about one on the mid-wheelbase line; the sharpest turn is where
/// the inner steered wheel reaches the largest steering angle.
struct SteeredTurn {
  double centre_x = 0.0;       ///< body x of the line the turn centre lies on [m]
  double max_curvature = 0.0;  ///< of the reference point's path [1/m]
};

/// What the steering asks for at a step.
struct Pursuit {
  double skid = 0.0;       ///< skid-steered: right minus left wheel ground speed [m/s]
  double curvature = 0.0;  ///< steered: 1 / turn radius of the reference point [1/m]
};

/// Pure pursuit of `point` [m] from (`x`, `y`) [m] heading `yaw` [rad] (docs/traverse.md, step
/// 6): with the heading error e and the distance d the arc through the point has the curvature
/// `2 sin(e) / d`; skid-steered (no `steer`) the speed difference is the yaw rate `speed`
/// [m/s] times it times the track `track_width` [m], limited to the speed, steered the
/// curvature limited by the steering's; beyond 90 deg of error, the limit towards the point.
[[nodiscard]] Pursuit pursue(const std::array<double, 2>& point, double x, double y, double yaw,
                             double speed, double track_width, const SteeredTurn* steer);

/// The point of a polyline nearest to the rover.
struct PathPoint {
  std::size_t segment = 0;  ///< the segment it lies on, from `line[segment]` to the next
  double along = 0.0;       ///< its distance along the line from `line[0]` [m]
};

/// The point of the polyline `line` [m] (cumulative lengths `along` [m], `along[0] = 0`)
/// nearest to (`x`, `y`) [m], among the segment of the previous nearest point `previous` and
/// the segments after it that start within `reach` [m] of it, and always the next one (a path
/// follower's nearest point only moves on, and not past a loop).
[[nodiscard]] PathPoint nearest_on_path(const std::vector<std::array<double, 2>>& line,
                                        const std::vector<double>& along, PathPoint previous,
                                        double x, double y, double reach);

/// The point of the polyline `line` [m] at distance `s` [m] along it, clamped to its ends.
[[nodiscard]] std::array<double, 2> point_along_path(const std::vector<std::array<double, 2>>& line,
                                                     const std::vector<double>& along, double s);

/// Each wheel's motion over the ground at a step.
struct WheelSpeeds {
  BodyPoints velocity;         ///< in the body frame [m/s]
  std::vector<double> ground;  ///< ground speed [m/s]
};

/// The wheels' velocities at commanded `speed` [m/s]: skid-steered, `speed -+ skid / 2` on the
/// left and right (`skid` [m/s] right minus left, scaled by y_k over half the track
/// `track_width` [m]); steered along an arc of `curvature` [1/m] (`steer` given, curvature not
/// 0), the body turning about (centre_x, 1 / curvature) at `speed * curvature`, no wheel
/// scrubbing.
[[nodiscard]] WheelSpeeds wheel_speeds(const BodyPoints& body, double speed, double skid,
                                       double curvature, const SteeredTurn* steer,
                                       double track_width);

/// The rover's pose after a step.
struct Advance {
  double x = 0.0, y = 0.0;  ///< the reference point [m]
  double yaw = 0.0;         ///< the heading [rad]
  double moved = 0.0;       ///< the reference point's plan displacement over the step [m]
  double along = 0.0;       ///< the same along the ground, in the body's plane [m]
};

/// Moves the rover at (`x`, `y`) [m], heading `yaw` [rad], attitude `pitch` and `roll` [rad]
/// (Euler angles, Attitude), for `dt` [s] (docs/traverse.md, step 5): each wheel at `body` [m]
/// moves over the ground by its `velocity` [m/s] (steered: along its exact arc about the turn
/// centre), a slide down the side slope adding `speed tan(drift)` across (`drift` [rad]). The
/// motion lies in the body's plane; its plan projection is `(a cos(pitch) - b sin(pitch)
/// sin(roll), b cos(roll))` for a body-frame displacement (a, b). Horn's absolute orientation
/// of the wheels' ground and axle points (`radius` [m]) before and after gives the translation
/// and yaw. One line of wheels (no track, not steered) moves along the heading and down the
/// slope.
[[nodiscard]] Advance advance(const BodyPoints& body, const BodyPoints& velocity, double x,
                              double y, double yaw, double pitch, double roll, double drift,
                              double speed, double dt, double curvature, const SteeredTurn* steer,
                              double track_width, double radius);

// ---------------------------------------------------------------------------------------------
// 5. Accounting

/// The figures of a step's wheels.
struct StepWheels {
  std::vector<DriveWheel> wheels;
  double slip = 0.0;        ///< largest over the driven wheels [-]
  double mechanical = 0.0;  ///< the wheels' mechanical power [W], braking wheels' negative
  double driving = 0.0;     ///< the driving wheels' mechanical power [W], braking ones' left out
};

/// Each wheel's figures at its slip (docs/traverse.md, step 5; docs/models.md, "Operating
/// point"): the rover at (`x`, `y`) [m] heading `yaw` [rad], wheels at `body` [m] moving at
/// `ground` [m/s], `spin_radius` r_s [m] the wheels' effective radius (effective_radius()).
/// Slip wheels: their forces, spinning at `v / (r_s (1 - i))` driving and `v (1 + i) / r_s`
/// braking, power `T omega`; closed form: the thrust `H` at the slip, torque `H r_s`, power
/// `H v / (1 - i)` when driven; none at slip 1.
[[nodiscard]] StepWheels step_wheels(const std::vector<DriveContact>& cs, const WheelSlips& slips,
                                     const BodyPoints& body, const std::vector<double>& ground,
                                     double x, double y, double yaw, const WheelModels& models,
                                     double spin_radius);

/// The driven wheel on the ground whose torque most exceeds what `motor` gives at its spin, or
/// none; sets every such wheel's DriveWheel::motor_torque (motor_torque_limit).
[[nodiscard]] std::optional<std::size_t> motor_limited_wheel(std::vector<DriveWheel>& wheels,
                                                             const MotorEnvelope& motor);

/// The traction policy `optimal` (docs/traverse.md, "Traction"): the driven wheels' slips, each
/// from 0 up to the slip limit (and its model's slips), that minimise the step's mechanical
/// driving power `sum_k T_k(i_k) w_k(i_k)` subject to the balance along the ground (closed form:
/// `sum_k H_k(i_k)` equal to every resistance the wheels carry; slip wheels: `sum_k DP_k(i_k)`
/// equal to the weight's component along the contacts) and, with `motor`, `T_k <= T_m(w_k)`.
/// By Lagrange's condition (equal marginal power per newton on every wheel): each wheel's
/// (pull, power) on 65 slips, the multiplier bisected to the balance, and the wheels that
/// change their choice across it interpolated to meet it exactly. `candidates` (the local and
/// common solutions) are kept when they need less power or the search finds no balance, so
/// the policy never needs more than either; a candidate that breaks a motor limit is no
/// candidate. When no slips balance within the motors but a candidate balances the soil, that
/// candidate (whose motor check stops the drive against "motor torque"); stuck when none
/// balances the soil.
/// With `groups` (a group number per contact), one balance a group instead: its wheels pull
/// the sum of their local-equilibrium needs (closed form: own, undriven share and turn share;
/// slip wheels: slope share and turn share), each group's multiplier its own. A skid turn's
/// lines of wheels (one lateral offset each) are the groups, so that the pulls' couple is local
/// equilibrium's at the least power; the solution's `need` are those needs. The candidates must
/// carry it too. A group whose least power already pulls more than its needs (a closed-form
/// inner side, which cannot brake) keeps the best candidate's slips.
[[nodiscard]] WheelSlips solve_optimal(const std::vector<DriveContact>& cs,
                                       const WheelModels& models, const PerformanceOptions& o,
                                       const std::vector<double>& ground, double spin_radius,
                                       const MotorEnvelope* motor,
                                       const std::vector<WheelSlips>& candidates,
                                       const std::vector<std::size_t>& groups = {});

/// The couple [N m] a skid turn's wheels carry: each driven wheel's turn share plus what it
/// pulls beyond its need (local equilibrium), times its lateral arm; 0 when they push together
/// at one slip (a closed-form wheel cannot brake, a test-data wheel not below its slips).
[[nodiscard]] double carried_couple(const std::vector<DriveContact>& cs, const WheelSlips& slips,
                                    const std::vector<DriveWheel>& wheels, const BodyPoints& body,
                                    const WheelModels& models);

/// Where a wheel last marked the pass map.
struct RutMark {
  std::optional<std::size_t> cell;  ///< the pass map's cell, none before the first mark
  double sinkage = 0.0;             ///< [m]
  double x = 0.0, y = 0.0;          ///< [m]
};

/// Marks the ruts of the step's wheels in `passes` (docs/traverse.md, "Multi-pass"): each wheel
/// on the ground at its contact point (`placed`) with its sinkage (`wheels`) and width `width`
/// [m] along `yaw` [rad], when it has entered another cell or sunk deeper than it marked
/// (`marked`, updated); a step longer than half a cell marks the cells between too, so that the
/// rut has no gaps.
void mark_ruts(PassMap& passes, std::vector<RutMark>& marked, const std::vector<DriveContact>& cs,
               const std::vector<WheelContact>& placed, const std::vector<DriveWheel>& wheels,
               double yaw, double width);

}  // namespace terramech::detail
