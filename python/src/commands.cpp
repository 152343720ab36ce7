#include "commands.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../../cli/compare_command.hpp"
#include "../../cli/drive_command.hpp"
#include "../../cli/fit_command.hpp"
#include "../../cli/mfp_command.hpp"
#include "../../cli/terrain_command.hpp"
#include "convert.hpp"
#include "objects.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/site.hpp"
#include "terramech/terrain/traversability.hpp"

namespace terramech::python {
namespace {

// The text the CLI's command `run` prints on std::cout, captured in memory (no file is
// written); std::cout is restored whatever happens.
template <class Run>
std::string printed_by(Run&& run) {
  std::ostringstream text;
  std::streambuf* const saved = std::cout.rdbuf(text.rdbuf());
  try {
    run();
  } catch (...) {
    std::cout.rdbuf(saved);
    throw;
  }
  std::cout.rdbuf(saved);
  return text.str();
}

// The JSON a command prints, as Python objects.
template <class Run>
py::object json_printed_by(Run&& run) {
  return to_python(json::Value::parse(with_python_warnings([&] { return printed_by(run); })));
}

std::string keyword_of(std::string long_name) {
  for (char& c : long_name)
    if (c == '-') c = '_';
  return long_name;
}

// A command line for one of the CLI's commands, built from Python arguments and parsed by the
// command's own CLI11 parser.
class CommandLine {
 public:
  // `name` is the Python function's ("terrain_stats"), `words` name the command ("terrain",
  // "stats"), `command` is its parser.
  CommandLine(std::string name, std::vector<std::string> words, const CLI::App& command)
      : name_(std::move(name)), command_(command), words_(std::move(words)) {}

  // A positional argument of the command (after `--`, so that a path that begins with `-` is
  // one).
  void positional(const std::string& text) { positionals_.push_back(text); }

  // The option `flag` (with its dashes) set by the module, which a keyword may not set.
  void fixed(const std::string& flag, const std::string& text) {
    taken_.push_back(flag);
    add(flag, text);
  }

  // A long option that no keyword may set (an output file the module never writes).
  void refuse(const std::string& flag) { taken_.push_back(flag); }

  // Every keyword argument as the option of its name.
  void keywords(const py::kwargs& kwargs) {
    for (const auto& [key, value] : kwargs)
      keyword(py::str(key).cast<std::string>(), value);
  }

  // Parses the command line (with --format json) into the options the command was set up with.
  // @throws InputError with the parser's message in the module's words
  void parse(CLI::App& app) {
    std::vector<std::string> args = words_;
    args.insert(args.end(), options_.begin(), options_.end());
    args.push_back("--format=json");
    if (!positionals_.empty()) {
      args.push_back("--");
      args.insert(args.end(), positionals_.begin(), positionals_.end());
    }
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
      app.parse(reversed);
    } catch (const CLI::ParseError& e) {
      throw InputError(name() + ": " + e.what());
    }
  }

 private:
  [[nodiscard]] const std::string& name() const { return name_; }

  [[nodiscard]] bool settable(const CLI::Option& option) const {
    if (option.get_positional() || option.get_lnames().empty()) return false;
    const std::string flag = "--" + option.get_lnames().front();
    if (flag == "--format" || flag == "--output" || flag == "--help" || flag == "--help-all") {
      return false;
    }
    for (const std::string& t : taken_)
      if (t == flag) return false;
    return true;
  }

  [[nodiscard]] std::string known() const {
    std::string list;
    for (const CLI::Option* option : command_.get_options()) {
      if (!settable(*option)) continue;
      list += (list.empty() ? "" : ", ") + keyword_of(option->get_lnames().front());
    }
    return list;
  }

