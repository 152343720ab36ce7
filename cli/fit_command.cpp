#include "fit_command.hpp"

#include <iostream>

#include "common.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

namespace terramech::cli {

CLI::App* setup_fit(CLI::App& app, FitCommandOptions& o) {
  auto* cmd = app.add_subcommand(kFitCommand.name, kFitCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  with_model_check(field_option(*cmd, "model"));
  cmd->add_option("--format", o.format, "text or json")
      ->check(CLI::IsMember(app::kFitFormats))
      ->default_str("text");
  cmd->add_option("-o,--output", o.output,
                  "Write the fitted soil file here (its name is the soil's id)");
  return cmd;
}

int run_fit(const FitCommandOptions& o) {
  ProgressLine bar("fit", "local searches");
  FitRun r = app::fit(o.inputs, o.output, [&bar](int done, int total) {
    bar.update(static_cast<std::size_t>(done), static_cast<std::size_t>(total));
  });
  bar.erase();
  int status = 0;
  if (!o.output.empty()) {
    if (r.fit.identifiable) {
      write_output_file("-o", o.output, r.fitted_text);
      r.written = o.output;
    } else {
      status = 1;
    }
  }
  std::cout << app::rendered(app::fit_document(r, o.format));
  if (status != 0) std::cerr << "terramech: " << r.fit.warnings.back() << "\n";
  return status;
}

}  // namespace terramech::cli
