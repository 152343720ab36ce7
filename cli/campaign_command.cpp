#include "campaign_command.hpp"

#include <filesystem>

#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

#include "common.hpp"
#include "output_options.hpp"
#include "progress_line.hpp"

namespace terramech::cli {

CLI::App* setup_campaign(CLI::App& app, CampaignOptions& o) {
  auto* cmd = app.add_subcommand(kCampaignCommand.name, kCampaignCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  add_output_options(*cmd, o.format, o.output, app::kCampaignFormats);
  return cmd;
}

int run_campaign(const CampaignOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kCampaignFormats);
  if (!o.output.empty() && !o.inputs.csv.empty() &&
      std::filesystem::weakly_canonical(o.output) ==
          std::filesystem::weakly_canonical(o.inputs.csv)) {
    throw InputError("-o and --csv name the same file, " + one_line(o.output));
  }
  app::CampaignInputs inputs = o.inputs;
  inputs.task_page = format == "html" && !inputs.only.empty();  // docs/campaigns.md
  ProgressLine bar("campaign", "tasks");
  const app::CampaignRun run = app::campaign(
      inputs, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.erase();
  emit(
      {format, o.output},
      app::rendered(run.page ? *run.page : app::campaign_document(run.campaign, run.rows, format)));
  return 0;
}

}  // namespace terramech::cli
