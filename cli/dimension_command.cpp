#include "dimension_command.hpp"
#include "output_options.hpp"

#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "output_file.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/traverse/dimensioning.hpp"

namespace terramech::cli {
namespace {

const auto& kFigures = kDimensioningFigures;

std::array<double, 5> figures_of(const CaseFigures& c) {
  return {c.max_torque, c.mean_torque, c.mean_power, c.specific_energy, c.slip};
}

std::string to_json(const Dimensioning& d, const Vehicle& v, const Soil& s,
                    const PerformanceOptions& p) {
  json::Array cases;
  for (const CaseFigures& c : d.cases) {
    json::Object o{{"name", c.test.name},
                   {"status", std::string(drive_status_name(c.status))},
                   {"reason", c.reason}};
    const auto x = figures_of(c);
    for (std::size_t k = 0; k < 5; ++k)
      o.emplace_back(kFigures[k], x[k]);
    cases.emplace_back(std::move(o));
  }
  json::Object worst, design, factors;
  const auto f = factor_array(d.factors);
  for (std::size_t k = 0; k < 5; ++k) {
    worst.emplace_back(kFigures[k], json::Object{{"value", d.worst[k]},
                                                 {"case", d.cases[d.worst_case[k]].test.name}});
    design.emplace_back(kFigures[k], d.design[k]);
    factors.emplace_back(kFigures[k], f[k]);
  }
  factors.emplace_back("margin", d.factors.margin);
  return json::dump(json::Object{{"vehicle", v.id},
                                 {"soil", s.id},
                                 {"model", model_word(p.model)},
                                 {"evaluation", evaluation_json(v, p)},
                                 {"all_arrived", d.all_arrived},
                                 {"cases", std::move(cases)},
                                 {"worst", std::move(worst)},
                                 {"factors", std::move(factors)},
                                 {"design", std::move(design)}}) +
         "\n";
}

std::string to_text(const Dimensioning& d, const Vehicle& v, const Soil& s,
                    const PerformanceOptions& p) {
  const WheelModel model = p.model;
  std::ostringstream t;
  t << "terramech dimension: " << v.id << " on " << s.id << " (" << model_word(model)
    << " wheels)\n  evaluation: " << evaluation_line(v, p) << "\n\n";
  t << fmt::format("  {:<16} {:<13} {:>10} {:>10} {:>9} {:>11} {:>7}\n", "case", "status", "T_max",
                   "T_avg", "P_avg", "E_spec", "slip");
  t << fmt::format("  {:<16} {:<13} {:>10} {:>10} {:>9} {:>11} {:>7}\n", "", "", "[N m]", "[N m]",
                   "[W]", "[J/m]", "[-]");
  for (const CaseFigures& c : d.cases) {
    t << fmt::format("  {:<16} {:<13} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n", c.test.name,
                     drive_status_name(c.status), c.max_torque, c.mean_torque, c.mean_power,
                     c.specific_energy, c.slip);
  }
  t << fmt::format("  {:<30} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n", "worst case",
                   d.worst[0], d.worst[1], d.worst[2], d.worst[3], d.worst[4]);
  const auto f = factor_array(d.factors);
  t << fmt::format("  {:<30} {:9.0f}% {:9.0f}% {:8.0f}% {:10.0f}% {:6.0f}%\n", "uncertainty factor",
                   100 * f[0], 100 * f[1], 100 * f[2], 100 * f[3], 100 * f[4]);
  t << fmt::format("  {:<30} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n",
                   "design (+ factor + " + format_number(100 * d.factors.margin, 3) + " % margin)",
                   d.design[0], d.design[1], d.design[2], d.design[3], d.design[4]);
  for (const CaseFigures& c : d.cases) {
    if (c.status != DriveStatus::arrived) {
      t << "  warning: " << c.test.name << " not completed (" << drive_status_name(c.status) << ": "
        << c.reason << "); the design does not cover it\n";
    }
  }
  for (std::size_t k = 0; k < 5; ++k) {
    t << (k == 0 ? "\n  worst cases: " : ", ") << kFigures[k] << " "
      << d.cases[d.worst_case[k]].test.name;
  }
  t << "\n";
  return t.str();
}

}  // namespace

CLI::App* setup_dimension(CLI::App& app, DimensionOptions& o) {
  auto* cmd = app.add_subcommand(kDimensionCommand.name, kDimensionCommand.description);
  cmd->add_option("VEHICLE", o.vehicle, "Vehicle id or path")->type_name("")->required();
  cmd->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  cmd->add_option("--soil", o.soil, "Soil id or path")->required();
  cmd->add_option("--soil-dir", o.soil_dir, "Soil directory");
  cmd->add_option("--cases", o.cases, "rpat, or a case file (YAML)")->capture_default_str();
  add_quantity_option(*cmd, "--dt", o.dt, QuantityKind::time, "Time step (bare: s)")
      ->capture_default_str();
  add_fields(*cmd, app::fields(o.evaluation));
  with_model_check(field_option(*cmd, "model"));
  add_output_options(*cmd, o.format, o.output, {"text", "json"});
  return cmd;
}

int run_dimension(const DimensionOptions& o) {
  const std::string format = output_format({o.format, o.output}, {"text", "json"});
  if (o.cases != "rpat") note_input(o.cases);
  if (!o.output.empty()) check_not_input("-o", o.output);
  const Vehicle vehicle = find_vehicle(o.vehicle, o.vehicle_dir);
  const Soil soil = find_soil(o.soil, o.soil_dir);
  std::vector<DimensioningCase> cases;
  DimensioningFactors factors;
  if (o.cases == "rpat") {
    cases = rpat_cases(vehicle);
  } else {
    read_dimensioning_cases(o.cases, cases, factors);
  }
  DriveOptions d;
  d.dt = option_in_range("--dt", o.dt, QuantityKind::time, 0.0, 10.0);
  d.distance = 1.0;  // replaced per case
  PerformanceOptions& p = d.performance;
  app::apply_evaluation_inputs(o.evaluation, vehicle, p);
  const Dimensioning result = dimension(vehicle, soil, cases, factors, d);
  write_output(o.output, format == "json" ? to_json(result, vehicle, soil, p)
                                          : to_text(result, vehicle, soil, p));
  return 0;
}

}  // namespace terramech::cli
