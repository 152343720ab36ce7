#pragma once
/// @file campaign.hpp
/// `campaign`: mobility statistics over many generated sites, vehicles and soils
/// (docs/campaigns.md). A campaign file names the site model, the designs and the task; each
/// task (one site, one vehicle, one soil) is a route from A to B followed by a drive along it,
/// or a drive along a heading, and gives one row. The rows are a pure function of the file and
/// the task's index, so that any task re-runs alone with the same row, in-process or on a Dask
/// worker.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/app/document.hpp"
#include "terramech/app/fields.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/app/terrain.hpp"

namespace terramech::app {

/// What each task does on its site.
struct CampaignTask {
  bool route = true;             ///< plan a route first (else drive a heading)
  std::string from;              ///< "X,Y" [m]: the route's start or the drive's
  std::string to;                ///< "X,Y" [m]: the route's goal
  std::vector<std::string> via;  ///< "X,Y" each
  std::string cost = "energy";   ///< the route's cost
  /// A start or goal in a no-go cell (under a rock) moves to the nearest go cell this near.
  std::string snap = "2 m";
  bool drive = true;         ///< drive the route (else the route only)
  std::string heading;       ///< without a route: the drive's heading
  std::string distance;      ///< without a route: how far to drive
  std::string dt = "0.1 s";  ///< the drive's time step
  std::string lookahead;     ///< the route follower's; empty: its default
};

/// A campaign file, read and checked.
struct Campaign {
  std::string id;
  std::string origin;                 ///< the file, for messages
  SiteInputs site;                    ///< the site model (its seed replaced per site)
  std::size_t sites = 1;              ///< how many sites
  std::uint64_t seed = 1;             ///< the campaign's seed
  std::vector<std::string> vehicles;  ///< ids or paths (resolved from the file's folder)
  std::vector<std::string> soils;     ///< ids or paths; with soil_map, its one name "map:FILE"
  /// `sites.soil_map`: the soil-map rules file (terrain generate's), resolved from the file's
  /// folder; each site gets its own map from them, and it takes the place of `soils`. Empty for
  /// none.
  std::string soil_map;
  std::string vehicle_dir, soil_dir;  ///< as the commands' options
  CampaignTask task;
  EvaluationInputs evaluation;  ///< `settings`: speed, equilibrium, model, ...
};

/// Reads a campaign file (docs/campaigns.md): every key checked, errors naming the file, line
/// and key; the site model checked by generating nothing.
/// @throws InputError for a bad file
[[nodiscard]] Campaign load_campaign(const std::filesystem::path& path,
                                     const std::string& vehicle_dir = {},
                                     const std::string& soil_dir = {});

/// The same from YAML text; `origin` names it in messages, `base` resolves relative paths.
/// @throws InputError for bad text
[[nodiscard]] Campaign campaign_from_text(std::string_view text, const std::string& origin,
                                          const std::filesystem::path& base = {},
                                          const std::string& vehicle_dir = {},
                                          const std::string& soil_dir = {});

/// How many tasks: sites x vehicles x soils, ordered site by site, then vehicle, then soil.
[[nodiscard]] std::size_t task_count(const Campaign& campaign);

/// The seed of site `site` (0-based): SplitMix64 of the campaign seed XOR SplitMix64 of the
/// index, so that every design meets the same sites.
[[nodiscard]] std::uint64_t site_seed(const Campaign& campaign, std::size_t site);

/// One task's result: a row of the campaign's CSV.
struct CampaignRow {
  std::size_t task = 0;
  std::uint64_t site_seed = 0;
  std::string vehicle, soil;
  std::string status;       ///< arrived, no route, stuck, tipped over, left the map, reached nodata
  std::string reason;       ///< the failure's word (too steep, rock, soil thrust, ...), "" arrived
  std::string detail;       ///< the failure in one line, "" arrived
  double energy = 0.0;      ///< [J] the drive's (the route's when not driven)
  double time = 0.0;        ///< [s]
  double distance = 0.0;    ///< along the ground [m]
  double max_torque = 0.0;  ///< the largest wheel torque [N m]
  double max_slip = 0.0;    ///< [-]
  double max_sinkage = 0.0;     ///< [m]
  double planned_energy = 0.0;  ///< the route's [J]; 0 without a route
  /// Whether the task reached its goal (status arrived; for a route-only task, found).
  [[nodiscard]] bool success() const { return status == "arrived" || status == "found"; }
};

/// A site of the campaign, generated (the same for every design).
/// @throws InputError for a site model that cannot be generated
[[nodiscard]] Site campaign_site(const Campaign& campaign, std::size_t site);

/// Runs task `task` on `site` (campaign_site of its site index): the same row every time.
/// A task that fails gives a row saying why; only bad input throws.
/// @throws InputError for a vehicle, soil or point that cannot be used
[[nodiscard]] CampaignRow run_campaign_task(const Campaign& campaign, std::size_t task,
                                            const Site& site);

/// The same, generating the site.
[[nodiscard]] CampaignRow run_campaign_task(const Campaign& campaign, std::size_t task);

/// Task `task`'s own page (HTML): its drive page (drive_document: the site in 3-D, the path,
/// the time and per-wheel plots), or its route's page (route_document) when the task plans a
/// route only or finds none. The page a summary's worst task opens as.
/// @throws InputError as run_campaign_task
[[nodiscard]] Document campaign_task_page(const Campaign& campaign, std::size_t task);

/// Runs the tasks `tasks` (indices, in order) on `threads` threads (0: the hardware's), each
/// site generated once per thread that needs it; calls `done` with each row in task order as
/// soon as it and every earlier one are ready.
/// @throws InputError for bad input (the first task's error, after the running ones finish)
void run_campaign(const Campaign& campaign, const std::vector<std::size_t>& tasks, unsigned threads,
                  const std::function<void(const CampaignRow&)>& done);

/// The tasks a run does: `only` alone when given, else every task, less those in `done`.
/// @throws InputError for an `only` that is not a task of the campaign
[[nodiscard]] std::vector<std::size_t> campaign_tasks(const Campaign& campaign,
                                                      std::optional<std::size_t> only,
                                                      const std::vector<CampaignRow>& done);

/// Throws unless `path` may be a campaign's new rows file, or `resume` continues it: an existing
/// file without `resume` is refused (CampaignCsv checks it first; a runner elsewhere, such as
/// the CLI's Dask one, checks it before it starts).
/// @throws InputError naming the file and `--resume`
void check_campaign_csv(const std::filesystem::path& path, bool resume);

/// The rows file of a campaign (`--csv`), written a line at a time as the rows arrive, so that
/// an interrupted campaign loses at most the line being written and resumes from the rest.
class CampaignCsv {
 public:
  /// A new file at `path` (refused when one exists, unless `resume`); with `resume` and a file
  /// there, its complete rows are read (each checked to be this campaign's task) and the file
  /// is cut to them.
  /// @throws InputError for a file that exists without `resume`, or rows of another campaign
  CampaignCsv(const Campaign& campaign, std::filesystem::path path, bool resume);

