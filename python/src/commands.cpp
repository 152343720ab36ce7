#include "commands.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "convert.hpp"
#include "fields.hpp"
#include "objects.hpp"
#include "terramech/app/campaign.hpp"
#include "terramech/app/compare.hpp"
#include "terramech/app/drive.hpp"
#include "terramech/app/fit.hpp"
#include "terramech/app/mfp.hpp"
#include "terramech/app/route.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/site.hpp"
#include "terramech/terrain/traversability.hpp"
#include "terramech/terrain/traversability_document.hpp"

namespace terramech::python {
namespace {

// The id or path and directory of a soil given to a command as a Soil, an id or a path.
std::pair<std::string, std::string> soil_of(const py::handle& soil) {
  if (py::isinstance<PySoil>(soil)) {
    const auto& s = soil.cast<const PySoil&>();
    if (s.spec.empty()) {
      throw InputError(
          "soil: a Soil built in Python (Soil(...) or replace()) has no file, which "
          "this function reads; give an id or a path (wheel, track and report take "
          "it)");
    }
    return {s.spec, s.soil_dir};
  }
  return {soil_spec(soil), ""};
}

std::pair<std::string, std::string> vehicle_of(const py::handle& vehicle) {
  if (py::isinstance<PyVehicle>(vehicle)) {
    const auto& v = vehicle.cast<const PyVehicle&>();
    if (v.spec.empty()) {
      throw InputError(
          "vehicle: a Vehicle built in Python (Vehicle(...) or replace()) has no "
          "file, which this function reads; give an id or a path (report takes "
          "it)");
    }
    return {v.spec, v.vehicle_dir};
  }
  return {vehicle_spec(vehicle), ""};
}

// A vehicle given to a command as a Vehicle, an id or a path: its id or path, and the
// directory it was loaded from unless the keywords give one.
void set_vehicle(std::string& spec, std::string& dir, const py::handle& vehicle,
                 const py::kwargs& kwargs) {
  auto [s, d] = vehicle_of(vehicle);
  spec = std::move(s);
  if (!d.empty() && !kwargs.contains("vehicle_dir")) dir = std::move(d);
}

// A soil given to a command as a Soil, an id or a path: its id or path, and the directory it
// was loaded from unless the keywords give one.
void set_soil(std::string& spec, std::string& dir, const py::handle& soil,
              const py::kwargs& kwargs) {
  auto [s, d] = soil_of(soil);
  spec = std::move(s);
  if (!d.empty() && !kwargs.contains("soil_dir")) dir = std::move(d);
}

// The name a DEM given in memory has in the command's output.
constexpr const char* kArrayName = "(height array)";

// A DEM given in memory as the argument `name` ("terrain", "dem"): a 2-D height array with its
// cell size and origin, or the dict of terrain_generate. Empty when it is a path. Heights are
// real numbers: an integer or floating-point array (or a list of numbers), not bools, complex
// numbers, strings or objects, which a cast to float64 would take.
std::optional<HeightGrid> grid_of(const std::string& name, const py::object& terrain,
                                  const py::object& cell_size_arg, const py::object& origin_arg) {
  py::object heights, cell_size = cell_size_arg, origin = origin_arg;
  if (py::isinstance<py::dict>(terrain)) {
    const auto site = terrain.cast<py::dict>();
    if (!site.contains("heights") || !site.contains("cell_size")) {
      throw InputError(name +
                       ": a dict must be a site of terrain_generate, with heights and "
                       "cell_size");
    }
    heights = site["heights"];
    if (cell_size.is_none()) cell_size = site["cell_size"];
    if (origin.is_none() && site.contains("origin")) origin = site["origin"];
  } else if (py::isinstance<py::str>(terrain) ||
             py::isinstance(terrain, py::module_::import("os").attr("PathLike"))) {
    if (!cell_size.is_none() || !origin.is_none()) {
      throw InputError("cell_size, origin: only with a height array (a file has its own grid)");
    }
    return std::nullopt;
  } else {
    heights = terrain;
  }
  const std::string what = name +
                           ": must be a DEM file, a 2-D array of heights [m] or a site of "
                           "terrain_generate, got ";
  check_sequence(name.c_str(), heights);
  py::object given;
  try {
    given = py::module_::import("numpy").attr("asarray")(heights);
  } catch (const py::error_already_set&) {  // a ragged list, a cycle
    throw InputError(what + type_name(heights));
  }
  const std::string kind = py::str(given.attr("dtype").attr("kind")).cast<std::string>();
  if (kind != "i" && kind != "u" && kind != "f") {
    throw InputError(name + ": heights must be real numbers [m] (an integer or float array), got " +
                     (kind == "b"   ? std::string("bools")
                      : kind == "c" ? std::string("complex numbers")
                      : kind == "U" || kind == "S"
                          ? std::string("strings")
                          : "dtype " + py::str(given.attr("dtype")).cast<std::string>()));
  }
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(given);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw InputError(what + type_name(heights));
  if (a.ndim() != 2) {
    throw InputError(name +
                     ": a height array must be 2-D (rows north to south, columns west to "
                     "east), got " +
                     std::to_string(a.ndim()) + "-D");
  }
  HeightGrid g;
  g.geometry.rows = static_cast<std::size_t>(a.shape(0));
  g.geometry.columns = static_cast<std::size_t>(a.shape(1));
  if (g.geometry.rows < 2 || g.geometry.columns < 2) {
    throw InputError(name + ": a height array needs at least 2 x 2 cells, got " +
                     std::to_string(g.geometry.rows) + " x " + std::to_string(g.geometry.columns));
  }
  if (g.geometry.cells() > kMaxGridCells) {
    throw InputError(name + ": at most " + std::to_string(kMaxGridCells) + " cells, got " +
                     std::to_string(g.geometry.cells()));
  }
  if (cell_size.is_none()) {
    throw InputError(
        "cell_size: give the cell size [m] of the height array (a number, or "
        "(x, y))");
  }
  double cx = 0.0, cy = 0.0;
  if (py::isinstance<py::tuple>(cell_size) || py::isinstance<py::list>(cell_size)) {
    if (py::len(cell_size) != 2) throw InputError("cell_size: give one number or two (x, y)");
    cx = number_argument("cell_size", cell_size[py::int_(0)]);
    cy = number_argument("cell_size", cell_size[py::int_(1)]);
  } else {
    cx = cy = number_argument("cell_size", cell_size);
  }
  if (!(cx > 0.0 && cy > 0.0 && std::isfinite(cx) && std::isfinite(cy))) {
    throw InputError("cell_size: must be positive and finite [m], got " + number_text(cx) + ", " +
                     number_text(cy));
  }
  double x0 = 0.0, y0 = 0.0;
  if (!origin.is_none()) {
    if (!(py::isinstance<py::tuple>(origin) || py::isinstance<py::list>(origin)) ||
        py::len(origin) != 2) {
      throw InputError("origin: give the south-west corner (x, y) [m]");
    }
    x0 = number_argument("origin", origin[py::int_(0)]);
    y0 = number_argument("origin", origin[py::int_(1)]);
    if (!std::isfinite(x0) || !std::isfinite(y0)) throw InputError("origin: must be finite");
  }
  g.geometry.cell_x = cx;
  g.geometry.cell_y = cy;
  g.geometry.x_min = x0;
  g.geometry.y_max = y0 + static_cast<double>(g.geometry.rows) * cy;
  const double* data = a.data();
  g.heights.assign(data, data + g.geometry.cells());
  // NaN is a hole (nodata), as in a DEM file (grid.hpp).
  for (std::size_t k = 0; k < g.heights.size(); ++k) {
    if (std::isinf(g.heights[k])) {
      throw InputError(name + ": heights must be finite, or NaN for a hole; row " +
                       std::to_string(k / g.geometry.columns) + ", column " +
                       std::to_string(k % g.geometry.columns) + " is " + number_text(g.heights[k]));
    }
  }
  if (g.nodata_count() == g.heights.size()) {
    throw InputError(name + ": every height is NaN (nodata); there is no terrain");
  }
  return g;
}

py::array_t<double> heights_array(const HeightGrid& g) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(g.geometry.rows), static_cast<py::ssize_t>(g.geometry.columns)});
  std::copy(g.heights.begin(), g.heights.end(), a.mutable_data());
  return a;
}

}  // namespace

