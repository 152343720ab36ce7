#pragma once
/// @file terrain_stats_document.hpp
/// The documents of a DEM's statistics (docs/json.md, `terrain stats`): JSON, CSV and text,
/// with its crater and rock lists counted against their laws.

#include <cstddef>
#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech {

/// A feature list counted per size bin against the law it records.
struct CountedFeatures {
  std::string what;           ///< "craters" or "rocks": the name of its part of the documents
  std::string law;            ///< the law it records; empty when it records none
  std::size_t total = 0;      ///< the features listed
  std::vector<SizeBin> bins;  ///< observed and expected per bin; empty without a law
};

/// The statistics of the DEM named `dem` as JSON: its grid, heights, Hurst exponent, slopes
/// and roughness, and each counted list's bins. SI units and radians.
[[nodiscard]] json::Value terrain_stats_json(const std::string& dem, const TerrainStatistics& stats,
                                             const std::vector<CountedFeatures>& counted);

/// The statistics as text (slopes in degrees), with each counted list's bins and their Poisson
/// z-scores `(observed - expected) / sqrt(expected)`.
[[nodiscard]] std::string terrain_stats_text(const std::string& dem, const TerrainStatistics& stats,
                                             const std::vector<CountedFeatures>& counted);

/// One row per figure, `quantity,value,unit` (slopes in degrees), then the observed and
/// expected counts of each bin of each counted list.
[[nodiscard]] std::string terrain_stats_csv(const TerrainStatistics& stats,
                                            const std::vector<CountedFeatures>& counted);

}  // namespace terramech
