#include "terramech/traverse/dimensioning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

constexpr double kCell = 0.02;  // [m]

// The case's DEM: x along the drive, the rover starting at x = 1 + its half length.
HeightGrid case_dem(const DimensioningCase& c, double length, double width, double step_at,
                    std::size_t& columns) {
  HeightGrid g;
  columns = static_cast<std::size_t>(std::ceil(length / kCell));
  const auto rows = static_cast<std::size_t>(std::ceil(width / kCell));
  g.geometry.columns = columns;
  g.geometry.rows = rows;
  g.geometry.cell_x = g.geometry.cell_y = kCell;
  g.geometry.y_max = static_cast<double>(rows) * kCell;
  g.heights.resize(columns * rows);
  const double mid = 0.5 * g.geometry.y_max;
  for (std::size_t r = 0; r < rows; ++r) {
    const double y = g.geometry.y(r);
    for (std::size_t col = 0; col < columns; ++col) {
      const double x = g.geometry.x(col);
      double z = std::tan(c.slope) * x;
      const bool stepped = c.step == DimensioningCase::Step::two_side ||
                           (c.step == DimensioningCase::Step::one_side && y > mid);
      if (stepped && x > step_at) z += c.step_height;
      g.at(col, r) = z;
    }
  }
  return g;
}

CaseFigures run_case(const Vehicle& v, const Soil& soil, const DimensioningCase& c,
                     const DriveOptions& base) {
  double track = 0.0;
  bool assumed = false;
  const auto positions = wheel_positions(v, track, assumed);
  double front = 0.0, rear = 0.0;
  for (const auto& p : positions) {
    front = std::max(front, p[0]);
    rear = std::min(rear, p[0]);
  }
  const double r = 0.5 * v.wheels->diameter;
  const double start = 1.0 + front + r;
  const double step_at = start + front + r + 1.0;  // 1 m ahead of the front wheels
  const double distance = c.distance > 0.0 ? c.distance
                          : c.step != DimensioningCase::Step::none
                              ? (step_at - start) + (front - rear) + 1.0
                              : 3.0;
  const double length = start + distance + front + 2.0 * r + 1.0;
  const double width = track + v.wheels->width + 2.0;
  std::size_t columns = 0;
  const HeightGrid dem = case_dem(c, length, width, step_at, columns);
  SoilMap map;
  map.geometry = dem.geometry;
  map.cells.assign(dem.geometry.cells(), 0);
  map.soils = {soil.id};
  DriveOptions o = base;
  o.start_x = start;
  o.start_y = 0.5 * dem.geometry.y_max;
  o.heading = 0.0;
  o.distance = distance;
  o.duration.reset();
  o.skid_difference = 0.0;
  const DriveResult d = simulate_drive(v, dem, map, {soil}, o);
  CaseFigures f;
  f.test = c;
  f.status = d.status;
  f.reason = d.reason;
  std::vector<double> torque_sum(d.max_torque.size(), 0.0);
  for (const DriveStep& st : d.steps) {
    for (std::size_t k = 0; k < st.wheels.size(); ++k)
      torque_sum[k] += st.wheels[k].torque;
  }
  for (std::size_t k = 0; k < torque_sum.size(); ++k) {
    f.max_torque = std::max(f.max_torque, d.max_torque[k]);
    if (!d.steps.empty()) {
      f.mean_torque = std::max(f.mean_torque, torque_sum[k] / static_cast<double>(d.steps.size()));
    }
  }
  f.mean_power = d.mean_power;
  f.specific_energy = d.distance > 0.0 ? d.energy / d.distance : 0.0;
  f.slip = d.mean_slip;
  return f;
}

DimensioningCase read_case(detail::Fields f) {
  DimensioningCase c;
  c.name = f.string("name");
  if (const auto s = f.optional_quantity("slope", QuantityKind::angle)) {
    f.require(*s >= 0.0 && *s < 60.0 * units::kRadiansPerDegree, "slope",
              "an uphill angle in [0, 60) deg",
              format_number(*s / units::kRadiansPerDegree) + " deg");
    c.slope = *s;
  }
  if (f.has("step")) {
    const std::string step = f.string("step");
    f.require(step == "two-side" || step == "one-side", "step", "two-side or one-side",
              "\"" + step + "\"");
    c.step =
        step == "two-side" ? DimensioningCase::Step::two_side : DimensioningCase::Step::one_side;
    c.step_height = f.quantity("step_height", QuantityKind::length);
    f.require(c.step_height > 0.0 && c.step_height < 10.0, "step_height", "a height in (0, 10) m",
              format_number(c.step_height) + " m");
    f.require(c.slope == 0.0, "slope", "0 with a step",
              format_number(c.slope / units::kRadiansPerDegree) + " deg");
  }
  if (const auto d = f.optional_quantity("distance", QuantityKind::length)) {
    f.require(*d > 0.0 && *d <= 1000.0, "distance", "a length in (0, 1000] m",
              format_number(*d) + " m");
    c.distance = *d;
  }
  f.finish();
  return c;
}

}  // namespace