py::object mfp(const py::object& vehicle, const py::kwargs& kwargs) {
  app::MfpInputs in;
  const app::Fields fields = app::fields(in);
  if (!vehicle.is_none()) set_vehicle(in.vehicle, in.vehicle_dir, vehicle, kwargs);
  set_fields("mfp", fields, kwargs, {"vehicle"});
  return json_document([&] { return app::mfp(std::move(in), "json"); });
}

py::object compare(const py::object& soil, const py::object& data, const py::kwargs& kwargs) {
  app::CompareInputs in;
  const app::Fields fields = app::fields(in);
  set_soil(in.soil.soil, in.soil.soil_dir, soil, kwargs);
  in.data = path_argument("data", data);
  set_fields("compare", fields, kwargs, {"soil", "data"});
  return json_document([&] { return app::compare(std::move(in), "json"); });
}

py::object fit(const py::object& soil, const py::object& data, const py::object& params,
               const py::kwargs& kwargs) {
  app::FitInputs in;
  const app::Fields fields = app::fields(in);
  set_soil(in.soil.soil, in.soil.soil_dir, soil, kwargs);
  in.data = path_argument("data", data);
  if (py::isinstance<py::str>(params)) {
    in.params = params.cast<std::string>();
  } else if (py::isinstance<py::list>(params) || py::isinstance<py::tuple>(params)) {
    for (const auto& k : params) {
      if (!in.params.empty()) in.params += ',';
      in.params += text_argument("params", k);
    }
  } else {
    throw InputError("params: must be a list of soil keys or one comma-separated string, got " +
                     type_name(params));
  }
  set_fields("fit", fields, kwargs, {"soil", "data", "params"});
  return to_python(
      without_gil([&] { return app::fit_document(app::fit(std::move(in)), "json"); }).json);
}

