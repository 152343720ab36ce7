#pragma once
// `terramech campaign`: mobility statistics over many generated sites, vehicles and soils
// (docs/campaigns.md).

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "terramech/app/campaign.hpp"

namespace terramech::cli {

/// `campaign`'s inputs (terramech/app/campaign.hpp), and where its summary goes.
struct CampaignOptions {
  app::CampaignInputs inputs;
  std::string scheduler;  // --scheduler: a Dask scheduler's address; empty: none
  std::string workers;    // --workers: a Dask LocalCluster of this many processes; empty: none
  std::string format;     // empty: from -o's extension, else text
  std::string output;     // -o; empty: standard output
};

/// `terramech campaign`, as the top-level help lists it.
inline constexpr CommandInfo kCampaignCommand{
    "campaign",
    "Run a route-and-drive task over many generated sites for each vehicle and soil: success "
    "rates with intervals, energy and torque quantiles, and the failures by reason"};

/// Declares `campaign` on `app`; returns it.
CLI::App* setup_campaign(CLI::App& app, CampaignOptions& options);

/// Runs the campaign and prints or writes its summary; returns the exit status (0: every task
/// ran, whatever its outcome).
/// @throws InputError for bad input
int run_campaign(const CampaignOptions& options);

}  // namespace terramech::cli
