#include "mfp_command.hpp"

#include "common.hpp"
#include "output_options.hpp"

namespace terramech::cli {

CLI::App* setup_mfp(CLI::App& app, MfpOptions& o) {
  auto* cmd = app.add_subcommand(kMfpCommand.name, kMfpCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  add_output_options(*cmd, o.format, o.output, app::kMfpFormats);
  return cmd;
}

int run_mfp(const MfpOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kMfpFormats);
  emit({format, o.output}, app::rendered(app::mfp(o.inputs, format)));
  return 0;
}

}  // namespace terramech::cli