py::object drive(const py::object& vehicle, const py::object& terrain, const py::object& soil,
                 const py::object& cell_size, const py::object& origin, const py::kwargs& kwargs) {
  app::DriveInputs in;
  const app::Fields fields = app::fields(in);
  set_vehicle(in.vehicle, in.vehicle_dir, vehicle, kwargs);
  in.dem = grid_of("terrain", terrain, cell_size, origin);
  in.terrain = in.dem ? std::string(kArrayName) : path_argument("terrain", terrain);
  if (!soil.is_none()) set_soil(in.soil.soil, in.soil.soil_dir, soil, kwargs);
  set_fields("drive", fields, kwargs, {"terrain", "soil"});
  return to_python(
      without_gil([&] { return app::drive_document(app::drive(std::move(in)), "json"); }).json);
}

py::object route(const py::object& vehicle, const py::object& terrain, const py::object& start,
                 const py::object& goal, const py::object& soil, const py::object& via,
                 const py::object& cell_size, const py::object& origin, const py::kwargs& kwargs) {
  app::RouteInputs in;
  const app::Fields fields = app::fields(in);
  set_vehicle(in.vehicle, in.vehicle_dir, vehicle, kwargs);
  in.dem = grid_of("terrain", terrain, cell_size, origin);
  in.terrain = in.dem ? std::string(kArrayName) : path_argument("terrain", terrain);
  if (!soil.is_none()) set_soil(in.soil.soil, in.soil.soil_dir, soil, kwargs);
  // `from` is a Python keyword: the start and goal are `start` and `goal`, (x, y) [m].
  set_field(*app::find_field(fields, "from"), start);
  set_field(*app::find_field(fields, "to"), goal);
  if (!via.is_none()) {
    if (!py::isinstance<py::list>(via) && !py::isinstance<py::tuple>(via)) {
      throw InputError("via: must be a list of (x, y) points [m], got " + type_name(via));
    }
    for (const auto& point : via) {
      std::string text;
      app::Field one = *app::find_field(fields, "from");
      one.target = &text;
      set_field(one, point);
      in.via.push_back(text);
    }
  }
  set_fields("route", fields, kwargs, {"terrain", "soil", "from", "to", "via"});
  return to_python(
      without_gil([&] { return app::route_document(app::route(std::move(in)), "json"); }).json);
}

