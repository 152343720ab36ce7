#include "terramech/synthesis/study.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/performance/maneuverability.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/report/uncertainty.hpp"
#include "terramech/rocks/rock_site.hpp"
#include "vehicle_sections.hpp"
#include "yaml_fields.hpp"

namespace terramech {
namespace {

using detail::Fields;

QuantityKind field_kind(const std::string& field) {
  if (field == "wheels.count") return QuantityKind::dimensionless;
  return QuantityKind::length;
}

QuantityKind metric_kind(const std::string& metric) {
  if (metric == "lateral_tip_over_angle" || metric == "longitudinal_tip_over_angle") {
    return QuantityKind::angle;
  }
  if (metric == "sinkage" || metric == "mean_free_path" || metric == "step_climbing_height" ||
      metric == "ground_clearance" || metric == "turning_radius") {
    return QuantityKind::length;
  }
  if (metric == "torque_per_driven_wheel") return QuantityKind::torque;
  if (metric == "mechanical_power") return QuantityKind::power;
  if (metric == "energy_per_metre") return QuantityKind::energy_per_length;
  if (metric == "max_slope") return QuantityKind::angle;
  if (metric == "drawbar_pull_to_weight" || metric == "skid_steering_margin" ||
      metric == "sinkage_to_diameter") {
    return QuantityKind::dimensionless;
  }
  if (metric == "footprint_area") return QuantityKind::area;
  if (metric == "wheel_volume") return QuantityKind::volume;
  return QuantityKind::force;
}

}  // namespace

const std::map<std::string, std::string>& design_metrics() {
  static const std::map<std::string, std::string> metrics = {
      {"sinkage", "m"},
      {"compaction_resistance", "N"},
      {"bulldozing_resistance", "N"},
      {"drawbar_pull", "N"},
      {"drawbar_pull_to_weight", "-"},
      {"torque_per_driven_wheel", "N m"},
      {"mechanical_power", "W"},
      {"energy_per_metre", "J/m"},
      {"max_slope", "rad"},
      {"mean_free_path", "m"},
      {"wheel_volume", "m^3"},
      {"footprint_area", "m^2"},
      {"sinkage_to_diameter", "-"},
      {"skid_steering_margin", "-"},
      {"turning_radius", "m"},
      {"step_climbing_height", "m"},
      {"ground_clearance", "m"},
      {"lateral_tip_over_angle", "rad"},
      {"longitudinal_tip_over_angle", "rad"}};
  return metrics;
}

namespace {

void set_wheel_count(Vehicle& v, double value) {
  const int count = static_cast<int>(std::lround(value));
  const bool all_driven = v.wheels->driven == v.wheels->count;
  const int ruts = std::max(1, v.wheels->count / v.wheels->per_rut);
  v.wheels->count = count;
  // Keep the number of ruts: the extra wheels run in line.
  v.wheels->per_rut = std::max(1, count / ruts);
  if (count % v.wheels->per_rut != 0) v.wheels->per_rut = 1;
  if (all_driven || v.wheels->driven > count) v.wheels->driven = count;
}

void set_grouser_height(Vehicle& v, double value) {
  v.wheels->grousers.height = value;
  if (value > 0.0 && v.wheels->grousers.count == 0) v.wheels->grousers.count = 16;
}

// Every design field: its name, the part of the vehicle it needs, how to set and read it.
struct FieldAccess {
  const char* name;
  bool (*present)(const Vehicle&);
  void (*set)(Vehicle&, double);
  double (*get)(const Vehicle&);
};

bool has_wheels(const Vehicle& v) {
  return v.wheels.has_value();
}
bool has_tracks(const Vehicle& v) {
  return v.tracks.has_value();
}
bool has_legs(const Vehicle& v) {
  return v.legs.has_value();
}
bool has_round_foot(const Vehicle& v) {
  return v.legs && v.legs->foot_diameter;
}
bool has_rectangular_foot(const Vehicle& v) {
  return v.legs && v.legs->foot_length;
}
bool always(const Vehicle&) {
  return true;
}

const std::array<FieldAccess, 13> kFields = {{
    {"wheels.diameter", has_wheels, [](Vehicle& v, double x) { v.wheels->diameter = x; },
     [](const Vehicle& v) { return v.wheels->diameter; }},
    {"wheels.width", has_wheels, [](Vehicle& v, double x) { v.wheels->width = x; },
     [](const Vehicle& v) { return v.wheels->width; }},
    {"wheels.count", has_wheels, set_wheel_count,
     [](const Vehicle& v) { return static_cast<double>(v.wheels->count); }},
    {"wheels.grousers.height", has_wheels, set_grouser_height,
     [](const Vehicle& v) { return v.wheels->grousers.height; }},
    {"tracks.contact_length", has_tracks,
     [](Vehicle& v, double x) { v.tracks->contact_length = x; },
     [](const Vehicle& v) { return v.tracks->contact_length; }},
    {"tracks.width", has_tracks, [](Vehicle& v, double x) { v.tracks->width = x; },
     [](const Vehicle& v) { return v.tracks->width; }},
    {"geometry.wheelbase", always, [](Vehicle& v, double x) { v.geometry.wheelbase = x; },
     [](const Vehicle& v) { return v.geometry.wheelbase.value_or(0.0); }},
    {"geometry.track_width", always, [](Vehicle& v, double x) { v.geometry.track_width = x; },
     [](const Vehicle& v) { return v.geometry.track_width.value_or(0.0); }},
    {"geometry.ground_clearance", always,
     [](Vehicle& v, double x) { v.geometry.ground_clearance = x; },
     [](const Vehicle& v) { return v.geometry.ground_clearance.value_or(0.0); }},
    {"legs.foot.diameter", has_round_foot, [](Vehicle& v, double x) { v.legs->foot_diameter = x; },
     [](const Vehicle& v) { return v.legs->foot_diameter.value_or(0.0); }},
    {"legs.foot.length", has_rectangular_foot,
     [](Vehicle& v, double x) { v.legs->foot_length = x; },
     [](const Vehicle& v) { return v.legs->foot_length.value_or(0.0); }},
    {"legs.foot.width", has_rectangular_foot, [](Vehicle& v, double x) { v.legs->foot_width = x; },
     [](const Vehicle& v) { return v.legs->foot_width.value_or(0.0); }},
    {"legs.stride", has_legs, [](Vehicle& v, double x) { v.legs->stride = x; },
     [](const Vehicle& v) { return v.legs->stride; }},
}};

}  // namespace

const std::vector<std::string>& design_fields() {
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> names;
    for (const auto& f : kFields)
      names.emplace_back(f.name);
    return names;
  }();
  return fields;
}

