#pragma once
/// @file soil_rules.hpp
/// Soil maps from rules (docs/terrain.md, "Soil maps"): a YAML file names a default soil and an
/// ordered list of rules, each placing one soil by slope, inside craters, or in patches of a
/// smooth random field; the first rule that matches a cell decides it.
///
/// ```yaml
/// default: lunar-regolith
/// slope_baseline: 1 m        # optional; default as terrain stats
/// rules:
///   - soil: hit-lss1
///     slope_above: 15 deg
///   - soil: toyoura-sand-ishigami
///     inside_craters: true
///   - soil: marssim-sand
///     patches: {fraction: 20 %, size: 4 m}
/// ```

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "terramech/terrain/craters.hpp"
#include "terramech/terrain/grid.hpp"

namespace terramech {

/// One rule; exactly one of its conditions is set.
struct SoilRule {
  std::string soil;                      ///< soil-database id
  std::optional<double> slope_above;     ///< the cell's slope exceeds this [rad]
  bool inside_craters = false;           ///< the cell's centre is inside a crater's rim
  std::optional<double> patch_fraction;  ///< the patch field's top fraction (0, 1) [-]
  double patch_size = 0.0;               ///< its correlation length [m]
  int line = 0;                          ///< line of the rule in its file
};

struct SoilRules {
  std::string default_soil;
  double slope_baseline = 0.0;  ///< [m]; 0 means default_slope_baseline
  std::vector<SoilRule> rules;
  std::string origin;  ///< the file
};

/// Reads a rules file strictly (unknown keys, missing units and bad values name file:line:key).
/// @throws InputError
[[nodiscard]] SoilRules read_soil_rules(const std::filesystem::path& path);

/// Every soil id the rules name: the default first, then the rules' in order, each once.
[[nodiscard]] std::vector<std::string> soils_named(const SoilRules& rules);

/// The soil map of `grid`: raster value k means soils_named(rules)[k]. Patch fields use the
/// `soil` stream of `seed`, one field per patches rule in order; each is a Gaussian field with
/// spectrum `exp(-(pi size f)^2)`, and its patches are the cells still undecided where the field
/// is highest, as many as the fraction [-] of the map's cells (to the nearest cell): they cover
/// that fraction of the map exactly, and cells taken by earlier rules stay theirs. When fewer
/// cells than that are left, the patches take them all and `warnings` (when given) gets one
/// line with the cover achieved.
[[nodiscard]] SoilMap apply_soil_rules(const SoilRules& rules, const HeightGrid& grid,
                                       const std::vector<Crater>& craters, std::uint64_t seed,
                                       std::vector<std::string>* warnings = nullptr);

}  // namespace terramech
