#pragma once
/// @file dimensioning.hpp
/// Rover locomotion dimensioning from standard test cases (RPAT, seed 000, section 4.2 and
/// Table 2): drive each case, tabulate the figures the motors, solar array and battery are
/// sized by (T_max and T_avg at the wheel, P_avg, E_spec, slip), take the worst case of each,
/// and add RPAT's dimensioning uncertainty factors and a general margin (docs/traverse.md).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "terramech/soil/soil.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// One test case: a uniform slope, or a step across both wheel lines or the left line only.
struct DimensioningCase {
  enum class Step { none, two_side, one_side };
  std::string name;
  double slope = 0.0;  ///< uphill [rad], for Step::none
  Step step = Step::none;
  double step_height = 0.0;  ///< [m]
  double distance = 0.0;     ///< [m] driven (for a step: from 1 m before the front wheels to
                             ///< 1 m past the rear ones, when 0)
};

/// RPAT Table 2's factors, added to the worst case, and the margin. Fractions [-].
struct DimensioningFactors {
  double max_torque = 0.25;
  double mean_torque = 0.02;
  double mean_power = 0.05;
  double specific_energy = 0.02;
  double slip = 0.02;
  double margin = 0.15;
};

/// The figures' names (JSON keys), in the order of Dimensioning::worst.
inline constexpr std::array<const char*, 5> kDimensioningFigures{
    "max_torque", "mean_torque", "mean_power", "specific_energy", "slip"};

/// The factors of `f` in the order of the figures: max_torque, mean_torque, mean_power,
/// specific_energy, slip.
[[nodiscard]] std::array<double, 5> factor_array(const DimensioningFactors& f);

/// The values to design for: worst * (1 + factor + margin), figure by figure.
[[nodiscard]] std::array<double, 5> design_values(const std::array<double, 5>& worst,
                                                  const DimensioningFactors& f);

/// RPAT's cases for `vehicle`: level soil, slopes of 15 and 21 deg, and two-side and
/// one-side steps of 0.3 wheel diameters (the project's choice: RPAT does not give the
/// height); 3 m on the slopes.
[[nodiscard]] std::vector<DimensioningCase> rpat_cases(const Vehicle& vehicle);

/// Reads a case file (docs/traverse.md, "Dimensioning"): `cases:` and optional `factors:`.
/// @throws InputError naming file:line: key
void read_dimensioning_cases(const std::filesystem::path& path,
                             std::vector<DimensioningCase>& cases, DimensioningFactors& factors);

/// The figures of one case.
struct CaseFigures {
  DimensioningCase test;
  DriveStatus status = DriveStatus::arrived;
  std::string reason;
  double max_torque = 0.0;       ///< largest wheel torque of the drive [N m]
  double mean_torque = 0.0;      ///< largest time-mean wheel torque [N m]
  double mean_power = 0.0;       ///< electrical [W]
  double specific_energy = 0.0;  ///< energy over distance [J/m] (RPAT's Ws/m)
  double slip = 0.0;             ///< mean of the largest wheel slip [-]
};

struct Dimensioning {
  std::vector<CaseFigures> cases;
  DimensioningFactors factors;
  /// The worst value over the completed cases and its case's index, for each figure in the
  /// order max_torque, mean_torque, mean_power, specific_energy, slip.
  std::array<double, 5> worst{};
  std::array<std::size_t, 5> worst_case{};
  /// worst * (1 + factor + margin).
  std::array<double, 5> design{};
  bool all_arrived = true;  ///< every case was driven to its end
};

/// Drives every case on a synthetic DEM (2 cm cells) of one soil.
/// @throws InputError as simulate_drive (its "drive: " messages as "dimension: "), or for no
///   cases
[[nodiscard]] Dimensioning dimension(const Vehicle& vehicle, const Soil& soil,
                                     const std::vector<DimensioningCase>& cases,
                                     const DimensioningFactors& factors,
                                     const DriveOptions& options);

}  // namespace terramech
