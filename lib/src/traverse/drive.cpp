#include "terramech/traverse/drive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/traverse/pass_map.hpp"
#include "terramech/traverse/wheel_placement.hpp"
#include "terramech/vehicle/provenance.hpp"
#include "traverse/drive_phases.hpp"
#include "traverse/side_slip.hpp"
#include "traverse/slip_wheels.hpp"

namespace terramech {
namespace {

// The most solves of a skid turn's couple and slips within a step; they settle to 1e-9 in a
// few (docs/traverse.md, "Skid turns").
constexpr int kTurnPasses = 20;

void check_options(const DriveOptions& o) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(o.performance.speed)) {
    throw InputError("DriveOptions::performance.speed must be positive, got " +
                     format_number(o.performance.speed) + " m/s");
  }
  if (!positive(o.dt) || o.dt > 10.0) {
    throw InputError("DriveOptions::dt must be in (0, 10] s, got " + format_number(o.dt) + " s");
  }
  if (!o.distance && !o.duration && o.waypoints.empty()) {
    throw InputError(
        "drive: give DriveOptions::distance, DriveOptions::duration or DriveOptions::waypoints");
  }
  for (const auto& p : o.waypoints) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      throw InputError("drive: waypoints must be finite");
    }
  }
  if (!(o.waypoint_tolerance > 0.0)) throw InputError("drive: waypoint tolerance must be positive");
  if (o.lookahead && !(*o.lookahead > 0.0 && std::isfinite(*o.lookahead))) {
    throw InputError("drive: the lookahead must be a positive length, got " +
                     format_number(*o.lookahead));
  }
  if (o.distance && !positive(*o.distance)) {
    throw InputError("DriveOptions::distance must be positive, got " + format_number(*o.distance));
  }
  if (o.duration && !positive(*o.duration)) {
    throw InputError("DriveOptions::duration must be positive, got " + format_number(*o.duration));
  }
  if (!std::isfinite(o.skid_difference) ||
      std::abs(o.skid_difference) > 2.0 * o.performance.speed) {
    throw InputError("drive: the skid speed difference must be at most twice the speed");
  }
  double path = 0.0;
  for (std::size_t k = 1; k < o.waypoints.size(); ++k) {
    path += std::hypot(o.waypoints[k][0] - o.waypoints[k - 1][0],
                       o.waypoints[k][1] - o.waypoints[k - 1][1]);
  }
  const double time = o.duration ? *o.duration
                      : o.distance
                          ? *o.distance / o.performance.speed
                          : 3.0 * (path + 1.0) / o.performance.speed;  // room for the turns
  // Every step is kept (DriveResult::steps) and written at the end, so the steps the options
  // imply are bounded before the first one: docs/traverse.md, "Limits".
  if (time / o.dt > static_cast<double>(o.max_steps)) {
    throw InputError(
        "drive: " + format_number(time / o.dt, 3) + " steps of " + format_number(o.dt) + " s (" +
        format_number(time, 3) + " s of driving); at most " + std::to_string(o.max_steps) +
        ", as every step is kept in memory and written (about 10 kB each while the JSON is "
        "written): raise DriveOptions::dt or shorten DriveOptions::distance or "
        "DriveOptions::duration");
  }
  validate(o.performance);
}
// The turning geometry of `v`'s steered wheels at `body` [m] (detail::SteeredTurn), or none
// for a skid-steered vehicle.
std::optional<detail::SteeredTurn> steered_turn(const Vehicle& v,
                                                const std::vector<std::array<double, 2>>& body) {
  if (!v.steering || v.steering->kind == SteeringKind::skid) return std::nullopt;
  if (!v.steering->max_steer_angle) {
    throw InputError("drive: vehicle \"" + v.id +
                     "\" has steered wheels but no steering.max_steer_angle");
  }
  const auto [lo, hi] = std::minmax_element(
      body.begin(), body.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  const double front = (*hi)[0], rear = (*lo)[0];
  double half_track = 0.0;
  for (const auto& p : body)
    half_track = std::max(half_track, std::abs(p[1]));
  detail::SteeredTurn t;
  const bool four = v.steering->kind == SteeringKind::four_wheel;
  t.centre_x = four ? 0.5 * (front + rear) : rear;
  // The inner steered wheel at (front, half_track) points at the centre (centre_x, R):
  // tan(delta) = (front - centre_x) / (R - half_track).
  const double arm = front - t.centre_x;
  if (!(arm > 0.0)) throw InputError("drive: steered wheels need a wheelbase");
  const double radius = arm / std::tan(*v.steering->max_steer_angle) + half_track;
  t.max_curvature = 1.0 / radius;
  return t;
}

}  // namespace

