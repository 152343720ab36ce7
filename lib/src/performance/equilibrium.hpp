#pragma once
// The equilibrium of a vehicle's driven elements, for both wheel models: where each pull (the
// vehicle's net pull at a common slip, or one element's pull less what it must carry) balances,
// how far short it falls at the slip limit, and which slip a balance would need. Internal; the
// closed-form and the Wong-Reece evaluations give their pulls and get the same answers from the
// same rules (docs/models.md, "Operating point").

#include <algorithm>
#include <optional>

#include "terramech/numerics/peak.hpp"
#include "terramech/numerics/root.hpp"
#include "terramech/performance/vehicle_performance.hpp"

namespace terramech::detail {

/// How a pull changes with the slip: rising all the way to `hi` (the closed form, whose best
/// pull at or below a slip is at that slip), or rising to a peak that must be searched for (the
/// stress integrals and measured wheels).
enum class PullShape { rising, peaked };

/// The slips a balance is sought over: from `lo` (0, or below it for a braked wheel) to `hi`
/// (1, or the highest tested slip), with the slip limit between.
struct SlipRange {
  double lo = 0.0;
  double limit = 0.8;
  double hi = 1.0;
};

/// Where one pull balances.
struct Balance {
  bool feasible = false;   ///< a balance at or below the slip limit
  double best = 0.0;       ///< the best pull at or below the slip limit [N]
  double slip = 1.0;       ///< the balance's slip when feasible, else 1
  double shortfall = 0.0;  ///< when not feasible: the best pull at or below the limit, negated [N]
  std::optional<double> slip_needed;  ///< when not: the lowest balancing slip above the limit
};

/// The default root of a pull between two slips of opposite sign: TOMS 748.
struct BracketRoot {
  int bits = 48;
  int max_iterations = 200;
  template <class F>
  double operator()(F&& f, double lo, double hi, double f_lo, double f_hi) const {
    return find_root(f, lo, hi, f_lo, f_hi, bits, max_iterations).value;
  }
};

/// The root of the pulls that peak (the stress integrals and measured wheels), each evaluation
/// costing a wheel's integrals or table look-ups: 40 bits, at most 80 evaluations. The report's
/// Wong-Reece and test-data balances and the traverse's use it.
inline constexpr BracketRoot peaked_root{40, 80};

/// The balance of `pull` [N] over `range`: the smallest slip from `range.lo` up to the pull's
/// best at or below the limit where it reaches zero, found by `root(f, lo, hi, f_lo, f_hi)`;
/// else the shortfall and the slip above the limit where it would balance. `at_limit`, when
/// given, is pull(range.limit) already computed.
template <class F, class Root = BracketRoot>
[[nodiscard]] Balance balance_of(F&& pull, PullShape shape, const SlipRange& range,
                                 std::optional<double> at_limit = std::nullopt,
                                 const Root& root = {}) {
  Balance b;
  const auto value_at_limit = [&] { return at_limit ? *at_limit : pull(range.limit); };
  const Peak best = shape == PullShape::rising
                        ? Peak{range.limit, value_at_limit()}
                        : find_peak(pull, std::max(0.0, range.lo), range.limit);
  b.best = best.value;
  if (best.value >= 0.0) {
    b.feasible = true;
    const double f_lo = pull(range.lo);
    b.slip = f_lo >= 0.0 ? range.lo : root(pull, range.lo, best.x, f_lo, best.value);
    return b;
  }
  b.shortfall = -best.value;
  if (!(range.limit < range.hi)) return b;
  const Peak beyond = shape == PullShape::rising ? Peak{range.hi, pull(range.hi)}
                                                 : find_peak(pull, range.limit, range.hi);
  if (beyond.value < 0.0) return b;
  const double f_limit = shape == PullShape::rising ? best.value : value_at_limit();
  b.slip_needed =
      f_limit >= 0.0 ? range.limit : root(pull, range.limit, beyond.x, f_limit, beyond.value);
  return b;
}

/// The slips of the driven elements and what the operating point says of them.
struct SlipSolution {
  bool common_slip_feasible = false;
  double common_slip = 0.0;
  double shortfall = 0.0;             ///< [N]: the common pull's, or the sum of the elements'
  std::optional<double> slip_needed;  ///< when some pull falls short but every one balances
                                      ///< below `range.hi`: the largest balancing slip
  /// Local equilibrium: some element could not balance what acts on it, and the elements push
  /// together at the common slip instead (the traverse's fallback, docs/traverse.md step 4).
  bool pushed_together = false;
};

/// Solves the driven elements' slips under `equilibrium`: one common slip where the net pull
/// balances (`common`, its balance, already computed: the margin reads it too), or each element
/// `k` (of `count`, those with `driven(k)`) where `excess(k, slip)`, its pull less what it must
/// carry, does. A vehicle that is not `mobile` (immobilised, tipped, nothing driven) gets no
/// balance: slip 1 under common equilibrium, 0 under local, and no shortfall. A forced `slip`
/// then sets every driven element's, the shortfall staying that of the balance. Each driven
/// element's slip goes to `set_slip(k, slip)`; `root` finds the elements' balances
/// (balance_of). Under local equilibrium, when some element alone cannot balance but the common
/// slip does, every driven element takes the common slip (`pushed_together`): the elements of
/// one chassis push one another, as in the traverse.
template <class Excess, class Driven, class SetSlip, class Root = BracketRoot>
[[nodiscard]] SlipSolution solve_slips(Equilibrium equilibrium, bool mobile, const Balance& common,
                                       std::size_t count, Driven&& driven, Excess&& excess,
                                       SetSlip&& set_slip, PullShape shape, const SlipRange& range,
                                       std::optional<double> slip, const Root& root = {}) {
  SlipSolution s;
  s.common_slip_feasible = mobile && common.feasible;
  if (s.common_slip_feasible) s.common_slip = common.slip;
  bool short_of_hi = false;
  bool some_short = false;
  double needed = 0.0;
  if (equilibrium == Equilibrium::common && mobile && !common.feasible) {
    s.shortfall = common.shortfall;
    short_of_hi = !common.slip_needed;
    needed = common.slip_needed.value_or(0.0);
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (!driven(k)) continue;
    double at = 0.0;
    if (equilibrium == Equilibrium::common) {
      at = s.common_slip_feasible ? s.common_slip : 1.0;
    } else if (mobile) {
      const Balance b =
          balance_of([&](double i) { return excess(k, i); }, shape, range, std::nullopt, root);
      at = b.slip;
      if (!b.feasible) {
        some_short = true;
        s.shortfall += b.shortfall;
        if (b.slip_needed) {
          needed = std::max(needed, *b.slip_needed);
        } else {
          short_of_hi = true;
        }
      }
    }
    set_slip(k, slip ? *slip : at);
  }
  if (equilibrium == Equilibrium::local && some_short && s.common_slip_feasible) {
    s.pushed_together = true;
    s.shortfall = 0.0;
    for (std::size_t k = 0; k < count; ++k)
      if (driven(k)) set_slip(k, slip ? *slip : s.common_slip);
    return s;
  }
  if (!short_of_hi && needed > 0.0) s.slip_needed = needed;
  return s;
}

}  // namespace terramech::detail
