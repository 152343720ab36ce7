// Raster files of the terrain layer: the public entry points, their checks and the atomic
// writes. The formats themselves are in gdal_raster.cpp, pgm.cpp and esri_ascii.cpp
// (a plain ESRI ASCII grid is read there without GDAL).
#include "terramech/terrain/raster_io.hpp"
#include "terramech/io/format.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "terrain/raster_internal.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech {
namespace detail {

std::string shortest(double v) {
  return round_trip_number(v);
}

void check_readable_file(const std::filesystem::path& path) {
  check_input_file(path);
}

std::string read_binary_file(const std::filesystem::path& path, std::size_t max_bytes) {
  return read_binary_input_file(path, max_bytes,
                                "the " + std::to_string(max_bytes) + " bytes a raster of at most " +
                                    std::to_string(kMaxGridCells) + " cells may have");
}

void check_geometry(const GridGeometry& g, const std::string& where) {
  if (g.columns == 0 || g.rows == 0 || g.columns > kMaxGridCells || g.rows > kMaxGridCells ||
      g.cells() > kMaxGridCells) {
    throw InputError(where + ": a raster must have 1 to " + std::to_string(kMaxGridCells) +
                     " cells, got " + std::to_string(g.columns) + " x " + std::to_string(g.rows));
  }
  if (!std::isfinite(g.cell_x) || !std::isfinite(g.cell_y) || g.cell_x <= 0 || g.cell_y <= 0) {
    throw InputError(where + ": the cell size must be finite and above 0 m, got " +
                     (std::isfinite(g.cell_x) ? shortest(g.cell_x) : "not finite") + " m by " +
                     (std::isfinite(g.cell_y) ? shortest(g.cell_y) : "not finite") + " m");
  }
  if (!std::isfinite(g.x_min) || !std::isfinite(g.y_max) || !std::isfinite(g.y_min())) {
    throw InputError(where + ": the origin (x_min, y_max) must be finite");
  }
}

void check_soil_cells(const GridGeometry& geometry, const std::vector<double>& cells,
                      std::size_t soils, const std::string& origin) {
  std::size_t bad = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double v = cells[i];
    if (!(v >= 0.0 && v < static_cast<double>(soils) && v == std::floor(v))) {
      if (bad++ == 0) first = i;
    }
  }
  if (bad == 0) return;
  const double v = cells[first];
  throw InputError(
      origin + ": " + std::to_string(bad) + (bad == 1 ? " cell does" : " cells do") +
      " not index the " + std::to_string(soils) + " soils of the id table (0 to " +
      std::to_string(soils - 1) + "), the first at column " +
      std::to_string(first % geometry.columns) + ", row " +
      std::to_string(first / geometry.columns) + " is " +
      (std::isfinite(v) ? shortest(v) : std::string(std::isnan(v) ? "NaN" : "infinite")));
}

}  // namespace detail

namespace {

using detail::shortest;

std::string output_where(const std::filesystem::path& path, const std::string& option) {
  return option + ": \"" + one_line(path.string()) + "\"";
}

// Writes a raster and its sidecar, which records the raster's identity (raster_bytes,
// raster_fnv1a: the reader refuses a pair that does not match). Both temporary files are
// opened and filled, and the raster's bytes written out, before either is renamed: a failed
// write (a full disk, a file size limit) or an unwritable target leaves the old pair as it
// was. Then the sidecar is renamed into place and the raster after it: a kill between the two
// leaves the new sidecar beside the old raster, which the reader refuses (the identity
// differs) rather than read with the new scale.
void write_pair(const std::filesystem::path& path, const std::string& bytes,
                const std::string& sidecar_text, const std::string& option) {
  AtomicFile sidecar(raster_sidecar_path(path), option);
  AtomicFile raster(path, option);
  sidecar.stream() << sidecar_text;
  raster.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  for (AtomicFile* file : {&raster, &sidecar}) {
    // A write that failed: commit() gives its error and renames nothing.
    if (!file->stream().flush()) file->commit();
  }
  sidecar.commit();
  raster.commit();
}

void require_square(const GridGeometry& g, const std::string& where) {
  if (g.cell_x != g.cell_y) {
    throw InputError(where + ": an ESRI ASCII grid needs square cells, got " + shortest(g.cell_x) +
                     " m by " + shortest(g.cell_y) + " m; write a GeoTIFF (.tif) or a PGM (.pgm)");
  }
}

// The first cell of `values` for which `bad` holds, and how many there are.
template <typename Bad>
std::pair<std::size_t, std::size_t> find_bad(const std::vector<double>& values, Bad bad) {
  std::size_t count = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (bad(values[i]) && count++ == 0) first = i;
  }
  return {count, first};
}

