#include "terramech/traverse/drive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "performance/equilibrium.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/slope.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/traverse/absolute_orientation.hpp"
#include "terramech/traverse/pass_map.hpp"
#include "terramech/traverse/wheel_placement.hpp"
#include "traverse/side_slip.hpp"
#include "traverse/slip_wheels.hpp"
#include "vehicle/wheel_layout.hpp"

namespace terramech {
namespace {

// The soils of the map as the closed-form wheel uses them.
struct SoilModels {
  std::vector<SoilModel> bekker;
};

// One wheel's forces at this step, before its slip is known.
struct Contact {
  detail::WheelSlot slot;
  int soil = 0;
  double gamma = 0.0;        // contact incline [rad]
  double load = 0.0;         // across the contact [N]
  double slope_need = 0.0;   // W_k sin(gamma) [N]
  BekkerWheelResult bekker;  // at zero slip (Bekker only)
  double own = 0.0;          // resistance it carries itself [N] (Bekker: R_c + R_b + R_g)
  double need = 0.0;         // local equilibrium: what it must pull [N]
  double turn = 0.0;         // its share of a skid turn's couple, > 0 on the outer side [N]
  int pass = 1;              // from the pass map
  double rut = 0.0;          // rut depth under it [m] (closed form, pass > 1)
  std::array<double, 2> range{-1.0, 1.0};  // slips its model is defined at
};

// Closed-form thrust of a contact at slip i.
double bekker_thrust(const Contact& c, const SoilModels& m, double i) {
  return c.bekker.max_soil_thrust *
         janosi_hanamoto_factor(
             i, c.bekker.contact_length,
             m.bekker[static_cast<std::size_t>(c.soil)].shear.shear_deformation_modulus);
}

struct Solved {
  std::vector<double> slip;
  bool common = false;
  bool stuck = false;
  std::string reason;
};

// The traverse's balances are the report's (performance/equilibrium.hpp, docs/models.md,
// "Operating point"): detail::balance_of over slips from the model's lowest up to the slip
// limit. The traverse asks for no slip beyond the limit, so the range ends there.
detail::SlipRange up_to_limit(double lo, double limit) {
  return {lo, limit, limit};
}

// Why no slip balances: the stuck reason of docs/traverse.md, step 4.
std::string short_of(double limit, double shortfall) {
  return "no slip up to the limit " + format_number(limit) + " balances the load (short of " +
         format_number(shortfall) + " N)";
}

Solved solve_bekker(std::vector<Contact>& cs, const SoilModels& m, const DriveOptions& o) {
  Solved s;
  s.slip.assign(cs.size(), 0.0);
  // The closed-form thrust rises with the slip: its best at or below the limit is at the limit.
  const detail::SlipRange range = up_to_limit(0.0, o.performance.slip_limit);
  double driven_load = 0.0, undriven = 0.0, total_own = 0.0;
  for (const Contact& c : cs) {
    if (!c.slot.on_ground) continue;
    total_own += c.own;
    if (c.slot.driven) {
      driven_load += c.load;
    } else {
      undriven += c.own;
    }
  }
  bool local_ok = o.performance.equilibrium == Equilibrium::local && driven_load > 0.0;
  for (std::size_t k = 0; k < cs.size() && local_ok; ++k) {
    Contact& c = cs[k];
    if (!c.slot.driven || !c.slot.on_ground) continue;
    c.need = c.own + undriven * c.load / driven_load + c.turn;
    const detail::Balance b =
        detail::balance_of([&](double i) { return bekker_thrust(c, m, i) - c.need; },
                           detail::PullShape::rising, range);
    local_ok = b.feasible;
    if (local_ok) s.slip[k] = b.slip;
  }
  if (local_ok) return s;
  // The driven wheels push together at one slip.
  s.common = true;
  s.slip.assign(cs.size(), 0.0);
  const auto net = [&](double i) {
    double dp = -total_own;
    for (const Contact& c : cs) {
      if (c.slot.driven && c.slot.on_ground) dp += bekker_thrust(c, m, i);
    }
    return dp;
  };
  const detail::Balance common = detail::balance_of(net, detail::PullShape::rising, range);
  if (!common.feasible || driven_load <= 0.0) {
    s.stuck = true;
    s.reason = short_of(range.limit, -common.best);
    return s;
  }
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (cs[k].slot.driven && cs[k].slot.on_ground) s.slip[k] = common.slip;
  }
  return s;
}

Solved solve_slip_wheels(const detail::SlipWheels& wheels, std::vector<Contact>& cs,
                         const DriveOptions& o) {
  Solved s;
  s.slip.assign(cs.size(), 0.0);
  const double limit = o.performance.slip_limit;
  // A pull that peaks, balanced from the lowest slip its model has (below 0 for a measured
  // wheel tested braking) with the report's root for such pulls.
  const auto balance = [&](const auto& pull, const std::array<double, 2>& r) {
    const detail::SlipRange range = up_to_limit(r[0], std::min(limit, r[1]));
    if (!(std::max(0.0, range.lo) < range.limit)) {
      // The model has no slip from 0 up to the limit.
      detail::Balance none;
      none.best = -1.0;
      none.shortfall = 1.0;
      return none;
    }
    return detail::balance_of(pull, detail::PullShape::peaked, range, std::nullopt,
                              detail::peaked_root);
  };
  bool local_ok = o.performance.equilibrium == Equilibrium::local;
  std::array<double, 2> common_range{-1.0, 1.0};
  for (const Contact& c : cs) {
    if (!c.slot.on_ground) continue;
    common_range[0] = std::max(common_range[0], c.range[0]);
    common_range[1] = std::min(common_range[1], c.range[1]);
  }
  for (std::size_t k = 0; k < cs.size() && local_ok; ++k) {
    Contact& c = cs[k];
    if (!c.slot.on_ground) continue;
    c.need = c.slope_need + c.turn;
    const detail::Balance b = balance(
        [&](double i) { return wheels.drawbar_pull(c.soil, c.load, i, c.pass) - c.need; }, c.range);
    local_ok = b.feasible;
    if (local_ok) s.slip[k] = b.slip;
  }
  if (local_ok) return s;
  s.common = true;
  s.slip.assign(cs.size(), 0.0);
  const auto net = [&](double i) {
    double dp = 0.0;
    for (const Contact& c : cs) {
      if (!c.slot.on_ground) continue;
      dp += wheels.drawbar_pull(c.soil, c.load, i, c.pass) - c.slope_need;
    }
    return dp;
  };
  const detail::Balance common = balance(net, common_range);
  if (!common.feasible) {
    s.stuck = true;
    s.reason = short_of(std::min(limit, common_range[1]), common.shortfall);
    return s;
  }
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (cs[k].slot.on_ground) s.slip[k] = common.slip;
  }
  return s;
}