  // The text of one value of an option: numbers as the CLI reads them back exactly (SI; an
  // angle in radians), strings and paths as they are.
  static std::string value_text(const CLI::Option& option, const std::string& keyword,
                                const py::handle& value) {
    if (py::isinstance<py::str>(value)) {
      std::string text = value.cast<std::string>();
      if (text.empty()) {
        throw InputError(keyword + ": must not be an empty string (None leaves it unset)");
      }
      return text;
    }
    if (py::isinstance<py::bool_>(value)) {
      throw InputError(keyword + ": must be a number or a string, got a bool");
    }
    const bool whole = py::isinstance<py::int_>(value);
    if (whole || py::isinstance(value, py::module_::import("numbers").attr("Real"))) {
      const std::string text = whole ? py::str(value).cast<std::string>()
                                     : number_text(number_argument(keyword.c_str(), value));
      return option.get_type_name() == "ANGLE" ? text + " rad" : text;  // bare: degrees
    }
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
        py::isinstance<py::dict>(value)) {
      // A list inside the list (a 2-D array), or a dict: not flattened into one line.
      throw InputError(keyword + ": each value must be a number or a string, got " +
                       type_name(value));
    }
    return path_argument(keyword.c_str(), value);
  }

  // `flag=text`; an empty text as its own argument, which CLI11 reads as the value (it reads
  // the argument after `--flag=` as the value, and that would be the next option).
  void add(const std::string& flag, const std::string& text) {
    if (text.empty()) {
      options_.push_back(flag);
      options_.push_back(text);
    } else {
      options_.push_back(flag + "=" + text);
    }
  }

  void keyword(const std::string& keyword, const py::handle& given) {
    std::string flag = "--" + keyword;
    for (char& c : flag)
      if (c == '_') c = '-';
    const CLI::Option* option = command_.get_option_no_throw(flag);
    if (keyword.find('-') != std::string::npos || option == nullptr || !settable(*option)) {
      throw InputError(name() + ": unknown option \"" + keyword + "\"; known: " + known());
    }
    if (given.is_none()) return;
    // A NumPy array or scalar as the Python list or number it holds.
    const py::object value = py::hasattr(given, "tolist") && !py::isinstance<py::str>(given)
                                 ? given.attr("tolist")()
                                 : py::reinterpret_borrow<py::object>(given);
    if (option->get_expected_max() == 0) {  // a flag
      if (!py::isinstance<py::bool_>(value)) {
        throw InputError(keyword + ": must be True or False, got " + type_name(value));
      }
      if (value.cast<bool>()) options_.push_back(flag);
      return;
    }
    const bool repeatable = option->get_items_expected_max() > 1;
    if (py::isinstance<py::dict>(value)) {
      if (!repeatable) throw InputError(keyword + ": must be a number or a string, got a dict");
      for (const auto& [k, v] : value.cast<py::dict>()) {
        add(flag,
            text_argument((keyword + " key").c_str(), k) + "=" + value_text(*option, keyword, v));
      }
      return;
    }
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      std::string joined;  // "X,Y" of a single option
      for (const auto& v : value) {
        const std::string text = value_text(*option, keyword, v);
        if (repeatable) {
          add(flag, text);
        } else {
          joined += (joined.empty() ? "" : ",") + text;
        }
      }
      if (!repeatable) add(flag, joined);
      return;
    }
    add(flag, value_text(*option, keyword, value));
  }

  std::string name_;
  const CLI::App& command_;
  std::vector<std::string> words_;        // the command's name
  std::vector<std::string> options_;      // --flag=value and --flag
  std::vector<std::string> positionals_;  // after --
  std::vector<std::string> taken_;
};

// The id or path and directory of a soil given to a command as a Soil, an id or a path.
std::pair<std::string, std::string> soil_of(const py::handle& soil) {
  if (py::isinstance<PySoil>(soil)) {
    const auto& s = soil.cast<const PySoil&>();
    return {s.spec, s.soil_dir};
  }
  return {soil_spec(soil), ""};
}

