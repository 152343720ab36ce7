#pragma once
/// @file feature_csv.hpp
/// The crater and rock lists of a generated site (docs/terrain.md, "Crater and rock lists"):
/// CSV with a units header, `x [m],y [m],diameter [m],depth [m]` or
/// `x [m],y [m],diameter [m],height [m]`, after `#` lines that record the law the features
/// were drawn from, the site's area and the diameter range, so that `terrain stats` can count
/// them against it:
///
/// ```
/// # terramech terrain: craters
/// # law: moon
/// # area: 4096 m^2
/// # diameters: 1 m to 20 m
/// x [m],y [m],diameter [m],depth [m]
/// 12.5,33.25,1.5,0.294
/// ```

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "terramech/terrain/craters.hpp"
#include "terramech/terrain/rock_field.hpp"

namespace terramech {

/// What the `#` lines of a list record; a list without them has law "" and area 0.
struct FeatureProvenance {
  std::string law;     ///< as given to --craters / --rocks ("moon", "vl2", "golombek:k=0.1")
  double area = 0.0;   ///< [m^2]
  double d_min = 0.0;  ///< [m]
  double d_max = 0.0;  ///< [m]
};

/// The crater list's text.
[[nodiscard]] std::string craters_csv(const std::vector<Crater>& craters,
                                      const FeatureProvenance& provenance);
/// The rock list's text.
[[nodiscard]] std::string rocks_csv(const std::vector<Rock>& rocks,
                                    const FeatureProvenance& provenance);

struct CraterList {
  FeatureProvenance provenance;
  std::vector<Crater> craters;  ///< rim heights are recomputed from the diameters
};
struct RockList {
  FeatureProvenance provenance;
  std::vector<Rock> rocks;
};

/// Reads a crater list strictly: the header exactly as written, four finite numbers per row,
/// positive diameters.
/// @throws InputError naming `file:line`
[[nodiscard]] CraterList read_craters_csv(const std::filesystem::path& path);
/// Reads a rock list, as read_craters_csv.
[[nodiscard]] RockList read_rocks_csv(const std::filesystem::path& path);

/// Reads a waypoint list (`drive --waypoints`): `#` lines and blank lines anywhere, the header
/// `x [m],y [m]`, then one point a line, two finite numbers in map metres.
/// @throws InputError naming the file and line: a missing or other header, a line that is not
///   two numbers, or no point at all
[[nodiscard]] std::vector<std::array<double, 2>> read_waypoints_csv(
    const std::filesystem::path& path);

}  // namespace terramech
