#pragma once
// The CLI's commands from Python: mfp, compare, fit, drive and terrain. Each keyword argument is
// the command's option of that name (slip_limit sets --slip-limit), read by the command's own
// parser, so that every check is the CLI's; the command runs with its output in memory and its
// JSON comes back as Python objects. Numbers are SI, angles radians.

#include <pybind11/pybind11.h>

namespace terramech::python {

namespace py = pybind11;

/// `terramech mfp --format json`: the mean free path among rocks, for `vehicle` (a Vehicle, an
/// id or a path; None: give `diagonal`) and mfp's options.
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object mfp(const py::object& vehicle, const py::kwargs& options);

/// `terramech compare --format json`: the wheel models against the measured wheel tests in
/// `data` (a CSV path), on `soil` (a Soil, an id or a path).
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object compare(const py::object& soil, const py::object& data,
                                 const py::kwargs& options);

/// `terramech fit --format json`: the soil parameters `params` (a list of soil keys, or one
/// comma-separated string) fitted to the wheel tests in `data`, from `soil`; `fix` and `error`
/// may be dicts (key: value with its unit).
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object fit(const py::object& soil, const py::object& data,
                             const py::object& params, const py::kwargs& options);

/// `terramech drive --format json`: `vehicle` driven over `terrain`, a DEM file, a 2-D height
/// array [m] (row 0 the northern row, with `cell_size` [m] and `origin`, the south-west corner
/// (x, y) [m], default (0, 0)) or the dict of terrain_generate, on `soil` (a Soil, an id or a
/// path; None: give soil_map); `start` (x, y) [m].
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object drive(const py::object& vehicle, const py::object& terrain,
                               const py::object& soil, const py::object& cell_size,
                               const py::object& origin, const py::kwargs& options);

/// `terramech route --format json`: the least-cost route of `vehicle` over `terrain` (as drive
/// takes it) from `start` to `goal`, (x, y) [m] each, through the points `via` in order, on
/// `soil` (or soil_map); the other options of route as keywords (cost, rocks_csv, speed, ...).
/// A route not found is the document with status "no_route", not an error.
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object route(const py::object& vehicle, const py::object& terrain,
                               const py::object& start, const py::object& goal,
                               const py::object& soil, const py::object& via,
                               const py::object& cell_size, const py::object& origin,
                               const py::kwargs& options);

/// `terramech terrain info --format json` of `dem` (a path, a height array or a site).
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object terrain_info(const py::object& dem, const py::object& cell_size,
                                      const py::object& origin);

/// `terramech terrain stats --format json` of `dem`: a DEM file, a height array (with
/// `cell_size` and `origin`, as drive) or the dict of terrain_generate.
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object terrain_stats(const py::object& dem, const py::object& cell_size,
                                       const py::object& origin, const py::kwargs& options);

/// `terramech terrain traversability` of `vehicle` on `dem` (a file, a height array with
/// `cell_size` and `origin`, or a terrain_generate site) and `soil` (or soil_map=FILE): its JSON
/// summary (`map` null: nothing is written) with the map as arrays of the DEM's shape:
/// `traversable` (bool), `energy_per_metre_map` [J/m] (NaN where not traversable) and `verdict`
/// (uint8 codes into `verdicts`: go, too_steep, rock, soil).
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::dict terrain_traversability(const py::object& dem, const py::object& vehicle,
                                              const py::object& soil, const py::object& cell_size,
                                              const py::object& origin, const py::kwargs& options);

/// The site of `terramech terrain generate` with its options (size [m], resolution [m], hurst,
/// rms [m], seed, craters, rocks, ...), in memory: a dict with `heights` (rows x columns [m],
/// row 0 northern), `cell_size` [m], `origin` (south-west corner [m]), `craters` and `rocks`
/// (lists of dicts [m]), `soil_map` and `soils` with `soil_rules`, and `warnings`.
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::dict terrain_generate(const py::kwargs& options);

/// `terramech.campaign(file, **options)`: the campaign's JSON summary, run in-process.
[[nodiscard]] py::object campaign(const py::object& file, const py::kwargs& options);

/// The number of tasks of a campaign file.
[[nodiscard]] std::size_t campaign_task_count(const py::object& file, const py::object& vehicle_dir,
                                              const py::object& soil_dir);

/// Task `task` of a campaign file, run alone: its CSV line (the same bytes as in a whole run).
[[nodiscard]] std::string campaign_row(const py::object& file, std::size_t task,
                                       const py::object& vehicle_dir, const py::object& soil_dir);

/// Task `task`'s own page (HTML text): its drive page, or its route's (app::campaign_task_page).
[[nodiscard]] std::string campaign_task_page(const py::object& file, std::size_t task,
                                             const py::object& vehicle_dir,
                                             const py::object& soil_dir);

/// Opens a campaign's rows file as `terramech campaign --csv` does (a new file, or with
/// `resume` the complete rows kept and checked); returns the tasks already there.
[[nodiscard]] std::vector<std::size_t> campaign_open_csv(const py::object& file,
                                                         const py::object& csv, bool resume,
                                                         const py::object& vehicle_dir,
                                                         const py::object& soil_dir);

/// The JSON summary of a campaign file's rows in `rows_csv`.
[[nodiscard]] py::object campaign_summary(const py::object& file, const py::object& rows_csv,
                                          const py::object& vehicle_dir,
                                          const py::object& soil_dir);

}  // namespace terramech::python
