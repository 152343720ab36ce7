#pragma once
/// @file scene_terrain.hpp
/// A DEM as the terrain of a 3-D view (io/scene_view.hpp; docs/pictures.md).

#include "terramech/io/scene_view.hpp"
#include "terramech/terrain/grid.hpp"

namespace terramech {

/// The DEM `dem` as the view's mesh: downsampled (downsample()) to at most kSceneMeshSide
/// vertices a side, one vertex a cell centre, coloured by its shaded relief (shaded_rgb, by the
/// soils of `soils` when not null, which must lie on the DEM's grid); a hole stands at the
/// lowest height, in kNodataColour. Local coordinates: x from the DEM's western edge, y from its
/// southern edge [m].
/// @throws InputError when `soils` lies on another grid
[[nodiscard]] io::SceneTerrain scene_terrain(const HeightGrid& dem, const SoilMap* soils);

}  // namespace terramech