std::string cell_name(const GridGeometry& g, std::size_t i) {
  return "column " + std::to_string(i % g.columns) + ", row " + std::to_string(i / g.columns);
}

bool is_metres(std::string unit) {
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return unit.empty() || unit == "m" || unit == "metre" || unit == "metres" || unit == "meter" ||
         unit == "meters";
}

// Throws unless every height of a DEM read from `where` is finite and within
// kMaxPlausibleHeight: a corrupt raster GDAL decodes without an error (docs/safety.md) or
// heights in another unit are refused, not used.
void check_plausible_heights(const HeightGrid& grid, const std::string& where) {
  const GridGeometry& g = grid.geometry;
  if (const auto [count, first] = find_bad(grid.heights, [](double v) { return std::isinf(v); });
      count > 0) {
    throw InputError(where + ": " + std::to_string(count) +
                     (count == 1 ? " height is" : " heights are") + " infinite, the first at " +
                     cell_name(g, first));
  }
  if (grid.nodata_count() == grid.heights.size()) {
    throw InputError(where + ": every one of its " + std::to_string(g.cells()) +
                     " cells is nodata; there is no terrain to use");
  }
  const auto [count, first] =
      find_bad(grid.heights, [](double v) { return std::fabs(v) > kMaxPlausibleHeight; });
  if (count == 0) return;
  throw InputError(
      where + ": " + std::to_string(count) + (count == 1 ? " height is" : " heights are") +
      " outside the plausible -100000 m to 100000 m, the first at " + cell_name(g, first) + " is " +
      shortest(grid.heights[first]) + " m (a corrupt raster, or heights not in metres?)");
}

// The bytes of a PGM and the text of its sidecar.
struct PgmPair {
  std::string pgm;
  std::string sidecar;
  std::string sidecar_origin;
};

PgmPair read_pgm_pair(const std::filesystem::path& path) {
  constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;
  PgmPair pair;
  pair.pgm = detail::read_binary_file(path, 2 * kMaxGridCells + kMaxHeaderBytes);
  const std::filesystem::path sidecar = raster_sidecar_path(path);
  pair.sidecar_origin = sidecar.string();
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(sidecar, ec))) {
    throw InputError(one_line(path.string()) + ": the sidecar \"" + one_line(sidecar.string()) +
                     "\" is missing; a PGM raster needs it (format, cell sizes, origin and, for "
                     "a DEM, the height offset and step)");
  }
  pair.sidecar = read_input_file(sidecar);
  return pair;
}

// The id table of the metadata item TERRAMECH_SOILS ("0=marssim-sand;1=jsc-1a").
std::vector<std::string> parse_soils_item(const std::string& item, const std::string& where) {
  const std::string prefix = where + ": metadata item TERRAMECH_SOILS: ";
  std::map<std::size_t, std::string> table;
  std::size_t start = 0;
  while (start <= item.size()) {
    const std::size_t end = std::min(item.find(';', start), item.size());
    const std::string entry = item.substr(start, end - start);
    const std::size_t eq = entry.find('=');
    std::size_t index = 0;
    const char* last = entry.data() + (eq == std::string::npos ? 0 : eq);
    const auto [ptr, ec] = std::from_chars(entry.data(), last, index);
    const std::string id = eq == std::string::npos ? "" : entry.substr(eq + 1);
    if (eq == std::string::npos || eq == 0 || ec != std::errc{} || ptr != last || index >= 65536 ||
        !is_valid_id(id)) {
      throw InputError(prefix + "each entry must be INDEX=SOIL-ID (\"0=marssim-sand\"), got \"" +
                       one_line(entry) + "\"");
    }
    if (!table.emplace(index, id).second) {
      throw InputError(prefix + "index " + std::to_string(index) + " is given twice");
    }
    start = end + 1;
  }
  std::vector<std::string> soils;
  for (const auto& [index, id] : table) {
    if (index != soils.size()) {
      throw InputError(prefix + "the indices must be 0 to " + std::to_string(table.size() - 1) +
                       ", got " + std::to_string(index) + " without " +
                       std::to_string(soils.size()));
    }
    soils.push_back(id);
  }
  return soils;
}

