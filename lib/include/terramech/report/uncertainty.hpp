#pragma once
/// @file uncertainty.hpp
/// The soil's published uncertainty carried to the report's answer (issue 12, section 3): the
/// uncertain parameters of a soil file are sampled (Latin hypercube by default), the vehicle is
/// evaluated on every sampled soil exactly as the report evaluates it on the nominal one, and
/// each figure is summarised by its 5 %, 50 % and 95 % sample quantiles (docs/models.md,
/// "Uncertainty").

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "terramech/numerics/sampling.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/report/curve.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// How to sample.
struct UncertaintyRequest {
  std::size_t samples = 1000;  ///< >= 2
  std::uint64_t seed = 1;
  SamplingMethod method = SamplingMethod::latin_hypercube;
  /// Worker threads; 0: every core (std::thread::hardware_concurrency). The samples are split
  /// into fixed blocks, so the numbers do not depend on it.
  unsigned threads = 0;
  /// Called with the samples done and the total after each block of samples, from the worker
  /// thread that finished it, one call at a time: for a progress display. build_report counts
  /// over all its soils.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// The quantile levels every band reports.
inline constexpr std::array<double, 3> kBandLevels{0.05, 0.50, 0.95};

/// P5, P50 and P95 of one figure over the samples. A sample without the figure (no operating
/// point, an immobilised vehicle, unbounded power) counts as its worst value (infinite), so a
/// quantile that reaches such samples is empty: "not reached".
struct Band {
  std::array<std::optional<double>, 3> q;  ///< at kBandLevels
};

/// One sampled parameter and its distribution, in SI units.
struct SampledParameter {
  std::string key;  ///< dotted soil key, e.g. `shear.friction_angle`
  ParameterUncertainty uncertainty;
  double nominal = 0.0;
  /// The support sampled: a half-range gives the uniform distribution on
  /// [nominal - h, nominal + h], a standard deviation the normal distribution truncated to the
  /// parameter's physical range; either is cut to that range (parameter_range).
  double lower = 0.0;
  double upper = 0.0;
};

/// The sampled parameters of `soil`, in the order of its `uncertainty` map.
/// @throws InputError when the soil has no uncertainty entries
[[nodiscard]] std::vector<SampledParameter> sampled_parameters(const Soil& soil);

/// The value of `p` at unit coordinate `u` in (0, 1): the inverse CDF of its distribution.
[[nodiscard]] double sample_value(const SampledParameter& p, double u);

/// `soil` with each of `parameters` set to sample_value at its unit coordinate `u[d]`.
[[nodiscard]] Soil sampled_soil(const Soil& soil, const std::vector<SampledParameter>& parameters,
                                const double* u);

/// The `request.samples` sampled soils of `soil`, in sample order (as soil_bands samples them).
/// @throws InputError when the soil has no uncertainty entries or samples < 2
[[nodiscard]] std::vector<Soil> sample_soils(const Soil& soil, const UncertaintyRequest& request);

/// The bands of one evaluated case (one soil, one slope).
struct CaseBands {
  Band drawbar_pull_to_weight;  ///< best DP/W at or below the slip limit [-]
  Band slip;                    ///< operating slip [-]
  Band torque;                  ///< largest torque per driven wheel [N m]
  Band electrical_power;        ///< [W]
  Band energy_per_metre;        ///< [J/m]
  Band mean_torque;             ///< mean torque of the driven wheels [N m] (dimensioning)
  /// The share [-] of samples whose verdict (status(), verdict.hpp) is each Status, in the
  /// order of the enum.
  std::array<double, 6> status_share{};
  [[nodiscard]] double cannot_climb() const {
    return status_share[static_cast<std::size_t>(Status::cannot_climb)];
  }
};

/// Bands of the HTML report's curves: P5 and P95 at each point of the nominal curve.
struct CurveBands {
  std::vector<CurvePoint> drawbar_pull_vs_slip_low, drawbar_pull_vs_slip_high;
  std::vector<CurvePoint> drawbar_pull_vs_slope_low, drawbar_pull_vs_slope_high;
  std::vector<CurvePoint> power_vs_slope_low, power_vs_slope_high;
};

/// Every band of one soil.
struct SoilBands {
  std::vector<SampledParameter> parameters;
  Band max_slope;                ///< [rad]
  std::vector<CaseBands> cases;  ///< by slope, in the order of the request's slopes
  std::optional<CurveBands> curves;
};

/// The uncertainty of a report: its request and the bands of every soil.
struct ReportUncertainty {
  UncertaintyRequest request;
  std::vector<SoilBands> soils;
};

/// The mean torque [N m] of the driven wheels with a torque in `p`; 0 when none has one.
[[nodiscard]] double mean_driven_torque(const VehiclePerformance& p);

/// Samples `soil` and evaluates `vehicle` on every sample at each of `slopes` [rad] with
/// `options` (whose slope is overridden), with the curves of the HTML report when `curves`.
/// @throws InputError when the soil has no uncertainty entries, or as evaluate_vehicle
[[nodiscard]] SoilBands soil_bands(const Vehicle& vehicle, const Soil& soil,
                                   const std::vector<double>& slopes,
                                   const PerformanceOptions& options,
                                   const UncertaintyRequest& request, bool curves);

}  // namespace terramech
