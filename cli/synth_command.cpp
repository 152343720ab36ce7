#include "synth_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "common.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"
#include "sweep_output.hpp"
#include "terramech/error.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/synthesis/synthesis.hpp"
#include "terramech/synthesis/synthesis_report.hpp"

namespace terramech::cli {

CLI::App* setup_synth(CLI::App& app, SynthOptions& o) {
  auto* cmd = app.add_subcommand(kSynthCommand.name, kSynthCommand.description);
  cmd->add_option("STUDY", o.study, "Path to a study file (YAML, see docs/synthesis.md)")
      ->type_name("")
      ->required();
  cmd->add_option("-o,--output", o.output,
                  "Write the optimal design as a vehicle file (a .yaml path; never one of the "
                  "inputs). The report goes to standard output in --format");
  cmd->add_flag("--force", o.force,
                "With -o: write the design even when the study is infeasible or unbounded");
  cmd->add_option("--format", o.format,
                  "text, json, csv, markdown or html (html plots the feasible region of the "
                  "first two variables and the Pareto front)")
      ->check(CLI::IsMember({"text", "json", "csv", "markdown", "html"}))
      ->default_str("text");
  cmd->add_option("--pareto", o.pareto,
                  "Second objective for a Pareto front: METRIC "
                  "(minimised) or maximize:METRIC");
  cmd->add_option("--points", o.points, "Points of the Pareto front")->default_str("20");
  cmd->add_option(
      "--sweep", o.sweeps,
      "Evaluate a grid instead of solving: FIELD=FROM:TO:STEP or FIELD=FROM:TO/COUNT, "
      "repeatable (e.g. wheels.diameter=0.3m:1.2m:1cm or wheels.diameter=0.3m:1.2m/1000)");
  cmd->add_option("--sweep-output", o.sweep_output,
                  "With --sweep: write every design as CSV to this path");
  cmd->add_option("--threads", o.threads, "With --sweep: threads (default: every core)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  cmd->add_option("--soil-dir", o.soil_dir, "Soil directory");
  return cmd;
}

namespace {

// A study names its vehicle and soils under its own keys, which its messages name: the option
// the loaders name (VEHICLE, --soil) would give the place twice, and wrongly.
template <class F>
auto without_option(const std::string& option, F&& load) {
  try {
    return load();
  } catch (const InputError& e) {
    const std::string_view what = e.what();
    if (what.starts_with(option + ": ")) {
      throw InputError(std::string(what.substr(option.size() + 2)));
    }
    throw;
  }
}

}  // namespace

int run_synth(const SynthOptions& o) {
  if (!is_regular_file_no_throw(o.study)) {
    throw InputError("STUDY: no study file \"" + one_line(o.study) + "\"");
  }
  note_input(o.study);
  const std::filesystem::path study_dir = std::filesystem::absolute(o.study).parent_path();
  const Study study = load_study_file(
      o.study,
      // A relative path in a study is taken from the study's folder (the catalog).
      [&](const std::string& spec) {
        const std::filesystem::path file = without_option(
            "VEHICLE", [&] { return find_vehicle_path(spec, o.vehicle_dir, study_dir); });
        return std::make_pair(load_vehicle_reporting(file), file);
      },
      [&](const std::string& spec) {
        return without_option("--soil", [&] { return find_soil(spec, o.soil_dir, study_dir); });
      });
  if (!o.output.empty()) {
    check_not_input("-o", o.output);
    // -o is the design's vehicle file, never the report: refuse a name that says otherwise.
    const std::string ext = lower_extension(o.output);
    if (ext == ".html" || ext == ".htm" || ext == ".json" || ext == ".csv" || ext == ".md" ||
        ext == ".txt" || ext == ".svg") {
      throw InputError("-o: writes the design as a vehicle file (.yaml), not the report; got \"" +
                       one_line(o.output) + "\" (for the " + o.format +
                       " report, redirect standard output: > FILE)");
    }
  }
  if (o.force && o.output.empty()) throw InputError("--force: needs -o");
  if (!o.sweep_output.empty()) check_not_input("--sweep-output", o.sweep_output);
  if (!o.sweeps.empty()) {
    if (o.format != "text" && o.format != "json") {
      throw InputError("--format: with --sweep, text or json, got \"" + o.format + "\"");
    }
    if (!o.output.empty()) throw InputError("-o: a sweep writes no design; use --sweep-output");
    if (!o.pareto.empty()) throw InputError("--pareto: not with --sweep");
    return run_sweep(study, o);
  }
  if (!o.sweep_output.empty()) throw InputError("--sweep-output: needs --sweep");
  if (o.threads != 0) throw InputError("--threads: needs --sweep");
  if (!o.pareto.empty() && (o.points < 2 || o.points > 200)) {
    throw InputError("--points: must be from 2 to 200, got " + std::to_string(o.points));
  }
  DesignObjective second;
  if (!o.pareto.empty()) {
    second.minimize = o.pareto.rfind("maximize:", 0) != 0;
    second.metric =
        o.pareto.substr(o.pareto.find(':') == std::string::npos ? 0 : o.pareto.find(':') + 1);
    try {
      (void)metric(second.metric);  // before the solve: an unknown metric, with the nearest
    } catch (const InputError& e) {
      throw InputError(std::string("--pareto: ") + e.what());
    }
  }
  SynthesisReport report;
  report.study = &study;
  ProgressLine bar("synth", "design evaluations");
  const SynthesisProgress tick = [&bar] { bar.tick(); };
  report.result = solve_study(study, true, tick);
  if (!o.pareto.empty()) {
    report.front = pareto_front(study, second, o.points, tick);
    report.second = second;
  }
  if (o.format == "html") report.region = feasible_region(study, report.result);
  bar.erase();
  write_synthesis_report(std::cout, report, o.format);
  const SynthesisResult& r = report.result;
  const bool no_design =
      r.status == SynthesisStatus::infeasible || r.status == SynthesisStatus::unbounded;
  if (!o.output.empty() && (!no_design || o.force)) {
    const std::string id = std::filesystem::path(o.output).stem().string();
    const std::string yaml = design_vehicle_yaml(study, r, id);
    write_output_file("-o", o.output, yaml);
  }
  if (no_design) {
    std::cout.flush();
    fmt::print(stderr, "terramech synth: the study is {}: {}\n", status_name(r.status),
               (!o.output.empty() && !o.force)
                   ? "no design written to " + one_line(o.output) + " (--force writes it)"
                   : std::string(o.force ? "design written (--force)" : "no design"));
    return kNoDesignStatus;
  }
  return 0;
}

}  // namespace terramech::cli
