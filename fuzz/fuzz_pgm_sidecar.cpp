// libFuzzer target: the PGM raster reader with its YAML sidecar (DEM and soil map), and the
// ESRI ASCII reader that does without GDAL (on the raster bytes). The input is the sidecar
// text, a NUL byte, then the raster bytes (a sidecar never holds a NUL).
#include "fuzz_support.hpp"
#include "terrain/raster_internal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  const std::string_view input = fuzz::text_of(data, size);
  const std::size_t nul = input.find('\0');
  const std::string_view sidecar = input.substr(0, nul);
  const std::string_view pgm =
      nul == std::string_view::npos ? std::string_view() : input.substr(nul + 1);
  fuzz::expect_input_error_at_most([&] {
    const HeightGrid g = detail::decode_pgm_dem(pgm, "fuzz.pgm", sidecar, "fuzz.pgm.yaml");
    if (g.heights.size() != g.geometry.cells()) std::abort();
    fuzz::require_finite(g.geometry.cell_x);
    fuzz::require_finite(g.geometry.cell_y);
    for (const double h : g.heights)
      fuzz::require_finite(h);
  });
  fuzz::expect_input_error_at_most([&] {
    const SoilMap m = detail::decode_pgm_soil_map(pgm, "fuzz.pgm", sidecar, "fuzz.pgm.yaml");
    if (m.cells.size() != m.geometry.cells()) std::abort();
    for (const std::uint16_t c : m.cells)
      if (c >= m.soils.size()) std::abort();
  });
  fuzz::expect_input_error_at_most([&] {
    (void)detail::parse_soil_sidecar(sidecar, "fuzz.asc.yaml", detail::raster_identity(pgm),
                                     "fuzz.asc");
  });
  if (const auto asc = detail::decode_plain_esri_ascii(pgm)) {
    const GridGeometry& g = asc->geometry;
    if (g.cells() == 0 || g.cells() > kMaxGridCells || asc->values.size() != g.cells())
      std::abort();
    if (!(g.cell_x > 0.0) || g.cell_x != g.cell_y) std::abort();
    fuzz::require_finite(g.cell_x);
    fuzz::require_finite(g.x_min);
    fuzz::require_finite(g.y_max);
    for (const double v : asc->values)
      fuzz::require_finite(v);
  }
  return 0;
}
