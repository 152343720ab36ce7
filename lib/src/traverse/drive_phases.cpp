#include "traverse/drive_phases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "performance/equilibrium.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/slope.hpp"
#include "terramech/models/thrust.hpp"
#include "terramech/traverse/absolute_orientation.hpp"
#include "terramech/vehicle/motor.hpp"

namespace terramech::detail {
namespace {

// The traverse's balances are the report's (performance/equilibrium.hpp, docs/models.md,
// "Operating point"): balance_of over slips from the model's lowest up to the slip limit. The
// traverse asks for no slip beyond the limit, so the range ends there.
SlipRange up_to_limit(double lo, double limit) {
  return {lo, limit, limit};
}

// Why no slip balances: the stuck reason of docs/traverse.md, step 4 (`limit` [-], `shortfall`
// [N]).
std::string shortfall_text(double limit, double shortfall) {
  return "no slip up to the limit " + format_number(limit) + " balances the load (short of " +
         format_number(shortfall) + " N)";
}

}  // namespace

Placement place_wheels(const HeightGrid& dem, const BodyPoints& body, double x, double y,
                       double yaw, double radius, double width, bool dem_has_holes) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Placement p;
  p.wheels.resize(body.size());
  for (std::size_t k = 0; k < body.size(); ++k) {
    const double wx = x + body[k][0] * c - body[k][1] * s;
    const double wy = y + body[k][0] * s + body[k][1] * c;
    p.wheels[k] = place_wheel(dem, wx, wy, yaw, radius, width, dem_has_holes);
    p.on_map = p.on_map && p.wheels[k].on_map;
    p.on_data = p.on_data && p.wheels[k].on_data;
  }
  return p;
}

Attitude plane_attitude(const BodyPoints& body, const std::vector<WheelContact>& placed) {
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
  // The body's x axis lies in the plane along the heading, its y axis in the plane square to
  // it: pitch atan(p), roll (the Euler angle about the pitched x axis) atan(q / sqrt(1 + p^2)).
  return {std::atan(p), std::atan(q / std::sqrt(1.0 + p * p)), (sz - p * sx - q * sy) / n};
}

RockerBogie rocker_bogie(const Vehicle& v, const BodyPoints& body,
                         const std::vector<WheelContact>& placed) {
  const Chassis& c = *v.chassis;
  RockerBogie rb;
  rb.vertical.assign(body.size(), 0.0);
  double tan_sum = 0.0;
  std::array<double, 2> pivot_z{}, pivot_y{};
  std::array<RockerSide, 2> sides{};
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t f = 3 * side, m = f + 1, r = f + 2;
    const RockerSide& g = sides[side] = rocker_side(c, body[f][0], body[m][0], body[r][0]);
    const double zf = placed[f].axle_height, zm = placed[m].axle_height, zr = placed[r].axle_height;
    const double zb = zm + (zr - zm) * (g.middle - g.bogie) / (g.middle - g.rear);
    pivot_z[side] = zf + (zb - zf) * (g.front - g.rocker) / (g.front - g.bogie);
    pivot_y[side] = (body[f][1] + body[m][1] + body[r][1]) / 3.0;
    tan_sum += (zf - zb) / (g.front - g.bogie);
  }
  Attitude& a = rb.attitude;
  a.pitch = std::atan(0.5 * tan_sum);
  const double dy = pivot_y[0] - pivot_y[1];
  // The Euler roll about the pitched x axis (plane_attitude).
  a.roll =
      std::abs(dy) > 1e-12 ? std::atan((pivot_z[0] - pivot_z[1]) / dy * std::cos(a.pitch)) : 0.0;
  a.z = 0.5 * (pivot_z[0] + pivot_z[1]);
  const double weight_n = weight(v);
  const std::optional<double> h = v.geometry.cg_height;
  const double across = h && std::abs(dy) > 1e-12 ? weight_n * *h * std::tan(a.roll) / dy : 0.0;
  const double cos_pitch = std::cos(a.pitch);
  for (std::size_t side = 0; side < 2; ++side) {
    // Side 0 high (roll > 0 with dy > 0) carries less.
    const double vertical =
        std::clamp(0.5 * weight_n + (side == 0 ? -across : across), 0.0, weight_n);
    bool lifts = false;
    const auto n = rocker_bogie_loads(sides[side], vertical * cos_pitch, std::tan(a.pitch),
                                      0.5 * v.wheels->diameter, h, lifts);
    rb.lifts = rb.lifts || lifts;
    for (std::size_t j = 0; j < 3; ++j)
      rb.vertical[3 * side + j] = n[j] / cos_pitch;
  }
  return rb;
}

