#pragma once
/// @file wheel_table.hpp
/// A wheel's drawbar pull, torque and sinkage against slip, by pass number and load, as
/// curves through measured (or tabulated) points: PCHIP in slip within a load, PCHIP across the
/// loads at that slip (docs/models.md, "Test data as a wheel model"). At a tabulated point the
/// table returns the tabulated value exactly.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "terramech/numerics/pchip.hpp"

namespace terramech {

enum class WheelQuantity { drawbar_pull, torque, sinkage };
inline constexpr std::size_t kWheelQuantities = 3;

/// The name of a quantity as the test data files spell it.
[[nodiscard]] const char* wheel_quantity_name(WheelQuantity q);

/// One tabulated value. Forces [N], torque [N m], sinkage [m], slip [-].
struct WheelTableSample {
  WheelQuantity quantity = WheelQuantity::drawbar_pull;
  int pass = 1;
  double load = 0.0;  ///< normal load [N]
  double slip = 0.0;  ///< [-]
  double value = 0.0;
  int line = 0;  ///< where it came from, for messages (0: computed)
};

/// The value of a quantity at a load and slip.
struct WheelTableValue {
  bool in_range = false;           ///< the slip lies within the tabulated slips at that load
  double value = 0.0;              ///< when in range
  bool load_extrapolated = false;  ///< the load lies outside the tabulated loads
};

/// Curves of one wheel.
class WheelTable {
 public:
  WheelTable() = default;

  /// Groups `samples` by quantity, pass and load (loads equal within 1e-6 relative) and puts a
  /// PCHIP through each group in slip.
  /// @throws InputError (prefixed by `origin`) for two values of one quantity at one pass, load
  ///   and slip, or a group of one quantity with a single slip
  WheelTable(const std::vector<WheelTableSample>& samples, const std::string& origin);

  /// Whether the quantity was tabulated.
  [[nodiscard]] bool has(WheelQuantity q) const { return !passes_[index(q)].empty(); }

  /// The tabulated pass that serves pass `pass`: the highest tabulated pass not above it, or
  /// the lowest tabulated pass.
  [[nodiscard]] int pass_used(WheelQuantity q, int pass) const;

  /// The value of `q` at `load` [N] and `slip` [-] for pass `pass`. Between tabulated loads:
  /// PCHIP across the loads; outside them: the nearest load's curve scaled, forces and torque
  /// in proportion to the load, sinkage by (W / W_0)^(2/3) (`load_extrapolated`).
  [[nodiscard]] WheelTableValue at(WheelQuantity q, double load, double slip, int pass = 1) const;

  /// The slips [-] at which `q` is defined at `load` for `pass`: the overlap of the slip
  /// ranges of the curves it interpolates between. lo > hi when there is none.
  [[nodiscard]] std::array<double, 2> slip_range(WheelQuantity q, double load, int pass = 1) const;

  /// The tabulated loads [N] of `q` for the pass serving `pass`.
  [[nodiscard]] std::vector<double> loads(WheelQuantity q, int pass = 1) const;

 private:
  struct LoadCurve {
    double load = 0.0;
    PchipCurve curve;
  };
  struct PassCurves {
    int pass = 1;
    std::vector<LoadCurve> loads;  // by increasing load
  };
  static std::size_t index(WheelQuantity q) { return static_cast<std::size_t>(q); }
  [[nodiscard]] const PassCurves* curves(WheelQuantity q, int pass) const;

  std::array<std::vector<PassCurves>, kWheelQuantities> passes_;  // by increasing pass
  // The slips when every curve has the same ones (a test matrix, a computed table): one search
  // of the slip interval serves every curve of a look-up. Empty otherwise.
  std::vector<double> shared_slips_;
};

}  // namespace terramech
