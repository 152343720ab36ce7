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

  /// A slip located on the table's curves once, for several look-ups at it.
  struct SlipPoint {
    double slip = 0.0;
    bool shared = false;   ///< on the slips every curve shares (`interval` and `weights` set)
    bool outside = false;  ///< shared, and outside them: no curve covers it
    std::size_t interval = 0;
    HermiteWeights weights;
  };
  /// `slip` [-] located for at(q, load, point, pass) on this table (a point located on another
  /// table is not valid here).
  [[nodiscard]] SlipPoint locate(double slip) const;
  /// at(q, load, point.slip, pass), to the bit, without locating the slip again.
  [[nodiscard]] WheelTableValue at(WheelQuantity q, double load, const SlipPoint& point,
                                   int pass = 1) const;

  /// at(q, load, 0, pass), to the bit, from each curve's value at zero slip kept when the table
  /// was built: the towed wheel's figures (the test-data model's resistance) without a search
  /// in slip.
  [[nodiscard]] WheelTableValue at_zero_slip(WheelQuantity q, double load, int pass = 1) const;

  /// The slips [-] at which `q` is defined at `load` for `pass`: the overlap of the slip
  /// ranges of the curves it interpolates between. lo > hi when there is none.
  [[nodiscard]] std::array<double, 2> slip_range(WheelQuantity q, double load, int pass = 1) const;

  /// The tabulated loads [N] of `q` for the pass serving `pass`.
  [[nodiscard]] std::vector<double> loads(WheelQuantity q, int pass = 1) const;

 private:
  struct LoadCurve {
    double load = 0.0;
    PchipCurve curve;
    std::optional<double> at_zero;  // the curve at slip 0, as at() evaluates it; empty off it
  };
  struct PassCurves {
    int pass = 1;
    std::vector<LoadCurve> loads;  // by increasing load
  };
  static std::size_t index(WheelQuantity q) { return static_cast<std::size_t>(q); }
  [[nodiscard]] const PassCurves* curves(WheelQuantity q, int pass) const;
  // The value across the curves' loads (PCHIP between them, scaled beyond), from each curve's
  // `covers` and `value`: the look-up of at() and at_zero_slip().
  template <class Covers, class Value>
  static WheelTableValue across_loads(const std::vector<LoadCurve>& curves, WheelQuantity q,
                                      double load, Covers covers, Value value);
  // The interval of shared_slips_ holding `slip` (shared_slips_ not empty, slip within it).
  [[nodiscard]] std::size_t shared_interval(double slip) const;

  std::array<std::vector<PassCurves>, kWheelQuantities> passes_;  // by increasing pass
  // The slips when every curve has the same ones (a test matrix, a computed table): one search
  // of the slip interval serves every curve of a look-up. Empty otherwise.
  std::vector<double> shared_slips_;
};

}  // namespace terramech
