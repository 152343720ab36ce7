// libFuzzer target: the rasters read through GDAL (the GDAL module, loaded as terramech loads
// it): a GeoTIFF DEM, a GeoTIFF soil map with its id table (the metadata item
// TERRAMECH_SOILS) and a pass map (a DEM of whole counts on another DEM's grid, as
// `drive --passes-in` reads it). The first byte picks the reader; the rest is the file. Read
// values must be finite and plausible, soil cells must index the table.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/traverse/pass_map.hpp"

namespace {

std::filesystem::path scratch() {
  return std::filesystem::temp_directory_path() /
         ("terramech-fuzz-" + std::to_string(getpid()) + ".tif");
}

void write(const std::filesystem::path& p, std::string_view bytes) {
  std::ofstream(p, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void check_dem(const terramech::HeightGrid& g) {
  if (g.heights.size() != g.geometry.cells()) std::abort();
  terramech::fuzz::require_finite(g.geometry.cell_x);
  terramech::fuzz::require_finite(g.geometry.cell_y);
  // A hole (nodata) is NaN (grid.hpp); every other height finite and plausible, and some cell
  // has one.
  std::size_t holes = 0;
  for (const double h : g.heights) {
    if (std::isnan(h)) {
      ++holes;
      continue;
    }
    terramech::fuzz::require_finite(h);
    if (std::fabs(h) > terramech::kMaxPlausibleHeight) std::abort();
  }
  if (holes == g.heights.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  if (size == 0) return 0;
  const auto path = scratch();
  write(path, fuzz::text_of(data + 1, size - 1));
  switch (data[0] % 3) {
    case 0:
      fuzz::expect_input_error_at_most([&] { check_dem(read_dem(path)); });
      break;
    case 1:
      fuzz::expect_input_error_at_most([&] {
        const SoilMap m = read_soil_map(path);
        if (m.cells.size() != m.geometry.cells() || m.soils.empty()) std::abort();
        for (const std::uint16_t c : m.cells)
          if (c >= m.soils.size()) std::abort();
      });
      break;
    default:
      fuzz::expect_input_error_at_most([&] {
        const HeightGrid g = read_dem(path);
        check_dem(g);
        std::vector<std::uint16_t> passes;
        for (const double v : g.heights) {
          if (!(v >= 0.0 && v <= 65535.0 && v == std::floor(v))) return;  // the CLI refuses it
          passes.push_back(static_cast<std::uint16_t>(v));
        }
        const PassMap map = make_pass_map(g.geometry, passes);
        const GridGeometry& geo = g.geometry;
        const double x = geo.x_min + 0.5 * geo.width();
        const double y = geo.y_min() + 0.5 * geo.height();
        if (pass_number(map, x, y, 0) < 1) std::abort();
      });
      break;
  }
  std::filesystem::remove(path);
  return 0;
}