WheelLoads wheel_loads(const Vehicle& v, double pitch, double roll, const BodyPoints& body,
                       const RockerBogie* rocker_bogie) {
  WheelLoads l;
  const double weight_n = weight(v);
  bool transferred = false;
  wheel_layout(v, normal_load(weight_n, pitch), gravitational_resistance(weight_n, pitch),
               transferred, l.tipped, l.slots);
  if (rocker_bogie) {
    l.tipped = l.tipped || rocker_bogie->lifts;
    // The rocker-bogie keeps every wheel on the ground with its lever-arm share.
    for (std::size_t k = 0; k < l.slots.size(); ++k) {
      l.slots[k].on_ground = true;
      l.slots[k].normal_load = rocker_bogie->vertical[k] * std::cos(pitch);
    }
    return l;
  }
  // A rigid chassis across a slope: the roll's moment `W h tan(roll)` moves vertical load to
  // the low side, each wheel's load changed in proportion to it and to its lateral offset (the
  // equal-stiffness distribution across, as wheel_layout's along), so that the loads keep their
  // sum and their moment along the body and gain the roll's.
  const std::optional<double> h = v.geometry.cg_height;
  if (!h || roll == 0.0 || body.size() != l.slots.size()) return l;
  // About the loads' own centre across (0 for a symmetric layout), so that the sum is kept.
  double total = 0.0, first = 0.0;
  for (std::size_t k = 0; k < body.size(); ++k) {
    total += l.slots[k].normal_load;
    first += l.slots[k].normal_load * body[k][1];
  }
  if (!(total > 0.0)) return l;
  const double centre = first / total;
  double second = 0.0;  // sum of N_k (y_k - centre) y_k [N m^2]
  for (std::size_t k = 0; k < body.size(); ++k)
    second += l.slots[k].normal_load * (body[k][1] - centre) * body[k][1];
  if (!(second > 0.0)) return l;
  const double moment = -weight_n * *h * std::tan(roll) * std::cos(pitch);  // added to sum N_k y_k
  const double kappa = moment / second;
  for (std::size_t k = 0; k < body.size(); ++k) {
    WheelSlot& s = l.slots[k];
    if (!s.on_ground) continue;
    const double n = s.normal_load * (1.0 + kappa * (body[k][1] - centre));
    // A side would carry less than nothing: the rover rolls over (the drive's lateral tip-over
    // angle says so too).
    if (n < 0.0) l.tipped = true;
    s.normal_load = std::max(0.0, n);
  }
  return l;
}

Contacts wheel_contacts(const std::vector<WheelSlot>& loads,
                        const std::vector<WheelContact>& placed, double pitch,
                        const SoilMap& soil_map, const PassMap* passes, const WheelModels& models) {
  Contacts out;
  out.wheels.resize(placed.size());
  for (std::size_t k = 0; k < placed.size(); ++k) {
    DriveContact& ct = out.wheels[k];
    ct.slot = loads[k];
    ct.gamma = placed[k].contact_angle;
    const GridGeometry& g = soil_map.geometry;
    const double fc = (placed[k].contact_x - g.x_min) / g.cell_x;
    const double fr = (g.y_max - placed[k].contact_y) / g.cell_y;
    const auto col =
        static_cast<std::size_t>(std::clamp(fc, 0.0, static_cast<double>(g.columns - 1)));
    const auto row = static_cast<std::size_t>(std::clamp(fr, 0.0, static_cast<double>(g.rows - 1)));
    ct.soil = soil_map.cells[g.index(col, row)];
    const double vertical = ct.slot.normal_load / std::cos(pitch);
    // Normal to the contact: its incline along the heading, and the terrain's across it (the
    // weight's component across is the side-slope balance's).
    ct.load = vertical * std::cos(ct.gamma) * std::cos(placed[k].cross_angle);
    ct.slope_need = vertical * std::sin(ct.gamma);
    const auto id = static_cast<std::uint32_t>(k);
    ct.pass = passes ? pass_number(*passes, placed[k].rut_x, placed[k].rut_y, id) : 1;
    if (!ct.slot.on_ground) continue;
    if (models.slip) {
      ct.range = models.slip->slip_range(ct.load, ct.pass);
    } else {
      const SoilModel& sm = models.bekker->bekker[static_cast<std::size_t>(ct.soil)];
      const bool leading = ct.pass == 1;
      ct.bekker = evaluate_bekker_wheel(sm, models.wheel, ct.load, 0.0, leading, models.bulldozing);
      if (!leading && !ct.bekker.immobilised) {
        // In the rut of the wheels before it: only the soil below the rut is compacted.
        ct.rut = pass_rut_depth(*passes, placed[k].rut_x, placed[k].rut_y, id, ct.bekker.sinkage);
        ct.bekker.compaction_resistance =
            ct.bekker.sinkage > ct.rut
                ? ct.bekker.compaction_resistance -
                      compaction_resistance(sm.bekker, models.wheel.width, ct.rut)
                : 0.0;
      }
      out.immobilised = out.immobilised || ct.bekker.immobilised;
      ct.own = ct.bekker.compaction_resistance + ct.bekker.bulldozing_resistance + ct.slope_need;
    }
  }
  return out;
}

double bekker_thrust(const DriveContact& c, const SoilModels& m, double slip) {
  return c.bekker.max_soil_thrust *
         janosi_hanamoto_factor(
             slip, c.bekker.contact_length,
             m.bekker[static_cast<std::size_t>(c.soil)].shear.shear_deformation_modulus);
}

