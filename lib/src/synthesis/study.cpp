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

// "in (0, 100] m", in the unit the study writes (deg for angles).
std::string range_text(const StudyRange& r, double (*display)(double), std::string_view unit) {
  std::string text = std::string("in ") + (r.min_open ? "(" : "[") + format_number(display(r.min)) +
                     ", " + format_number(display(r.max)) + (r.max_open ? ")" : "]");
  if (!unit.empty() && unit != "-") text += " " + std::string(unit);
  return text;
}

std::string display_value_text(double v, double (*display)(double), std::string_view unit) {
  std::string text = format_number(display(v));
  if (!unit.empty() && unit != "-") text += " " + std::string(unit);
  return text;
}

double as_si(double v) {
  return v;
}

double as_degrees(double v) {
  return v * 180.0 / std::numbers::pi;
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

bool StudyRange::contains(double value) const {
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;
}

StudyRange requirement_range(const Metric& m) {
  constexpr double kRightAngle = std::numbers::pi / 2.0;
  constexpr double kForce = 1e8;  // [N]: the weight of 10,000 t, a vehicle file's largest mass
  struct Entry {
    std::string_view metric;
    StudyRange range;
  };
  static const std::array<Entry, 21> kRanges = {{
      {"sinkage", {0.0, 100.0, true, false}},
      {"compaction_resistance", {0.0, kForce, false, false}},
      {"bulldozing_resistance", {0.0, kForce, false, false}},
      {"drawbar_pull", {-kForce, kForce, false, false}},
      {"drawbar_pull_to_weight", {-10.0, 10.0, false, false}},
      {"slip", {0.0, 1.0, false, false}},
      {"torque_per_driven_wheel", {0.0, kForce, false, false}},
      {"mechanical_power", {0.0, 1e10, false, false}},
      {"energy_per_metre", {0.0, 1e10, false, false}},
      {"operating_margin", {-kForce, kForce, false, false}},
      {"max_slope", {0.0, kRightAngle, false, true}},
      {"mean_free_path", {0.0, 1e6, true, false}},
      {"wheel_volume", {0.0, 1e9, true, false}},
      {"footprint_area", {0.0, 1e7, true, false}},
      {"sinkage_to_diameter", {0.0, 1.0, true, false}},
      {"skid_steering_margin", {-10.0, 10.0, false, false}},
      {"turning_radius", {0.0, 1e4, false, false}},
      {"step_climbing_height", {0.0, 100.0, true, false}},
      {"ground_clearance", {0.0, 100.0, true, false}},
      {"lateral_tip_over_angle", {0.0, kRightAngle, true, true}},
      {"longitudinal_tip_over_angle", {0.0, kRightAngle, true, true}},
  }};
  for (const Entry& e : kRanges) {
    if (e.metric == m.name) return e.range;
  }
  throw InputError("metric \"" + std::string(m.name) + "\" has no range for a requirement");
}

StudyRange variable_range(const std::string& field) {
  (void)design_field_ref(field);  // an unknown field is an error
  if (field == "wheels.count") return {1.0, 1000.0, false, false};
  if (field == "wheels.grousers.height") return {0.0, 100.0, false, false};
  return {1e-4, 100.0, false, false};
}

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
  // Read outside the try: the study's own errors carry their location already.
  const std::string vehicle_spec = f.string("vehicle");
  try {
    auto [vehicle, file] = find_vehicle(vehicle_spec);
    s.vehicle = vehicle;
    s.vehicle_file = file;
  } catch (const InputError& e) {
    f.fail("vehicle", e.what());
  }
  const YAML::Node soils = f.node("soils");
  if (!soils.IsSequence() || soils.size() == 0) {
    f.fail("soils", "must be a list of soil ids, got " + detail::given(soils));
  }
  for (const auto& item : soils) {
    if (!item.IsScalar()) f.fail("soils", "must be a list of soil ids, got " + detail::given(item));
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
      if (!item.IsScalar()) {
        f.fail("slopes", "must be a list of angles, got " + detail::given(item));
      }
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
  // The template vehicle's evaluation section first (as every command reads it), then the
  // study's own settings over it.
  std::optional<std::string> evaluation_model;
  if (s.vehicle.evaluation) {
    apply_vehicle_evaluation(*s.vehicle.evaluation, s.options);
    evaluation_model = s.vehicle.evaluation->model;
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
  } else if (evaluation_model) {
    if (evaluation_model->starts_with("test-data:")) {
      test_data = evaluation_model->substr(10);  // resolved against the vehicle file
    } else {
      s.options.model =
          *evaluation_model == "wong-reece" ? WheelModel::wong_reece : WheelModel::bekker;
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
    if (!kFields[design_field_ref(field).index].present(s.vehicle)) {
      vars.fail(field, "vehicle \"" + s.vehicle.id + "\" has no such part");
    }
    Fields bounds = vars.section(field);
    DesignVariable v;
    v.field = field;
    v.integer = field == "wheels.count";
    v.min = bounds.quantity("min", field_kind(field));
    v.max = bounds.quantity("max", field_kind(field));
    const StudyRange range = variable_range(field);
    const std::string_view unit = v.integer ? "" : "m";
    for (const char* key : {"min", "max"}) {
      const double x = std::string_view(key) == "min" ? v.min : v.max;
      bounds.require(range.contains(x), key, range_text(range, as_si, unit),
                     display_value_text(x, as_si, unit));
    }
    bounds.require(v.max > v.min, "max", "above min (" + format_number(v.min) + ")",
                   format_number(v.max));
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
      const StudyRange range = requirement_range(*known);
      const auto display = known->kind == QuantityKind::angle ? as_degrees : as_si;
      c.require(range.contains(dc.limit), has_max ? "max" : "min",
                range_text(range, display, display_unit(*known)),
                display_value_text(dc.limit, display, display_unit(*known)));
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
  // A figure of the operating point exists only where there is one: the study then requires
  // one on every soil and slope, as a constraint of its own (issue 30), unless it states it.
  const auto reads_operating_point =
      is_operating_point_figure(s.objective.metric) ||
      std::any_of(s.constraints.begin(), s.constraints.end(),
                  [](const DesignConstraint& c) { return is_operating_point_figure(c.metric); });
  const bool has_margin =
      std::any_of(s.constraints.begin(), s.constraints.end(),
                  [](const DesignConstraint& c) { return c.metric == "operating_margin"; });
  if (reads_operating_point && !has_margin)
    s.constraints.push_back({"operating_margin", false, 0.0});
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