py::object terrain_info(const py::object& dem, const py::object& cell_size,
                        const py::object& origin) {
  app::TerrainInfoInputs in;
  in.grid = grid_of("dem", dem, cell_size, origin);
  in.dem = in.grid ? std::string(kArrayName) : path_argument("dem", dem);
  return json_document([&] { return app::terrain_info(std::move(in), "json"); });
}

py::object terrain_stats(const py::object& dem, const py::object& cell_size,
                         const py::object& origin, const py::kwargs& kwargs) {
  app::TerrainStatsInputs in;
  const app::Fields fields = app::fields(in);
  in.grid = grid_of("dem", dem, cell_size, origin);
  in.dem = in.grid ? std::string(kArrayName) : path_argument("dem", dem);
  set_fields("terrain_stats", fields, kwargs);
  return json_document([&] { return app::terrain_stats(std::move(in), "json"); });
}

py::dict terrain_traversability(const py::object& dem, const py::object& vehicle,
                                const py::object& soil, const py::object& cell_size,
                                const py::object& origin, const py::kwargs& kwargs) {
  app::TraversabilityInputs in;
  const app::Fields fields = app::fields(in);
  in.grid = grid_of("dem", dem, cell_size, origin);
  in.dem = in.grid ? std::string(kArrayName) : path_argument("dem", dem);
  set_vehicle(in.vehicle, in.vehicle_dir, vehicle, kwargs);
  if (!soil.is_none()) set_soil(in.soil.soil, in.soil.soil_dir, soil, kwargs);
  set_fields("terrain_traversability", fields, kwargs, {"vehicle", "soil"});
  const std::string dem_name = in.dem;
  const app::TraversabilityRun run =
      without_gil([&] { return app::traversability(std::move(in)); });
  const TraversabilityMap& map = run.map;
  const auto rows = static_cast<py::ssize_t>(map.geometry.rows);
  const auto columns = static_cast<py::ssize_t>(map.geometry.columns);
  py::array_t<bool> traversable({rows, columns});
  py::array_t<double> energy({rows, columns});
  py::array_t<std::uint8_t> verdict({rows, columns});
  bool* t = traversable.mutable_data();
  double* e = energy.mutable_data();
  std::uint8_t* v = verdict.mutable_data();
  for (std::size_t k = 0; k < map.verdicts.size(); ++k) {
    t[k] = map.verdicts[k] == CellVerdict::go;
    e[k] = t[k] ? map.energy_per_metre[k] : std::numeric_limits<double>::quiet_NaN();
    v[k] = static_cast<std::uint8_t>(map.verdicts[k]);
  }
  py::dict out =
      to_python(traversability_json(run.map, run.vehicle, run.options, dem_name, nullptr));
  out["traversable"] = traversable;
  out["energy_per_metre_map"] = energy;
  out["verdict"] = verdict;
  out["verdicts"] = std::vector<std::string>{"go", "too_steep", "rock", "soil", "nodata"};
  return out;
}