WheelSlips solve_bekker(const std::vector<DriveContact>& cs, const SoilModels& m,
                        const PerformanceOptions& o) {
  WheelSlips s;
  s.slip.assign(cs.size(), 0.0);
  s.need.assign(cs.size(), 0.0);
  // The closed-form thrust rises with the slip: its best at or below the limit is at the limit.
  const SlipRange range = up_to_limit(0.0, o.slip_limit);
  double driven_load = 0.0, undriven = 0.0, total_own = 0.0;
  for (const DriveContact& c : cs) {
    if (!c.slot.on_ground) continue;
    total_own += c.own;
    if (c.slot.driven) {
      driven_load += c.load;
    } else {
      undriven += c.own;
    }
  }
  bool local_ok = o.equilibrium == Equilibrium::local && driven_load > 0.0;
  for (std::size_t k = 0; k < cs.size() && local_ok; ++k) {
    const DriveContact& c = cs[k];
    if (!c.slot.driven || !c.slot.on_ground) continue;
    const double need = s.need[k] = c.own + undriven * c.load / driven_load + c.turn;
    const Balance b = balance_of([&](double i) { return bekker_thrust(c, m, i) - need; },
                                 PullShape::rising, range);
    local_ok = b.feasible;
    if (local_ok) s.slip[k] = b.slip;
  }
  if (local_ok) return s;
  // The driven wheels push together at one slip.
  s.common = true;
  s.slip.assign(cs.size(), 0.0);
  const auto net = [&](double i) {
    double dp = -total_own;
    for (const DriveContact& c : cs) {
      if (c.slot.driven && c.slot.on_ground) dp += bekker_thrust(c, m, i);
    }
    return dp;
  };
  const Balance common = balance_of(net, PullShape::rising, range);
  if (!common.feasible || driven_load <= 0.0) {
    s.stuck = true;
    s.reason = shortfall_text(range.limit, -common.best);
    return s;
  }
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (cs[k].slot.driven && cs[k].slot.on_ground) s.slip[k] = common.slip;
  }
  return s;
}

WheelSlips solve_slip_wheels(const SlipWheels& wheels, const std::vector<DriveContact>& cs,
                             const PerformanceOptions& o) {
  WheelSlips s;
  s.slip.assign(cs.size(), 0.0);
  s.need.assign(cs.size(), 0.0);
  // A pull that peaks, balanced from the lowest slip its model has (below 0 for a measured
  // wheel tested braking) with the report's root for such pulls.
  const auto balance = [&](const auto& pull, const std::array<double, 2>& r) {
    const SlipRange range = up_to_limit(r[0], std::min(o.slip_limit, r[1]));
    if (!(std::max(0.0, range.lo) < range.limit)) {
      // The model has no slip from 0 up to the limit.
      Balance none;
      none.best = -1.0;
      none.shortfall = 1.0;
      return none;
    }
    return balance_of(pull, PullShape::peaked, range, std::nullopt, peaked_root);
  };
  bool local_ok = o.equilibrium == Equilibrium::local;
  std::array<double, 2> common_range{-1.0, 1.0};
  for (const DriveContact& c : cs) {
    if (!c.slot.on_ground) continue;
    common_range[0] = std::max(common_range[0], c.range[0]);
    common_range[1] = std::min(common_range[1], c.range[1]);
  }
  for (std::size_t k = 0; k < cs.size() && local_ok; ++k) {
    const DriveContact& c = cs[k];
    if (!c.slot.on_ground) continue;
    const double need = s.need[k] = c.slope_need + c.turn;
    const Balance b = balance(
        [&](double i) { return wheels.drawbar_pull(c.soil, c.load, i, c.pass) - need; }, c.range);
    local_ok = b.feasible;
    if (local_ok) s.slip[k] = b.slip;
  }
  if (local_ok) return s;
  s.common = true;
  s.slip.assign(cs.size(), 0.0);
  const auto net = [&](double i) {
    double dp = 0.0;
    for (const DriveContact& c : cs) {
      if (!c.slot.on_ground) continue;
      dp += wheels.drawbar_pull(c.soil, c.load, i, c.pass) - c.slope_need;
    }
    return dp;
  };
  const Balance common = balance(net, common_range);
  if (!common.feasible) {
    s.stuck = true;
    s.reason = shortfall_text(std::min(o.slip_limit, common_range[1]), common.shortfall);
    return s;
  }
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (cs[k].slot.on_ground) s.slip[k] = common.slip;
  }
  return s;
}

WheelSlips solve_wheels(const std::vector<DriveContact>& cs, const WheelModels& models,
                        const PerformanceOptions& o) {
  return models.slip ? solve_slip_wheels(*models.slip, cs, o) : solve_bekker(cs, *models.bekker, o);
}

double skid_couple(std::vector<DriveContact>& cs, const BodyPoints& body,
                   const BodyPoints& velocity, double yaw_rate, const std::vector<double>& slip,
                   double track_width, SideSlip& side) {
  double moment = 0.0;
  std::array<double, 2> side_load{};  // driven wheels on the ground: left (y > 0), right
  for (std::size_t k = 0; k < cs.size(); ++k) {
    DriveContact& c = cs[k];
    c.turn = 0.0;
    if (!c.slot.on_ground) continue;
    const double beta = std::atan2(std::abs(yaw_rate * body[k][0]), std::abs(velocity[k][0]));
    moment +=
        side.coefficient(c.soil, std::max(0.0, slip[k]), beta) * c.load * std::abs(body[k][0]);
    if (c.slot.driven && body[k][1] != 0.0) side_load[body[k][1] > 0.0 ? 0 : 1] += c.load;
  }
  if (!(side_load[0] > 0.0 && side_load[1] > 0.0)) return moment;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    DriveContact& c = cs[k];
    if (!c.slot.on_ground || !c.slot.driven || body[k][1] == 0.0) continue;
    const bool left = body[k][1] > 0.0;
    const bool outer = left == (yaw_rate < 0.0);
    c.turn = (outer ? 1.0 : -1.0) * moment / track_width * c.load / side_load[left ? 0 : 1];
  }
  return moment;
}

