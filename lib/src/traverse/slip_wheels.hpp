#pragma once
// The wheels of a traverse whose forces depend on slip (docs/traverse.md, "Wheel models"): the
// Wong-Reece stress integrals, tabulated per soil over load and slip at the start of a drive
// (models/wheel_table.hpp) so that a step costs table look-ups instead of integrals; or measured
// wheel tests, pass by pass. Internal to the traverse.

#include <array>
#include <optional>
#include <vector>

#include "terramech/models/test_data_wheel.hpp"
#include "terramech/models/wheel_table.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::detail {

/// A wheel's figures at one slip. Forces [N], torque [N m], sinkage [m].
struct SlipWheelForces {
  double drawbar_pull = 0.0;
  double torque = 0.0;
  double sinkage = 0.0;
  bool immobilised = false;
};

class SlipWheels {
 public:
  /// Wong-Reece wheels of `vehicle` on `soils` (tabulated when `tabulate`), or the tested wheel
  /// `data` when it is given.
  SlipWheels(const Vehicle& vehicle, const std::vector<Soil>& soils, const TestDataWheel* data,
             bool tabulate);

  /// The drawbar pull [N] of a wheel on soil `soil` under `load` [N] at `slip`, pass `pass`.
  [[nodiscard]] double drawbar_pull(int soil, double load, double slip, int pass) const;

  /// Every figure at that point.
  [[nodiscard]] SlipWheelForces forces(int soil, double load, double slip, int pass) const;

  /// The slips [-] the wheel is defined at: [-1, 1], or the tested slips at that load and pass.
  [[nodiscard]] std::array<double, 2> slip_range(double load, int pass) const;

  /// Whether a load [N] on `soil` is served by the table (else by the integrals).
  [[nodiscard]] bool tabulated(int soil, double load) const;

  /// The Wong-Reece grid: slips and loads relative to the static wheel load.
  [[nodiscard]] static const std::vector<double>& table_slips();
  [[nodiscard]] static const std::vector<double>& table_load_ratios();

 private:
  const Vehicle& v_;
  const TestDataWheel* data_ = nullptr;
  std::vector<WongReeceSoil> wong_reece_;
  struct Table {
    WheelTable table;
    double min_load = 0.0, max_load = -1.0;  // loads it serves [N]
  };
  std::vector<Table> tables_;  // per soil; empty when not tabulated
};

}  // namespace terramech::detail