// A skid turn at yaw rate `yaw_rate` [rad/s] about the body's mid-wheelbase line (docs/traverse.md,
// "Skid turns"): each wheel scrubs sideways at `yaw_rate * x_k`, so it runs at the slip angle
// atan(yaw_rate x_k / v_k), and its lateral force (the Ishigami wheel of the side slopes, at its
// slip) resists the turn with the moment |F_y| |x_k|. The driven wheels carry the couple of the
// sum, M / B a side, the outer (faster) side pulling more and the inner less, shared by load
// within a side. Sets each contact's `turn`; returns M [N m].
double skid_couple(std::vector<Contact>& cs, const std::vector<std::array<double, 2>>& body,
                   const std::vector<std::array<double, 2>>& velocity, double yaw_rate,
                   const std::vector<double>& slip, double track_width, detail::SideSlip& side) {
  double moment = 0.0;
  std::array<double, 2> side_load{};  // driven wheels on the ground: left (y > 0), right
  for (std::size_t k = 0; k < cs.size(); ++k) {
    Contact& c = cs[k];
    c.turn = 0.0;
    if (!c.slot.on_ground) continue;
    const double beta = std::atan2(std::abs(yaw_rate * body[k][0]), std::abs(velocity[k][0]));
    moment +=
        side.coefficient(c.soil, std::max(0.0, slip[k]), beta) * c.load * std::abs(body[k][0]);
    if (c.slot.driven && body[k][1] != 0.0) side_load[body[k][1] > 0.0 ? 0 : 1] += c.load;
  }
  if (!(side_load[0] > 0.0 && side_load[1] > 0.0)) return moment;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    Contact& c = cs[k];
    if (!c.slot.on_ground || !c.slot.driven || body[k][1] == 0.0) continue;
    const bool left = body[k][1] > 0.0;
    const bool outer = left == (yaw_rate < 0.0);
    c.turn = (outer ? 1.0 : -1.0) * moment / track_width * c.load / side_load[left ? 0 : 1];
  }
  return moment;
}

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

