#include <ostream>

#include "terramech/performance/evaluation_document.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/report/report.hpp"
#include "terramech/vehicle/vehicle_json.hpp"

namespace terramech {
namespace {

const char* kind_name(ElementKind k) {
  switch (k) {
    case ElementKind::wheel:
      return "wheel";
    case ElementKind::track:
      return "track";
    case ElementKind::foot:
      return "foot";
  }
  return "wheel";
}

// A figure, or null when the case is immobilised and no figure is meaningful.
json::Value figure(double v, bool meaningless) {
  if (meaningless) return nullptr;
  return v;
}

json::Value element_json(const ElementResult& e, bool immobilised) {
  json::Object o;
  o.reserve(22);
  o.emplace_back("kind", kind_name(e.kind));
  o.emplace_back("axle", e.axle);
  o.emplace_back("rut", e.rut);
  o.emplace_back("label", element_label(e.kind, e.axle, e.rut));
  o.emplace_back("driven", e.driven);
  o.emplace_back("leading", e.leading);
  o.emplace_back("normal_load", e.normal_load);
  o.emplace_back("sinkage", figure(e.sinkage, immobilised));
  if (e.kind == ElementKind::wheel)
    o.emplace_back("entry_angle", figure(e.entry_angle, immobilised));
  o.emplace_back("contact_length", figure(e.contact_length, immobilised));
  o.emplace_back("compaction_resistance", figure(e.compaction_resistance, immobilised));
  o.emplace_back("bulldozing_resistance", figure(e.bulldozing_resistance, immobilised));
  o.emplace_back("gravitational_resistance", e.gravitational_resistance);
  o.emplace_back("other_resistance", e.other_resistance);
  o.emplace_back("max_soil_thrust", figure(e.max_soil_thrust, immobilised));
  o.emplace_back("soil_thrust", figure(e.soil_thrust, immobilised));
  o.emplace_back("drawbar_pull", figure(e.drawbar_pull, immobilised));
  o.emplace_back("required_thrust", figure(e.required_thrust, immobilised || !e.driven));
  o.emplace_back("slip", figure(e.slip, immobilised));
  o.emplace_back("torque", figure(e.torque, immobilised || !e.has_torque));
  o.emplace_back("motor_torque", e.motor_torque ? json::Value(*e.motor_torque) : nullptr);
  o.emplace_back("valid", !e.large_sinkage && !e.immobilised);
  return json::Value(std::move(o));
}

std::string status_of(const VehiclePerformance& p) {
  return std::string(status_name(status(p)));
}

json::Value statuses_of(const VehiclePerformance& p) {
  json::Array out;
  for (const Status s : statuses(p))
    out.emplace_back(std::string(status_name(s)));
  return json::Value(std::move(out));
}

// The vehicle's steering figures (level ground, per soil for skid steering), or null.
json::Value steering_json(const Report& r, const SoilSummary& s) {
  const auto& st = r.vehicle.steering;
  if (!st) return nullptr;
  auto o = json::object(5);
  const bool skid = st->kind == SteeringKind::skid;
  o.emplace_back("type", steering_word(st->kind));
  if (skid) {
    o.emplace_back("lateral_resistance_coefficient", *st->lateral_resistance_coefficient);
    o.emplace_back("skid_steering_margin", s.skid ? json::Value(s.skid->margin) : nullptr);
    o.emplace_back("turning_radius", s.skid && s.skid->turning_radius
                                         ? json::Value(*s.skid->turning_radius)
                                         : nullptr);
    o.emplace_back("note", s.steering_note);
  } else {
    o.emplace_back("max_steer_angle", *st->max_steer_angle);
    o.emplace_back("turning_radius",
                   r.steered_turning_radius ? json::Value(*r.steered_turning_radius) : nullptr);
    o.emplace_back("note", r.steering_note);
  }
  return o;
}

json::Value band_json(const Band& b) {
  auto o = json::object(3);
  const char* names[] = {"p5", "p50", "p95"};
  for (std::size_t k = 0; k < b.q.size(); ++k)
    o.emplace_back(names[k], b.q[k] ? json::Value(*b.q[k]) : nullptr);
  return o;
}

// The bands of case `index` (within its soil) of soil `soil`.
json::Value uncertainty_json(const ReportUncertainty& u, std::size_t soil, std::size_t index) {
  const SoilBands& s = u.soils[soil];
  const CaseBands& c = s.cases[index];
  auto o = json::object(14);
  o.emplace_back("samples", u.request.samples);
  o.emplace_back("seed", u.request.seed);
  o.emplace_back("method", sampling_method_name(u.request.method));
  json::Array params;
  for (const SampledParameter& p : s.parameters) {
    auto e = json::object(7);
    e.emplace_back("key", p.key);
    e.emplace_back("distribution",
                   p.uncertainty.standard_deviation ? "truncated-normal" : "uniform");
    e.emplace_back("nominal", p.nominal);
    e.emplace_back(p.uncertainty.standard_deviation ? "sd" : "plus_minus", p.uncertainty.value);
    e.emplace_back("basis", std::string(uncertainty_basis_word(p.uncertainty.basis)));
    e.emplace_back("lower", p.lower);
    e.emplace_back("upper", p.upper);
    params.push_back(std::move(e));
  }
  o.emplace_back("parameters", std::move(params));
  o.emplace_back("max_slope", band_json(s.max_slope));
  o.emplace_back("max_drawbar_pull_to_weight", band_json(c.drawbar_pull_to_weight));
  o.emplace_back("slip", band_json(c.slip));
  o.emplace_back("torque_per_driven_wheel", band_json(c.torque));
  o.emplace_back("electrical_power", band_json(c.electrical_power));
  o.emplace_back("energy_per_metre", band_json(c.energy_per_metre));
  o.emplace_back("cannot_climb", c.cannot_climb());
  auto shares = json::object(c.status_share.size());
  for (std::size_t k = 0; k < c.status_share.size(); ++k)
    shares.emplace_back(std::string(status_name(static_cast<Status>(k))), c.status_share[k]);
  o.emplace_back("status_shares", std::move(shares));
  return o;
}

json::Value dimensioning_json(const Report& r) {
  const ReportDimensioning& d = *r.dimensioning;
  const auto f = factor_array(d.factors);
  json::Object worst, design, factors;
  for (std::size_t k = 0; k < 5; ++k) {
    const ReportCase& c = r.cases[d.worst_case[k]];
    worst.emplace_back(kDimensioningFigures[k],
                       d.found[k] ? json::Value(json::Object{{"value", d.worst[k]},
                                                             {"soil", r.soils[c.soil].soil.id},
                                                             {"slope", c.slope}})
                                  : nullptr);
    design.emplace_back(kDimensioningFigures[k], d.found[k] ? json::Value(d.design[k]) : nullptr);
    factors.emplace_back(kDimensioningFigures[k], f[k]);
  }
  factors.emplace_back("margin", d.factors.margin);
  json::Array left_out;
  for (const std::size_t i : d.left_out) {
    left_out.emplace_back(
        json::Object{{"soil", r.soils[r.cases[i].soil].soil.id}, {"slope", r.cases[i].slope}});
  }
  return json::Object{{"quantile", d.quantile ? json::Value(*d.quantile) : nullptr},
                      {"worst", std::move(worst)},
                      {"factors", std::move(factors)},
                      {"design", std::move(design)},
                      {"left_out", std::move(left_out)}};
}

json::Value case_json(const Report& r, const ReportCase& c) {
  const VehiclePerformance& p = c.performance;
  const SoilSummary& s = r.soils[c.soil];
  const bool imm = p.immobilised;
  json::Object o;
  o.reserve(16);
  o.emplace_back("vehicle", r.vehicle.id);
  o.emplace_back("soil", s.soil.id);
  o.emplace_back("model", wheel_model_name(effective_model(r.vehicle, r.options)));
  o.emplace_back("slope", c.slope);
  o.emplace_back("weight", p.weight);
  o.emplace_back("gravity", r.vehicle.gravity);
  if (!r.what_if.empty()) {
    json::Object what_if;
    for (const WhatIf& x : r.what_if)
      what_if.emplace_back(x.key, json::Object{{"file", x.file}, {"used", x.used}});
    o.emplace_back("what_if", std::move(what_if));
  }
  // `options` as before the evaluation object (the contract is additive: docs/json.md): the same
  // settings, without the model and the bulldozing.
  json::Object options;
  options.emplace_back("slip", r.options.slip ? json::Value(*r.options.slip) : nullptr);
  options.emplace_back("slip_limit", r.options.slip_limit);
  options.emplace_back("speed", r.options.speed);
  options.emplace_back("efficiency", r.options.efficiency);
  options.emplace_back("multipass", r.options.multipass);
  options.emplace_back("other_resistance_coefficient", r.options.other_resistance_coefficient);
  options.emplace_back("equilibrium", equilibrium_name(r.options.equilibrium));
  o.emplace_back("options", std::move(options));
  o.emplace_back("evaluation", evaluation_json(r.vehicle, r.options));
  json::Array elements;
  for (const auto& e : p.elements)
    elements.push_back(element_json(e, imm));
  o.emplace_back("elements", std::move(elements));
  const PerformanceTotals& t = p.totals;
  json::Object totals;
  totals.emplace_back("compaction_resistance", figure(t.compaction_resistance, imm));
  totals.emplace_back("bulldozing_resistance", figure(t.bulldozing_resistance, imm));
  totals.emplace_back("gravitational_resistance", t.gravitational_resistance);
  totals.emplace_back("other_resistance", t.other_resistance);
  totals.emplace_back("soil_thrust", figure(t.soil_thrust, imm));
  totals.emplace_back("drawbar_pull", figure(t.drawbar_pull, imm));
  totals.emplace_back("drawbar_pull_to_weight", figure(t.drawbar_pull_to_weight, imm));
  totals.emplace_back("max_drawbar_pull", figure(t.max_drawbar_pull, imm));
  totals.emplace_back("max_drawbar_pull_to_weight", figure(t.max_drawbar_pull_to_weight, imm));
  o.emplace_back("totals", std::move(totals));
  const OperatingPoint& op = p.operating_point;
  // Figures exist for a feasible operating point and at a forced slip; power is unbounded (null)
  // with a driven wheel at slip 1.
  const bool no_op = !has_operating_figures(p);
  const bool no_power = no_op || op.power_unbounded;
  json::Value torque = nullptr;
  if (!no_op && op.torque_per_driven_wheel) torque = *op.torque_per_driven_wheel;
  json::Object point;
  point.emplace_back("feasible", op.feasible);
  point.emplace_back("margin", figure(op.margin, op.forced));
  point.emplace_back("forced", op.forced);
  point.emplace_back("slip", figure(op.slip, no_op));
  point.emplace_back("torque_per_driven_wheel", std::move(torque));
  point.emplace_back("mechanical_power", figure(op.mechanical_power, no_power));
  point.emplace_back("electrical_power", figure(op.electrical_power, no_power));
  point.emplace_back("energy_per_metre", figure(op.energy_per_metre, no_power));
  point.emplace_back("power_unbounded", op.power_unbounded);
  point.emplace_back("net_force", figure(op.net_force, !op.forced || imm));
  point.emplace_back("shortfall", figure(op.shortfall, imm || op.forced));
  point.emplace_back("slip_needed", op.slip_needed ? json::Value(*op.slip_needed) : nullptr);
  point.emplace_back("reason", op.reason);
  point.emplace_back("common_slip", figure(op.common_slip, !op.common_slip_feasible));
  point.emplace_back("pushed_together", op.pushed_together);
  point.emplace_back("motor_limited", op.motor_limited);
  o.emplace_back("operating_point", std::move(point));
  o.emplace_back("max_slope", s.max_slope.slope);
  o.emplace_back("max_slope_each_balanced", s.max_slope.each_balanced
                                                ? json::Value(*s.max_slope.each_balanced)
                                                : json::Value(nullptr));
  o.emplace_back("steering", steering_json(r, s));
  if (r.mean_free_path) {
    const auto& m = *r.mean_free_path;
    auto mfp = json::object();
    mfp.emplace_back("rocks", r.rocks.name);
    mfp.emplace_back("mode", r.mfp_mode == MfpMode::seed ? "seed" : "physical");
    mfp.emplace_back("diagonal", m.diagonal);
    mfp.emplace_back("min_diameter", m.min_diameter);
    mfp.emplace_back("rock_height", m.max_rock_height);
    mfp.emplace_back("mean_free_path", m.mfp.mean_free_path);
    mfp.emplace_back("mean_free_path_in_lengths", m.in_lengths);
    o.emplace_back("mean_free_path", std::move(mfp));
  } else {
    o.emplace_back("mean_free_path", nullptr);
  }
  o.emplace_back("valid", p.valid && !imm);
  o.emplace_back("status", status_of(p));
  o.emplace_back("statuses", statuses_of(p));
  json::Array warnings;
  for (const auto& w : p.warnings)
    warnings.emplace_back(w);
  if (!s.max_slope.level_ok) {
    warnings.emplace_back(
        "no operating point on level ground at or below the slip limit: "
        "max_slope is 0");
  } else if (!s.max_slope.bounded) {
    warnings.emplace_back("drawbar pull stays positive up to 80 deg: max_slope is a lower bound");
  }
  o.emplace_back("warnings", std::move(warnings));
  if (r.uncertainty) {
    const auto index = static_cast<std::size_t>(&c - r.cases.data()) % r.slopes;
    o.emplace_back("uncertainty", uncertainty_json(*r.uncertainty, c.soil, index));
  }
  if (r.dimensioning) o.emplace_back("dimensioning", dimensioning_json(r));
  return json::Value(std::move(o));
}

}  // namespace

void write_report_json(const Report& report, std::ostream& out) {
  if (report.cases.size() == 1) {
    out << json::dump(report_json(report));
    return;
  }
  std::string buffer = "[";
  for (std::size_t k = 0; k < report.cases.size(); ++k) {
    buffer += k == 0 ? "\n  " : ",\n  ";
    json::dump_to(buffer, case_json(report, report.cases[k]), 1);
    if (buffer.size() > (1u << 16)) {
      out << buffer;
      buffer.clear();
    }
  }
  buffer += "\n]\n";
  out << buffer;
}

json::Value report_json(const Report& report) {
  if (report.cases.size() == 1) return case_json(report, report.cases.front());
  json::Array all;
  for (const auto& c : report.cases)
    all.push_back(case_json(report, c));
  return json::Value(std::move(all));
}

}  // namespace terramech