std::vector<DimensioningCase> rpat_cases(const Vehicle& v) {
  const double h = v.wheels ? 0.3 * v.wheels->diameter : 0.0;
  using Step = DimensioningCase::Step;
  return {{"level", 0.0, Step::none, 0.0, 0.0},
          {"slope 15 deg", 15.0 * units::kRadiansPerDegree, Step::none, 0.0, 0.0},
          {"slope 21 deg", 21.0 * units::kRadiansPerDegree, Step::none, 0.0, 0.0},
          {"two-side step", 0.0, Step::two_side, h, 0.0},
          {"one-side step", 0.0, Step::one_side, h, 0.0}};
}

void read_dimensioning_cases(const std::filesystem::path& path,
                             std::vector<DimensioningCase>& cases, DimensioningFactors& factors) {
  detail::Fields f(detail::load_yaml_file(path), path.string(), "");
  cases.clear();
  const YAML::Node list = f.node("cases");
  if (!list.IsSequence() || list.size() == 0) {
    f.fail("cases", "must be a non-empty list of cases, got " + detail::given(list));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    cases.push_back(
        read_case(detail::Fields(list[i], path.string(), "cases[" + std::to_string(i) + "]")));
  }
  if (auto fs = f.optional_section("factors")) {
    const auto read = [&](const char* key, double& v) {
      if (const auto x = fs->optional_quantity(key, QuantityKind::dimensionless)) {
        fs->require(*x >= 0.0 && *x <= 10.0, key, "a fraction in [0, 10] (or 0 % to 1000 %)",
                    format_number(*x));
        v = *x;
      }
    };
    read("max_torque", factors.max_torque);
    read("mean_torque", factors.mean_torque);
    read("mean_power", factors.mean_power);
    read("specific_energy", factors.specific_energy);
    read("slip", factors.slip);
    read("margin", factors.margin);
    fs->finish();
  }
  f.finish();
}

Dimensioning dimension(const Vehicle& v, const Soil& soil,
                       const std::vector<DimensioningCase>& cases,
                       const DimensioningFactors& factors, const DriveOptions& options) {
  if (cases.empty()) throw InputError("dimension: no test cases");
  Dimensioning d;
  d.factors = factors;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CaseFigures c;
    try {
      c = run_case(v, soil, cases[i], options);
    } catch (const InputError& e) {
      // The drive's messages name the drive; here the drive is the dimensioning's.
      const std::string_view what = e.what();
      if (what.starts_with("drive: ")) {
        throw InputError("dimension: " + std::string(what.substr(7)));
      }
      throw;
    }
    const bool arrived = c.status == DriveStatus::arrived;
    d.all_arrived = d.all_arrived && arrived;
    if (arrived) {
      const std::array<double, 5> x{c.max_torque, c.mean_torque, c.mean_power, c.specific_energy,
                                    c.slip};
      for (std::size_t k = 0; k < 5; ++k) {
        if (x[k] > d.worst[k]) {
          d.worst[k] = x[k];
          d.worst_case[k] = i;
        }
      }
    }
    d.cases.push_back(std::move(c));
  }
  d.design = design_values(d.worst, factors);
  return d;
}

std::array<double, 5> factor_array(const DimensioningFactors& f) {
  return {f.max_torque, f.mean_torque, f.mean_power, f.specific_energy, f.slip};
}

std::array<double, 5> design_values(const std::array<double, 5>& worst,
                                    const DimensioningFactors& f) {
  const std::array<double, 5> factor = factor_array(f);
  std::array<double, 5> out{};
  for (std::size_t k = 0; k < 5; ++k)
    out[k] = worst[k] * (1.0 + factor[k] + f.margin);
  return out;
}

}  // namespace terramech
