// ESRI ASCII grids, written by terramech (read through GDAL's AAIGrid driver).
#include "terrain/raster_internal.hpp"

namespace terramech::detail {

std::string encode_esri_ascii(const GridGeometry& geometry, const std::vector<double>& values) {
  std::string out;
  out.reserve(80 + values.size() * 8);
  out += "ncols " + std::to_string(geometry.columns) + "\n";
  out += "nrows " + std::to_string(geometry.rows) + "\n";
  out += "xllcorner " + shortest(geometry.x_min) + "\n";
  out += "yllcorner " + shortest(geometry.y_min()) + "\n";
  out += "cellsize " + shortest(geometry.cell_x) + "\n";
  for (std::size_t row = 0; row < geometry.rows; ++row) {
    for (std::size_t column = 0; column < geometry.columns; ++column) {
      if (column > 0) out += ' ';
      out += shortest(values[geometry.index(column, row)]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace terramech::detail
