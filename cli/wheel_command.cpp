#include "wheel_command.hpp"

#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>

#include "calculator_output.hpp"
#include "output_file.hpp"
#include "output_options.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/soil/soil_schema.hpp"

namespace terramech::cli {

CLI::App* setup_wheel(CLI::App& app, WheelOptions& o) {
  auto* cmd = app.add_subcommand(kWheelCommand.name, kWheelCommand.description);
  add_soil_options(*cmd, o.soil);
  // A measured wheel (--model test-data:FILE) needs no soil: run_wheel requires it otherwise.
  cmd->get_option("--soil")->required(false)->description(
      "Soil id (in the soil directory) or path to a soil file; required unless --model "
      "test-data:FILE (a measured wheel needs no soil)");
  add_quantity_option(*cmd, "--diameter", o.diameter, QuantityKind::length,
                      "Wheel diameter, e.g. 81.3 cm (bare number: m)")
      ->required();
  add_quantity_option(*cmd, "--width", o.width, QuantityKind::length,
                      "Wheel width, e.g. 23 cm (bare number: m)")
      ->required();
  add_quantity_option(*cmd, "--load", o.load, QuantityKind::force,
                      "Normal load on the wheel, e.g. 259 N or 58 lbf (bare: N)")
      ->required();
  add_quantity_option(*cmd, "--slip", o.slip, QuantityKind::dimensionless,
                      "Slip in [-1, 1] (0.2, 20 %; negative: braked, not with --model bekker, "
                      "which takes [0, 1]) or a range start:stop:step");
  add_gravity_options(*cmd, o.gravity);
  add_grouser_options(*cmd, o.grousers);
  add_output_options(*cmd, o.out, calculator_formats());
  add_model_option(*cmd, o.model);
  add_bulldozing_option(*cmd, o.bulldozing);
  add_quantity_option(*cmd, "--n-slip", o.n_slip, QuantityKind::dimensionless,
                      "Wong-Reece: slip-sinkage n1 of the exponent n = n0 + n1 |i|, in "
                      "[0, 2]; overrides the soil's slip_sinkage.n1")
      ->default_str("the soil's slip_sinkage.n1, else 0");
  return cmd;
}

namespace {

// `--model test-data:FILE`: the measured curves at the load, slip by slip.
int run_test_data_wheel(const WheelOptions& o, const TestDataWheel& data, const RigidWheel& wheel,
                        double load, const SlipSpec& slip, bool slip_given,
                        const std::optional<Soil>& soil, double g) {
  WheelSet ws;
  ws.diameter = wheel.diameter;
  ws.width = wheel.width;
  ws.grousers = wheel.grousers;
  check_test_data_geometry(data, ws, "given by --diameter, --width and the grouser options");
  CalculatorOutput out;
  out.model = "test-data";
  out.title = "terramech wheel: measured tests " + data.origin +
              (soil ? " on " + soil->id + " (" + soil->name + ")" : std::string());
  out.slip_range = slip.is_range;
  out.slip_given = slip_given;
  out.inputs = json::Object{{"soil", soil ? json::Value(soil->id) : json::Value(nullptr)},
                            {"test_data", data.origin},
                            {"diameter", wheel.diameter},
                            {"width", wheel.width},
                            {"load", load},
                            {"slip", slip_json(slip, slip_given)},
                            {"gravity", g}};
  out.input_lines = {"wheel     D = " + format_number(wheel.diameter) +
                         " m, b = " + format_number(wheel.width) + " m",
                     "load      " + format_number(load) + " N",
                     "slip      " + slip_text(slip, slip_given), "tests     " + data.origin};
  const auto range = test_data_slip_range(data, load);
  for (const double i : slip.values) {
    if (i < range[0] || i > range[1]) {
      throw InputError("--slip: " + format_number(i) + " is outside the tested slips [" +
                       format_number(range[0]) + ", " + format_number(range[1]) + "] of " +
                       data.origin + " at " + format_number(load) + " N");
    }
    const TestDataPoint p = evaluate_test_data_wheel(data, load, i);
    if (p.load_extrapolated && out.valid) {
      out.valid = false;
      out.warnings.push_back("outside validity: the load " + format_number(load) +
                             " N lies outside the tested loads " + format_number(data.min_load) +
                             " to " + format_number(data.max_load) +
                             " N (curves scaled from the nearest load)");
    }
    out.points.push_back(CalculatorPoint{i, test_data_wheel_figures(p)});
    if (p.torque_estimated && out.points.size() == 1) {
      out.warnings.push_back(
          p.resistance_from_sinkage
              ? "torque not measured: estimated as (D/2 + h) (DP(i) - DP(0) z(i)/z(0)), the "
                "towed resistance grown with the measured sinkage"
              : "torque not measured: estimated as (D/2 + h) (DP(i) - DP(0))");
    }
  }
  if (!data.table.has(WheelQuantity::sinkage)) out.warnings.push_back("sinkage not measured");
  if (std::abs(data.gravity - g) > 1e-3 * g) {
    out.warnings.push_back("the tests were run at gravity " + format_number(data.gravity) +
                           " m/s^2, not " + format_number(g) + " m/s^2");
  }
  emit(o.out, render(out, output_format(o.out, calculator_formats())));
  return 0;
}

}  // namespace

int run_wheel(const WheelOptions& o) {
  (void)output_format(o.out, calculator_formats());  // a bad -o fails before any work
  const ModelChoice choice = parse_model(o.model);
  if (o.soil.soil.empty() && !choice.test_data) {
    throw InputError(
        "--soil is required (a soil id or file), except with --model test-data:FILE, a measured "
        "wheel");
  }
  const std::optional<Soil> given_soil =
      o.soil.soil.empty() ? std::nullopt : std::optional<Soil>(find_soil(o.soil));
  const double g = resolve_gravity(o.gravity);
  RigidWheel wheel;
  wheel.diameter = option_in_range("--diameter", o.diameter, QuantityKind::length, 0.0, 100.0);
  wheel.width = option_in_range("--width", o.width, QuantityKind::length, 0.0, 100.0);
  wheel.grousers = parse_grousers(o.grousers);
  const double load = option_in_range("--load", o.load, QuantityKind::force, 0.0, 1e9);
  const bool slip_given = !o.slip.empty();
  const bool wong_reece = choice.model == WheelModel::wong_reece;
  const BulldozingOnset bulldozing = parse_bulldozing(o.bulldozing);
  const SlipSpec slip =
      slip_given ? parse_slip(o.slip, choice.model != WheelModel::bekker) : SlipSpec{{0.0}};
  const std::optional<double> n1 =
      o.n_slip.empty() ? std::nullopt
                       : std::optional<double>(option_in_range(
                             "--n-slip", o.n_slip, QuantityKind::dimensionless, 0.0, 2.0, true));

  if (choice.test_data) {
    return run_test_data_wheel(o, *choice.test_data, wheel, load, slip, slip_given, given_soil, g);
  }
  const Soil& soil = *given_soil;
  const SoilModel model = make_soil_model(soil, g);
  CalculatorOutput out;
  out.model = wong_reece ? "wong-reece" : "bekker";
  out.title = std::string("terramech wheel: ") +
              (wong_reece ? "Wong-Reece stress-integral" : "closed-form Bekker") +
              " rigid wheel on " + soil.id + " (" + soil.name + ")";
  out.slip_range = slip.is_range;
  out.slip_given = slip_given;
  out.inputs = json::Object{{"soil", soil.id},
                            {"diameter", wheel.diameter},
                            {"width", wheel.width},
                            {"load", load},
                            {"slip", slip_json(slip, slip_given)},
                            {"gravity", g},
                            {"grousers", json::Object{{"count", wheel.grousers.count},
                                                      {"height", wheel.grousers.height}}}};
  out.input_lines = {
      "wheel     D = " + format_number(wheel.diameter) + " m, b = " + format_number(wheel.width) +
          " m" +
          (wheel.grousers.count > 0
               ? ", " + std::to_string(wheel.grousers.count) + " grousers of " +
                     format_number(wheel.grousers.height) + " m"
               : ", no grousers"),
      "load      " + format_number(load) + " N, gravity " + format_number(g) + " m/s^2",
      "slip      " + slip_text(slip, slip_given), calculator_soil_line(soil)};
  if (wong_reece) {
    const WongReeceSoil wr = make_wong_reece_soil(soil, g, n1);
    out.inputs["n1"] = wr.n1;  // the slip-sinkage used (docs/json.md)
    if (n1) {
      const SoilField& own = soil_field(SoilKey::slip_sinkage_n1);
      out.input_lines.push_back("n1        " + format_number(wr.n1) +
                                " (--n-slip, in place of the soil's " + std::string(own.key) + " " +
                                format_number(own.get(soil).value_or(0.0)) + ")");
    }
    out.warnings = soil_warnings(wr);
    for (const double i : slip.values) {
      const WongReeceResult r =
          evaluate_wong_reece_wheel(wr, wheel.diameter, wheel.width, wheel.grousers, load, i);
      out.immobilised = out.immobilised || r.immobilised;
      if (r.large_sinkage && !r.immobilised && out.valid) {
        out.valid = false;
        out.warnings.insert(out.warnings.begin(), wong_reece_large_sinkage_warning(r.sinkage));
      }
      out.points.push_back(
          CalculatorPoint{i, wong_reece_wheel_figures(r, wheel.diameter, wheel.grousers.height)});
      if (!r.immobilised) {
        out.stresses.push_back({i, r.angles,
                                wong_reece_rim_stresses(wr, wheel.diameter, wheel.width,
                                                        wheel.grousers, i, r.angles.theta_1)});
      }
    }
    if (out.immobilised) {
      out.valid = false;
      out.warnings.insert(out.warnings.begin(), wong_reece_immobilised_warning());
    }
    emit(o.out, render(out, output_format(o.out, calculator_formats())));
    return 0;
  }
  for (const double i : slip.values) {
    const BekkerWheelResult r = evaluate_bekker_wheel(model, wheel, load, i, true, bulldozing);
    out.valid = r.valid();
    out.immobilised = r.immobilised;
    if (out.points.empty()) {
      out.warnings = warnings(r, wheel);
      if (moduli_width_mismatch(model.bekker, wheel.width)) {
        out.warnings.push_back(moduli_width_warning(model.bekker, wheel.width));
      }
    }
    out.points.push_back(
        CalculatorPoint{i, bekker_wheel_figures(r, wheel.diameter, wheel.grousers.height)});
  }
  emit(o.out, render(out, output_format(o.out, calculator_formats())));
  return 0;
}

}  // namespace terramech::cli
