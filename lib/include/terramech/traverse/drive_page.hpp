#pragma once
/// @file drive_page.hpp
/// The documents of a traverse (docs/json.md, `drive`): JSON, CSV, text and the HTML page with
/// the path over the hillshade and time plots.

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/io/scene_view.hpp"

#include "terramech/terrain/grid.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// Which of a traverse's steps its documents list (`drive --steps`, docs/traverse.md,
/// "Output"): every one, none, every n-th, or one each time the distance travelled passes the
/// next multiple of a length. It thins the documents only: the simulation and its summary are
/// the same whatever it is.
struct StepSelection {
  enum class Kind { all, none, every_count, every_distance };
  Kind kind = Kind::all;
  std::size_t count = 1;     ///< every_count: steps 0, count, 2 count, ... and the last
  double distance = 0.0;     ///< every_distance [m] (> 0)
  std::string text = "all";  ///< as given (`"every:10"`), for the documents
};

/// The indices into `result.steps` (increasing) of the steps `selection` lists. all: every
/// step; none: no step; every_count n: steps 0, n, 2n, ... and the last; every_distance d: the
/// first step, each step at which the distance travelled along the ground (the steps' speed
/// times their time step, as DriveResult::distance) has passed the next multiple of d after the
/// last step kept, and the last step.
[[nodiscard]] std::vector<std::size_t> written_steps(const DriveResult& result,
                                                     const StepSelection& selection);

/// The traverse as JSON: `summary` (with the settings it used) and `steps` with each wheel's
/// figures, each wheel with its `axle` and `rut` (from 0) and its `label` (element_label);
/// SI units and radians. Only the steps `selection` lists are written; `steps_selection` (its
/// text) and `steps_written` (their count) say so beside the summary, whose `steps` is the count
/// simulated.
[[nodiscard]] json::Value drive_json(const DriveResult& result, const Vehicle& vehicle,
                                     const DriveOptions& options, const SoilMap& map,
                                     const StepSelection& selection = {});

/// The bytes json::dump(drive_json(...)) gives, handed to `sink` in pieces of about 64 kB as
/// they are written, without the JSON tree (the steps are 3 kB each; a 90 m drive has 45 MB of
/// them): the summary through the JSON value, the steps by a writer of their own, which writes
/// numbers with nlohmann/json's own shortest-round-trip routine and strings as nlohmann/json
/// escapes them. tests/test_drive.cpp compares the two byte for byte.
/// @throws InputError for a non-finite number, as json::dump does, before anything is handed to
///   the sink
void write_drive_json(const DriveResult& result, const Vehicle& vehicle,
                      const DriveOptions& options, const SoilMap& map,
                      const StepSelection& selection,
                      const std::function<void(std::string_view)>& sink);

/// The bytes of write_drive_json, in one string.
/// @throws InputError for a non-finite number
[[nodiscard]] std::string drive_json_text(const DriveResult& result, const Vehicle& vehicle,
                                          const DriveOptions& options, const SoilMap& map,
                                          const StepSelection& selection = {});

/// One row per step (`t_s,x_m,...`, then `wheel_axle_A_rut_R_normal_load_N,...` for each
/// wheel, its prefix element_column's), of the steps `selection` lists.
[[nodiscard]] std::string drive_csv(const DriveResult& result, const Vehicle& vehicle,
                                    const StepSelection& selection = {});

/// The summary as text (degrees), for the traverse over the DEM named `terrain`.
[[nodiscard]] std::string drive_text(const DriveResult& result, const Vehicle& vehicle,
                                     const DriveOptions& options, const std::string& terrain);

/// One self-contained page: the warnings under the heading, the summary, the path (and the
/// wheels' tracks, the start, the end, and the options' waypoints [m], or the planned route they
/// come from as a dashed line) drawn at least 900 px wide over
/// the DEM's hillshade coloured by soil, with a scale bar; a 3-D view of the site with the rover
/// posed at each step (drive_scene); the elevation and the power against the distance along the
/// path; speed and power against time, and slip and torque per wheel as small multiples (one
/// plot a wheel, one y scale for all). The path, the 3-D view and the plots are drawn through
/// the steps `selection` lists; the summary table is the whole traverse's, with the steps
/// simulated and written.
[[nodiscard]] std::string drive_page(const DriveResult& result, const Vehicle& vehicle,
                                     const HeightGrid& dem, const SoilMap& soils,
                                     const DriveOptions& options, const std::string& terrain,
                                     const std::string& model, const StepSelection& selection = {});

/// The traverse as a 3-D scene (io/scene_view.hpp): the DEM's mesh coloured by the soils, the
/// body's path and each wheel's track, at most kScenePoses poses (sampled evenly, the last
/// kept), coloured by the electrical power [W], the largest slip [-], the largest sinkage [m]
/// or the pitch [deg]; the rover as a box over its wheels (wheel_positions, the wheels'
/// diameter and width; the body the vehicle's length and width when given, else the wheelbase
/// plus a wheel and the track plus a wheel width).
[[nodiscard]] io::Scene drive_scene(const DriveResult& result, const Vehicle& vehicle,
                                    const HeightGrid& dem, const SoilMap& soils);

}  // namespace terramech