std::string soils_item(const std::vector<std::string>& soils) {
  std::string item;
  for (std::size_t i = 0; i < soils.size(); ++i) {
    if (i > 0) item += ';';
    item += std::to_string(i) + "=" + soils[i];
  }
  return item;
}

}  // namespace

std::filesystem::path raster_sidecar_path(const std::filesystem::path& path) {
  std::filesystem::path sidecar = path;
  sidecar += ".yaml";
  return sidecar;
}

RasterFormat raster_format_for(const std::filesystem::path& path, const std::string& option) {
  const std::string ext = lower_extension(path);
  if (ext == ".tif" || ext == ".tiff") return RasterFormat::geotiff;
  if (ext == ".asc") return RasterFormat::esri_ascii;
  if (ext == ".pgm") return RasterFormat::pgm;
  throw InputError(option +
                   ": the file extension must be .tif, .tiff (GeoTIFF), .asc (ESRI ASCII "
                   "grid) or .pgm (16-bit PGM), got " +
                   (ext.empty() ? std::string("none") : "\"" + one_line(ext) + "\"") + " (\"" +
                   one_line(path.string()) + "\")");
}

HeightGrid read_dem(const std::filesystem::path& path) {
  const std::string where = one_line(path.string());
  if (lower_extension(path) == ".pgm") {
    const PgmPair pair = read_pgm_pair(path);
    HeightGrid grid = detail::decode_pgm_dem(pair.pgm, where, pair.sidecar, pair.sidecar_origin);
    check_plausible_heights(grid, where);
    return grid;
  }
  detail::GdalRaster raster = detail::read_raster_band(path);
  if (!is_metres(raster.unit)) {
    throw InputError(where + ": the heights are in \"" + one_line(raster.unit) +
                     "\", not metres; convert them (gdal_calc or gdal_translate -scale)");
  }
  // terramech's own rasters that hold no heights.
  if (raster.soils) {
    throw InputError(where +
                     " is a soil map (it has the TERRAMECH_SOILS table), not a DEM; give it as "
                     "--soil-map with its DEM");
  }
  for (const char* layer : {"traversable", "energy_per_metre", "verdict"}) {
    if (raster.description == layer) {
      throw InputError(where + " is a traversability map (band 1 is its \"" + raster.description +
                       "\" layer), not a DEM; draw it with terrain traversability -o map.png or "
                       "map.html");
    }
  }
  // The nodata cells (and NaN heights) are holes: NaN in the grid (grid.hpp).
  if (raster.nodata) {
    const double nodata = *raster.nodata;
    // As GDAL compares them: a Float32 band holds the nodata value rounded to Float32.
    const auto as_float = static_cast<float>(nodata);
    for (double& v : raster.values) {
      if (v == nodata || static_cast<float>(v) == as_float) {
        v = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  const GridGeometry& g = raster.geometry;
  HeightGrid grid;
  grid.geometry = g;
  grid.heights = std::move(raster.values);
  for (double& h : grid.heights)
    h = h * raster.scale + raster.offset;
  check_plausible_heights(grid, where);
  return grid;
}

void write_dem(const std::filesystem::path& path, const HeightGrid& grid,
               const std::string& option) {
  const RasterFormat format = raster_format_for(path, option);
  const std::string where = output_where(path, option);
  const GridGeometry& g = grid.geometry;
  detail::check_geometry(g, where);
  if (grid.heights.size() != g.cells()) {
    throw InputError(where + ": the grid has " + std::to_string(grid.heights.size()) +
                     " heights for " + std::to_string(g.cells()) + " cells");
  }
  constexpr double kMaxFloat = static_cast<double>(std::numeric_limits<float>::max());
  const auto [count, first] =
      find_bad(grid.heights, [](double v) { return std::isinf(v) || std::fabs(v) > kMaxFloat; });
  if (count > 0) {
    throw InputError(where + ": " + std::to_string(count) +
                     (count == 1 ? " height is" : " heights are") +
                     " infinite or beyond Float32, the first at " + cell_name(g, first));
  }
  const std::size_t holes = grid.nodata_count();
  if (holes == grid.heights.size()) {
    throw InputError(where + ": every cell is nodata; there is no terrain to write");
  }
  switch (format) {
    case RasterFormat::geotiff: {
      // Holes as NaN, the band's nodata value.
      const std::optional<double> nodata =
          holes > 0 ? std::optional<double>(std::numeric_limits<double>::quiet_NaN())
                    : std::nullopt;
      const std::string bytes =
          detail::encode_geotiff(g, false, {{"height", &grid.heights, "m"}}, nodata, {}, where);
      write_file_atomically(path, bytes, option);
      return;
    }
    case RasterFormat::esri_ascii:
      require_square(g, where);
      write_file_atomically(path, detail::encode_esri_ascii(g, grid.heights), option);
      return;
    case RasterFormat::pgm: {
      if (holes > 0) {
        throw InputError(where + ": a PGM has no nodata value, and " + std::to_string(holes) +
                         (holes == 1 ? " cell has" : " cells have") +
                         " no height; write a .tif or .asc");
      }
      const auto [lo, hi] = std::minmax_element(grid.heights.begin(), grid.heights.end());
      const double offset = *lo;
      const double step = (*hi - *lo) / 65535.0;
      std::vector<std::uint16_t> counts(grid.heights.size(), 0);
      if (step > 0.0) {
        for (std::size_t i = 0; i < counts.size(); ++i) {
          const double c = std::round((grid.heights[i] - offset) / step);
          counts[i] = static_cast<std::uint16_t>(std::clamp(c, 0.0, 65535.0));
        }
      }
      const std::string pgm = detail::encode_pgm(g.columns, g.rows, counts);
      write_pair(path, pgm, detail::dem_sidecar_text(g, offset, step, detail::raster_identity(pgm)),
                 option);
      return;
    }
  }
}

SoilMap read_soil_map(const std::filesystem::path& path) {
  const std::string where = one_line(path.string());
  if (lower_extension(path) == ".pgm") {
    const PgmPair pair = read_pgm_pair(path);
    return detail::decode_pgm_soil_map(pair.pgm, where, pair.sidecar, pair.sidecar_origin);
  }
  const detail::GdalRaster raster = detail::read_raster_band(path);
  SoilMap map;
  map.geometry = raster.geometry;
  const std::filesystem::path sidecar = raster_sidecar_path(path);
  if (raster.soils && lower_extension(path) != ".asc") {
    map.soils = parse_soils_item(*raster.soils, where);
  } else if (is_regular_file_no_throw(sidecar)) {
    map.soils = detail::parse_soil_sidecar(read_input_file(sidecar), sidecar.string(),
                                           detail::file_identity(path), path.string());
  } else {
    throw InputError(where +
                     ": no soil id table: neither the GeoTIFF metadata item "
                     "TERRAMECH_SOILS nor the sidecar \"" +
                     one_line(sidecar.string()) + "\"");
  }
  detail::check_soil_cells(map.geometry, raster.values, map.soils.size(), where);
  map.cells.assign(raster.values.size(), 0);
  std::transform(raster.values.begin(), raster.values.end(), map.cells.begin(),
                 [](double v) { return static_cast<std::uint16_t>(v); });
  return map;
}

void write_soil_map(const std::filesystem::path& path, const SoilMap& map,
                    const std::string& option) {
  const RasterFormat format = raster_format_for(path, option);
  const std::string where = output_where(path, option);
  const GridGeometry& g = map.geometry;
  detail::check_geometry(g, where);
  if (map.cells.size() != g.cells()) {
    throw InputError(where + ": the soil map has " + std::to_string(map.cells.size()) +
                     " cells for " + std::to_string(g.cells()) + " in its geometry");
  }
  if (map.soils.empty() || map.soils.size() > 65536) {
    throw InputError(where + ": a soil map needs 1 to 65536 soils, got " +
                     std::to_string(map.soils.size()));
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < map.soils.size(); ++i) {
    if (!is_valid_id(map.soils[i])) {
      throw InputError(where + ": soil " + std::to_string(i) +
                       " must be a soil id ([a-z0-9][a-z0-9-_.]*, at most 100 characters), got \"" +
                       one_line(map.soils[i]) + "\"");
    }
    if (!ids.insert(map.soils[i]).second) {
      throw InputError(where + ": soil id \"" + map.soils[i] + "\" is in the table twice");
    }
  }
  const std::vector<double> values(map.cells.begin(), map.cells.end());
  detail::check_soil_cells(g, values, map.soils.size(), where);
  switch (format) {
    case RasterFormat::geotiff: {
      const std::string bytes =
          detail::encode_geotiff(g, true, {{"soil", &values, ""}}, std::nullopt,
                                 {{"TERRAMECH_SOILS", soils_item(map.soils)}}, where);
      write_file_atomically(path, bytes, option);
      return;
    }
    case RasterFormat::esri_ascii: {
      require_square(g, where);
      const std::string asc = detail::encode_esri_ascii(g, values);
      write_pair(path, asc,
                 detail::soil_sidecar_text(nullptr, map.soils, detail::raster_identity(asc)),
                 option);
      return;
    }
    case RasterFormat::pgm: {
      const std::string pgm = detail::encode_pgm(g.columns, g.rows, map.cells);
      write_pair(path, pgm, detail::soil_sidecar_text(&g, map.soils, detail::raster_identity(pgm)),
                 option);
      return;
    }
  }
}

void write_geotiff_layers(const std::filesystem::path& path, const GridGeometry& geometry,
                          const std::vector<RasterLayer>& layers, const std::string& option) {
  const std::string where = output_where(path, option);
  if (raster_format_for(path, option) != RasterFormat::geotiff) {
    throw InputError(option +
                     ": raster layers are written as GeoTIFF: the file extension must "
                     "be .tif or .tiff, got \"" +
                     one_line(path.string()) + "\"");
  }
  detail::check_geometry(geometry, where);
  if (layers.empty() || layers.size() > 64) {
    throw InputError(where + ": a GeoTIFF of layers needs 1 to 64 layers, got " +
                     std::to_string(layers.size()));
  }
  const bool all_integer =
      std::all_of(layers.begin(), layers.end(), [](const RasterLayer& l) { return l.integer; });
  std::optional<double> nodata;
  for (const RasterLayer& layer : layers) {
    if (!layer.nodata) continue;
    const double nd = *layer.nodata;
    if (nodata && !(*nodata == nd || (std::isnan(*nodata) && std::isnan(nd)))) {
      throw InputError(where + ": a GeoTIFF has one nodata value for all bands, the layers give " +
                       shortest(*nodata) + " and " + (std::isnan(nd) ? "NaN" : shortest(nd)));
    }
    nodata = nd;
  }
  const auto is_nodata = [&](double v) {
    return nodata && (v == *nodata || (std::isnan(v) && std::isnan(*nodata)));
  };
  const auto fits = [&](double v, bool integer) {
    if (integer) return v >= 0.0 && v <= 65535.0 && v == std::floor(v);
    return std::isfinite(v) &&
           std::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max());
  };
  if (nodata && !std::isnan(*nodata) && !fits(*nodata, all_integer)) {
    throw InputError(where + ": the nodata value " + shortest(*nodata) + " does not fit the " +
                     (all_integer ? "UInt16" : "Float32") + " bands");
  }
  std::vector<detail::BandOut> bands;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const RasterLayer& layer = layers[i];
    const std::string name =
        "layer " + std::to_string(i + 1) + " (\"" + one_line(layer.name) + "\")";
    if (layer.name.empty() || one_line(layer.name) != layer.name) {
      throw InputError(where + ": " + name + ": a layer name must be one line, not empty");
    }
    if (layer.values.size() != geometry.cells()) {
      throw InputError(where + ": " + name + " has " + std::to_string(layer.values.size()) +
                       " values for " + std::to_string(geometry.cells()) + " cells");
    }
    const auto [count, first] = find_bad(layer.values, [&](double v) {
      if (is_nodata(v)) return !layer.nodata.has_value();
      return !fits(v, layer.integer);
    });
    if (count > 0) {
      const double v = layer.values[first];
      throw InputError(
          where + ": " + name + ": " + std::to_string(count) +
          (count == 1 ? " value is not " : " values are not ") +
          (is_nodata(v) ? "allowed (the nodata value of another layer)"
                        : (layer.integer ? "whole numbers 0 to 65535" : "finite Float32 values")) +
          ", the first at " + cell_name(geometry, first) + " is " +
          (std::isfinite(v) ? shortest(v) : std::string("not finite")));
    }
    bands.push_back({layer.name, &layer.values, ""});
  }
  write_file_atomically(
      path, detail::encode_geotiff(geometry, all_integer, bands, nodata, {}, where), option);
}

}  // namespace terramech
