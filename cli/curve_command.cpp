#include "curve_command.hpp"
#include "output_options.hpp"

#include <iostream>

#include "output_file.hpp"
#include "terramech/error.hpp"
#include "terramech/io/json.hpp"
#include "terramech/models/curve_document.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/wong_reece.hpp"

namespace terramech::cli {

CLI::App* setup_curve(CLI::App& app, CurveOptions& o) {
  auto* cmd = app.add_subcommand(kCurveCommand.name, kCurveCommand.description);
  add_soil_options(*cmd, o.soil);
  add_quantity_option(*cmd, "--diameter", o.diameter, QuantityKind::length,
                      "Wheel diameter (bare: m)")
      ->required();
  add_quantity_option(*cmd, "--width", o.width, QuantityKind::length, "Wheel width (bare: m)")
      ->required();
  add_quantity_option(*cmd, "--load", o.loads, QuantityKind::force,
                      "Normal load on the wheel; repeat for several (bare: N)")
      ->required();
  add_quantity_option(*cmd, "--slip", o.slip, QuantityKind::dimensionless,
                      "Slip range start:stop:step (default 0:1:0.02)");
  add_gravity_options(*cmd, o.gravity);
  add_grouser_options(*cmd, o.grousers);
  add_model_option(*cmd, o.model);
  add_bulldozing_option(*cmd, o.bulldozing);
  add_output_options(*cmd, o.format, o.output, {"text", "json", "csv", "html"});
  return cmd;
}

int run_curve(const CurveOptions& o) {
  const std::string format = output_format({o.format, o.output}, {"text", "json", "csv", "html"});
  const Soil soil = find_soil(o.soil);
  const double g = resolve_gravity(o.gravity);
  const double d = option_in_range("--diameter", o.diameter, QuantityKind::length, 0, 100);
  const double b = option_in_range("--width", o.width, QuantityKind::length, 0, 100);
  const Grousers grousers = parse_grousers(o.grousers);
  const ModelChoice choice = parse_model(o.model);
  const bool wong_reece = choice.model == WheelModel::wong_reece;
  const TestDataWheel* data = choice.test_data.get();
  if (data)
    check_test_data_geometry(*data, WheelSet{0, d, b, 0, grousers, 1, {}}, "of the options");
  const BulldozingOnset bulldozing = parse_bulldozing(o.bulldozing);
  const SlipSpec slips = parse_slip(o.slip, choice.model != WheelModel::bekker);
  std::vector<double> loads;
  for (const auto& l : o.loads) {
    loads.push_back(option_in_range("--load", l, QuantityKind::force, 0.0, 1e9));
  }
  const WongReeceSoil wr = make_wong_reece_soil(soil, g);
  const SoilModel bekker = make_soil_model(soil, g);
  WheelCurves curves;
  curves.model = wheel_model_name(choice.model);
  curves.wheel = data         ? "measured (" + data->origin + ")"
                 : wong_reece ? "Wong-Reece"
                              : "closed-form Bekker";
  curves.soil = soil.id;
  curves.diameter = d;
  curves.width = b;
  for (const double load : loads) {
    std::vector<SlipPoint> rows;
    for (const double i : slips.values) {
      if (data) {
        // Outside the tested slips the curve has no value (an empty cell, null in JSON).
        const auto r = evaluate_test_data_wheel(*data, load, i);
        rows.push_back({i, r.drawbar_pull, r.torque, r.sinkage, r.in_range});
      } else if (wong_reece) {
        const auto r = evaluate_wong_reece_wheel(wr, d, b, grousers, load, i);
        rows.push_back({i, r.forces.drawbar_pull, r.forces.torque, r.sinkage, !r.immobilised});
      } else {
        const auto r = evaluate_bekker_wheel(bekker, {d, b, grousers}, load, i, true, bulldozing);
        rows.push_back({i, r.drawbar_pull, r.soil_thrust * 0.5 * d, r.sinkage, !r.immobilised});
      }
    }
    curves.curves.push_back({load, std::move(rows)});
  }
  std::string out;
  if (format == "json") {
    out = json::dump(curve_json(curves));
  } else if (format == "csv") {
    out = curve_csv(curves);
  } else if (format == "html") {
    out = curve_html(curves);
  } else {
    out = curve_text(curves);
  }
  if (o.output.empty()) {
    std::cout << out;
  } else {
    write_output_file("-o", o.output, out);
  }
  return 0;
}

}  // namespace terramech::cli