SideHold hold_across(const std::vector<DriveContact>& cs, const std::vector<double>& slip,
                     double pitch, double roll, SideSlip& side) {
  SideHold h;
  if (!(std::abs(std::sin(roll)) > 1e-3)) return h;
  std::vector<SideWheel> wheels;
  double lateral = 0.0;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const DriveContact& ct = cs[k];
    if (!ct.slot.on_ground) continue;
    wheels.push_back({ct.soil, ct.load, std::max(0.0, slip[k])});
    // The weight's component along the body's y axis, W cos(pitch) sin(roll) (Euler angles).
    lateral += ct.slot.normal_load / std::cos(pitch) * std::cos(pitch) * std::sin(roll);
  }
  const Drift d = side.drift(wheels, lateral);
  if (!d.holds) {
    h.holds = false;
    h.reason = "slides down the side slope: at a slip angle of " +
               format_number(d.angle * 180.0 / std::numbers::pi) +
               " deg the wheels' lateral force falls short by " + format_number(d.shortfall) + " N";
    return h;
  }
  h.drift = std::copysign(d.angle, roll);
  return h;
}

Pursuit pursue(const std::array<double, 2>& point, double x, double y, double yaw, double speed,
               double track_width, const SteeredTurn* steer) {
  Pursuit p;
  const double dx = point[0] - x, dy = point[1] - y;
  const double e = std::remainder(std::atan2(dy, dx) - yaw, 2.0 * std::numbers::pi);
  const double pursuit = 2.0 * std::sin(e) / std::max(std::hypot(dx, dy), 1e-9);
  if (steer) {
    p.curvature = std::abs(e) > 0.5 * std::numbers::pi
                      ? std::copysign(steer->max_curvature, e)
                      : std::clamp(pursuit, -steer->max_curvature, steer->max_curvature);
  } else {
    const double rate = speed * pursuit;
    const double limit = speed;
    p.skid = std::clamp(rate * std::max(track_width, 1e-9), -limit, limit);
    if (std::abs(e) > 0.5 * std::numbers::pi) p.skid = e > 0 ? limit : -limit;
  }
  return p;
}

PathPoint nearest_on_path(const std::vector<std::array<double, 2>>& line,
                          const std::vector<double>& along, PathPoint previous, double x, double y,
                          double reach) {
  const std::size_t from = previous.segment;
  PathPoint best = previous;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = from;
       k + 1 < line.size() && (k <= from + 1 || along[k] <= previous.along + reach); ++k) {
    const double ax = line[k][0], ay = line[k][1];
    const double dx = line[k + 1][0] - ax, dy = line[k + 1][1] - ay;
    const double len2 = dx * dx + dy * dy;
    // On the previous point's own segment, not behind it.
    const double span = along[k + 1] - along[k];
    const double lo =
        k == from && span > 0.0 ? std::clamp((previous.along - along[k]) / span, 0.0, 1.0) : 0.0;
    const double u = len2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, lo, 1.0) : 0.0;
    const double px = ax + u * dx - x, py = ay + u * dy - y;
    const double d2 = px * px + py * py;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {k, along[k] + u * (along[k + 1] - along[k])};
    }
  }
  return best;
}

std::array<double, 2> point_along_path(const std::vector<std::array<double, 2>>& line,
                                       const std::vector<double>& along, double s) {
  if (s <= 0.0) return line.front();
  if (!(s < along.back())) return line.back();  // NaN too
  const auto it = std::upper_bound(along.begin(), along.end(), s);
  const auto k = static_cast<std::size_t>(it - along.begin()) - 1;
  const double span = along[k + 1] - along[k];
  const double u = span > 0.0 ? (s - along[k]) / span : 0.0;
  return {line[k][0] + u * (line[k + 1][0] - line[k][0]),
          line[k][1] + u * (line[k + 1][1] - line[k][1])};
}

WheelSpeeds wheel_speeds(const BodyPoints& body, double speed, double skid, double curvature,
                         const SteeredTurn* steer, double track_width) {
  const double half_track = 0.5 * track_width;
  WheelSpeeds w;
  w.velocity.resize(body.size());
  w.ground.resize(body.size());
  for (std::size_t k = 0; k < body.size(); ++k) {
    if (steer && curvature != 0.0) {
      w.velocity[k] = {speed * (1.0 - curvature * body[k][1]),
                       speed * curvature * (body[k][0] - steer->centre_x)};
    } else {
      w.velocity[k] = {speed + (half_track > 0.0 ? -0.5 * skid * body[k][1] / half_track : 0.0),
                       0.0};
    }
    w.ground[k] = std::hypot(w.velocity[k][0], w.velocity[k][1]);
  }
  return w;
}

