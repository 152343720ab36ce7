#include "terramech/route/cost_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "../traverse/side_slip.hpp"
#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/terrainability.hpp"

namespace terramech {
namespace {

constexpr double kSteepest = 80.0 * std::numbers::pi / 180.0;  // max_climbable_slope's bound

// The resistance the ground and the rest oppose to motion, R = R_c + R_b + R_other [N].
double motion_resistance(const PerformanceTotals& t) {
  return t.compaction_resistance + t.bulldozing_resistance + t.other_resistance;
}

// The driven elements' largest soil thrust [N], which also bounds their braking force.
double largest_thrust(const VehiclePerformance& perf) {
  double h = 0.0;
  for (const ElementResult& e : perf.elements)
    if (e.driven && e.on_ground) h += e.max_soil_thrust;
  return h;
}

}  // namespace

const char* route_cost_name(RouteCost cost) {
  switch (cost) {
    case RouteCost::time:
      return "time";
    case RouteCost::distance:
      return "distance";
    case RouteCost::energy:
      break;
  }
  return "energy";
}

const char* no_go_word(NoGo verdict) {
  switch (verdict) {
    case NoGo::go:
      return "heading";
    case NoGo::too_steep_up:
      return "too steep";
    case NoGo::too_steep_down:
      return "too steep downhill";
    case NoGo::roll:
      return "side slope";
    case NoGo::rock:
      return "rock";
    case NoGo::nodata:
      return "nodata";
    case NoGo::soil:
      return "soil";
  }
  return "no route";
}

const char* no_go_reason(NoGo verdict) {
  switch (verdict) {
    case NoGo::go:
      return "go";
    case NoGo::too_steep_up:
      return "pitch above the maximum climbable slope";
    case NoGo::too_steep_down:
      return "descent steeper than braking holds or the tip-over angle";
    case NoGo::roll:
      return "roll above the lateral tip-over angle or what the wheels' lateral force holds";
    case NoGo::rock:
      return "a rock taller than the negotiable height";
    case NoGo::nodata:
      return "no height in the DEM";
    case NoGo::soil:
      return "no operating point on the soil";
  }
  return "go";
}

SlopeAttitude attitude_on_slope(double alpha, double psi) {
  return {std::atan(std::tan(alpha) * std::cos(psi)),
          std::asin(std::clamp(std::sin(alpha) * std::sin(psi), -1.0, 1.0))};
}

double CostTable::roll_limit_tan(double tan_pitch) const {
  return roll_limit_tan(tan_pitch, std::tan(max_roll));
}

NoGo CostTable::verdict(double pitch, double roll) const {
  if (!level_ok) return NoGo::soil;
  if (std::abs(std::tan(roll)) > roll_limit_tan(std::tan(pitch))) return NoGo::roll;
  if (pitch > max_pitch) return NoGo::too_steep_up;
  if (-pitch > max_descent) return NoGo::too_steep_down;
  return NoGo::go;
}

double CostTable::energy_per_metre(double pitch) const {
  return energy_at_tan(std::tan(pitch));
}

double CostTable::min_cost_per_metre(RouteCost cost) const {
  if (cost != RouteCost::energy) return cost_per_metre(cost, 0.0);
  double m = std::numeric_limits<double>::infinity();
  for (const double e : up_energy)
    m = std::min(m, e);
  for (const double e : down_energy)
    m = std::min(m, e);
  return std::isfinite(m) ? m : 0.0;
}

CostTable cost_table(const Vehicle& vehicle, const Soil& soil, const CostTableOptions& o) {
  if (o.pitches < 2 || o.pitches > 100000) {
    throw InputError("cost table: pitches must be 2 to 100000, got " + std::to_string(o.pitches));
  }
  if (!(o.max_roll >= 0.0 && o.max_roll <= 0.5 * std::numbers::pi)) {
    throw InputError("cost table: max_roll must be 0 to 90 deg");
  }
  CostTable t;
  t.soil = soil.id;
  t.speed = o.performance.speed;
  const std::optional<double> lateral = lateral_tip_over_angle(vehicle);
  t.max_roll = o.max_roll > 0.0 ? o.max_roll : lateral ? *lateral : 0.5 * std::numbers::pi;
  const SoilModel model = make_soil_model(soil, vehicle.gravity);
  PerformanceOptions p = o.performance;
  p.slope = 0.0;
  validate(p);
  const VehiclePerformance level = evaluate_vehicle(vehicle, model, p);
  const MaxSlope max = max_climbable_slope(vehicle, model, p);
  t.level_ok = max.level_ok && level.operating_point.feasible;
  if (!t.level_ok) {
    t.reason = level.operating_point.reason.empty() ? "no operating point on level ground"
                                                    : level.operating_point.reason;
    return t;
  }
  t.max_pitch = max.slope;
  const auto n = static_cast<std::size_t>(o.pitches);
  // Uphill: the report's operating point at each node, the last just inside the maximum (as
  // terrain traversability tabulates it).
  const double up_top = std::tan(t.max_pitch * (1.0 - 1e-9));
  std::vector<double> up_slips;  // the operating point's slip at each uphill node
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = up_top * static_cast<double>(k) / static_cast<double>(n - 1);
    p.slope = std::atan(tk);
    const VehiclePerformance perf = k == 0 ? level : evaluate_vehicle(vehicle, model, p);
    if (!perf.operating_point.feasible || perf.operating_point.power_unbounded) break;
    t.up_tan.push_back(tk);
    t.up_energy.push_back(perf.operating_point.energy_per_metre);
    up_slips.push_back(perf.operating_point.slip);
  }
  if (t.up_tan.size() < n) {
    // Cannot happen below the maximum slope; keep what is feasible.
    t.max_pitch = t.up_tan.size() > 1 ? std::atan(t.up_tan.back()) : 0.0;
    if (t.up_tan.size() < 2) {
      t.up_tan = {0.0, 1e-12};
      t.up_energy = {level.operating_point.energy_per_metre,
                     level.operating_point.energy_per_metre};
    }
  }
  // Across a slope: the traverse's side hold (docs/traverse.md, "Side slopes"). The lateral
  // load W cos(pitch) sin(roll) against the wheels' lateral forces c W cos(pitch) cos(roll) at
  // the best tabulated slip angle: the rover holds while tan(roll) <= c, c the coefficient at
  // the node's slip (the level node's at pitch 0; slip 0 downhill, where the wheels brake). Unless
  // a roll limit is given.
  if (vehicle.wheels && o.max_roll == 0.0) {
    detail::SideSlip side(vehicle, {soil});
    const auto hold = [&](double slip) {
      double best = 0.0;
      for (const double beta : detail::SideSlip::angles())
        best = std::max(best, side.coefficient(0, std::max(0.0, slip), beta));
      return best;
    };
    for (const double slip : up_slips)
      t.up_side_tan.push_back(hold(slip));
    t.up_side_tan.resize(t.up_tan.size(), t.up_side_tan.empty() ? hold(0.0) : t.up_side_tan.back());
    t.down_side_tan = hold(0.0);
  }
  // Downhill: where braking holds (braking force W sin(theta) - R within the driven elements'
  // largest thrust), up to the longitudinal tip-over angle.
  const double e0 = level.operating_point.energy_per_metre;
  const double r0 = motion_resistance(level.totals);
  const auto holds = [&](double slope) {
    p.slope = slope;
    const VehiclePerformance perf = evaluate_vehicle(vehicle, model, p);
    if (perf.tipped || perf.immobilised) return false;
    const double braking = perf.totals.gravitational_resistance - motion_resistance(perf.totals);
    return braking <= largest_thrust(perf);
  };
  const std::optional<double> longitudinal = longitudinal_tip_over_angle(vehicle);
  double hi = longitudinal ? std::min(*longitudinal, kSteepest) : kSteepest;
  if (!holds(hi)) {
    double lo = 0.0;
    for (int k = 0; k < 50 && hi - lo > 1e-9; ++k) {
      const double mid = 0.5 * (lo + hi);
      (holds(mid) ? lo : hi) = mid;
    }
    hi = lo;
  }
  t.max_descent = hi;
  const double down_top = std::tan(t.max_descent * (1.0 - 1e-9));
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = down_top * static_cast<double>(k) / static_cast<double>(n - 1);
    double e = e0;
    if (k > 0) {
      p.slope = std::atan(tk);
      const VehiclePerformance perf = evaluate_vehicle(vehicle, model, p);
      const double net = motion_resistance(perf.totals) - perf.totals.gravitational_resistance;
      e = net >= 0.0 ? (r0 > 0.0 ? e0 * net / r0 : 0.0) : -net;
    }
    t.down_tan.push_back(tk);
    t.down_energy.push_back(std::isfinite(e) ? std::max(0.0, e) : 0.0);
  }
  if (t.max_descent <= 0.0) {
    t.down_tan = {0.0, 1e-12};
    t.down_energy = {e0, e0};
  }
  return t;
}

}  // namespace terramech