const char* drive_status_name(DriveStatus s) {
  switch (s) {
    case DriveStatus::arrived:
      return "arrived";
    case DriveStatus::stuck:
      return "stuck";
    case DriveStatus::tipped_over:
      return "tipped over";
    case DriveStatus::left_map:
      return "left the map";
    case DriveStatus::nodata:
      return "reached nodata";
  }
  return "arrived";
}

std::vector<std::array<double, 2>> wheel_positions(const Vehicle& v, double& track, bool& assumed) {
  if (v.locomotion != Locomotion::wheeled || !v.wheels) {
    throw InputError("drive: vehicle \"" + v.id + "\" is not wheeled");
  }
  const WheelSet& w = *v.wheels;
  const int axles = w.per_rut;
  const int ruts = w.count / w.per_rut;
  const VehicleGeometry& g = v.geometry;
  if (v.chassis && !v.chassis->wheel_positions.empty()) {
    const auto& p = v.chassis->wheel_positions;
    const auto [lo, hi] = std::minmax_element(
        p.begin(), p.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; });
    track = (*hi)[1] - (*lo)[1];
    assumed = false;
    return p;
  }
  if (axles > 1 && !g.wheelbase) {
    throw InputError("drive: vehicle \"" + v.id +
                     "\" has no geometry.wheelbase, so its wheels cannot be placed");
  }
  assumed = false;
  track = 0.0;
  if (ruts > 1) {
    if (g.track_width) {
      track = *g.track_width;
    } else if (g.width && *g.width > w.width) {
      track = *g.width - w.width;
      assumed = true;
    } else {
      throw InputError("drive: vehicle \"" + v.id +
                       "\" has neither geometry.track_width nor geometry.width, so its wheels "
                       "cannot be placed");
    }
  }
  const double l = axles > 1 ? *g.wheelbase : 0.0;
  std::vector<std::array<double, 2>> p;
  for (int r = 0; r < ruts; ++r) {
    const double y = ruts > 1 ? 0.5 * track - track * r / (ruts - 1) : 0.0;
    for (int a = 0; a < axles; ++a) {
      p.push_back({axles > 1 ? 0.5 * l - l * a / (axles - 1) : 0.0, y});
    }
  }
  return p;
}

