#include "terramech/vehicle/vehicle_json.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "terramech/vehicle/provenance.hpp"

namespace terramech {
namespace {

json::Value optional_number(const std::optional<double>& v) {
  return v ? json::Value(*v) : json::Value(nullptr);
}

// The height is null for grousers given by count alone (`unknown` lists `<prefix>.height`).
json::Value grousers_json(const Grousers& g, const Vehicle& v, const std::string& prefix) {
  const auto& unknown = v.provenance.unknown;
  const bool no_height = g.height == 0.0 && std::find(unknown.begin(), unknown.end(),
                                                      prefix + ".height") != unknown.end();
  return json::Object{{"count", g.count},
                      {"height", no_height ? json::Value(nullptr) : json::Value(g.height)}};
}

json::Value motor_json(const std::optional<MotorEnvelope>& m) {
  if (!m) return nullptr;
  return json::Object{{"stall_torque", m->stall_torque},
                      {"max_power", optional_number(m->max_power)},
                      {"no_load_speed", optional_number(m->no_load_speed)}};
}

}  // namespace

const char* steering_word(SteeringKind k) {
  switch (k) {
    case SteeringKind::skid:
      return "skid";
    case SteeringKind::ackermann:
      return "ackermann";
    case SteeringKind::four_wheel:
      return "four-wheel";
  }
  return "skid";
}

const char* suspension_word(Chassis::Suspension s) {
  return s == Chassis::Suspension::rigid ? "rigid" : "rocker-bogie";
}

json::Value vehicle_json(const Vehicle& v) {
  const char* locomotion = v.wheels ? "wheeled" : v.tracks ? "tracked" : "legged";
  auto out = json::object(16);
  out.emplace_back("id", v.id);
  out.emplace_back("name", v.name);
  out.emplace_back("source", v.source);
  out.emplace_back("mass", v.mass);
  out.emplace_back("body", v.body);
  out.emplace_back("gravity", v.gravity);
  out.emplace_back("locomotion", locomotion);
  if (v.wheels) {
    const WheelSet& w = *v.wheels;
    out.emplace_back("wheels",
                     json::Object{{"count", w.count},
                                  {"diameter", w.diameter},
                                  {"width", w.width},
                                  {"driven", w.driven},
                                  {"per_rut", w.per_rut},
                                  {"grousers", grousers_json(w.grousers, v, "wheels.grousers")},
                                  {"motor", motor_json(w.motor)}});
  } else if (v.tracks) {
    const TrackSet& t = *v.tracks;
    out.emplace_back("tracks",
                     json::Object{{"count", t.count},
                                  {"contact_length", t.contact_length},
                                  {"width", t.width},
                                  {"grousers", grousers_json(t.grousers, v, "tracks.grousers")}});
  } else if (v.legs) {
    const LegSet& l = *v.legs;
    out.emplace_back("legs", json::Object{{"count", l.count},
                                          {"in_stance", l.in_stance},
                                          {"foot_diameter", optional_number(l.foot_diameter)},
                                          {"foot_length", optional_number(l.foot_length)},
                                          {"foot_width", optional_number(l.foot_width)},
                                          {"stride", l.stride}});
  }
  const VehicleGeometry& g = v.geometry;
  out.emplace_back("geometry",
                   json::Object{{"wheelbase", optional_number(g.wheelbase)},
                                {"track_width", optional_number(g.track_width)},
                                {"cg_height", optional_number(g.cg_height)},
                                {"ground_clearance", optional_number(g.ground_clearance)},
                                {"length", optional_number(g.length)},
                                {"width", optional_number(g.width)}});
  if (v.steering) {
    out.emplace_back("steering",
                     json::Object{{"type", steering_word(v.steering->kind)},
                                  {"max_steer_angle", optional_number(v.steering->max_steer_angle)},
                                  {"lateral_resistance_coefficient",
                                   optional_number(v.steering->lateral_resistance_coefficient)}});
  } else {
    out.emplace_back("steering", nullptr);
  }
  if (v.chassis) {
    const Chassis& c = *v.chassis;
    json::Array positions;
    for (const auto& xy : c.wheel_positions)
      positions.push_back(json::Array{xy[0], xy[1]});
    out.emplace_back("chassis", json::Object{{"suspension", suspension_word(c.suspension)},
                                             {"wheel_positions", std::move(positions)},
                                             {"rocker_pivot", optional_number(c.rocker_pivot)},
                                             {"bogie_pivot", optional_number(c.bogie_pivot)},
                                             {"assumed", c.assumed}});
  } else {
    out.emplace_back("chassis", nullptr);
  }
  if (v.provenance.given) {
    auto entries = json::object(v.provenance.entries.size());
    for (const ProvenanceEntry& e : v.provenance.entries)
      entries.emplace_back(e.key, json::Object{{provenance_word(e.kind), e.text}});
    out.emplace_back("provenance", json::Value(std::move(entries)));
  } else {
    out.emplace_back("provenance", nullptr);
  }
  out.emplace_back("wheel_test_data",
                   v.wheel_test_data ? json::Value(*v.wheel_test_data) : json::Value(nullptr));
  out.emplace_back("notes", v.notes);
  return json::Value(std::move(out));
}

}  // namespace terramech
