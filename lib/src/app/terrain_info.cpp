// `terramech terrain info`: what a DEM file is, as gdalinfo would say it: size, cells, extent,
// CRS, holes and heights.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/io/format.hpp"
#include "terramech/terrain/raster_io.hpp"

namespace terramech::app {

Fields fields(TerrainInfoInputs& o) {
  return {{.name = "DEM",
           .kind = FieldKind::path,
           .target = &o.dem,
           .help = "The DEM (GeoTIFF, ESRI ASCII, PGM, or a PDS3, PDS4 or ISIS3 label)",
           .required = true}};
}

Document terrain_info(TerrainInfoInputs o, const std::string& format) {
  check(fields(o));
  if (!o.grid) note_input(o.dem);
  const HeightGrid dem = o.grid ? std::move(*o.grid) : read_dem(o.dem);
  const GridGeometry& g = dem.geometry;
  const std::size_t holes = dem.nodata_count();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double z : dem.heights) {
    if (std::isnan(z)) continue;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  const double x_max = g.x_min + g.width();
  if (format == "json") {
    json::Value crs = nullptr;
    if (!g.crs.empty()) {
      crs = json::Object{
          {"name", g.crs.name},
          {"code", g.crs.code.empty() ? json::Value(nullptr) : json::Value(g.crs.code)},
          {"wkt", g.crs.wkt}};
    }
    return document_in(format,
                       json::Object{{"dem", o.dem},
                                    {"columns", g.columns},
                                    {"rows", g.rows},
                                    {"cell_x", g.cell_x},
                                    {"cell_y", g.cell_y},
                                    {"x_min", g.x_min},
                                    {"x_max", x_max},
                                    {"y_min", g.y_min()},
                                    {"y_max", g.y_max},
                                    {"crs", std::move(crs)},
                                    {"nodata_cells", holes},
                                    {"min_height", lo},
                                    {"max_height", hi}},
                       {});
  }
  std::ostringstream t;
  t << "terramech terrain info: " << o.dem << "\n"
    << "  size      " << g.columns << " x " << g.rows << " cells of " << format_number(g.cell_x)
    << " m x " << format_number(g.cell_y) << " m (" << format_number(g.width()) << " m x "
    << format_number(g.height()) << " m)\n"
    << "  extent    x " << format_number(g.x_min, 10) << " to " << format_number(x_max, 10)
    << " m, y " << format_number(g.y_min(), 10) << " to " << format_number(g.y_max, 10) << " m\n"
    << "  CRS       ";
  if (g.crs.empty()) {
    t << "none (the coordinates are the file's own, in metres)\n";
  } else {
    t << (g.crs.name.empty() ? std::string("unnamed") : g.crs.name)
      << (g.crs.code.empty() ? std::string() : " (" + g.crs.code + ")") << "\n";
  }
  t << "  nodata    ";
  if (holes == 0) {
    t << "none\n";
  } else {
    t << holes << (holes == 1 ? " cell" : " cells") << " ("
      << format_number(100.0 * static_cast<double>(holes) / static_cast<double>(g.cells()), 3)
      << " %), holes\n";
  }
  t << "  heights   " << format_number(lo) << " to " << format_number(hi) << " m\n";
  return document_in(format, {}, t.str());
}

}  // namespace terramech::app
