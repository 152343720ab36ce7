#include "compare_command.hpp"

#include "common.hpp"
#include "output_options.hpp"

namespace terramech::cli {

CLI::App* setup_compare(CLI::App& app, CompareOptions& o) {
  auto* cmd = app.add_subcommand(kCompareCommand.name, kCompareCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  add_output_options(*cmd, o.format, o.output, app::kCompareFormats);
  return cmd;
}

int run_compare(const CompareOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kCompareFormats);
  emit({format, o.output}, app::rendered(app::compare(o.inputs, format)));
  return 0;
}

}  // namespace terramech::cli