Advance advance(const BodyPoints& body, const BodyPoints& velocity, double x, double y, double yaw,
                double pitch, double roll, double drift, double speed, double dt, double curvature,
                const SteeredTurn* steer, double track_width, double radius) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  // A displacement (a, b) in the body's plane (x forward, y left) seen in plan, in the
  // heading's frame: the body's axes are (cos p, 0, sin p) and (-sin p sin r, cos r, cos p sin r).
  const auto plan = [&](double a, double b) {
    return std::array<double, 2>{a * cp - b * sp * sr, b * cr};
  };
  const bool turning = steer && curvature != 0.0;
  // Horn: each wheel's ground motion, as two points, on the ground and at the axle, that move
  // together. Skid-steered, a wheel moves along the heading and is fused at its lateral
  // position (its fore-aft offset does not constrain the yaw: it scrubs sideways); steered,
  // it moves along its arc about the instantaneous centre.
  std::vector<Vector3> from, to;
  for (std::size_t k = 0; k < body.size(); ++k) {
    const double bx = turning ? body[k][0] : 0.0, by = body[k][1];
    // Body-frame displacement; a slide down a side slope (roll > 0: towards -y) adds
    // v tan(drift) across.
    double mx = velocity[k][0] * dt, my = -speed * std::tan(drift) * dt;
    if (turning) {
      // The exact arc of the body point (bx, by) about (centre_x, 1 / curvature).
      const double a = speed * curvature * dt;
      const double rx = bx - steer->centre_x, ry = by - 1.0 / curvature;
      mx = rx * std::cos(a) - ry * std::sin(a) - rx;
      my += rx * std::sin(a) + ry * std::cos(a) - ry;
    }
    const auto [hx, hy] = plan(mx, my);
    const double px = x + bx * c - by * s, py = y + bx * s + by * c;
    for (const double pz : {0.0, radius}) {
      from.push_back({px, py, pz});
      to.push_back({px + hx * c - hy * s, py + hx * s + hy * c, pz});
    }
  }
  RigidTransform motion;
  if (track_width > 0.0 || turning) {
    motion = absolute_orientation(from, to);
  } else {
    // One line of wheels: along the heading, and down a side slope.
    const auto [hx, hy] = plan(speed * dt, -speed * std::tan(drift) * dt);
    motion.translation = {hx * c - hy * s, hx * s + hy * c, 0.0};
  }
  const Vector3 next = motion.apply({x, y, 0.0});
  // Back into the body's plane: the reference point's path along the ground.
  const double dx = next[0] - x, dy = next[1] - y;
  const double hx = dx * c + dy * s, hy = -dx * s + dy * c;
  const double b = hy / cr, a = (hx + b * sp * sr) / cp;
  return {next[0], next[1], yaw + motion.yaw(), std::hypot(dx, dy), std::hypot(a, b)};
}

StepWheels step_wheels(const std::vector<DriveContact>& cs, const WheelSlips& slips,
                       const BodyPoints& body, const std::vector<double>& ground, double x,
                       double y, double yaw, const WheelModels& models, double spin_radius) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  StepWheels out;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const DriveContact& ct = cs[k];
    DriveWheel dw;
    dw.x = x + body[k][0] * c - body[k][1] * s;
    dw.y = y + body[k][0] * s + body[k][1] * c;
    dw.normal_load = ct.slot.on_ground ? ct.load : 0.0;
    dw.contact_angle = ct.gamma;
    dw.soil = ct.soil;
    dw.pass = ct.pass;
    dw.driven = ct.slot.driven;
    dw.slip = slips.slip[k];
    if (ct.slot.on_ground && models.slip) {
      const auto r = models.slip->forces(ct.soil, ct.load, dw.slip, ct.pass);
      dw.sinkage = r.sinkage;
      dw.drawbar_pull = r.drawbar_pull;
      dw.torque = r.torque;
      // The wheel's spin: driven r omega = v / (1 - i), braked r omega = v (1 + i).
      const double spin = dw.slip >= 0.0 ? ground[k] / (spin_radius * (1.0 - dw.slip))
                                         : ground[k] * (1.0 + dw.slip) / spin_radius;
      dw.power = dw.slip < 1.0 ? dw.torque * spin : 0.0;
      dw.angular_speed = dw.slip < 1.0 ? spin : 0.0;
    } else if (ct.slot.on_ground) {
      const double h = ct.slot.driven ? bekker_thrust(ct, *models.bekker, dw.slip) : 0.0;
      dw.sinkage = ct.bekker.sinkage;
      dw.drawbar_pull = h - ct.bekker.compaction_resistance - ct.bekker.bulldozing_resistance;
      dw.torque = h * spin_radius;
      dw.power = ct.slot.driven && dw.slip < 1.0 ? h * ground[k] / (1.0 - dw.slip) : 0.0;
      dw.angular_speed = dw.slip < 1.0 ? ground[k] / (spin_radius * (1.0 - dw.slip)) : 0.0;
    }
    if (dw.driven) out.slip = std::max(out.slip, dw.slip);
    out.mechanical += dw.power;
    // No regeneration (a vehicle file cannot declare it): a braking wheel's motor draws
    // nothing, and its power goes to the brakes, not back to the others.
    out.driving += std::max(0.0, dw.power);
    out.wheels.push_back(dw);
  }
  return out;
}

std::optional<std::size_t> motor_limited_wheel(std::vector<DriveWheel>& wheels,
                                               const MotorEnvelope& motor) {
  std::optional<std::size_t> worst;
  double most = 0.0;
  for (std::size_t k = 0; k < wheels.size(); ++k) {
    DriveWheel& dw = wheels[k];
    if (!dw.driven || dw.normal_load <= 0.0) continue;
    dw.motor_torque = motor_torque_limit(motor, dw.angular_speed);
    const double over = dw.torque - *dw.motor_torque;
    if (over > most) {
      most = over;
      worst = k;
    }
  }
  return worst;
}

namespace {

// One wheel's pull [N] (closed form: its thrust), torque [N m] and driving power [W] at a slip.
struct WheelAt {
  double pull = 0.0;
  double torque = 0.0;
  double spin = 0.0;
  double power = 0.0;
};

WheelAt wheel_at(const DriveContact& c, const WheelModels& m, double slip, double ground,
                 double r) {
  WheelAt a;
  // Driven r w = v / (1 - i), braked r w = v (1 + i), as step_wheels.
  a.spin = slip >= 1.0   ? 0.0
           : slip >= 0.0 ? ground / (r * (1.0 - slip))
                         : ground * (1.0 + slip) / r;
  if (m.slip) {
    const SlipWheelForces f = m.slip->forces(c.soil, c.load, slip, c.pass);
    a.pull = f.immobilised ? -c.load : f.drawbar_pull;
    a.torque = f.torque;
  } else {
    a.pull = bekker_thrust(c, *m.bekker, slip);
    a.torque = a.pull * r;
  }
  a.power = std::max(0.0, a.torque * a.spin);
  return a;
}

}  // namespace