// The attitude of a rocker-bogie and the vertical loads of its wheels (docs/traverse.md): per
// side the bogie pivot lies on the line of the middle and rear axles, the rocker pivot on the
// line of the front axle and the bogie pivot; the differential sets the body's pitch to the mean
// of the two rockers' and its roll from the rocker pivots' heights. The loads are the rocker's
// and bogie's moment balances at that pitch (detail::rocker_bogie_loads), each side carrying
// half the weight less the roll's moment `W h tan(roll)` over the pivots' spacing when the CG
// height is known.
struct RockerBogie {
  double pitch = 0.0, roll = 0.0, z = 0.0;
  std::vector<double> vertical;
  bool lifts = false;  // a wheel's share would be negative: the rover tips over
};

RockerBogie rocker_bogie(const Vehicle& v, const std::vector<std::array<double, 2>>& body,
                         const std::vector<WheelContact>& placed) {
  const Chassis& c = *v.chassis;
  RockerBogie rb;
  rb.vertical.assign(body.size(), 0.0);
  double tan_sum = 0.0;
  std::array<double, 2> pivot_z{}, pivot_y{};
  std::array<detail::RockerSide, 2> sides{};
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t f = 3 * side, m = f + 1, r = f + 2;
    const detail::RockerSide& g = sides[side] =
        detail::rocker_side(c, body[f][0], body[m][0], body[r][0]);
    const double zf = placed[f].axle_height, zm = placed[m].axle_height, zr = placed[r].axle_height;
    const double zb = zm + (zr - zm) * (g.middle - g.bogie) / (g.middle - g.rear);
    pivot_z[side] = zf + (zb - zf) * (g.front - g.rocker) / (g.front - g.bogie);
    pivot_y[side] = (body[f][1] + body[m][1] + body[r][1]) / 3.0;
    tan_sum += (zf - zb) / (g.front - g.bogie);
  }
  rb.pitch = std::atan(0.5 * tan_sum);
  const double dy = pivot_y[0] - pivot_y[1];
  rb.roll = std::abs(dy) > 1e-12 ? std::atan((pivot_z[0] - pivot_z[1]) / dy) : 0.0;
  rb.z = 0.5 * (pivot_z[0] + pivot_z[1]);
  const double weight_n = weight(v);
  const std::optional<double> h = v.geometry.cg_height;
  const double across = h && std::abs(dy) > 1e-12 ? weight_n * *h * std::tan(rb.roll) / dy : 0.0;
  const double cos_pitch = std::cos(rb.pitch);
  for (std::size_t side = 0; side < 2; ++side) {
    // Side 0 high (roll > 0 with dy > 0) carries less.
    const double vertical =
        std::clamp(0.5 * weight_n + (side == 0 ? -across : across), 0.0, weight_n);
    bool lifts = false;
    const auto n = detail::rocker_bogie_loads(sides[side], vertical * cos_pitch, std::tan(rb.pitch),
                                              0.5 * v.wheels->diameter, h, lifts);
    rb.lifts = rb.lifts || lifts;
    for (std::size_t j = 0; j < 3; ++j)
      rb.vertical[3 * side + j] = n[j] / cos_pitch;
  }
  return rb;
}

// The turning geometry of a vehicle with steered wheels (docs/traverse.md, "Steering"):
// Ackermann turns about a point on the rear axle's line, four-wheel steering (front and rear
// axles steered oppositely) about one on the mid-wheelbase line; the sharpest turn is where
// the inner steered wheel reaches the largest steering angle.
struct SteeredTurn {
  double centre_x = 0.0;       // body x of the line the turn centre lies on [m]
  double max_curvature = 0.0;  // of the reference point's path [1/m]
};

