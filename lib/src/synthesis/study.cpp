#include "terramech/synthesis/study.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/report/uncertainty.hpp"
#include "vehicle/vehicle_sections.hpp"

namespace terramech {
namespace {

using detail::Fields;

QuantityKind field_kind(const std::string& field) {
  if (field == "wheels.count") return QuantityKind::dimensionless;
  return QuantityKind::length;
}

}  // namespace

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

MetricValue evaluate_metric(const Study& study, const Vehicle& v, const std::string& name,
                            bool worst_is_max) {
  const DesignPlan plan = plan_design(study, {name});
  return metric_value(plan, evaluate_design(plan, v), *plan.metrics.front(), worst_is_max);
}

namespace {

Study study_from(const YAML::Node& root, const std::string& origin,
                 const std::filesystem::path& base,
                 const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
                     find_vehicle,
                 const std::function<Soil(const std::string&)>& find_soil);

}  // namespace

Study load_study_file(
    const std::filesystem::path& path,
    const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
        find_vehicle,
    const std::function<Soil(const std::string&)>& find_soil) {
  return study_from(detail::load_yaml_file(path), path.string(), path.parent_path(), find_vehicle,
                    find_soil);
}

Study load_study_text(
    std::string_view text, const std::string& origin,
    const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
        find_vehicle,
    const std::function<Soil(const std::string&)>& find_soil) {
  return study_from(detail::load_yaml_text(text, origin), origin, std::filesystem::path(),
                    find_vehicle, find_soil);
}

namespace {

Study study_from(const YAML::Node& root, const std::string& origin,
                 const std::filesystem::path& base,
                 const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
                     find_vehicle,
                 const std::function<Soil(const std::string&)>& find_soil) {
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
      test_data = (file.is_absolute() ? file : base / file).string();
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
      const Metric* known = find_metric(metric);
      if (known == nullptr) {
        const std::string close = nearest_metric(metric);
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
      dc.limit = c.quantity(has_max ? "max" : "min", known->kind);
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
  if (find_metric(s.objective.metric) == nullptr) {
    const std::string close = nearest_metric(s.objective.metric);
    obj.fail(minimize ? "minimize" : "maximize",
             "unknown metric \"" + s.objective.metric + "\"" +
                 (close.empty() ? std::string(" (see docs/synthesis.md)")
                                : "; did you mean \"" + close + "\"?"));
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

}  // namespace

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
