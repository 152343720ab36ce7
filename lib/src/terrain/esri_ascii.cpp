// ESRI ASCII grids, written by terramech (read through GDAL's AAIGrid driver).
#include <algorithm>
#include <cmath>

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
  // NaN values are holes: written as a NODATA_value below every value (-9999 when it is).
  std::string nodata;
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) {
    double lowest = 0.0;
    for (const double v : values)
      if (!std::isnan(v)) lowest = std::min(lowest, v);
    nodata = shortest(std::min(-9999.0, std::floor(lowest) - 1.0));
    out += "NODATA_value " + nodata + "\n";
  }
  for (std::size_t row = 0; row < geometry.rows; ++row) {
    for (std::size_t column = 0; column < geometry.columns; ++column) {
      if (column > 0) out += ' ';
      const double v = values[geometry.index(column, row)];
      out += std::isnan(v) ? nodata : shortest(v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace terramech::detail
