#include "dimension_command.hpp"
#include "output_options.hpp"

#include "output_file.hpp"
#include "progress_line.hpp"
#include "terramech/error.hpp"
#include "terramech/io/json.hpp"
#include "terramech/traverse/dimensioning.hpp"
#include "terramech/traverse/dimensioning_document.hpp"

namespace terramech::cli {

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
  ProgressLine bar("dimension", "steps");
  d.on_step = [&bar](double) { bar.tick(); };
  const Dimensioning result = dimension(vehicle, soil, cases, factors, d);
  bar.erase();
  write_output(o.output, format == "json"
                             ? json::dump(dimension_json(result, vehicle, soil, p)) + "\n"
                             : dimension_text(result, vehicle, soil, p));
  return 0;
}

}  // namespace terramech::cli