DesignField design_field_ref(const std::string& field) {
  for (std::size_t k = 0; k < kFields.size(); ++k) {
    if (field == kFields[k].name) return DesignField{k};
  }
  throw InputError("unknown design variable \"" + field + "\"");
}

void set_design_field(Vehicle& v, DesignField field, double value) {
  const FieldAccess& f = kFields.at(field.index);
  if (!f.present(v)) {
    throw InputError("variable " + std::string(f.name) + ": vehicle \"" + v.id +
                     "\" has no such part");
  }
  f.set(v, value);
}

void set_design_field(Vehicle& v, const std::string& field, double value) {
  set_design_field(v, design_field_ref(field), value);
}

double design_field(const Vehicle& v, const std::string& field) {
  const FieldAccess& f = kFields.at(design_field_ref(field).index);
  return f.present(v) ? f.get(v) : 0.0;
}

MetricValue evaluate_metric(const Study& study, const Vehicle& v, const std::string& metric,
                            bool worst_is_max) {
  MetricValue worst;
  worst.value = worst_is_max ? -1e300 : 1e300;
  auto take = [&](double value, const std::string& soil, double slope) {
    if (worst_is_max ? value > worst.value : value < worst.value) worst = {value, soil, slope};
  };
  if (metric == "wheel_volume") {
    if (!v.wheels) throw InputError("wheel_volume needs a wheeled vehicle");
    const double vol = v.wheels->count * std::numbers::pi * v.wheels->diameter *
                       v.wheels->diameter * v.wheels->width / 4.0;
    return {vol, "", 0.0};
  }
  if (metric == "step_climbing_height") {
    if (!v.wheels) throw InputError("step_climbing_height needs a wheeled vehicle");
    return {step_climbing_height(0.5 * v.wheels->diameter, 0.7, 0.7 * (v.wheels->per_rut - 1)), "",
            0.0};
  }
  if (metric == "ground_clearance" || metric == "lateral_tip_over_angle" ||
      metric == "longitudinal_tip_over_angle") {
    const std::optional<double> value = metric == "ground_clearance" ? v.geometry.ground_clearance
                                        : metric == "lateral_tip_over_angle"
                                            ? lateral_tip_over_angle(v)
                                            : longitudinal_tip_over_angle(v);
    if (!value) {
      throw InputError(metric +
                       " needs the vehicle's geometry (ground_clearance, or track_width "
                       "or wheelbase with cg_height)");
    }
    return {*value, "", 0.0};
  }
  if (metric == "mean_free_path") {
    const auto m = vehicle_mean_free_path(v, parse_rock_site("vl2"), MfpMode::physical);
    if (!m) throw InputError("mean_free_path needs geometry.length and geometry.width");
    return {m->mfp.mean_free_path, "", 0.0};
  }
  if ((metric == "turning_radius" || metric == "skid_steering_margin") && !v.steering) {
    throw InputError(metric +
                     " needs a steering section in the vehicle file or the study (type "
                     "skid, ackermann or four-wheel)");
  }
  if (metric == "turning_radius" && v.steering && v.steering->kind != SteeringKind::skid) {
    return {steered_turning_radius(v), "", 0.0};
  }
  const double penalty = worst_is_max ? kDesignPenalty : -kDesignPenalty;
  // The worst value over the slopes on one soil.
  const auto on_soil = [&](const Soil& soil) {
    MetricValue w;
    w.value = worst_is_max ? -1e300 : 1e300;
    w.soil = soil.id;
    auto take_here = [&](double value, double slope) {
      if (worst_is_max ? value > w.value : value < w.value) {
        w.value = value;
        w.slope = slope;
      }
    };
    const SoilModel model = make_soil_model(soil, v.gravity);
    if (metric == "skid_steering_margin" || metric == "turning_radius") {
      // Steering on level ground, every driven element at the slip limit.
      PerformanceOptions o = study.options;
      o.slope = 0.0;
      const VehiclePerformance level = evaluate_vehicle(v, model, o);
      if (level.immobilised) {
        take_here(penalty, 0.0);
        return w;
      }
      const SkidSteering s = skid_steering(v, level);
      if (metric == "skid_steering_margin") {
        take_here(s.margin, 0.0);
      } else {
        take_here(s.turning_radius ? *s.turning_radius : penalty, 0.0);
      }
      return w;
    }
    if (metric == "max_slope") {
      take_here(max_climbable_slope(v, model, study.options).slope, 0.0);
      return w;
    }
    for (const double slope : study.slopes) {
      PerformanceOptions o = study.options;
      o.slope = slope;
      const VehiclePerformance p = evaluate_vehicle(v, model, o);
      const auto& op = p.operating_point;
      double value = 0.0;
      if (p.immobilised) {
        value = penalty;
      } else if (metric == "sinkage_to_diameter") {
        for (const auto& e : p.elements) {
          if (e.kind == ElementKind::wheel) value = std::max(value, e.sinkage / v.wheels->diameter);
        }
      } else if (metric == "footprint_area") {
        for (const auto& e : p.elements)
          value += footprint_area(v, e);
      } else if (metric == "sinkage") {
        for (const auto& e : p.elements)
          value = std::max(value, e.sinkage);
      } else if (metric == "compaction_resistance") {
        value = p.totals.compaction_resistance;
      } else if (metric == "bulldozing_resistance") {
        value = p.totals.bulldozing_resistance;
      } else if (metric == "drawbar_pull") {
        value = p.totals.max_drawbar_pull;
      } else if (metric == "drawbar_pull_to_weight") {
        value = p.totals.max_drawbar_pull_to_weight;
      } else if (!op.feasible) {
        value = penalty + (worst_is_max ? op.shortfall : -op.shortfall);
      } else if (metric == "torque_per_driven_wheel") {
        value = op.torque_per_driven_wheel.value_or(0.0);
      } else if (metric == "mechanical_power") {
        value = op.mechanical_power;
      } else if (metric == "energy_per_metre") {
        value = op.energy_per_metre;
      } else {
        throw InputError("unknown metric \"" + metric + "\"");
      }
      take_here(value, slope);
    }
    return w;
  };
  for (std::size_t i = 0; i < study.soils.size(); ++i) {
    MetricValue m;
    if (study.uncertainty) {
      // The value at the quantile on the bad side over the soil's samples (type 7).
      std::vector<MetricValue> samples;
      for (const Soil& sample : study.uncertainty->soils[i])
        samples.push_back(on_soil(sample));
      std::sort(samples.begin(), samples.end(),
                [](const MetricValue& a, const MetricValue& b) { return a.value < b.value; });
      std::vector<double> sorted;
      for (const auto& x : samples)
        sorted.push_back(x.value);
      const double q =
          worst_is_max ? study.uncertainty->quantile : 1.0 - study.uncertainty->quantile;
      m.value = quantile_type7(sorted, q);
      m.soil = study.soils[i].id;
      m.slope =
          samples[static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1))].slope;
    } else {
      m = on_soil(study.soils[i]);
    }
    take(m.value, m.soil, m.slope);
  }
  return worst;
}