DriveResult simulate_drive(const Vehicle& v, const HeightGrid& dem, const SoilMap& soil_map,
                           const std::vector<Soil>& soils, const DriveOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  check_options(o);
  check_soil_map(dem.geometry, soil_map, soils.size());
  // Once for the DEM: a wheel's footprint is checked cell by cell for holes only on a DEM that
  // has any.
  const bool dem_has_holes = dem.nodata_count() > 0;
  DriveResult result;
  const std::vector<std::array<double, 2>> body =
      wheel_positions(v, result.track_width, result.track_width_assumed);
  if (result.track_width_assumed) {
    result.warnings.push_back("track width assumed: the overall width less a wheel width, " +
                              format_number(result.track_width) + " m");
  }
  const bool slip_model = o.performance.model != WheelModel::bekker;
  const WheelSet& w = *v.wheels;
  if (slip_model && w.driven < w.count) {
    throw InputError(std::string("drive: with ") + wheel_model_name(o.performance.model) +
                     " wheels every wheel must be driven (towed wheels are not modelled in the "
                     "traverse yet); use PerformanceOptions::model = bekker");
  }
  const TestDataWheel* data =
      o.performance.model == WheelModel::test_data ? o.performance.test_data.get() : nullptr;
  if (o.performance.model == WheelModel::test_data) {
    if (!data) throw InputError("drive: the test-data wheel model needs its test data file");
    check_test_data_geometry(*data, w, v.id);
  }
  detail::SoilModels models;
  for (const Soil& s : soils)
    models.bekker.push_back(make_soil_model(s, v.gravity));
  const std::optional<detail::SlipWheels> slip_wheels =
      slip_model
          ? std::optional<detail::SlipWheels>(std::in_place, v, soils, data, o.tabulate_wong_reece)
          : std::nullopt;
  const double radius = 0.5 * w.diameter;
  const double spin_radius = effective_radius(w.diameter, w.grousers.height);
  detail::SideSlip side_slip(v, soils);
  PassMap passes = make_pass_map(dem.geometry, o.prior_passes);
  const bool use_passes = o.performance.multipass;
  std::vector<detail::RutMark> marked(body.size());
  if (slip_model && !data && use_passes) {
    result.warnings.push_back(
        "Wong-Reece wheels: every wheel on virgin soil (the pass map is kept, the stress "
        "integrals have no rut memory)");
  }
  const bool rocker = v.chassis && v.chassis->suspension == Chassis::Suspension::rocker_bogie;
  // The vehicle's values that no source states (derived, assumed, not given).
  for (std::string& warning : provenance_warnings(v))
    result.warnings.push_back(std::move(warning));
  const double tip_roll = v.geometry.cg_height && result.track_width > 0.0
                              ? std::atan(0.5 * result.track_width / *v.geometry.cg_height)
                              : 0.5 * std::numbers::pi;
  result.max_torque.assign(body.size(), 0.0);
  // A stop that is not an arrival: where, on what, and which wheel, before the reason.
  const auto stop_at = [&](DriveStatus status, const std::string& why, double x_stop, double y_stop,
                           double t_stop, double travelled, double pitch_stop, double roll_stop,
                           int soil, std::optional<std::size_t> wheel) {
    constexpr double kToDeg = 180.0 / std::numbers::pi;
    DriveStop s{x_stop, y_stop, t_stop, travelled, pitch_stop, roll_stop, "", "", ""};
    if (soil >= 0) s.soil = soil_map.soils[static_cast<std::size_t>(soil)];
    if (wheel) {
      const int per_rut = std::max(1, w.per_rut);
      const int k = static_cast<int>(*wheel);
      s.wheel = element_label(ElementKind::wheel, k % per_rut, k / per_rut);
    }
    result.status = status;
    result.reason =
        why + " (at x = " + format_number(x_stop) + " m, y = " + format_number(y_stop) + " m, " +
        format_number(travelled) + " m from the start, t = " + format_number(t_stop) + " s" +
        (s.soil.empty() ? "" : ", on " + s.soil) + ", pitch " + format_number(pitch_stop * kToDeg) +
        " deg, roll " + format_number(roll_stop * kToDeg) + " deg" +
        (s.wheel.empty() ? "" : ", " + s.wheel) + ")";
    result.stop = std::move(s);
  };

  const std::optional<detail::SteeredTurn> steer = steered_turn(v, body);
  const detail::SteeredTurn* steering = steer ? &*steer : nullptr;
  const detail::WheelModels wheel_models{&models, RigidWheel{w.diameter, w.width, w.grousers},
                                         slip_wheels ? &*slip_wheels : nullptr,
                                         o.performance.bulldozing};
  double x = o.start_x, y = o.start_y, yaw = o.heading;
  std::size_t target = 0;  // the waypoint being followed
  // A path followed with a lookahead: the start and the waypoints as one polyline, its
  // cumulative lengths, and the segment the rover's nearest point is on (it only moves on).
  std::vector<std::array<double, 2>> line;
  std::vector<double> path_length;
  detail::PathPoint nearest;
  if (o.lookahead && !o.waypoints.empty()) {
    line.push_back({o.start_x, o.start_y});
    line.insert(line.end(), o.waypoints.begin(), o.waypoints.end());
    path_length.push_back(0.0);
    for (std::size_t k = 1; k < line.size(); ++k) {
      path_length.push_back(path_length.back() +
                            std::hypot(line[k][0] - line[k - 1][0], line[k][1] - line[k - 1][1]));
    }
  }
  double t = 0.0, energy = 0.0, distance = 0.0, horizontal = 0.0, slip_sum = 0.0;
  // The closest the rover has come to the route's end since the end became the path's nearest
  // point [m].
  double end_approach = std::numeric_limits<double>::infinity();
  for (std::size_t step = 0;; ++step) {
    // Steering: pure pursuit of the current waypoint (detail::pursue), by skid steering or by
    // steered wheels.
    double skid = o.skid_difference;
    double curvature = 0.0;  // steered wheels: 1 / turn radius of the reference [1/m]
    if (!line.empty()) {
      const detail::PathPoint near =
          detail::nearest_on_path(line, path_length, nearest, x, y, 2.0 * *o.lookahead);
      nearest = near;
      const std::array<double, 2>& last = line.back();
      if (std::hypot(last[0] - x, last[1] - y) <= o.waypoint_tolerance &&
          near.along + *o.lookahead >= path_length.back()) {
        result.status = DriveStatus::arrived;
        result.reason = "reached the end of the route";
        break;
      }
      // Past the end: the end is the path's nearest point and the rover draws away from it, so
      // its turns are too wide to come within the tolerance (it would circle the end). Within
      // a lookahead of it that is an arrival; farther it is not.
      const double to_end = std::hypot(last[0] - x, last[1] - y);
      // The end behind the rover too: a stall that slides back is not a pass.
      const bool behind = (last[0] - x) * std::cos(yaw) + (last[1] - y) * std::sin(yaw) < 0.0;
      if (path_length.back() - near.along <= 1e-9 && to_end > end_approach && behind) {
        if (end_approach <= *o.lookahead) {
          result.status = DriveStatus::arrived;
          result.reason = "passed the end of the route " + format_number(end_approach, 3) +
                          " m from it (within the lookahead; the turn could not come nearer)";
          break;
        }
        stop_at(DriveStatus::stuck,
                "path: turns too wide to reach the end of the route (nearest " +
                    format_number(end_approach, 3) + " m, beyond the " +
                    format_number(*o.lookahead, 3) + " m lookahead)",
                x, y, t, distance, 0.0, 0.0, -1, std::nullopt);
        result.stop->against = "path";
        break;
      }
      end_approach = path_length.back() - near.along <= 1e-9
                         ? std::min(end_approach, to_end)
                         : std::numeric_limits<double>::infinity();
      if (step >= o.max_steps) {
        stop_at(DriveStatus::stuck,
                "path: did not reach the end of the route in " + std::to_string(o.max_steps) +
                    " steps (" + format_number(path_length.back() - near.along, 3) +
                    " m of it left)",
                x, y, t, distance, 0.0, 0.0, -1, std::nullopt);
        result.stop->against = "path";
        break;
      }
      const std::array<double, 2> aim =
          detail::point_along_path(line, path_length, near.along + *o.lookahead);
      const detail::Pursuit p =
          detail::pursue(aim, x, y, yaw, o.performance.speed, result.track_width, steering);
      if (steer) {
        curvature = p.curvature;
      } else {
        skid = p.skid;
      }
    } else if (!o.waypoints.empty()) {
      while (target < o.waypoints.size() &&
             std::hypot(o.waypoints[target][0] - x, o.waypoints[target][1] - y) <=
                 o.waypoint_tolerance) {
        ++target;
      }
      if (target == o.waypoints.size()) {
        result.status = DriveStatus::arrived;
        result.reason = "reached the last waypoint";
        break;
      }
      if (step >= o.max_steps) {
        stop_at(DriveStatus::stuck,
                "path: did not reach waypoint " + std::to_string(target + 1) + " in " +
                    std::to_string(o.max_steps) + " steps",
                x, y, t, distance, 0.0, 0.0, -1, std::nullopt);
        result.stop->against = "path";
        break;
      }
      const detail::Pursuit p = detail::pursue(o.waypoints[target], x, y, yaw, o.performance.speed,
                                               result.track_width, steering);
      if (steer) {
        curvature = p.curvature;
      } else {
        skid = p.skid;
      }
    }
    const detail::WheelSpeeds speeds = detail::wheel_speeds(
        body, o.performance.speed, skid, curvature, steering, result.track_width);
    const detail::BodyPoints& velocity = speeds.velocity;
    // 1. Wheel placement.
    const detail::Placement placement =
        detail::place_wheels(dem, body, x, y, yaw, radius, w.width, dem_has_holes);
    const std::vector<WheelContact>& placed = placement.wheels;
    if (!placement.on_map) {
      if (step == 0)
        throw InputError("drive: the rover's wheels are not all on the map at the start");
      std::optional<std::size_t> off;
      for (std::size_t k = 0; k < placed.size() && !off; ++k)
        if (!placed[k].on_map) off = k;
      stop_at(DriveStatus::left_map, "a wheel reached the edge of the map", x, y, t, distance, 0.0,
              0.0, -1, off);
      break;
    }
    if (!placement.on_data) {
      if (step == 0) {
        throw InputError(
            "drive: a wheel of the rover stands on a hole in the DEM (nodata) at the start");
      }
      std::optional<std::size_t> off;
      for (std::size_t k = 0; k < placed.size() && !off; ++k)
        if (!placed[k].on_data) off = k;
      stop_at(DriveStatus::nodata, "a wheel reached a hole in the DEM (a nodata cell)", x, y, t,
              distance, 0.0, 0.0, -1, off);
      break;
    }
    // 2. Attitude: the least-squares plane through the axle points, or the rocker-bogie's.
    std::optional<detail::RockerBogie> rb;
    if (rocker) rb = detail::rocker_bogie(v, body, placed);
    const detail::Attitude attitude = rb ? rb->attitude : detail::plane_attitude(body, placed);
    const double pitch = attitude.pitch, roll = attitude.roll;
    // 3. Loads at that pitch, as the report has them.
    const detail::WheelLoads loads = detail::wheel_loads(v, pitch, roll, body, rb ? &*rb : nullptr);
    if (loads.tipped || std::abs(roll) > tip_roll) {
      stop_at(DriveStatus::tipped_over,
              loads.tipped
                  ? "the pitch " + format_number(pitch * 180 / std::numbers::pi) +
                        " deg tips the rover over " + (pitch > 0.0 ? "backwards" : "forwards")
                  : "the roll " + format_number(std::abs(roll) * 180 / std::numbers::pi) +
                        " deg exceeds the static lateral tip-over angle " +
                        format_number(tip_roll * 180 / std::numbers::pi) + " deg",
              x, y, t, distance, pitch, roll, -1, std::nullopt);
      break;
    }
    if (step == 0 && use_passes && o.arrived_in_ruts) {
      // The rover came to its start along its heading: each wheel ahead of another in its line
      // passed over that one's place on the way in, leaving a rut as deep as it sinks here.
      const detail::Contacts start =
          detail::wheel_contacts(loads.slots, placed, pitch, soil_map, nullptr, wheel_models);
      const double c0 = std::cos(o.heading), s0 = std::sin(o.heading);
      const auto world = [&](const std::array<double, 2>& b) {
        return std::array<double, 2>{o.start_x + b[0] * c0 - b[1] * s0,
                                     o.start_y + b[0] * s0 + b[1] * c0};
      };
      for (std::size_t j = 0; j < body.size(); ++j) {
        const double sinkage = slip_model || !start.wheels[j].slot.on_ground
                                   ? std::numeric_limits<double>::quiet_NaN()
                                   : start.wheels[j].bekker.sinkage;
        for (std::size_t k = 0; k < body.size(); ++k) {
          if (k == j || std::abs(body[k][1] - body[j][1]) > 0.5 * w.width ||
              body[k][0] >= body[j][0]) {
            continue;
          }
          const auto from = world(body[k]), to = world(body[j]);
          mark_approach(passes, from[0], from[1], to[0], to[1], w.width, sinkage,
                        static_cast<std::uint32_t>(j));
        }
      }
    }
    // 4. Each wheel on its own contact incline, at the pass number of the cell under it.
    detail::Contacts contact_set = detail::wheel_contacts(
        loads.slots, placed, pitch, soil_map, use_passes ? &passes : nullptr, wheel_models);
    std::vector<detail::DriveContact>& contacts = contact_set.wheels;
    if (contact_set.immobilised) {
      std::size_t k = 0;
      while (k + 1 < contacts.size() && !contacts[k].bekker.immobilised)
        ++k;
      stop_at(DriveStatus::stuck,
              "sinkage: a wheel sinks to its limit (immobilised): " +
                  format_number(contacts[k].bekker.sinkage) + " m under a load of " +
                  format_number(contacts[k].load) + " N",
              x, y, t, distance, pitch, roll, contacts[k].soil, k);
      result.stop->against = "sinkage";
      break;
    }
    detail::WheelSlips solved = detail::solve_wheels(contacts, wheel_models, o.performance);
    // A skid turn: the scrub's couple at those slips, then the slips that carry it, to a fixed
    // point within the step (the couple depends on the slips through the lateral forces), so
    // that a step's answer depends on its pose alone, not on the steps before it.
    double scrub = 0.0;
    const bool skid_turn = !(steer && curvature != 0.0) && skid != 0.0 && result.track_width > 0.0;
    for (int pass = 0; skid_turn && !solved.stuck && pass < kTurnPasses; ++pass) {
      const double before = scrub;
      scrub = detail::skid_couple(contacts, body, velocity, skid / result.track_width, solved.slip,
                                  result.track_width, side_slip);
      solved = detail::solve_wheels(contacts, wheel_models, o.performance);
      if (std::abs(scrub - before) <= 1e-9 * std::max(1.0, std::abs(scrub))) break;
    }
    if (o.optimal_traction && scrub == 0.0) {
      // The least power for the balance, never more than either equilibrium's (step 4d): the
      // slips just solved are one candidate, the other equilibrium's the second.
      PerformanceOptions other = o.performance;
      other.equilibrium = o.performance.equilibrium == Equilibrium::local ? Equilibrium::common
                                                                          : Equilibrium::local;
      const std::vector<detail::WheelSlips> candidates{
          solved, detail::solve_wheels(contacts, wheel_models, other)};
      solved = detail::solve_optimal(contacts, wheel_models, o.performance, speeds.ground,
                                     spin_radius, w.motor ? &*w.motor : nullptr, candidates);
    } else if (o.optimal_traction && !solved.stuck && !solved.common) {
      // A skid turn carried by local equilibrium: each line of wheels (those at one lateral
      // offset) pulls what local equilibrium has it pull, so that the pulls' couple is local's,
      // at the least power for the line; local's slips are the candidate (a common slip carries
      // no couple), and the couple stays the one at local's slips.
      std::vector<double> offsets;
      std::vector<std::size_t> lines(body.size());
      for (std::size_t k = 0; k < body.size(); ++k) {
        const auto at = std::find(offsets.begin(), offsets.end(), body[k][1]);
        lines[k] = static_cast<std::size_t>(at - offsets.begin());
        if (at == offsets.end()) offsets.push_back(body[k][1]);
      }
      solved = detail::solve_optimal(contacts, wheel_models, o.performance, speeds.ground,
                                     spin_radius, w.motor ? &*w.motor : nullptr, {solved}, lines);
    }
    if (solved.stuck) {
      // Against what: the weight's component along the contacts.
      double along = 0.0;
      for (const detail::DriveContact& c : contacts)
        along += c.slot.on_ground ? c.slope_need : 0.0;
      stop_at(DriveStatus::stuck,
              "soil thrust: " + solved.reason + "; the weight pulls " + format_number(along) +
                  " N back along the ground",
              x, y, t, distance, pitch, roll, contacts.front().soil, std::nullopt);
      result.stop->against = "soil thrust";
      break;
    }
    // Across the slope: the weight's component along the body's lateral axis, held by the
    // wheels' lateral forces at a common slip angle (docs/traverse.md, "Side slopes").
    const detail::SideHold across =
        detail::hold_across(contacts, solved.slip, pitch, roll, side_slip);
    if (!across.holds) {
      stop_at(DriveStatus::stuck, "side slope: " + across.reason, x, y, t, distance, pitch, roll,
              contacts.front().soil, std::nullopt);
      result.stop->against = "side slope";
      break;
    }
    detail::StepWheels figures = detail::step_wheels(contacts, solved, body, speeds.ground, x, y,
                                                     yaw, wheel_models, spin_radius);
    // The motors (docs/traverse.md, step 4c): every driven wheel's torque at its spin within what
    // its motor gives there, as in the report (docs/models.md, "Motor limits").
    if (w.motor) {
      if (const auto k = detail::motor_limited_wheel(figures.wheels, *w.motor)) {
        const DriveWheel& dw = figures.wheels[*k];
        stop_at(DriveStatus::stuck,
                "motor torque: the wheel needs " + format_number(dw.torque, 4) + " N m at " +
                    format_number(dw.angular_speed, 4) + " rad/s, its motor gives " +
                    format_number(*dw.motor_torque, 4) + " N m",
                x, y, t, distance, pitch, roll, dw.soil, *k);
        result.stop->against = "motor torque";
        break;
      }
    }
    const double drift = across.drift;
    // 5. Record the step, then move.
    DriveStep st;
    st.t = t;
    st.x = x;
    st.y = y;
    st.z = attitude.z;
    st.roll = roll;
    st.pitch = pitch;
    st.yaw = yaw;
    st.common = solved.common;
    st.drift = drift;
    st.scrub_moment = scrub;
    result.common_steps += solved.common ? 1 : 0;
    st.wheels = std::move(figures.wheels);
    st.slip = figures.slip;
    for (std::size_t k = 0; k < body.size(); ++k)
      result.max_torque[k] = std::max(result.max_torque[k], st.wheels[k].torque);
    st.power = figures.driving / o.performance.efficiency;
    if (scrub > 0.0) {
      // The couple the wheels' pulls carry.
      const double carried =
          detail::carried_couple(contacts, solved, st.wheels, body, wheel_models);
      if (carried < 0.99 * scrub && !result.turn_shortfall) {
        result.turn_shortfall = true;
        result.warnings.push_back(
            "skid turn: from t = " + format_number(t) + " s the wheels carry " +
            format_number(carried) + " N m of the " + format_number(scrub) +
            " N m turning couple (" +
            (solved.common ? std::string("they push together at one slip")
             : slip_model  ? std::string("the inner wheels would need slips below the model's")
                           : std::string("the closed-form wheel cannot brake the inner side")) +
            ")");
      }
    }
    detail::mark_ruts(passes, marked, contacts, placed, st.wheels, yaw, w.width);
    const detail::Advance next =
        detail::advance(body, velocity, x, y, yaw, pitch, roll, drift, o.performance.speed, o.dt,
                        curvature, steering, result.track_width, radius);
    const double moved = next.along;
    st.speed = moved / o.dt;
    energy += st.power * o.dt;
    st.energy = energy;
    slip_sum += st.slip;
    result.steps.push_back(std::move(st));
    if (o.on_step) o.on_step(t);
    x = next.x;
    y = next.y;
    yaw = next.yaw;
    t += o.dt;
    distance += moved;
    horizontal += next.moved;
    // Within a millionth of a step of the distance counts as there (the path's round-off).
    if ((o.distance && distance >= *o.distance - 1e-6 * moved) ||
        (o.duration && t >= *o.duration * (1.0 - 1e-12))) {
      result.status = DriveStatus::arrived;
      result.reason = o.distance ? "drove the distance" : "drove for the duration";
      break;
    }
  }
  if (const auto assumed = side_slip.assumed_lateral_modulus(); !assumed.empty()) {
    std::string ids;
    for (const std::string& id : assumed)
      ids += (ids.empty() ? "" : ", ") + id;
    result.warnings.push_back(
        "side slopes: the lateral shear modulus k_y is taken equal to K on " + ids +
        " (no lateral section in the soil file; docs/traverse.md, \"Side slopes\")");
  }
  result.distance = distance;
  result.horizontal_distance = horizontal;
  result.duration = t;
  result.energy = energy;
  result.mean_power = t > 0.0 ? energy / t : 0.0;
  result.mean_slip =
      result.steps.empty() ? 0.0 : slip_sum / static_cast<double>(result.steps.size());
  result.passes = std::move(passes);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace terramech
