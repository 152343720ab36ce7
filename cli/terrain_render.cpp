// `terramech terrain render`: a DEM's shaded relief as a PNG, or one self-contained HTML page
// with the relief, its statistics and plots (docs/terrain.md, "Rendering").

#include <string>
#include <vector>

#include "output_file.hpp"
#include "terrain_command.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/hillshade.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/render_page.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech::cli {
namespace {

std::string describe_grid(const GridGeometry& g) {
  return std::to_string(g.columns) + " x " + std::to_string(g.rows) + " cells of " +
         format_number(g.cell_x) + " m x " + format_number(g.cell_y) + " m, north-west corner (" +
         format_number(g.x_min) + ", " + format_number(g.y_max) + ") m";
}

}  // namespace

int run_terrain_render(const TerrainRenderOptions& o) {
  const std::string ext = lower_extension(o.output);
  if (ext != ".png" && ext != ".html") {
    throw InputError(
        "-o: the file extension must be .png (the shaded relief) or .html (a page "
        "with the relief, statistics and plots), got " +
        (ext.empty() ? std::string("none") : "\"" + ext + "\"") + " (\"" + o.output + "\")");
  }
  check_not_input("-o", o.output);
  note_input(o.dem);
  const HeightGrid dem = read_dem(o.dem);
  SoilMap soils;
  if (!o.soil_map.empty()) {
    note_input(o.soil_map);
    soils = read_soil_map(o.soil_map);
    if (!same_geometry(soils.geometry, dem.geometry)) {
      throw InputError("--soil-map " + o.soil_map + ": its grid (" + describe_grid(soils.geometry) +
                       ") is not the DEM's (" + describe_grid(dem.geometry) + ")");
    }
  }
  const SoilMap* soil_map = o.soil_map.empty() ? nullptr : &soils;
  if (ext == ".png") {
    if (!o.craters_csv.empty() || !o.rocks_csv.empty()) {
      throw InputError(
          "--craters-csv and --rocks-csv are plotted on the HTML page only; "
          "-o is a .png");
    }
    const GridGeometry& g = dem.geometry;
    write_output_file("-o", o.output, encode_png_rgb(g.columns, g.rows, shaded_rgb(dem, soil_map)));
    return 0;
  }
  const TerrainStatistics s = terrain_statistics(dem);
  std::vector<PageFeatures> features;
  const double site_area = dem.geometry.width() * dem.geometry.height();
  if (!o.craters_csv.empty()) {
    note_input(o.craters_csv);
    features.push_back(crater_page_features(read_craters_csv(o.craters_csv), site_area));
  }
  if (!o.rocks_csv.empty()) {
    note_input(o.rocks_csv);
    features.push_back(rock_page_features(read_rocks_csv(o.rocks_csv), site_area));
  }
  write_output_file("-o", o.output, render_page(o.dem, dem, o.soil_map, soil_map, s, features));
  return 0;
}

}  // namespace terramech::cli