Study load_study_file(
    const std::filesystem::path& path,
    const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
        find_vehicle,
    const std::function<Soil(const std::string&)>& find_soil) {
  const YAML::Node root = detail::load_yaml_file(path);
  const std::string origin = path.string();
  Fields f(root, origin, "");
  Study s;
  s.id = f.string("id");
  try {
    auto [vehicle, file] = find_vehicle(f.string("vehicle"));
    s.vehicle = vehicle;
    s.vehicle_file = file;
  } catch (const InputError& e) {
    f.fail("vehicle", e.what());
  }
  const YAML::Node soils = f.node("soils");
  if (!soils.IsSequence() || soils.size() == 0) f.fail("soils", "must be a list of soil ids");
  for (const auto& item : soils) {
    try {
      s.soils.push_back(find_soil(item.Scalar()));
    } catch (const InputError& e) {
      f.fail("soils", e.what());
    }
  }
  if (f.has("slopes")) {
    const YAML::Node slopes = f.node("slopes");
    if (!slopes.IsSequence() || slopes.size() == 0) f.fail("slopes", "must be a list of angles");
    s.slopes.clear();
    for (const auto& item : slopes) {
      double a = 0.0;
      try {
        a = parse_quantity(item.Scalar(), QuantityKind::angle, BareNumber::rejected);
      } catch (const InputError& e) {
        f.fail("slopes", e.what());
      }
      f.require(a >= 0.0 && a < 80.0 * std::numbers::pi / 180.0, "slopes", "in [0, 80) deg",
                format_number(a * 180.0 / std::numbers::pi) + " deg");
      s.slopes.push_back(a);
    }
  } else {
    (void)f.node("slopes");
  }
  std::optional<std::string> test_data;  // the file of a test-data model
  if (auto model = f.optional_string("model")) {
    f.require(*model == "bekker" || *model == "wong-reece" ||
                  (model->starts_with("test-data:") && model->size() > 10),
              "model", "bekker, wong-reece or test-data:FILE.csv", "\"" + *model + "\"");
    if (model->starts_with("test-data:")) {
      const std::filesystem::path file(model->substr(10));
      test_data = (file.is_absolute() ? file : path.parent_path() / file).string();
    } else {
      s.options.model = *model == "wong-reece" ? WheelModel::wong_reece : WheelModel::bekker;
    }
  } else if (s.vehicle.wheel_test_data) {
    test_data = s.vehicle.wheel_test_data;
  }
  if (test_data) {
    s.options.model = WheelModel::test_data;
    try {
      s.options.test_data = load_test_data_wheel(*test_data);
      if (s.vehicle.wheels)
        check_test_data_geometry(*s.options.test_data, *s.vehicle.wheels, s.vehicle.id);
    } catch (const InputError& e) {
      f.fail("model", e.what());
    }
  }
  if (auto mp = f.optional_string("multipass")) {
    f.require(*mp == "true" || *mp == "false", "multipass", "true or false", "\"" + *mp + "\"");
    s.options.multipass = *mp == "true";
  }
  if (auto limit = f.optional_quantity("slip_limit", QuantityKind::dimensionless)) {
    f.require(*limit > 0.0 && *limit < 1.0, "slip_limit", "in (0, 1)", format_number(*limit));
    s.options.slip_limit = *limit;
  }
  Fields vars = f.section("variables");
  for (auto it = root["variables"].begin(); it != root["variables"].end(); ++it) {
    const std::string field = it->first.Scalar();
    const auto& fields = design_fields();
    if (std::find(fields.begin(), fields.end(), field) == fields.end()) {
      const std::string close = detail::nearest(field, fields);
      vars.fail(field, "not a design variable" +
                           (close.empty() ? " (allowed: wheels.diameter, wheels.width, ...)"
                                          : "; did you mean \"" + close + "\"?"));
    }
    Fields bounds = vars.section(field);
    DesignVariable v;
    v.field = field;
    v.integer = field == "wheels.count";
    v.min = bounds.quantity("min", field_kind(field));
    v.max = bounds.quantity("max", field_kind(field));
    bounds.require(v.max > v.min, "max", "above min (" + format_number(v.min) + ")",
                   format_number(v.max));
    bounds.require(v.min > 0.0 || field == "wheels.grousers.height", "min", "positive",
                   format_number(v.min));
    bounds.finish();
    s.variables.push_back(v);
  }
  if (s.variables.empty()) f.fail("variables", "must name at least one variable");
  for (const DesignVariable& v : s.variables) {
    if (s.options.model == WheelModel::test_data && v.field != "wheels.count" &&
        v.field.starts_with("wheels.")) {
      vars.fail(v.field,
                "cannot vary with test-data wheels: the tested wheel is fixed (vary "
                "wheels.count, or use a soil model)");
    }
  }
  if (f.has("constraints")) {
    Fields cons = f.section("constraints");
    for (auto it = root["constraints"].begin(); it != root["constraints"].end(); ++it) {
      const std::string metric = it->first.Scalar();
      if (design_metrics().count(metric) == 0) {
        std::vector<std::string> names;
        for (const auto& [k, u] : design_metrics())
          names.push_back(k);
        const std::string close = detail::nearest(metric, names);
        cons.fail(metric,
                  "unknown metric" + (close.empty() ? std::string(" (see docs/synthesis.md)")
                                                    : "; did you mean \"" + close + "\"?"));
      }
      Fields c = cons.section(metric);
      const bool has_max = c.has("max");
      const bool has_min = c.has("min");
      if (has_max == has_min) c.fail("max", "give exactly one of min and max");
      DesignConstraint dc;
      dc.metric = metric;
      dc.is_max = has_max;
      dc.limit = c.quantity(has_max ? "max" : "min", metric_kind(metric));
      c.finish({"min", "max"});
      s.constraints.push_back(dc);
    }
  } else {
    (void)f.node("constraints");
  }
  Fields obj = f.section("objective");
  const bool minimize = obj.has("minimize");
  if (minimize == obj.has("maximize"))
    obj.fail("minimize", "give exactly one of minimize and maximize");
  s.objective.minimize = minimize;
  s.objective.metric = obj.string(minimize ? "minimize" : "maximize");
  if (design_metrics().count(s.objective.metric) == 0) {
    obj.fail(minimize ? "minimize" : "maximize", "unknown metric \"" + s.objective.metric + "\"");
  }
  obj.finish({"minimize", "maximize"});
  // The closed-form wheel holds for z <= D/6 (docs/models.md section 2): a study of Bekker
  // wheels keeps its designs there unless it states its own limit.
  const bool has_validity =
      std::any_of(s.constraints.begin(), s.constraints.end(),
                  [](const DesignConstraint& c) { return c.metric == "sinkage_to_diameter"; });
  if (s.vehicle.wheels && s.options.model == WheelModel::bekker && !has_validity) {
    s.constraints.push_back({"sinkage_to_diameter", true, 1.0 / 6.0});
  }
  if (auto steering = f.optional_section("steering")) {
    // The steering assumption of the study, in place of the template's.
    s.vehicle.steering = detail::read_steering(*steering, s.vehicle.locomotion);
  }
  if (auto alg = f.optional_string("algorithm")) {
    const auto& names = synthesis_algorithms();
    std::string allowed;
    for (const auto& n : names)
      allowed += (allowed.empty() ? "" : ", ") + n;
    f.require(std::find(names.begin(), names.end(), *alg) != names.end(), "algorithm", allowed,
              "\"" + *alg + "\"");
    s.algorithm = *alg;
  }
  if (auto u = f.optional_section("uncertainty")) {
    StudyUncertainty su;
    const int n = u->integer("samples");
    u->require(n >= 2 && n <= 100000, "samples", "a whole number from 2 to 100000",
               std::to_string(n));
    su.samples = static_cast<std::size_t>(n);
    if (auto q = u->optional_quantity("quantile", QuantityKind::dimensionless)) {
      u->require(*q >= 0.5 && *q <= 1.0, "quantile", "in [0.5, 1]", format_number(*q));
      su.quantile = *q;
    }
    if (auto seed = u->optional_integer("seed")) {
      u->require(*seed >= 0, "seed", "a whole number from 0", std::to_string(*seed));
      su.seed = static_cast<std::uint64_t>(*seed);
    }
    u->finish({"samples", "quantile", "seed"});
    try {
      set_study_uncertainty(s, std::move(su));
    } catch (const InputError& e) {
      f.fail("uncertainty", e.what());
    }
  }
  f.finish();
  return s;
}

void set_study_uncertainty(Study& study, StudyUncertainty uncertainty) {
  UncertaintyRequest r;
  r.samples = uncertainty.samples;
  r.seed = uncertainty.seed;
  uncertainty.soils.clear();
  for (const Soil& soil : study.soils)
    uncertainty.soils.push_back(sample_soils(soil, r));
  study.uncertainty = std::move(uncertainty);
}

}  // namespace terramech
