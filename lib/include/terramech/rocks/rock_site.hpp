#pragma once
/// @file rock_site.hpp
/// A site's rock statistics: a number law, an area law, or both (Viking sites), a height law,
/// and the mean free path of a vehicle there.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/rocks/mean_free_path.hpp"
#include "terramech/rocks/rock_distribution.hpp"

namespace terramech {

struct RockSite {
  std::string name;
  std::optional<RockDistribution> number_law;
  std::optional<RockDistribution> area_law;
  RockHeightLaw heights;
};

/// Parses a site: `vl1`, `vl2` (both Viking laws), `golombek:k=0.1` (Golombek et al. 2003),
/// `number:L=6.84,s=8.30` or `area:K=0.176,q=2.73` (custom laws, SI).
/// @throws InputError naming what is allowed
[[nodiscard]] RockSite parse_rock_site(std::string_view spec);

/// The law eq. 16 uses in `mode`: physical prefers the number law; seed needs the area law's
/// K and q.
/// @throws InputError when the site has no law for the mode
[[nodiscard]] const RockDistribution& law_for(const RockSite& site, MfpMode mode);

/// The number of rocks of diameter >= `d` [m] in `area` [m^2], rounded down (the seed's
/// Fig. 5 column), from the number law when the site has one.
[[nodiscard]] double rocks_in_area(const RockSite& site, double d, double area);

/// One vehicle scale of a scale sweep: every length of the vehicle and its negotiable rock
/// height multiplied by `scale`.
struct ScalePoint {
  double scale = 1.0;           ///< [-]
  double diagonal = 0.0;        ///< [m]
  double min_diameter = 0.0;    ///< D0 [m]
  double mean_free_path = 0.0;  ///< [m]; 0 where every rock blocks and the law diverges
  double in_lengths = 0.0;      ///< [-]
};

/// The mean free path in vehicle lengths against scale, from 0.1 to 10 times the vehicle
/// (61 log-spaced scales), and the scale that maximises it when the maximum is inside the
/// range (refined by golden-section search on log scale).
struct ScaleSweep {
  std::vector<ScalePoint> points;
  std::optional<ScalePoint> best;  ///< empty when the curve is monotonic over the range
};
[[nodiscard]] ScaleSweep mfp_scale_sweep(const RockSite& site, MfpMode mode, double diagonal,
                                         double length, double max_rock_height);

/// One row of the seed's Fig. 5 table: rocks of diameter >= `min_diameter` block the vehicle.
struct MfpTableRow {
  double min_diameter = 0.0;     ///< D0 [m]
  double number_of_rocks = 0.0;  ///< rocks of diameter >= D0 in the table's area [-]
  double rock_height = 0.0;      ///< the height of a rock of diameter D0 [m]
  double mean_free_path = 0.0;   ///< [m]
};

/// The seed's Fig. 5 table for a vehicle of largest diagonal `diagonal` [m]: one row for each
/// of its 17 limiting diameters, from 1 m down to 0.015 m, with the number of rocks in `area`
/// [m^2].
[[nodiscard]] std::vector<MfpTableRow> mfp_table(const RockSite& site, MfpMode mode,
                                                 double diagonal, double area);

}  // namespace terramech
