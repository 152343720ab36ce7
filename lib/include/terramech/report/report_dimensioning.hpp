#pragma once
/// @file report_dimensioning.hpp
/// RPAT-style dimensioning of a report (`report --dimensioning`; RPAT, seed 000, section 4.2
/// and Table 2): the worst case over the report's cases of the figures the motors, solar array
/// and battery are sized by, with RPAT's uncertainty factors and a margin added, as
/// `terramech dimension` does for driven test cases (traverse/dimensioning.hpp).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "terramech/traverse/dimensioning.hpp"

namespace terramech {

struct Report;

/// The dimensioning of a report.
struct ReportDimensioning {
  DimensioningFactors factors;
  /// With uncertainty: the quantile (0.95) of each figure the worst case is taken over; none:
  /// the nominal figures.
  std::optional<double> quantile;
  /// Per figure, in the order of kDimensioningFigures: the largest over the cases with the
  /// figure, and that case's index into Report::cases (no case: 0 and `found` false).
  /// Torques [N m] (largest of a driven wheel; mean of the driven wheels), electrical power
  /// [W], energy per metre [J/m], slip [-].
  std::array<double, 5> worst{};
  std::array<std::size_t, 5> worst_case{};
  std::array<bool, 5> found{};
  std::array<double, 5> design{};  ///< design_values(worst, factors)
  /// Cases left out: no operating point (or, with uncertainty, its quantile not reached).
  std::vector<std::size_t> left_out;
};

/// The dimensioning of `report` with `factors`: its uncertainty bands' P95 when it has them,
/// else the nominal figures.
[[nodiscard]] ReportDimensioning dimension_report(const Report& report,
                                                  const DimensioningFactors& factors);

}  // namespace terramech
