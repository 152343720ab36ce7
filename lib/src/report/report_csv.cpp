#include <cstdio>
#include <numbers>
#include <sstream>

#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/report/report.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

std::string cell(double v, bool ok = true) {
  if (!ok) return "";
  return round_trip_number(v);
}

std::string element_name(const ElementResult& e) {
  return element_label(e.kind, e.axle, e.rut);
}

// The vehicle's figure columns, all empty on an element's row.
constexpr int kVehicleColumns = 17;

}  // namespace

std::string report_csv(const Report& r) {
  std::ostringstream o;
  std::string soils;
  for (const auto& s : r.soils)
    soils += (soils.empty() ? "" : ", ") + s.soil.id;
  o << csv_context({"terramech report: " + r.vehicle.id + " (" + r.vehicle.name + ")",
                    "soils: " + soils, "evaluation: " + evaluation_line(r.vehicle, r.options)});
  o << "vehicle,soil,slope_deg,weight_N,status,compaction_resistance_N,bulldozing_resistance_N,"
       "gravitational_resistance_N,other_resistance_N,soil_thrust_N,drawbar_pull_N,"
       "drawbar_pull_to_weight,max_drawbar_pull_to_weight,feasible,slip,"
       "torque_per_driven_wheel_N_m,mechanical_power_W,electrical_power_W,energy_per_metre_J_m,"
       "shortfall_N,max_slope_deg,valid,row,driven,normal_load_N,sinkage_m,"
       "element_compaction_resistance_N,element_bulldozing_resistance_N,max_soil_thrust_N,"
       "element_soil_thrust_N,element_slip,element_torque_N_m\n";
  for (const auto& c : r.cases) {
    const auto& p = c.performance;
    const auto& t = p.totals;
    const auto& op = p.operating_point;
    const bool ok = !p.immobilised;
    const bool f = has_operating_figures(p);
    const bool power = f && !op.power_unbounded;
    const std::string status(status_name(terramech::status(p)));
    o << r.vehicle.id << ',' << r.soils[c.soil].soil.id << ','
      << cell(c.slope / units::kRadiansPerDegree) << ',' << cell(p.weight) << ',' << status << ','
      << cell(t.compaction_resistance, ok) << ',' << cell(t.bulldozing_resistance, ok) << ','
      << cell(t.gravitational_resistance) << ',' << cell(t.other_resistance) << ','
      << cell(t.soil_thrust, ok) << ',' << cell(t.drawbar_pull, ok) << ','
      << cell(t.drawbar_pull_to_weight, ok) << ',' << cell(t.max_drawbar_pull_to_weight, ok) << ','
      << (op.feasible ? "true" : "false") << ',' << cell(op.slip, f) << ','
      << cell(op.torque_per_driven_wheel.value_or(0), f && op.torque_per_driven_wheel) << ','
      << cell(op.mechanical_power, power) << ',' << cell(op.electrical_power, power) << ','
      << cell(op.energy_per_metre, power) << ',' << cell(op.shortfall, ok && !op.forced) << ','
      << cell(r.soils[c.soil].max_slope.slope / units::kRadiansPerDegree) << ','
      << (p.valid ? "true" : "false") << ",vehicle" << std::string(9, ',') << '\n';
    // Each element's row at this case: the case's first five columns, then its own.
    for (const auto& e : p.elements) {
      o << r.vehicle.id << ',' << r.soils[c.soil].soil.id << ','
        << cell(c.slope / units::kRadiansPerDegree) << ',' << cell(p.weight) << ',' << status
        << std::string(kVehicleColumns + 1, ',') << element_name(e) << ','
        << (e.driven ? "true" : "false") << ',' << cell(e.normal_load) << ',' << cell(e.sinkage, ok)
        << ',' << cell(e.compaction_resistance, ok) << ',' << cell(e.bulldozing_resistance, ok)
        << ',' << cell(e.max_soil_thrust, ok) << ',' << cell(e.soil_thrust, ok) << ','
        << cell(e.slip, ok) << ',' << cell(e.torque, ok && e.has_torque) << '\n';
    }
  }
  return o.str();
}

}  // namespace terramech