std::pair<std::string, std::string> vehicle_of(const py::handle& vehicle) {
  if (py::isinstance<PyVehicle>(vehicle)) {
    const auto& v = vehicle.cast<const PyVehicle&>();
    return {v.spec, v.vehicle_dir};
  }
  return {vehicle_spec(vehicle), ""};
}

// A soil given to a command's --soil (and --soil-dir, unless the keywords give it).
void add_soil(CommandLine& line, const py::handle& soil, const py::kwargs& kwargs) {
  const auto [spec, dir] = soil_of(soil);
  line.fixed("--soil", spec);
  if (!dir.empty() && !kwargs.contains("soil_dir")) line.fixed("--soil-dir", dir);
}

// A vehicle given to a command: its id or path as the option `flag` ("": the positional), and
// the directory it was loaded from, unless the keywords give one.
void add_vehicle(CommandLine& line, const py::handle& vehicle, const py::kwargs& kwargs,
                 const std::string& flag) {
  const auto [spec, dir] = vehicle_of(vehicle);
  if (flag.empty()) {
    line.positional(spec);
  } else {
    line.fixed(flag, spec);
  }
  if (!dir.empty() && !kwargs.contains("vehicle_dir")) line.fixed("--vehicle-dir", dir);
}

// A soil everywhere, or None: then soil_map=FILE gives the soils, and a keyword may not.
void add_soil_or_map(CommandLine& line, const py::object& soil, const py::kwargs& kwargs) {
  if (!soil.is_none()) {
    add_soil(line, soil, kwargs);
  } else {
    line.refuse("--soil");
  }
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
  for (std::size_t k = 0; k < g.heights.size(); ++k) {
    if (!std::isfinite(g.heights[k])) {
      throw InputError(name + ": heights must be finite; row " +
                       std::to_string(k / g.geometry.columns) + ", column " +
                       std::to_string(k % g.geometry.columns) + " is " + number_text(g.heights[k]));
    }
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
  cli::MfpOptions o;
  CLI::App app;
  const CLI::App& cmd = *cli::setup_mfp(app, o);
  CommandLine line("mfp", {"mfp"}, cmd);
  if (!vehicle.is_none()) {
    add_vehicle(line, vehicle, kwargs, "--vehicle");
  } else {
    line.refuse("--vehicle");
  }
  line.keywords(kwargs);
  line.parse(app);
  return json_printed_by([&] { (void)cli::run_mfp(o); });
}

py::object compare(const py::object& soil, const py::object& data, const py::kwargs& kwargs) {
  cli::CompareOptions o;
  CLI::App app;
  const CLI::App& cmd = *cli::setup_compare(app, o);
  CommandLine line("compare", {"compare"}, cmd);
  add_soil(line, soil, kwargs);
  line.fixed("--data", path_argument("data", data));
  line.keywords(kwargs);
  line.parse(app);
  return json_printed_by([&] { (void)cli::run_compare(o); });
}

py::object fit(const py::object& soil, const py::object& data, const py::object& params,
               const py::kwargs& kwargs) {
  cli::FitCommandOptions o;
  CLI::App app;
  const CLI::App& cmd = *cli::setup_fit(app, o);
  CommandLine line("fit", {"fit"}, cmd);
  add_soil(line, soil, kwargs);
  line.fixed("--data", path_argument("data", data));
  std::string keys;
  if (py::isinstance<py::str>(params)) {
    keys = params.cast<std::string>();
  } else if (py::isinstance<py::list>(params) || py::isinstance<py::tuple>(params)) {
    for (const auto& k : params)
      keys += (keys.empty() ? "" : ",") + text_argument("params", k);
  } else {
    throw InputError("params: must be a list of soil keys or one comma-separated string, got " +
                     type_name(params));
  }
  line.fixed("--params", keys);
  line.keywords(kwargs);
  line.parse(app);
  return json_printed_by([&] { (void)cli::run_fit(o); });
}

py::object drive(const py::object& vehicle, const py::object& terrain, const py::object& soil,
                 const py::object& cell_size, const py::object& origin, const py::kwargs& kwargs) {
  cli::DriveCommandOptions o;
  CLI::App app;
  const CLI::App& cmd = *cli::setup_drive(app, o);
  CommandLine line("drive", {"drive"}, cmd);
  add_vehicle(line, vehicle, kwargs, "");
  std::optional<HeightGrid> grid = grid_of("terrain", terrain, cell_size, origin);
  line.fixed("--terrain", grid ? std::string(kArrayName) : path_argument("terrain", terrain));
  add_soil_or_map(line, soil, kwargs);
  line.keywords(kwargs);
  line.parse(app);
  o.dem = std::move(grid);
  return json_printed_by([&] { (void)cli::run_drive(o); });
}

py::object terrain_stats(const py::object& dem, const py::object& cell_size,
                         const py::object& origin, const py::kwargs& kwargs) {
  cli::TerrainOptions o;
  CLI::App app;
  CLI::App& terrain = *cli::setup_terrain(app, o);
  const CLI::App& cmd = *terrain.get_subcommand("stats");
  CommandLine line("terrain_stats", {"terrain", "stats"}, cmd);
  std::optional<HeightGrid> grid = grid_of("dem", dem, cell_size, origin);
  line.positional(grid ? std::string(kArrayName) : path_argument("dem", dem));
  line.keywords(kwargs);
  line.parse(app);
  o.stats.grid = std::move(grid);
  return json_printed_by([&] { (void)cli::run_terrain_stats(o.stats); });
}

py::dict terrain_traversability(const py::object& dem, const py::object& vehicle,
                                const py::object& soil, const py::object& cell_size,
                                const py::object& origin, const py::kwargs& kwargs) {
  cli::TerrainOptions o;
  CLI::App app;
  CLI::App& terrain = *cli::setup_terrain(app, o);
  const CLI::App& cmd = *terrain.get_subcommand("traversability");
  CommandLine line("terrain_traversability", {"terrain", "traversability"}, cmd);
  std::optional<HeightGrid> grid = grid_of("dem", dem, cell_size, origin);
  line.positional(grid ? std::string(kArrayName) : path_argument("dem", dem));
  add_vehicle(line, vehicle, kwargs, "--vehicle");
  add_soil_or_map(line, soil, kwargs);
  line.fixed("--output", "traversability.tif");  // required by the parser; nothing is written
  line.keywords(kwargs);
  line.parse(app);
  o.traversability.grid = std::move(grid);
  const cli::TraversabilityRun run =
      with_python_warnings([&] { return cli::traversability_run(o.traversability); });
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
  py::dict out = to_python(cli::traversability_json(run, o.traversability.dem, nullptr));
  out["traversable"] = traversable;
  out["energy_per_metre_map"] = energy;
  out["verdict"] = verdict;
  out["verdicts"] = std::vector<std::string>{"go", "too_steep", "rock", "soil"};
  return out;
}

py::dict terrain_generate(const py::kwargs& kwargs) {
  cli::TerrainOptions o;
  CLI::App app;
  CLI::App& terrain = *cli::setup_terrain(app, o);
  const CLI::App& cmd = *terrain.get_subcommand("generate");
  CommandLine line("terrain_generate", {"terrain", "generate"}, cmd);
  // Required by the parser (the soil map's output with soil-map rules); nothing is written.
  line.fixed("--output", "site.tif");
  if (kwargs.contains("soil_map") && !kwargs["soil_map"].is_none()) {
    line.fixed("--soil-map-output", "soil-map.tif");
  }
  for (const char* file : {"--soil-map-output", "--rocks-csv", "--craters-csv"})
    line.refuse(file);
  line.keywords(kwargs);
  line.parse(app);
  const SiteOptions options = cli::site_options(o.generate);
  Site site;
  {
    py::gil_scoped_release release;
    site = generate_site(options);
  }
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

}  // namespace terramech::python