WheelSlips solve_optimal(const std::vector<DriveContact>& cs, const WheelModels& models,
                         const PerformanceOptions& o, const std::vector<double>& ground,
                         double spin_radius, const MotorEnvelope* motor,
                         const std::vector<WheelSlips>& candidates,
                         const std::vector<std::size_t>& groups) {
  const auto within_motor = [&](const WheelAt& a) {
    return !motor || a.torque <= motor_torque_limit(*motor, a.spin);
  };
  // The power of a solution, or none when it breaks a motor limit.
  const auto power_of = [&](const std::vector<double>& slip) -> std::optional<double> {
    double p = 0.0;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const DriveContact& c = cs[k];
      if (!c.slot.on_ground || (!models.slip && !c.slot.driven)) continue;
      const WheelAt a = wheel_at(c, models, slip[k], ground[k], spin_radius);
      if (!within_motor(a)) return std::nullopt;
      p += a.power;
    }
    return p;
  };
  // The best candidate; `balanced`, the first that balances the soil whatever its motors.
  const WheelSlips* best = nullptr;
  const WheelSlips* balanced = nullptr;
  double best_power = std::numeric_limits<double>::infinity();
  for (const WheelSlips& w : candidates) {
    if (w.stuck) continue;
    if (!balanced) balanced = &w;
    const auto p = power_of(w.slip);
    if (p && *p < best_power) {
      best_power = *p;
      best = &w;
    }
  }
  // The balances: one for all the wheels, what they must pull together; with `groups`, one a
  // group, the sum of its wheels' local needs (own, undriven share and turn share), so that
  // each side of a skid turn pulls what local equilibrium has it pull and the couple is carried.
  struct Group {
    std::vector<std::size_t> wheels;
    double required = 0.0;
  };
  std::vector<Group> balances;
  std::vector<double> need(cs.size(), 0.0);
  if (groups.empty()) {
    Group all;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const DriveContact& c = cs[k];
      if (!c.slot.on_ground) continue;
      if (models.slip) {
        all.required += c.slope_need;
        all.wheels.push_back(k);
      } else {
        all.required += c.own;
        if (c.slot.driven) all.wheels.push_back(k);
      }
    }
    balances.push_back(std::move(all));
  } else {
    double driven_load = 0.0, undriven = 0.0;
    for (const DriveContact& c : cs) {
      if (!c.slot.on_ground) continue;
      if (models.slip || c.slot.driven) {
        driven_load += c.load;
      } else {
        undriven += c.own;
      }
    }
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const DriveContact& c = cs[k];
      if (!c.slot.on_ground || (!models.slip && !c.slot.driven)) continue;
      need[k] =
          models.slip ? c.slope_need + c.turn : c.own + undriven * c.load / driven_load + c.turn;
      if (groups[k] >= balances.size()) balances.resize(groups[k] + 1);
      balances[groups[k]].wheels.push_back(k);
      balances[groups[k]].required += need[k];
    }
  }
  // Each wheel's sampled slips.
  constexpr int kSamples = 65;
  struct Sample {
    double slip, pull, power;
  };
  std::vector<std::vector<Sample>> samples(cs.size());
  // From slip 0 (and in a turn from the model's lowest, so that the inner side may brake as
  // local equilibrium has it brake) up to the slip limit.
  const auto slip_range = [&](std::size_t k) {
    const DriveContact& c = cs[k];
    const double lowest = groups.empty() ? std::max(0.0, c.range[0]) : c.range[0];
    return std::array<double, 2>{models.slip ? lowest : 0.0,
                                 models.slip ? std::min(o.slip_limit, c.range[1]) : o.slip_limit};
  };
  for (const Group& group : balances) {
    for (const std::size_t k : group.wheels) {
      const auto [lo, hi] = slip_range(k);
      for (int n = 0; n < kSamples && lo < hi; ++n) {
        const double i = lo + (hi - lo) * n / (kSamples - 1);
        const WheelAt a = wheel_at(cs[k], models, i, ground[k], spin_radius);
        if (within_motor(a)) samples[k].push_back({i, a.pull, a.power});
      }
    }
  }
  // One balance's least power, by Lagrange's condition on the samples (the multiplier
  // bisected to the balance, the wheels that change their choice across it interpolated to
  // meet it exactly): writes the group's slips into `slip`, and whether it balances.
  const auto sampled_optimum = [&](const Group& group, std::vector<double>& slip) {
    const std::vector<std::size_t>& wheels = group.wheels;
    const double required = group.required;
    // Each wheel's choice at the multiplier `lambda` [W/N]: the least power less lambda pull.
    const auto choose = [&](double lambda, std::vector<std::size_t>& pick) {
      double pull = 0.0;
      for (std::size_t j = 0; j < wheels.size(); ++j) {
        const std::vector<Sample>& v = samples[wheels[j]];
        std::size_t b = 0;
        for (std::size_t n = 1; n < v.size(); ++n) {
          if (v[n].power - lambda * v[n].pull < v[b].power - lambda * v[b].pull) b = n;
        }
        pick[j] = b;
        pull += v[b].pull;
      }
      return pull;
    };
    const bool sampled = !wheels.empty() && std::all_of(wheels.begin(), wheels.end(), [&](auto k) {
      return !samples[k].empty();
    });
    std::vector<std::size_t> lo_pick(wheels.size()), hi_pick(wheels.size());
    if (!sampled || choose(0.0, lo_pick) >= required) return false;
    double lo = 0.0, hi = 1.0;
    while (choose(hi, hi_pick) < required && hi < 1e12)
      hi *= 4.0;
    if (choose(hi, hi_pick) < required) return false;
    for (int n = 0; n < 80; ++n) {
      const double mid = 0.5 * (lo + hi);
      (choose(mid, lo_pick) < required ? lo : hi) = mid;
    }
    (void)choose(lo, lo_pick);
    (void)choose(hi, hi_pick);
    // Between the two choices, the wheels that differ move together to the balance.
    const auto slips_at = [&](double t) {
      for (std::size_t j = 0; j < wheels.size(); ++j) {
        const std::vector<Sample>& v = samples[wheels[j]];
        slip[wheels[j]] = (1.0 - t) * v[lo_pick[j]].slip + t * v[hi_pick[j]].slip;
      }
    };
    const auto excess = [&](double t) {
      slips_at(t);
      double pull = -required;
      for (const std::size_t k : wheels)
        pull += wheel_at(cs[k], models, slip[k], ground[k], spin_radius).pull;
      return pull;
    };
    const double f0 = excess(0.0), f1 = excess(1.0);
    double t = 1.0;
    if (f0 >= 0.0) {
      t = 0.0;
    } else if (f1 > 0.0) {
      t = find_root(excess, 0.0, 1.0, f0, f1).value;
    }
    return std::abs(excess(t)) <= 1e-6 * std::max(1.0, std::abs(required));
  };
  WheelSlips out;
  out.slip.assign(cs.size(), 0.0);
  // A group with no wheel on the ground (a line of wheels in the air) has nothing to balance.
  std::erase_if(balances, [](const Group& group) { return group.wheels.empty(); });
  bool found = !balances.empty();
  // With groups, a group whose least power already pulls more than it needs (a closed-form
  // inner side, which cannot brake) keeps the best candidate's slips, as local equilibrium
  // does; the others are still optimised.
  std::vector<bool> kept(balances.size(), false);
  for (std::size_t n = 0; n < balances.size(); ++n) {
    if (sampled_optimum(balances[n], out.slip)) continue;
    if (!groups.empty() && best) {
      for (const std::size_t k : balances[n].wheels)
        out.slip[k] = best->slip[k];
      kept[n] = true;
    } else {
      found = false;
    }
  }
  if (std::all_of(kept.begin(), kept.end(), [](bool b) { return b; })) found = false;
  // Newton's method on Lagrange's conditions P_k'(i_k) = lambda F_k'(i_k), sum F_k = required,
  // a balance at a time from the best answer so far (derivatives by central differences): the
  // system is an arrow, solved in closed form; then the balance met exactly along the last
  // Newton direction.
  const auto polish = [&](const Group& group, std::vector<double>& slip) {
    const std::vector<std::size_t>& wheels = group.wheels;
    const double required = group.required;
    if (wheels.empty()) return false;
    std::vector<double> lo_i(wheels.size()), hi_i(wheels.size());
    for (std::size_t j = 0; j < wheels.size(); ++j) {
      const auto [lo, hi] = slip_range(wheels[j]);
      lo_i[j] = lo;
      hi_i[j] = hi;
    }
    constexpr double h = 1e-4;
    struct Local {
      double f, f1, f2, p1, p2;
    };
    const auto local_at = [&](std::size_t j, double i) {
      const std::size_t k = wheels[j];
      const double a = std::max(lo_i[j], i - h), b = std::min(hi_i[j], i + h);
      const double m = 0.5 * (a + b), d = 0.5 * (b - a);
      const WheelAt l = wheel_at(cs[k], models, a, ground[k], spin_radius);
      const WheelAt c = wheel_at(cs[k], models, m, ground[k], spin_radius);
      const WheelAt u = wheel_at(cs[k], models, b, ground[k], spin_radius);
      return Local{c.pull, (u.pull - l.pull) / (2.0 * d),
                   (u.pull - 2.0 * c.pull + l.pull) / (d * d), (u.power - l.power) / (2.0 * d),
                   (u.power - 2.0 * c.power + l.power) / (d * d)};
    };
    std::vector<Local> at(wheels.size());
    double lambda = 0.0;
    for (std::size_t j = 0; j < wheels.size(); ++j) {
      at[j] = local_at(j, slip[wheels[j]]);
      lambda += at[j].f1 > 0.0 ? at[j].p1 / at[j].f1 / static_cast<double>(wheels.size()) : 0.0;
    }
    std::vector<double> direction(wheels.size(), 0.0);
    bool convex = true;
    for (int iteration = 0; iteration < 12 && convex; ++iteration) {
      double pull = -required, top = 0.0, bottom = 0.0;
      for (std::size_t j = 0; j < wheels.size(); ++j) {
        const double hess = at[j].p2 - lambda * at[j].f2;
        if (!(hess > 0.0) || !(at[j].f1 > 0.0)) convex = false;
        pull += at[j].f;
        top += at[j].f1 * (at[j].p1 - lambda * at[j].f1) / hess;
        bottom += at[j].f1 * at[j].f1 / hess;
      }
      if (!convex || !(bottom > 0.0)) break;
      const double dl = (-pull + top) / bottom;
      double largest = 0.0;
      for (std::size_t j = 0; j < wheels.size(); ++j) {
        const double hess = at[j].p2 - lambda * at[j].f2;
        direction[j] = at[j].f1 / hess;
        const double step = (-(at[j].p1 - lambda * at[j].f1) + at[j].f1 * dl) / hess;
        double& i = slip[wheels[j]];
        const double next = std::clamp(i + std::clamp(step, -0.05, 0.05), lo_i[j], hi_i[j]);
        largest = std::max(largest, std::abs(next - i));
        i = next;
        at[j] = local_at(j, i);
      }
      lambda += dl;
      if (largest < 1e-10) break;
    }
    if (!convex) return false;
    // The balance exactly: along the direction that changes the pull at the least power.
    const std::vector<double> from = slip;
    const auto along = [&](double t) {
      for (std::size_t j = 0; j < wheels.size(); ++j)
        slip[wheels[j]] = std::clamp(from[wheels[j]] + t * direction[j], lo_i[j], hi_i[j]);
    };
    const auto excess = [&](double t) {
      along(t);
      double pull = -required;
      for (const std::size_t k : wheels)
        pull += wheel_at(cs[k], models, slip[k], ground[k], spin_radius).pull;
      return pull;
    };
    double a = 0.0, fa = excess(a);
    double b = fa < 0.0 ? 1e-3 : -1e-3, fb = excess(b);
    for (int n = 0; n < 30 && (fa < 0.0) == (fb < 0.0); ++n) {
      a = b;
      fa = fb;
      b *= 2.0;
      fb = excess(b);
    }
    if ((fa < 0.0) == (fb < 0.0)) return false;
    const double t = fa == 0.0 ? a
                               : find_root(excess, std::min(a, b), std::max(a, b), a < b ? fa : fb,
                                           a < b ? fb : fa)
                                     .value;
    return std::abs(excess(t)) <= 1e-6 * std::max(1.0, std::abs(required));
  };
  const std::vector<double>* start = found ? &out.slip : best ? &best->slip : nullptr;
  WheelSlips newton;
  bool polished = false;
  if (start) {
    newton.slip = *start;
    polished = !balances.empty();
    for (std::size_t n = 0; n < balances.size(); ++n)
      if (!(found && kept[n])) polished = polish(balances[n], newton.slip) && polished;
  }
  if (polished) {
    const auto p = power_of(newton.slip);
    if (p && *p < best_power && (!found || *p < power_of(out.slip).value_or(best_power))) {
      newton.need = need;
      return newton;
    }
  }
  if (found) {
    const auto p = power_of(out.slip);
    if (p && *p < best_power) {
      out.need = need;
      return out;
    }
  }
  if (best) return *best;
  // The soil balances but no slips do within the motors: that answer, which the drive's motor
  // check then stops against "motor torque", naming the wheel.
  if (balanced) return *balanced;
  WheelSlips stuck;
  stuck.slip.assign(cs.size(), 0.0);
  stuck.need.assign(cs.size(), 0.0);
  stuck.stuck = true;
  stuck.reason = "no slips up to the limit " + format_number(o.slip_limit) +
                 " balance the load within the motors";
  return stuck;
}

