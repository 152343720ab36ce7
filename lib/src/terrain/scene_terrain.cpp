#include "terramech/terrain/scene_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "terramech/terrain/hillshade.hpp"

namespace terramech {

io::SceneTerrain scene_terrain(const HeightGrid& dem, const SoilMap* soils) {
  if (soils != nullptr) check_soil_map(dem.geometry, *soils, soils->soils.size());
  const std::size_t factor = downsample_factor(dem.geometry, io::kSceneMeshSide);
  const HeightGrid small = downsample(dem, factor);
  std::optional<SoilMap> small_soils;
  if (soils != nullptr) small_soils = downsample(*soils, factor);
  io::SceneTerrain t;
  const GridGeometry& g = small.geometry;
  t.columns = g.columns;
  t.rows = g.rows;
  t.cell_x = g.cell_x;
  t.cell_y = g.cell_y;
  // The blocks keep the DEM's north-west corner; their last row may reach past its south edge.
  t.y_offset = g.y_min() - dem.geometry.y_min();
  t.rgb = shaded_rgb(small, small_soils ? &*small_soils : nullptr);
  double lowest = std::numeric_limits<double>::infinity();
  for (const double z : small.heights)
    if (!std::isnan(z)) lowest = std::min(lowest, z);
  t.heights.reserve(small.heights.size());
  for (const double z : small.heights)
    t.heights.push_back(static_cast<float>(std::isnan(z) ? lowest : z));
  return t;
}

}  // namespace terramech
