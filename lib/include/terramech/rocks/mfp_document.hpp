#pragma once
/// @file mfp_document.hpp
/// The documents of a mean free path among rocks (docs/json.md, `mfp`): JSON, CSV and text,
/// with the seed's Fig. 5 table, the scale sweep and the Monte Carlo check when they were
/// asked for.

#include <optional>
#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/rocks/mean_free_path.hpp"
#include "terramech/rocks/rock_distribution.hpp"
#include "terramech/rocks/rock_site.hpp"

namespace terramech {

/// A mean free path with everything its documents need.
struct MfpRun {
  RockSite site;
  MfpMode mode = MfpMode::physical;
  RockDistribution law;       ///< the law eq. 16 used: law_for(site, mode)
  double diagonal = 0.0;      ///< the vehicle's largest diagonal [m]
  double length = 0.0;        ///< the vehicle's length, the unit of MFP in lengths [m]
  double min_diameter = 0.0;  ///< D0, the smallest blocking rock [m]
  double rock_height = 0.0;   ///< the largest negotiable rock height [m]
  double area = 0.0;          ///< the area of the table's rock counts [m^2]
  MeanFreePath mfp;
  std::optional<std::vector<MfpTableRow>> table;  ///< the seed's Fig. 5 table, when asked for
  std::optional<ScaleSweep> scale_sweep;          ///< when asked for
  std::optional<MonteCarloResult> monte_carlo;    ///< when asked for
};

/// The mean free path as JSON: the rock site's laws, the vehicle's figures, the mean free path
/// [m] and in vehicle lengths, the Poisson mean distance [m], then `rows`, `scale_sweep` and
/// `best_scale`, and the Monte Carlo figures when the run has them. SI units.
[[nodiscard]] json::Value mfp_json(const MfpRun& run);

/// The mean free path as text, with a warning when hazards are expected in the footprint at
/// the start, and the table, sweep and Monte Carlo check when the run has them.
[[nodiscard]] std::string mfp_text(const MfpRun& run);

/// The table when the run has one, else the scale sweep when it has one, else one row of
/// `min_diameter_m,rock_height_m,diagonal_m,mean_free_path_m,mean_free_path_in_lengths`;
/// numbers that read back exactly.
[[nodiscard]] std::string mfp_csv(const MfpRun& run);

}  // namespace terramech