py::dict terrain_generate(const py::kwargs& kwargs) {
  app::SiteInputs in;
  const app::Fields fields = app::fields(in);
  set_fields("terrain_generate", fields, kwargs);
  const auto [options, site] = without_gil([&] {
    SiteOptions o = app::site_options(std::move(in));
    Site generated = generate_site(o);
    return std::pair{std::move(o), std::move(generated)};
  });
  py::dict out;
  const GridGeometry& g = site.dem.geometry;
  out["heights"] = heights_array(site.dem);
  out["cell_size"] = g.cell_x;
  out["origin"] = py::make_tuple(g.x_min, g.y_min());
  py::list craters;
  for (const Crater& c : site.craters) {
    py::dict d;
    d["x"] = c.x;
    d["y"] = c.y;
    d["diameter"] = c.diameter;
    d["depth"] = c.depth;
    d["rim_height"] = c.rim_height;
    craters.append(d);
  }
  out["craters"] = craters;
  py::list rocks;
  for (const Rock& r : site.rocks) {
    py::dict d;
    d["x"] = r.x;
    d["y"] = r.y;
    d["diameter"] = r.diameter;
    d["height"] = r.height;
    rocks.append(d);
  }
  out["rocks"] = rocks;
  if (site.soil_map) {
    py::array_t<std::uint16_t> cells(
        {static_cast<py::ssize_t>(g.rows), static_cast<py::ssize_t>(g.columns)});
    std::uint16_t* c = cells.mutable_data();
    for (std::size_t k = 0; k < site.soil_map->cells.size(); ++k)
      c[k] = static_cast<std::uint16_t>(site.soil_map->cells[k]);
    out["soil_map"] = cells;
    out["soils"] = site.soil_map->soils;
  }
  out["hurst"] = options.fbm.hurst;
  out["rms_base"] = options.fbm.rms;
  out["seed"] = options.fbm.seed;
  out["warnings"] = site.warnings;
  return out;
}

py::object campaign(const py::object& file, const py::kwargs& kwargs) {
  app::CampaignInputs in;
  const app::Fields fields = app::fields(in);
  in.file = path_argument("file", file);
  set_fields("campaign", fields, kwargs, {"CAMPAIGN"});
  return json_document([&] {
    const app::CampaignRun run = app::campaign(std::move(in));
    return app::campaign_document(run.campaign, run.rows, "json");
  });
}

namespace {

app::Campaign campaign_of(const py::object& file, const py::object& vehicle_dir,
                          const py::object& soil_dir) {
  const std::string path = path_argument("file", file);
  const std::string vdir = vehicle_dir.is_none() ? "" : path_argument("vehicle_dir", vehicle_dir);
  const std::string sdir = soil_dir.is_none() ? "" : path_argument("soil_dir", soil_dir);
  return without_gil([&] { return app::load_campaign(path, vdir, sdir); });
}

}  // namespace

std::size_t campaign_task_count(const py::object& file, const py::object& vehicle_dir,
                                const py::object& soil_dir) {
  return app::task_count(campaign_of(file, vehicle_dir, soil_dir));
}

std::string campaign_row(const py::object& file, std::size_t task, const py::object& vehicle_dir,
                         const py::object& soil_dir) {
  const app::Campaign c = campaign_of(file, vehicle_dir, soil_dir);
  return without_gil([&] { return app::campaign_csv_line(app::run_campaign_task(c, task)); });
}

std::string campaign_task_page(const py::object& file, std::size_t task,
                               const py::object& vehicle_dir, const py::object& soil_dir) {
  const app::Campaign c = campaign_of(file, vehicle_dir, soil_dir);
  return without_gil([&] { return app::campaign_task_page(c, task).text; });
}

std::vector<std::size_t> campaign_open_csv(const py::object& file, const py::object& csv,
                                           bool resume, const py::object& vehicle_dir,
                                           const py::object& soil_dir) {
  const app::Campaign c = campaign_of(file, vehicle_dir, soil_dir);
  const std::string path = path_argument("csv", csv);
  return without_gil([&] {
    const app::CampaignCsv rows(c, path, resume);
    std::vector<std::size_t> done;
    for (const app::CampaignRow& r : rows.existing())
      done.push_back(r.task);
    return done;
  });
}

py::object campaign_summary(const py::object& file, const py::object& rows_csv,
                            const py::object& vehicle_dir, const py::object& soil_dir) {
  const app::Campaign c = campaign_of(file, vehicle_dir, soil_dir);
  const std::string rows = path_argument("rows_csv", rows_csv);
  return json_document(
      [&] { return app::campaign_document(c, app::read_campaign_csv(rows), "json"); });
}

}  // namespace terramech::python
