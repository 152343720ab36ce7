#include "report_command.hpp"
#include "output_options.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/report/report.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace terramech::cli {
CLI::App* setup_report(CLI::App& app, ReportOptions& o) {
  auto* cmd = app.add_subcommand(kReportCommand.name, kReportCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  with_model_check(field_option(*cmd, "model"));
  add_output_options(*cmd, o.format, o.output, app::kReportFormats);
  return cmd;
}

int run_report(const ReportOptions& given) {
  const ReportOptions& o = given;  // -o and --format: the evaluation section sets neither
  ReportRequest request = app::make_report_request(given.inputs);
  if (!o.output.empty()) check_not_input("-o", o.output);
  const std::string format = output_format({o.format, o.output}, app::kReportFormats);
  request.curves = format == "html";
  ProgressLine bar("report --uncertainty", "samples");
  if (request.uncertainty) {
    request.uncertainty->progress = [&bar](std::size_t done, std::size_t total) {
      bar.update(done, total);
    };
  }
  const Report report = build_report(request);
  bar.erase();
  std::string text;
  if (format == "json") {
    if (o.output.empty()) {
      write_report_json(report, std::cout);
      return 0;
    }
    std::ostringstream json;
    write_report_json(report, json);
    text = json.str();
  } else if (format == "csv") {
    text = report_csv(report);
  } else if (format == "markdown") {
    text = report_markdown(report);
  } else if (format == "html") {
    text = report_html(report);
  } else {
    text = report_text(report);
  }
  write_output(o.output, text);
  return 0;
}

}  // namespace terramech::cli
