#pragma once
/// @file study.hpp
/// Design studies (MobSyn, after LocSyn): variables of a vehicle file with bounds,
/// requirements on the report's figures over every soil and slope listed, and an objective.
/// docs/synthesis.md.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/synthesis/design_metrics.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// A design variable: a numeric field of the vehicle file, in SI, with its bounds.
struct DesignVariable {
  std::string field;  ///< `wheels.diameter`, `wheels.width`, `wheels.count`, ...
  double min = 0.0;
  double max = 0.0;
  bool integer = false;  ///< counts are enumerated
};

/// A requirement `metric <= limit` (`max`) or `metric >= limit` (`min`), in SI.
struct DesignConstraint {
  std::string metric;
  bool is_max = true;
  double limit = 0.0;
};

struct DesignObjective {
  std::string metric;
  bool minimize = true;
};

/// A robust design (`uncertainty: {samples: N, quantile: q}`): each soil's uncertainty entries
/// are sampled as `report --uncertainty` samples them, and every requirement and the objective
/// hold at the quantile q of their values over the samples (1 - q for a `min` requirement or a
/// maximised objective, whose bad side is low).
struct StudyUncertainty {
  std::size_t samples = 100;
  double quantile = 0.95;  ///< in [0.5, 1]
  std::uint64_t seed = 1;
  /// The sampled soils, per soil of Study::soils (filled by load_study_file, or by
  /// set_study_uncertainty for a study built in code).
  std::vector<std::vector<Soil>> soils;
};

struct Study {
  std::string id;
  Vehicle vehicle;                     ///< the template the variables override
  std::filesystem::path vehicle_file;  ///< where the template came from
  std::vector<Soil> soils;
  std::vector<double> slopes{0.0};  ///< [rad]
  PerformanceOptions options;       ///< model, multipass, slip limit
  std::vector<DesignVariable> variables;
  std::vector<DesignConstraint> constraints;
  DesignObjective objective;
  std::string algorithm = "auto";
  std::optional<StudyUncertainty> uncertainty;  ///< a robust design when set
};

/// Samples the soils of `study` for `uncertainty` and sets it on the study.
/// @throws InputError for a soil without uncertainty entries
void set_study_uncertainty(Study& study, StudyUncertainty uncertainty);

/// The physical range of a requirement's limit or a variable's bound in a study, in SI (rad for
/// angles); a study with a value outside it is refused where it is loaded (docs/synthesis.md,
/// "Ranges").
struct StudyRange {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  ///< min itself lies outside
  bool max_open = false;  ///< max itself lies outside
  /// Whether `value` (SI) lies in the range; never for NaN.
  [[nodiscard]] bool contains(double value) const;
};

/// The range of a requirement's limit on `metric`: angles in [0, 90) deg, lengths positive and
/// at most 100 m (10 km for a turning radius, 1000 km for a mean free path), slip and z/D within
/// [0, 1], forces and torques within 1e8 (SI), and so on (docs/synthesis.md).
/// @throws InputError for a metric without a range (not one of metric_table())
[[nodiscard]] StudyRange requirement_range(const Metric& metric);

/// The range of a bound of the design variable `field`, a vehicle file's: 1 to 1000 wheels,
/// lengths from 0.1 mm to 100 m (a grouser height from 0).
/// @throws InputError for a name that is not a design field
[[nodiscard]] StudyRange variable_range(const std::string& field);

/// The algorithms a study may name (`algorithm:`), `auto` first.
[[nodiscard]] const std::vector<std::string>& synthesis_algorithms();
/// The vehicle fields a study may vary.
[[nodiscard]] const std::vector<std::string>& design_fields();

/// Loads a study file; `find_vehicle` and `find_soil` resolve ids or paths.
/// @throws InputError naming the file, line and key of the first problem
[[nodiscard]] Study load_study_file(
    const std::filesystem::path& path,
    const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
        find_vehicle,
    const std::function<Soil(const std::string&)>& find_soil);

/// Loads a study from YAML (or JSON) `text`, named `origin` in its messages; as
/// load_study_file, with a relative test-data path taken from the working directory.
/// @throws InputError naming the origin, line and key of the first problem
[[nodiscard]] Study load_study_text(
    std::string_view text, const std::string& origin,
    const std::function<std::pair<Vehicle, std::filesystem::path>(const std::string&)>&
        find_vehicle,
    const std::function<Soil(const std::string&)>& find_soil);

/// A design field resolved once (an index into the table of fields), for setting it often.
struct DesignField {
  std::size_t index = 0;
};

/// @throws InputError for a name that is not a design field
[[nodiscard]] DesignField design_field_ref(const std::string& field);

/// `vehicle` with `field` set to `value` (SI).
/// @throws InputError for a field that the vehicle does not have
void set_design_field(Vehicle& vehicle, const std::string& field, double value);
void set_design_field(Vehicle& vehicle, DesignField field, double value);

/// The value a metric takes, with the sign that makes it worst, on a design where a wheel is
/// immobilised or that has no operating point (plus the thrust shortfall where there is one).
inline constexpr double kDesignPenalty = 1e9;

/// Whether `value` is a penalty (kDesignPenalty, with the shortfall on its side) rather than a
/// figure: no output shows one; a design of such a value has no figure there (an empty CSV
/// cell, JSON null) and is infeasible.
[[nodiscard]] inline bool is_penalty(double value) {
  return value >= kDesignPenalty || value <= -kDesignPenalty;
}

/// The value (SI) of `field` in `vehicle`.
/// @throws InputError for an unknown field
[[nodiscard]] double design_field(const Vehicle& vehicle, const std::string& field);

/// The worst value of one metric over the study's soils and slopes for `vehicle`: a design
/// evaluation for that metric alone (evaluate_design, metric_value).
/// @throws InputError for an unknown metric or one the vehicle lacks the inputs for
[[nodiscard]] MetricValue evaluate_metric(const Study& study, const Vehicle& vehicle,
                                          const std::string& metric, bool worst_is_max);

}  // namespace terramech