double carried_couple(const std::vector<DriveContact>& cs, const WheelSlips& slips,
                      const std::vector<DriveWheel>& wheels, const BodyPoints& body,
                      const WheelModels& models) {
  if (slips.common) return 0.0;
  double couple = 0.0;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const DriveContact& ct = cs[k];
    if (!ct.slot.on_ground || !ct.slot.driven) continue;
    const double pulled =
        models.slip ? wheels[k].drawbar_pull : bekker_thrust(ct, *models.bekker, wheels[k].slip);
    const double excess = pulled - slips.need[k];
    couple += (ct.turn + excess) * -body[k][1];
  }
  return std::abs(couple);
}

void mark_ruts(PassMap& passes, std::vector<RutMark>& marked, const std::vector<DriveContact>& cs,
               const std::vector<WheelContact>& placed, const std::vector<DriveWheel>& wheels,
               double yaw, double width) {
  const GridGeometry g = passes.geometry;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (!cs[k].slot.on_ground) continue;
    // A wheel moves a few millimetres a step: it marks again when it enters another cell or
    // sinks deeper than it marked.
    const auto cell = pass_cell(g, placed[k].rut_x, placed[k].rut_y);
    if (cell == marked[k].cell && wheels[k].sinkage <= marked[k].sinkage) continue;
    const double cx = placed[k].rut_x, cy = placed[k].rut_y;
    if (marked[k].cell && cell != marked[k].cell) {
      // A step longer than half a cell (a fast rover, a long dt) runs over the cells between
      // too, so that the rut behind it has no gaps.
      const double half_cell = 0.5 * std::min(g.cell_x, g.cell_y);
      const double length = std::hypot(cx - marked[k].x, cy - marked[k].y);
      const int pieces = static_cast<int>(std::ceil(length / half_cell));
      for (int j = 1; j < pieces && j < 10'000; ++j) {
        const double f = static_cast<double>(j) / pieces;
        mark_pass(passes, marked[k].x + f * (cx - marked[k].x),
                  marked[k].y + f * (cy - marked[k].y), yaw, width, wheels[k].sinkage,
                  static_cast<std::uint32_t>(k));
      }
    }
    marked[k] = {cell, wheels[k].sinkage, cx, cy};
    mark_pass(passes, cx, cy, yaw, width, wheels[k].sinkage, static_cast<std::uint32_t>(k));
  }
}

}  // namespace terramech::detail