  /// The rows the file already held (resume), in the file's order.
  [[nodiscard]] const std::vector<CampaignRow>& existing() const { return existing_; }

  /// Appends one row and flushes it to the file.
  /// @throws InputError when the file cannot be written
  void append(const CampaignRow& row);

 private:
  std::filesystem::path path_;
  std::vector<CampaignRow> existing_;
};

/// The CSV's header line (with its newline).
[[nodiscard]] std::string campaign_csv_header();
/// One row as a CSV line (with its newline): the same row, the same bytes.
[[nodiscard]] std::string campaign_csv_line(const CampaignRow& row);
/// Reads the rows of a CSV that campaign_csv_header and campaign_csv_line wrote, keeping the
/// complete lines (a line cut short by an interruption is dropped).
/// @throws InputError naming the file and line for anything else
[[nodiscard]] std::vector<CampaignRow> read_campaign_csv(const std::filesystem::path& path);

/// Quantiles of a sample: the 5th, 50th and 95th percentiles (linear between order statistics,
/// Hyndman and Fan's type 7), or empty for an empty sample.
struct Quantiles {
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;
};
[[nodiscard]] std::optional<Quantiles> quantiles(std::vector<double> sample);

/// The Wilson score interval of `successes` of `trials` at the 95 % level (z = 1.959964),
/// {lo, hi}; {0, 1} for no trials.
[[nodiscard]] std::array<double, 2> wilson_interval(std::size_t successes, std::size_t trials);

/// The statistics of one design (a vehicle on a soil).
struct DesignSummary {
  std::string vehicle, soil;
  std::size_t tasks = 0, successes = 0;
  std::array<double, 2> interval{0.0, 1.0};  ///< Wilson 95 % of the success rate
  /// Over the tasks that reached their goal.
  std::optional<Quantiles> energy, time, max_torque, max_slip, max_sinkage;
  std::map<std::string, std::size_t> failures;  ///< by reason
  std::size_t worst = 0;  ///< the failure that got least far, else the success of most energy
};

/// The designs' statistics, in the order vehicles then soils.
[[nodiscard]] std::vector<DesignSummary> summarize(const Campaign& campaign,
                                                   const std::vector<CampaignRow>& rows);

/// The inputs of `campaign`, as given.
struct CampaignInputs {
  std::string file;  ///< the campaign file
  std::string vehicle_dir, soil_dir;
  std::string threads;  ///< empty: the hardware's threads
  std::string only;     ///< one task alone (its index); empty: all
  std::string csv;      ///< the rows file, written as rows arrive; empty: none
  bool resume = false;  ///< continue the rows file from the rows already in it
  /// With `only`: the task's own page (campaign_task_page) instead of a summary; no rows file.
  /// `campaign --only K` in HTML (docs/campaigns.md).
  bool task_page = false;
};

/// The checks of a campaign run on Dask (the Python package's runner, from either face), before
/// anything is started: a scheduler to use or workers to start, not both; not `threads` (the
/// in-process runner's); `csv` given (the rows go there); not `only` with `resume`.
/// @throws InputError naming the options in the face's words
void check_campaign_on_dask(const CampaignInputs& inputs, bool scheduler, bool workers);

/// The table of CampaignInputs.
[[nodiscard]] Fields fields(CampaignInputs& inputs);

/// A campaign run: the campaign and every row, in task order.
struct CampaignRun {
  Campaign campaign;
  std::vector<CampaignRow> rows;
  std::optional<Document> page;  ///< CampaignInputs::task_page: the task's page (no rows)
};

/// Runs the campaign: the tasks not already in the rows file (all, or `only`), each row
/// appended to the rows file as it comes; `progress` (when set) is called with the rows done
/// and the total after each.
/// @throws InputError for bad input
[[nodiscard]] CampaignRun campaign(
    CampaignInputs inputs, const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The formats of `campaign`'s summary, the default first.
inline const std::vector<std::string> kCampaignFormats{"text", "json", "html"};

/// The summary as a document in `format` (one of kCampaignFormats).
[[nodiscard]] Document campaign_document(const Campaign& campaign,
                                         const std::vector<CampaignRow>& rows,
                                         const std::string& format);

}  // namespace terramech::app
