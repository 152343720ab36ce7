#pragma once
// Side slopes in the traverse (docs/traverse.md, "Side slopes"): the wheels' lateral force
// against their slip angle, from the Ishigami et al. (2007) slip-angle wheel
// (models/lateral_force.hpp), and the drift angle at which they hold the rover's weight across
// the slope. Internal to the traverse.

#include <array>
#include <optional>
#include <vector>

#include "terramech/models/lateral_force.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::detail {

/// One wheel holding the rover across the slope.
struct SideWheel {
  int soil = 0;
  double load = 0.0;  ///< across its contact [N]
  double slip = 0.0;  ///< its longitudinal slip [-]
};

/// The drift angle that balances a lateral load.
struct Drift {
  bool holds = true;       ///< some angle up to the largest tabulated holds the rover
  double angle = 0.0;      ///< the smallest slip angle whose lateral force carries it [rad]
  double shortfall = 0.0;  ///< lateral force missing at the largest angle [N]
};

class SideSlip {
 public:
  SideSlip(const Vehicle& vehicle, const std::vector<Soil>& soils);

  /// The lateral force coefficient |F_y| / W [-] of a wheel on `soil` at slip `slip` and slip
  /// angle `beta` [rad], >= 0: the table at the static wheel load (forces taken in proportion
  /// to the load), bilinear in slip and slip angle; built for a soil when first asked. Its
  /// first angle is 0+, the limit from above: the side bulldozing jumps there from 0 to its
  /// full size, so a rover whose side bulldozing alone holds it does not drift.
  [[nodiscard]] double coefficient(int soil, double slip, double beta);

  /// The smallest common slip angle at which the wheels' lateral forces sum to `lateral` [N].
  [[nodiscard]] Drift drift(const std::vector<SideWheel>& wheels, double lateral);

  /// The ids of the soils that have held the rover across a slope with their lateral shear
  /// modulus assumed equal to K (no `lateral` section), in the map's order.
  [[nodiscard]] std::vector<std::string> assumed_lateral_modulus() const;

  /// The tabulated slip angles [rad] and slips [-].
  [[nodiscard]] static const std::vector<double>& angles();
  [[nodiscard]] static const std::vector<double>& slips();

 private:
  const Vehicle& v_;
  std::vector<LateralForceSoil> soils_;
  std::vector<std::vector<double>> tables_;  // per soil: slips x angles, empty until built
  std::vector<std::string> ids_;             // per soil
  std::vector<bool> assumed_;                // per soil: no lateral section
};

}  // namespace terramech::detail