std::optional<SteeredTurn> steered_turn(const Vehicle& v,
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
  SteeredTurn t;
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
  if (!same_geometry(dem.geometry, soil_map.geometry)) {
    throw InputError("drive: the soil map's grid differs from the DEM's");
  }
  if (soils.size() != soil_map.soils.size()) {
    throw InputError("drive: the soil map names " + std::to_string(soil_map.soils.size()) +
                     " soils; " + std::to_string(soils.size()) + " were loaded");
  }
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
  SoilModels models;
  for (const Soil& s : soils)
    models.bekker.push_back(make_soil_model(s, v.gravity));
  const std::optional<detail::SlipWheels> slip_wheels =
      slip_model
          ? std::optional<detail::SlipWheels>(std::in_place, v, soils, data, o.tabulate_wong_reece)
          : std::nullopt;
  const double radius = 0.5 * w.diameter;
  const double spin_radius = slip_model ? radius + std::max(0.0, w.grousers.height) : radius;
  detail::SideSlip side_slip(v, soils);
  PassMap passes = make_pass_map(dem.geometry, o.prior_passes);
  const bool use_passes = o.performance.multipass;
  struct Marked {
    std::optional<std::size_t> cell;
    double sinkage = 0.0;
    double x = 0.0, y = 0.0;  // where it marked [m]
  };
  std::vector<Marked> marked(body.size());
  if (use_passes && o.arrived_in_ruts) {
    // The rover came to its start along its heading: each wheel ahead of another in its line
    // passed over that one's place on the way in.
    const double c0 = std::cos(o.heading), s0 = std::sin(o.heading);
    const auto world = [&](const std::array<double, 2>& b) {
      return std::array<double, 2>{o.start_x + b[0] * c0 - b[1] * s0,
                                   o.start_y + b[0] * s0 + b[1] * c0};
    };
    for (std::size_t j = 0; j < body.size(); ++j) {
      for (std::size_t k = 0; k < body.size(); ++k) {
        if (k == j || std::abs(body[k][1] - body[j][1]) > 0.5 * w.width ||
            body[k][0] >= body[j][0]) {
          continue;
        }
        const auto from = world(body[k]), to = world(body[j]);
        mark_approach(passes, from[0], from[1], to[0], to[1], w.width,
                      static_cast<std::uint32_t>(j));
      }
    }
  }
  if (slip_model && !data && use_passes) {
    result.warnings.push_back(
        "Wong-Reece wheels: every wheel on virgin soil (the pass map is kept, the stress "
        "integrals have no rut memory)");
  }
  const RigidWheel wheel{w.diameter, w.width, w.grousers};
  const bool rocker = v.chassis && v.chassis->suspension == Chassis::Suspension::rocker_bogie;
  if (v.chassis && !v.chassis->assumed.empty()) {
    result.warnings.push_back("chassis values assumed: " + v.chassis->assumed);
  }
  const double weight_n = weight(v);
  const double tip_roll = v.geometry.cg_height && result.track_width > 0.0
                              ? std::atan(0.5 * result.track_width / *v.geometry.cg_height)
                              : 0.5 * std::numbers::pi;
  result.max_torque.assign(body.size(), 0.0);

  const std::optional<SteeredTurn> steer = steered_turn(v, body);
  double x = o.start_x, y = o.start_y, yaw = o.heading;
  std::size_t target = 0;  // the waypoint being followed
  double t = 0.0, energy = 0.0, distance = 0.0, slip_sum = 0.0;
  std::vector<detail::WheelSlot> slots;
  std::vector<Contact> contacts(body.size());
  std::vector<WheelContact> placed(body.size());
  for (std::size_t step = 0;; ++step) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    // Steering: pure pursuit of the current waypoint (curvature 2 sin(e) / d, e the heading
    // error, d the distance): by skid steering (yaw rate v times it, the speed difference limited
    // to the commanded speed), or by steered wheels (the curvature limited by the steering's).
    double skid = o.skid_difference;
    double curvature = 0.0;  // steered wheels: 1 / turn radius of the reference [1/m]
    if (!o.waypoints.empty()) {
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
        result.status = DriveStatus::stuck;
        result.reason = "did not reach waypoint " + std::to_string(target + 1) + " in " +
                        std::to_string(o.max_steps) + " steps";
        break;
      }
      const double dx = o.waypoints[target][0] - x, dy = o.waypoints[target][1] - y;
      const double e = std::remainder(std::atan2(dy, dx) - yaw, 2.0 * std::numbers::pi);
      const double pursuit = 2.0 * std::sin(e) / std::max(std::hypot(dx, dy), 1e-9);
      if (steer) {
        curvature = std::abs(e) > 0.5 * std::numbers::pi
                        ? std::copysign(steer->max_curvature, e)
                        : std::clamp(pursuit, -steer->max_curvature, steer->max_curvature);
      } else {
        const double rate = o.performance.speed * pursuit;
        const double limit = o.performance.speed;
        skid = std::clamp(rate * std::max(result.track_width, 1e-9), -limit, limit);
        if (std::abs(e) > 0.5 * std::numbers::pi) skid = e > 0 ? limit : -limit;
      }
    }
    // Each wheel's ground speed [m/s] and, steered, its velocity in the body frame: the body
    // turns about the instantaneous centre (steer->centre_x, 1 / curvature) at the rate
    // v * curvature, v the speed of the point (centre_x, 0); no wheel scrubs.
    const double half_track = 0.5 * result.track_width;
    std::vector<std::array<double, 2>> velocity(body.size());
    std::vector<double> ground(body.size());
    for (std::size_t k = 0; k < body.size(); ++k) {
      if (steer && curvature != 0.0) {
        velocity[k] = {o.performance.speed * (1.0 - curvature * body[k][1]),
                       o.performance.speed * curvature * (body[k][0] - steer->centre_x)};
      } else {
        velocity[k] = {
            o.performance.speed + (half_track > 0.0 ? -0.5 * skid * body[k][1] / half_track : 0.0),
            0.0};
      }
      ground[k] = std::hypot(velocity[k][0], velocity[k][1]);
    }
    // 1. Wheel placement.
    bool on_map = true;
    for (std::size_t k = 0; k < body.size(); ++k) {
      const double wx = x + body[k][0] * c - body[k][1] * s;
      const double wy = y + body[k][0] * s + body[k][1] * c;
      placed[k] = place_wheel(dem, wx, wy, yaw, radius, w.width);
      on_map = on_map && placed[k].on_map;
    }
    if (!on_map) {
      if (step == 0)
        throw InputError("drive: the rover's wheels are not all on the map at the start");
      result.status = DriveStatus::left_map;
      result.reason = "a wheel reached the edge of the map";
      break;
    }
    // 2. Attitude: the least-squares plane z = a + p x_b + q y_b through the axle points.
    double sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0;
    for (std::size_t k = 0; k < body.size(); ++k) {
      const double bx = body[k][0], by = body[k][1], z = placed[k].axle_height;
      sx += bx;
      sy += by;
      sz += z;
      sxx += bx * bx;
      syy += by * by;
      sxy += bx * by;
      sxz += bx * z;
      syz += by * z;
    }
    const auto n = static_cast<double>(body.size());
    const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
    const double cxz = sxz - sx * sz / n, cyz = syz - sy * sz / n;
    const double det = cxx * cyy - cxy * cxy;
    double p = 0.0, q = 0.0;
    if (cyy <= 1e-12 * std::max(1.0, cxx)) {
      p = cxx > 0.0 ? cxz / cxx : 0.0;
    } else if (det > 0.0) {
      p = (cxz * cyy - cyz * cxy) / det;
      q = (cyz * cxx - cxz * cxy) / det;
    }
    double pitch = std::atan(p);
    double roll = std::atan(q);
    double z_ref = (sz - p * sx - q * sy) / n;
    std::optional<RockerBogie> rb;
    if (rocker) {
      rb = rocker_bogie(v, body, placed);
      pitch = rb->pitch;
      roll = rb->roll;
      z_ref = rb->z;
    }
    // 3. Loads at that pitch, as the report has them.
    bool transferred = false, tipped = false;
    detail::wheel_layout(v, normal_load(weight_n, pitch), gravitational_resistance(weight_n, pitch),
                         transferred, tipped, slots);
    if (rb && rb->lifts) tipped = true;
    if (tipped || std::abs(roll) > tip_roll) {
      result.status = DriveStatus::tipped_over;
      result.reason = tipped ? "the pitch " + format_number(pitch * 180 / std::numbers::pi) +
                                   " deg tips the rover over " +
                                   (pitch > 0.0 ? "backwards" : "forwards")
                             : "the roll exceeds the static lateral tip-over angle";
      break;
    }
    if (rb) {
      // The rocker-bogie keeps every wheel on the ground with its lever-arm share.
      for (std::size_t k = 0; k < slots.size(); ++k) {
        slots[k].on_ground = true;
        slots[k].normal_load = rb->vertical[k] * std::cos(pitch);
      }
    }
    // 4. Each wheel on its own contact incline, at the pass number of the cell under it.
    for (std::size_t k = 0; k < body.size(); ++k) {
      Contact& ct = contacts[k];
      ct.slot = slots[k];
      ct.gamma = placed[k].contact_angle;
      const GridGeometry& g = soil_map.geometry;
      const double fc = (placed[k].contact_x - g.x_min) / g.cell_x;
      const double fr = (g.y_max - placed[k].contact_y) / g.cell_y;
      const auto col =
          static_cast<std::size_t>(std::clamp(fc, 0.0, static_cast<double>(g.columns - 1)));
      const auto row =
          static_cast<std::size_t>(std::clamp(fr, 0.0, static_cast<double>(g.rows - 1)));
      ct.soil = soil_map.cells[g.index(col, row)];
      const double vertical = ct.slot.normal_load / std::cos(pitch);
      // Normal to the contact: its incline along the heading, and the terrain's across it (the
      // weight's component across is the side-slope balance's).
      ct.load = vertical * std::cos(ct.gamma) * std::cos(placed[k].cross_angle);
      ct.slope_need = vertical * std::sin(ct.gamma);
      const auto id = static_cast<std::uint32_t>(k);
      ct.pass = use_passes ? pass_number(passes, placed[k].contact_x, placed[k].contact_y, id) : 1;
      if (!ct.slot.on_ground) continue;
      if (slip_model) {
        ct.range = slip_wheels->slip_range(ct.load, ct.pass);
      } else {
        const SoilModel& sm = models.bekker[static_cast<std::size_t>(ct.soil)];
        const bool leading = ct.pass == 1;
        ct.bekker =
            evaluate_bekker_wheel(sm, wheel, ct.load, 0.0, leading, o.performance.bulldozing);
        if (!leading && !ct.bekker.immobilised) {
          // In the rut of the wheels before it: only the soil below the rut is compacted.
          ct.rut =
              pass_rut_depth(passes, placed[k].contact_x, placed[k].contact_y, ct.bekker.sinkage);
          ct.bekker.compaction_resistance =
              ct.bekker.sinkage > ct.rut ? ct.bekker.compaction_resistance -
                                               compaction_resistance(sm.bekker, w.width, ct.rut)
                                         : 0.0;
        }
        if (ct.bekker.immobilised) {
          result.status = DriveStatus::stuck;
          result.reason = "a wheel sinks to its limit (immobilised)";
        }
        ct.own = ct.bekker.compaction_resistance + ct.bekker.bulldozing_resistance + ct.slope_need;
      }
    }
    if (result.status == DriveStatus::stuck) break;
    const auto solve = [&] {
      return slip_model ? solve_slip_wheels(*slip_wheels, contacts, o)
                        : solve_bekker(contacts, models, o);
    };
    Solved solved = solve();
    // A skid turn: the scrub's couple at the straight slips, then the slips that carry it.
    double scrub = 0.0;
    const bool skid_turn = !(steer && curvature != 0.0) && skid != 0.0 && result.track_width > 0.0;
    if (skid_turn && !solved.stuck) {
      scrub = skid_couple(contacts, body, velocity, skid / result.track_width, solved.slip,
                          result.track_width, side_slip);
      solved = solve();
    }
    if (solved.stuck) {
      result.status = DriveStatus::stuck;
      result.reason = solved.reason;
      break;
    }
    // Across the slope: the weight's component along the body's lateral axis, held by the
    // wheels' lateral forces at a common slip angle (docs/traverse.md, "Side slopes").
    double drift = 0.0;
    if (std::abs(std::sin(roll)) > 1e-3) {
      std::vector<detail::SideWheel> side;
      double lateral = 0.0;
      for (std::size_t k = 0; k < body.size(); ++k) {
        const Contact& ct = contacts[k];
        if (!ct.slot.on_ground) continue;
        side.push_back({ct.soil, ct.load, std::max(0.0, solved.slip[k])});
        lateral += ct.slot.normal_load / std::cos(pitch) * std::sin(roll);
      }
      const detail::Drift d = side_slip.drift(side, lateral);
      if (!d.holds) {
        result.status = DriveStatus::stuck;
        result.reason = "slides down the side slope: at a slip angle of " +
                        format_number(d.angle * 180.0 / std::numbers::pi) +
                        " deg the wheels' lateral force falls short by " +
                        format_number(d.shortfall) + " N";
        break;
      }
      drift = std::copysign(d.angle, roll);
    }
    // 5. Record the step, then move.
    DriveStep st;
    st.t = t;
    st.x = x;
    st.y = y;
    st.z = z_ref;
    st.roll = roll;
    st.pitch = pitch;
    st.yaw = yaw;
    st.common = solved.common;
    st.drift = drift;
    st.scrub_moment = scrub;
    result.common_steps += solved.common ? 1 : 0;
    double mechanical = 0.0;
    for (std::size_t k = 0; k < body.size(); ++k) {
      const Contact& ct = contacts[k];
      DriveWheel dw;
      dw.x = x + body[k][0] * c - body[k][1] * s;
      dw.y = y + body[k][0] * s + body[k][1] * c;
      dw.normal_load = ct.slot.on_ground ? ct.load : 0.0;
      dw.contact_angle = ct.gamma;
      dw.soil = ct.soil;
      dw.pass = ct.pass;
      dw.driven = ct.slot.driven;
      dw.slip = solved.slip[k];
      if (ct.slot.on_ground && slip_model) {
        const auto r = slip_wheels->forces(ct.soil, ct.load, dw.slip, ct.pass);
        dw.sinkage = r.sinkage;
        dw.drawbar_pull = r.drawbar_pull;
        dw.torque = r.torque;
        // The wheel's spin: driven r omega = v / (1 - i), braked r omega = v (1 + i).
        const double spin = dw.slip >= 0.0 ? ground[k] / (spin_radius * (1.0 - dw.slip))
                                           : ground[k] * (1.0 + dw.slip) / spin_radius;
        dw.power = dw.slip < 1.0 ? dw.torque * spin : 0.0;
      } else if (ct.slot.on_ground) {
        const double h = ct.slot.driven ? bekker_thrust(ct, models, dw.slip) : 0.0;
        dw.sinkage = ct.bekker.sinkage;
        dw.drawbar_pull = h - ct.bekker.compaction_resistance - ct.bekker.bulldozing_resistance;
        dw.torque = h * radius;
        dw.power = ct.slot.driven && dw.slip < 1.0 ? h * ground[k] / (1.0 - dw.slip) : 0.0;
      }
      if (dw.driven) st.slip = std::max(st.slip, dw.slip);
      mechanical += dw.power;
      result.max_torque[k] = std::max(result.max_torque[k], dw.torque);
      st.wheels.push_back(dw);
    }
    st.power = mechanical / o.performance.efficiency;
    if (scrub > 0.0) {
      // The couple the wheels' pulls carry: each driven wheel's share plus what it pulls beyond
      // its need (a closed-form wheel cannot brake, a test-data wheel not below its slips).
      double couple = 0.0;
      for (std::size_t k = 0; k < body.size(); ++k) {
        const Contact& ct = contacts[k];
        if (!ct.slot.on_ground || !ct.slot.driven) continue;
        const DriveWheel& dw = st.wheels[k];
        const double pulled = slip_model ? dw.drawbar_pull : bekker_thrust(ct, models, dw.slip);
        const double excess = solved.common ? 0.0 : pulled - ct.need;
        couple += (ct.turn + excess) * -body[k][1];
      }
      const double carried = solved.common ? 0.0 : std::abs(couple);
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
    for (std::size_t k = 0; k < body.size(); ++k) {
      if (!contacts[k].slot.on_ground) continue;
      // A wheel moves a few millimetres a step: it marks again when it enters another cell or
      // sinks deeper than it marked.
      const auto cell = pass_cell(dem.geometry, placed[k].contact_x, placed[k].contact_y);
      if (cell == marked[k].cell && st.wheels[k].sinkage <= marked[k].sinkage) continue;
      const double cx = placed[k].contact_x, cy = placed[k].contact_y;
      if (marked[k].cell && cell != marked[k].cell) {
        // A step longer than half a cell (a fast rover, a long dt) runs over the cells between
        // too, so that the rut behind it has no gaps.
        const double half_cell = 0.5 * std::min(dem.geometry.cell_x, dem.geometry.cell_y);
        const double length = std::hypot(cx - marked[k].x, cy - marked[k].y);
        const int pieces = static_cast<int>(std::ceil(length / half_cell));
        for (int j = 1; j < pieces && j < 10'000; ++j) {
          const double f = static_cast<double>(j) / pieces;
          mark_pass(passes, marked[k].x + f * (cx - marked[k].x),
                    marked[k].y + f * (cy - marked[k].y), yaw, w.width, st.wheels[k].sinkage,
                    static_cast<std::uint32_t>(k));
        }
      }
      marked[k] = {cell, st.wheels[k].sinkage, cx, cy};
      mark_pass(passes, cx, cy, yaw, w.width, st.wheels[k].sinkage, static_cast<std::uint32_t>(k));
    }
    // Horn: each wheel's ground motion, as two points, on the ground and at the axle, that move
    // together. Skid-steered, a wheel moves along the heading and is fused at its lateral
    // position (its fore-aft offset does not constrain the yaw: it scrubs sideways); steered,
    // it moves along its arc about the instantaneous centre.
    std::vector<Vector3> from, to;
    for (std::size_t k = 0; k < body.size(); ++k) {
      const bool turning = steer && curvature != 0.0;
      const double bx = turning ? body[k][0] : 0.0, by = body[k][1];
      // Body-frame displacement; a slide down a side slope (roll > 0: towards -y) adds
      // v tan(drift) across.
      double mx = velocity[k][0] * o.dt, my = -o.performance.speed * std::tan(drift) * o.dt;
      if (turning) {
        // The exact arc of the body point (bx, by) about (centre_x, 1 / curvature).
        const double a = o.performance.speed * curvature * o.dt;
        const double rx = bx - steer->centre_x, ry = by - 1.0 / curvature;
        mx = rx * std::cos(a) - ry * std::sin(a) - rx;
        my += rx * std::sin(a) + ry * std::cos(a) - ry;
      }
      const double px = x + bx * c - by * s, py = y + bx * s + by * c;
      for (const double pz : {0.0, radius}) {
        from.push_back({px, py, pz});
        to.push_back({px + mx * c - my * s, py + mx * s + my * c, pz});
      }
    }
    RigidTransform motion;
    if (result.track_width > 0.0 || (steer && curvature != 0.0)) {
      motion = absolute_orientation(from, to);
    } else {
      // One line of wheels: along the heading, and down a side slope.
      const double across = -o.performance.speed * std::tan(drift) * o.dt;
      motion.translation = {o.performance.speed * o.dt * c - across * s,
                            o.performance.speed * o.dt * s + across * c, 0.0};
    }
    const Vector3 next = motion.apply({x, y, 0.0});
    const double moved = std::hypot(next[0] - x, next[1] - y);
    st.speed = moved / o.dt;
    energy += st.power * o.dt;
    st.energy = energy;
    slip_sum += st.slip;
    result.steps.push_back(std::move(st));
    x = next[0];
    y = next[1];
    yaw += motion.yaw();
    t += o.dt;
    distance += moved;
    if ((o.distance && distance >= *o.distance * (1.0 - 1e-12)) ||
        (o.duration && t >= *o.duration * (1.0 - 1e-12))) {
      result.status = DriveStatus::arrived;
      result.reason = o.distance ? "drove the distance" : "drove for the duration";
      break;
    }
  }
  result.distance = distance;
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
