#include "curve_command.hpp"
#include "output_options.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "output_file.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/wong_reece.hpp"

namespace terramech::cli {
namespace {

struct CurveRow {
  double slip, drawbar_pull, torque, sinkage;
  bool valid;
};

}  // namespace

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
  if (data) check_test_data_geometry(*data, WheelSet{0, d, b, 0, grousers, 1}, "of the options");
  const BulldozingOnset bulldozing = parse_bulldozing(o.bulldozing);
  const SlipSpec slips = parse_slip(o.slip, choice.model != WheelModel::bekker);
  std::vector<double> loads;
  for (const auto& l : o.loads) {
    loads.push_back(option_in_range("--load", l, QuantityKind::force, 0.0, 1e9));
  }
  const WongReeceSoil wr = make_wong_reece_soil(soil, g);
  const SoilModel bekker = make_soil_model(soil, g);
  std::vector<std::vector<CurveRow>> curves;
  for (const double load : loads) {
    std::vector<CurveRow> rows;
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
    curves.push_back(std::move(rows));
  }
  std::ostringstream out;
  const std::string title = std::string(data         ? "measured (" + data->origin + ")"
                                        : wong_reece ? "Wong-Reece"
                                                     : "closed-form Bekker") +
                            " wheel, D = " + format_number(d) + " m, b = " + format_number(b) +
                            " m, on " + soil.id;
  if (format == "json") {
    json::Array all;
    for (std::size_t k = 0; k < loads.size(); ++k) {
      json::Array points;
      for (const auto& r : curves[k]) {
        auto p = json::object();
        p.emplace_back("slip", r.slip);
        p.emplace_back("drawbar_pull", r.valid ? json::Value(r.drawbar_pull) : nullptr);
        p.emplace_back("torque", r.valid ? json::Value(r.torque) : nullptr);
        p.emplace_back("sinkage", r.valid ? json::Value(r.sinkage) : nullptr);
        points.emplace_back(std::move(p));
      }
      auto c = json::object();
      c.emplace_back("load", loads[k]);
      c.emplace_back("points", std::move(points));
      all.emplace_back(std::move(c));
    }
    auto top = json::object();
    top.emplace_back("model", wheel_model_name(choice.model));
    top.emplace_back("soil", soil.id);
    top.emplace_back("diameter", d);
    top.emplace_back("width", b);
    top.emplace_back("curves", std::move(all));
    out << json::dump(std::move(top));
  } else if (format == "csv") {
    out << "load_N,slip,drawbar_pull_N,torque_N_m,sinkage_m\n";
    for (std::size_t k = 0; k < loads.size(); ++k) {
      for (const auto& r : curves[k]) {
        out << round_trip_number(loads[k]) << ',' << round_trip_number(r.slip);
        if (r.valid) {
          out << ',' << round_trip_number(r.drawbar_pull) << ',' << round_trip_number(r.torque)
              << ',' << round_trip_number(r.sinkage) << '\n';
        } else {
          out << ",,,\n";
        }
      }
    }
  } else if (format == "html") {
    io::PlotSpec dp{"Drawbar pull against slip", "slip [-]", "drawbar pull [N]", {}};
    io::PlotSpec torque{"Torque against slip", "slip [-]", "torque [N m]", {}};
    io::PlotSpec sinkage{"Sinkage against slip", "slip [-]", "sinkage [m]", {}};
    for (std::size_t k = 0; k < loads.size(); ++k) {
      io::PlotSeries a{"load " + format_number(loads[k]) + " N", {}};
      io::PlotSeries t = a;
      io::PlotSeries z = a;
      for (const auto& r : curves[k]) {
        a.points.push_back({r.slip, r.drawbar_pull, r.valid});
        t.points.push_back({r.slip, r.torque, r.valid});
        z.points.push_back({r.slip, r.sinkage, r.valid});
      }
      dp.series.push_back(a);
      torque.series.push_back(t);
      sinkage.series.push_back(z);
    }
    out << io::html_page_start(title) << "<h1>" << io::escape_html(title) << "</h1>\n"
        << io::svg_plot(dp) << io::svg_plot(torque) << io::svg_plot(sinkage) << io::html_page_end();
  } else {
    out << "terramech curve: " << title << "\n";
    for (std::size_t k = 0; k < loads.size(); ++k) {
      out << "\nload " << format_number(loads[k])
          << " N\n  slip [-]  drawbar pull [N]  torque [N m]  "
          << "sinkage [m]\n";
      for (const auto& r : curves[k]) {
        if (r.valid) {
          out << fmt::format("  {:8.3f} {:17.4g} {:13.4g} {:12.4g}\n", r.slip,
                             require_finite(r.drawbar_pull), require_finite(r.torque),
                             require_finite(r.sinkage));
        } else {
          out << fmt::format("  {:8.3f}  immobilised\n", r.slip);
        }
      }
    }
  }
  if (o.output.empty()) {
    std::cout << out.str();
  } else {
    write_output_file("-o", o.output, out.str());
  }
  return 0;
}

}  // namespace terramech::cli
