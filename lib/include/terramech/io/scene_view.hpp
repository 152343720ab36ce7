#pragma once
/// @file scene_view.hpp
/// A 3-D view of a site and a traverse for the HTML pages (docs/pictures.md): the terrain as a
/// shaded mesh, the body's path and the wheels' tracks coloured by a chosen quantity, and the
/// rover as a simple model (a body box and its wheels) posed at each step, with a time slider,
/// play and pause, and orbit, pan and zoom. three.js and its orbit controls (Debian's
/// libjs-three) are inlined, so the page is one file that opens offline.
///
/// Every coordinate here is local [m]: x east and y north from the terrain's south-west corner,
/// z up; the caller subtracts the map's origin, so that WebGL's single precision keeps
/// millimetres on a projected CRS's six-digit coordinates.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace terramech::io {

/// The terrain as a regular grid of vertices, row 0 the northern row, as in a DEM.
struct SceneTerrain {
  std::size_t columns = 0;
  std::size_t rows = 0;
  double cell_x = 1.0;  ///< [m] between vertices
  double cell_y = 1.0;  ///< [m]
  /// The grid's southern edge above the local origin [m] (<= 0: a downsampled grid's last row
  /// of blocks may reach beyond the DEM's southern edge, the local origin).
  double y_offset = 0.0;
  std::vector<float> heights;     ///< row-major [m], every one finite
  std::vector<std::uint8_t> rgb;  ///< 3 bytes a vertex: its colour (the shaded relief)
};

/// The rover as boxes and cylinders, in the body frame (x forward, y left, z up, from the
/// reference point at the wheels' axle height).
struct SceneRover {
  double length = 1.0;         ///< of the body box [m]
  double width = 1.0;          ///< [m]
  double height = 0.3;         ///< [m]
  double clearance = 0.3;      ///< the box's underside above the axles' plane [m] (may be < 0)
  double wheel_radius = 0.25;  ///< [m]
  double wheel_width = 0.2;    ///< [m]
  std::vector<std::array<double, 2>> wheels;  ///< wheel centres (x, y) [m]
};

/// The rover's pose at one step.
struct ScenePose {
  double t = 0.0;                             ///< [s]
  double x = 0.0, y = 0.0, z = 0.0;           ///< the reference point, local [m]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< [rad]: roll > 0 left up, pitch > 0 nose up
};

/// A quantity the path and the tracks may be coloured by, one value per pose.
struct SceneQuantity {
  std::string name;  ///< "power"
  std::string unit;  ///< "W"
  std::vector<double> values;
};

struct Scene {
  SceneTerrain terrain;
  std::optional<SceneRover> rover;  ///< none: the terrain alone
  std::vector<ScenePose> poses;     ///< the path, in order (empty: no traverse)
  /// Each wheel's track, one point (x, y, z) [m] a pose.
  std::vector<std::vector<std::array<double, 3>>> tracks;
  std::vector<SceneQuantity> quantities;  ///< the first is the default colouring
  std::string caption;                    ///< under the view, escaped
};

/// The most vertices a side of the terrain mesh gets: a 2048 x 2048 DEM is downsampled by 7 to
/// 293 x 293 (the page then holds about 0.7 MB of mesh beside three.js's 0.9 MB).
inline constexpr std::size_t kSceneMeshSide = 320;

/// The most poses a view keeps: longer traverses are sampled evenly, the last pose kept.
inline constexpr std::size_t kScenePoses = 2000;

/// The view as one HTML fragment (a section with its canvas, its controls and the inlined
/// scripts), for a page of html_page.hpp. Numbers are written with 7 significant digits.
/// For the browser tests the page exposes `window.terramechView` (`poses`, `pose(k)`,
/// `roverPosition()`) and sets `data-rendered` on the section to the number of drawn pixels
/// (not the background's) after its first frame.
[[nodiscard]] std::string scene_view_html(const Scene& scene);

}  // namespace terramech::io
