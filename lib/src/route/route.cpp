#include "terramech/route/route.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint8_t kNoMove = 0xFF;

// One piece of a move: the cell it crosses, relative to the move's start.
struct Piece {
  long dc = 0, dr = 0;
};

// A monotone priority queue of (key, node) entries: a radix heap (Ahuja, Mehlhorn, Orlin and
// Tarjan, "Faster algorithms for the shortest path problem", J. ACM 37(2), 1990) over keys >= 0
// taken as their IEEE 754 bit patterns, which order as the keys do. Entries pop in the order of
// (key, node), as std::priority_queue with std::greater pops pairs, provided that no key pushed
// is below the last popped: a key that is (by rounding, in A* with a consistent heuristic) is
// raised to it. Dijkstra's and A*'s queues are monotone, and pushes and pops cost O(1)
// amortised over the 64 bits instead of a binary heap's O(log n).
class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }

  void push(double key, std::size_t node) {
    std::uint64_t k = std::bit_cast<std::uint64_t>(key);
    if (k < last_) k = last_;
    buckets_[bucket(k)].push_back({k, node});
    ++size_;
  }

  // The node of the least (key, node), removed.
  std::size_t pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty())
        ++b;
      std::vector<Item>& from = buckets_[b];
      last_ = std::min_element(from.begin(), from.end(), [](const Item& x, const Item& y) {
                return x.key < y.key;
              })->key;
      for (const Item& it : from)
        buckets_[bucket(it.key)].push_back(it);
      from.clear();
    }
    std::vector<Item>& zero = buckets_[0];  // all at key last_: the least node first
    const auto least = std::min_element(
        zero.begin(), zero.end(), [](const Item& x, const Item& y) { return x.node < y.node; });
    const std::size_t node = least->node;
    *least = zero.back();
    zero.pop_back();
    --size_;
    return node;
  }

 private:
  struct Item {
    std::uint64_t key = 0;
    std::size_t node = 0;
  };
  // Bucket b > 0 holds keys whose highest bit differing from last_ is bit b - 1.
  std::size_t bucket(std::uint64_t k) const {
    return k == last_ ? 0 : static_cast<std::size_t>(64 - std::countl_zero(k ^ last_));
  }
  std::array<std::vector<Item>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

// A move of the search: a cell offset, its horizontal length and unit heading in map
// coordinates, and the pieces of equal length it is cut into (one per half cell along its
// longer axis, so that each lies in one cell).
struct Move {
  long dc = 0, dr = 0;
  double length = 0.0;        // [m]
  double ux = 0.0, uy = 0.0;  // unit heading, y north
  double heading = 0.0;       // [rad]
  std::vector<Piece> pieces;
};

std::vector<Move> moves_of(const GridGeometry& g, int connectivity) {
  std::vector<std::array<long, 2>> base{{1, 0}, {1, 1}};
  if (connectivity >= 16) base.insert(base.end(), {{2, 1}, {1, 2}});
  if (connectivity >= 32) base.insert(base.end(), {{3, 1}, {1, 3}, {3, 2}, {2, 3}});
  std::vector<Move> out;
  for (const auto& b : base) {
    for (const long sx : {1L, -1L}) {
      for (const long sy : {1L, -1L}) {
        for (const bool swap : {false, true}) {
          long dc = sx * b[0], dr = sy * b[1];
          if (swap) std::swap(dc, dr);
          const bool seen = std::any_of(out.begin(), out.end(),
                                        [&](const Move& m) { return m.dc == dc && m.dr == dr; });
          if (seen) continue;
          Move m;
          m.dc = dc;
          m.dr = dr;
          const double mx = static_cast<double>(dc) * g.cell_x;
          const double my = -static_cast<double>(dr) * g.cell_y;  // rows run south
          m.length = std::hypot(mx, my);
          m.ux = mx / m.length;
          m.uy = my / m.length;
          m.heading = std::atan2(my, mx);
          const long n = 2 * std::max(std::labs(dc), std::labs(dr));
          for (long k = 0; k < n; ++k) {
            const double t = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
            m.pieces.push_back({std::lround(t * static_cast<double>(dc)),
                                std::lround(t * static_cast<double>(dr))});
          }
          out.push_back(std::move(m));
        }
      }
    }
  }
  return out;
}

// A table as the search reads it: its limits without trigonometry, and by the sign of
// tan(pitch) (0 downhill, 1 uphill) its curves on their common nodes, located once a piece and
// chosen without a branch on the sign, a coin toss on rough ground. The values are
// CostTable's (energy_at_tan, cost_per_metre, roll_limit_tan), bit for bit: the same
// detail::UniformCurve arithmetic on the same nodes, with constants tabulated as curves.
struct Limits {
  double tan_up = 0.0, tan_down = 0.0, tan_roll = 0.0;
  struct Curves {
    double inv_step = 0.0;
    std::size_t last = 0;
    std::vector<double> cost, energy, hold;  // per metre [J/m, s/m or -], [J/m]; tan(roll)
  } by_sign[2];
};

// What one move costs and how it goes, piece by piece.
struct MoveCost {
  bool ok = false;
  NoGo why = NoGo::go;
  double cost = 0.0, energy = 0.0, length = 0.0, time = 0.0;
  double mean_tan = 0.0, mean_lateral = 0.0;  // length-weighted slope tangents [-]
  double max_pitch = 0.0, max_roll = 0.0;     // [rad]
};

// What the search needs of a move: whether it goes, why not, and its cost.
struct Step {
  bool ok = false;
  NoGo why = NoGo::go;
  double cost = 0.0;
};

class Search {
 public:
  Search(const RouteMap& map, const RouteOptions& o)
      : map_(map), o_(o), moves_(moves_of(map.geometry, o.connectivity)) {
    for (const CostTable& t : map.tables) {
      Limits l;
      l.tan_up = std::tan(t.max_pitch);
      l.tan_down = std::tan(t.max_descent);
      l.tan_roll = std::tan(t.max_roll);
      if (t.level_ok) {
        // A table made by hand (CostTable is a plain struct) must have cost_table()'s shape.
        const auto nodes_ok = [](const std::vector<double>& at, const std::vector<double>& v) {
          return at.size() >= 2 && v.size() == at.size() && at[1] > at[0];
        };
        if (!nodes_ok(t.up_tan, t.up_energy) || !nodes_ok(t.down_tan, t.down_energy) ||
            !(t.up_side_tan.empty() || t.up_side_tan.size() == t.up_tan.size())) {
          throw InputError("route: the cost table of soil \"" + t.soil +
                           "\" needs 2 or more uphill and downhill nodes, rising, with a value "
                           "at each (and a side hold at each uphill node, or none)");
        }
        min_cost_ = std::min(min_cost_, t.min_cost_per_metre(o.cost));
        for (const double v : t.up_energy)
          largest_cost_ = std::max(largest_cost_, std::abs(v));
        for (const double v : t.down_energy)
          largest_cost_ = std::max(largest_cost_, std::abs(v));
        largest_cost_ = std::max(largest_cost_, std::abs(t.cost_per_metre(o.cost, 0.0)));
        for (const std::size_t w : {std::size_t{0}, std::size_t{1}}) {
          const std::vector<double>& nodes = w == 1 ? t.up_tan : t.down_tan;
          Limits::Curves& c = l.by_sign[w];
          c.energy = w == 1 ? t.up_energy : t.down_energy;
          const detail::UniformCurve curve(nodes, c.energy);
          c.inv_step = curve.inv_step;
          c.last = curve.last;
          // Time and distance cost the same per metre at any pitch: v + f (v - v) = v.
          c.cost = o.cost == RouteCost::energy
                       ? c.energy
                       : std::vector<double>(c.energy.size(), t.cost_per_metre(o.cost, 0.0));
          // The roll limit, min(tip-over, side hold): the hold on the uphill nodes, a constant
          // downhill; the tip-over roll alone without a hold.
          if (t.up_side_tan.empty()) {
            c.hold.assign(c.energy.size(), l.tan_roll);
          } else if (w == 1) {
            c.hold = t.up_side_tan;
          } else {
            c.hold.assign(c.energy.size(), t.down_side_tan);
          }
        }
      }
      limits_.push_back(std::move(l));
    }
    if (!std::isfinite(min_cost_)) min_cost_ = 0.0;
    const auto columns = static_cast<std::ptrdiff_t>(map.geometry.columns);
    for (long dr = -2; dr <= 2; ++dr)
      if (dr != 0) prefetch_.push_back(dr * columns);
    for (const Move& m : moves_) {
      offsets_.emplace_back();
      for (const Piece& p : m.pieces)
        offsets_.back().push_back(p.dr * columns + p.dc);
      step_.push_back(m.dr * columns + m.dc);
      // Less the interpolation's rounding, which can dip below the least node by an ulp of
      // the largest: then a skipped move could not have improved its end.
      floor_.push_back(std::max(0.0, min_cost_ * (1.0 - 1e-12) - 1e-12 * largest_cost_) * m.length);
      reach_ = std::max({reach_, static_cast<std::size_t>(std::labs(m.dc)),
                         static_cast<std::size_t>(std::labs(m.dr))});
    }
  }

  // The cost of move `k` from cell `i`; `detail` also fills the figures of the path. Every
  // piece lies on the map when the move's end does.
  template <bool detail>
  std::conditional_t<detail, MoveCost, Step> cost(std::size_t i, std::size_t k) const {
    std::conditional_t<detail, MoveCost, Step> mc;
    const Move& move = moves_[k];
    const double piece = move.length / static_cast<double>(move.pieces.size());
    for (const std::ptrdiff_t offset : offsets_[k]) {
      const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + offset);
      const RouteCell& cell = map_.cells[j];
      if (cell.verdict != NoGo::go) {
        mc.why = cell.verdict;
        return mc;
      }
      const double gx = static_cast<double>(cell.gradient_x);
      const double gy = static_cast<double>(cell.gradient_y);
      const double t = gx * move.ux + gy * move.uy;   // tan(pitch)
      const double q = -gx * move.uy + gy * move.ux;  // rise to the left per metre
      const std::uint16_t s = cell.soil;
      const Limits& l = limits_[s];
      if (t > l.tan_up) {
        mc.why = NoGo::too_steep_up;
        return mc;
      }
      if (-t > l.tan_down) {
        mc.why = NoGo::too_steep_down;
        return mc;
      }
      // tan(roll) = q / sqrt(1 + t^2), against CostTable::roll_limit_tan
      const Limits::Curves& curves = l.by_sign[t >= 0.0 ? 1 : 0];
      const detail::UniformCurve::Place at =
          detail::UniformCurve::locate(std::abs(t), curves.inv_step, curves.last);
      const double hold = detail::UniformCurve::value(curves.hold.data(), at);
      const double roll_tan = hold < l.tan_roll ? hold : l.tan_roll;
      if (q * q > roll_tan * roll_tan * (1.0 + t * t)) {
        mc.why = NoGo::roll;
        return mc;
      }
      const double along = piece * std::sqrt(1.0 + t * t);  // [m] along the ground
      mc.cost += detail::UniformCurve::value(curves.cost.data(), at) * along;
      if constexpr (detail) {
        const CostTable& table = map_.tables[s];
        mc.energy += detail::UniformCurve::value(curves.energy.data(), at) * along;
        mc.length += along;
        mc.time += along / table.speed;
        mc.mean_tan += t * piece;
        mc.mean_lateral += q * piece;
        mc.max_pitch = std::max(mc.max_pitch, std::abs(std::atan(t)));
        mc.max_roll =
            std::max(mc.max_roll, std::abs(std::asin(q / std::sqrt(1.0 + t * t + q * q))));
      }
    }
    if constexpr (detail) {
      mc.mean_tan /= move.length;
      mc.mean_lateral /= move.length;
    }
    mc.ok = true;
    return mc;
  }

  // Whether the move stays on the map.
  bool inside(std::size_t c, std::size_t r, const Move& m) const {
    const long cc = static_cast<long>(c) + m.dc, rr = static_cast<long>(r) + m.dr;
    return cc >= 0 && rr >= 0 && cc < static_cast<long>(map_.geometry.columns) &&
           rr < static_cast<long>(map_.geometry.rows);
  }

  // One leg from cell `from` to cell `to`: the cells in order, or empty with `nearest` the
  // reached cell closest to the goal (the lowest index among equally close ones).
  // With `arrive`, the last move's heading must be within `tolerance` of it [rad]: the goal is
  // then a node of its own, reached from each cell one such move away at that cell's cost plus
  // the move's, and the goal cell itself is an ordinary cell on the way.
  std::vector<std::size_t> leg(std::size_t from, std::size_t to, std::size_t& expanded,
                               std::size_t& nearest, std::optional<double> arrive = std::nullopt,
                               double tolerance = 0.0) {
    const GridGeometry& g = map_.geometry;
    const std::size_t n = g.cells();
    g_.assign(n, kInfinity);
    parent_.assign(n, kNoMove);
    closed_.assign((n + 63) / 64, 0);
    const double xg = g.x(to % g.columns), yg = g.y(to / g.columns);
    // The straight distance from cell (c, r) to the goal [m].
    const auto distance = [&](std::size_t c, std::size_t r) {
      const double dx = g.x(c) - xg, dy = g.y(r) - yg;
      return std::sqrt(dx * dx + dy * dy);
    };
    // 0 without a positive cost per metre.
    const auto h = [&](std::size_t c, std::size_t r) {
      return min_cost_ > 0.0 ? min_cost_ * distance(c, r) : 0.0;
    };
    RadixHeap open;
    g_[from] = 0.0;
    open.push(h(from % g.columns, from / g.columns), from);
    const std::size_t goal_node = n;  // the goal reached along an allowed heading
    double goal_cost = kInfinity;
    std::size_t goal_parent = n;
    bool arrived = false;
    const auto allowed = [&](const Move& m) {
      return std::abs(std::remainder(m.heading - *arrive, 2.0 * std::numbers::pi)) <=
             tolerance + 1e-12;
    };
    while (!open.empty()) {
      const std::size_t i = open.pop();
      if (i == goal_node) {
        arrived = true;
        break;
      }
      if (closed(i)) continue;  // a stale entry
      close(i);
      const double gi = g_[i];
      ++expanded;
      if (i == to && !arrive) break;
      const std::size_t c = i % g.columns, r = i / g.columns;
      // Far enough from the edge that every move stays on the map.
      const bool interior =
          c >= reach_ && r >= reach_ && c + reach_ < g.columns && r + reach_ < g.rows;
#if defined(__GNUC__)
      // The rows the moves reach, fetched while the first is read (within the map: interior).
      for (std::size_t k = 0; interior && k < prefetch_.size(); ++k) {
        const auto at = static_cast<std::ptrdiff_t>(i) + prefetch_[k];
        __builtin_prefetch(g_.data() + at);
        __builtin_prefetch(map_.cells.data() + at);
      }
#endif
      for (std::size_t k = 0; k < moves_.size(); ++k) {
        const Move& m = moves_[k];
        if (!interior && !inside(c, r, m)) continue;
        const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + step_[k]);
        if (arrive && j == to && allowed(m)) {
          const Step mc = cost<false>(i, k);
          if (mc.ok && gi + mc.cost < goal_cost) {
            goal_cost = gi + mc.cost;
            goal_parent = i;
            open.push(goal_cost, goal_node);
          }
        }
        if (closed(j)) continue;
        const double gj_now = g_[j];
        if (gi + floor_[k] >= gj_now) continue;  // cannot improve: saves the cost's reads
        const Step mc = cost<false>(i, k);
        if (!mc.ok) continue;
        const double gj = gi + mc.cost;
        if (gj < gj_now) {
          g_[j] = gj;
          parent_[j] = static_cast<std::uint8_t>(k);
          open.push(gj + h(static_cast<std::size_t>(static_cast<long>(c) + m.dc),
                           static_cast<std::size_t>(static_cast<long>(r) + m.dr)),
                    j);
        }
      }
    }
    // No way: the reached cell nearest the goal, the lowest index among equally near ones.
    const auto no_way = [&]() -> std::vector<std::size_t> {
      double nearest_d = kInfinity;
      for (std::size_t i = 0; i < n; ++i) {
        if (!reached(i)) continue;
        const double d = distance(i % g.columns, i / g.columns);
        if (d < nearest_d) {
          nearest_d = d;
          nearest = i;
        }
      }
      return {};
    };
    if (arrive) {
      if (!arrived) return no_way();
      std::vector<std::size_t> cells{to};
      for (std::size_t i = goal_parent;;) {
        cells.push_back(i);
        if (i == from) break;
        i = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) - step_[parent_[i]]);
      }
      std::reverse(cells.begin(), cells.end());
      return cells;
    }
    if (!reached(to)) return no_way();
    std::vector<std::size_t> cells{to};
    for (std::size_t i = to; i != from;) {
      i = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) - step_[parent_[i]]);
      cells.push_back(i);
    }
    std::reverse(cells.begin(), cells.end());
    return cells;
  }

  // Whether the last leg's search reached cell `i` by any heading.
  bool reached(std::size_t i) const {
    return closed(i);
  }

  // After a leg that found no way: the moves from a reached cell to one the search did not
  // reach, counted by why each is no-go (indexed by NoGo; moves off the map are not counted).
  std::array<std::size_t, 7> blocking() const {
    std::array<std::size_t, 7> counts{};
    const GridGeometry& g = map_.geometry;
    for (std::size_t i = 0; i < g_.size(); ++i) {
      if (!reached(i)) continue;
      const std::size_t c = i % g.columns, r = i / g.columns;
      for (std::size_t k = 0; k < moves_.size(); ++k) {
        if (!inside(c, r, moves_[k])) continue;
        const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + step_[k]);
        if (reached(j)) continue;
        const Step mc = cost<false>(i, k);
        if (!mc.ok) ++counts[static_cast<std::size_t>(mc.why)];
      }
    }
    return counts;
  }

  // The move from cell a to the neighbouring cell b.
  std::size_t move_between(std::size_t a, std::size_t b) const {
    const GridGeometry& g = map_.geometry;
    const long dc = static_cast<long>(b % g.columns) - static_cast<long>(a % g.columns);
    const long dr = static_cast<long>(b / g.columns) - static_cast<long>(a / g.columns);
    for (std::size_t k = 0; k < moves_.size(); ++k)
      if (moves_[k].dc == dc && moves_[k].dr == dr) return k;
    throw InputError("route: cells that are not neighbours");  // cannot happen
  }

  const Move& move(std::size_t k) const {
    return moves_[k];
  }

 private:
  const RouteMap& map_;
  RouteOptions o_;
  std::vector<Move> moves_;
  std::vector<std::vector<std::ptrdiff_t>> offsets_;  // each move's pieces, as index offsets
  std::vector<std::ptrdiff_t> step_;                  // each move, as an index offset
  std::vector<std::ptrdiff_t> prefetch_;
  std::vector<double> floor_;  // each move's least cost, a hair under [J, s or m]
  double largest_cost_ = 0.0;  // the largest cost per metre of any table's nodes
  std::size_t reach_ = 0;      // the longest move along an axis [cells]
  std::vector<Limits> limits_;
  double min_cost_ = kInfinity;
  // Whether cell i is closed (expanded), from a bit map that a cache holds (0.5 MiB for 2048 x
  // 2048 cells), so that stale entries and closed neighbours cost no read of g_.
  bool closed(std::size_t i) const {
    return ((closed_[i >> 6] >> (i & 63)) & 1U) != 0;
  }
  void close(std::size_t i) {
    closed_[i >> 6] |= std::uint64_t{1} << (i & 63);
  }

  std::vector<std::uint64_t> closed_;
  // The cost so far; the move that reached it.
  std::vector<double, detail::LargeAllocator<double>> g_;
  std::vector<std::uint8_t, detail::LargeAllocator<std::uint8_t>> parent_;
};

std::string point_text(double x, double y) {
  std::string t = "(";
  t += format_number(x);
  t += ", ";
  t += format_number(y);
  t += ")";
  return t;
}

// "the start", "a via" or "the goal": point `which` of `count`.
const char* point_name(std::size_t which, std::size_t count) {
  return which == 0 ? "the start" : which + 1 == count ? "the goal" : "a via";
}

std::size_t cell_of(const GridGeometry& g, const std::array<double, 2>& p, std::size_t which,
                    std::size_t count) {
  const double u = (p[0] - g.x_min) / g.cell_x, v = (g.y_max - p[1]) / g.cell_y;
  if (!(u >= 0.0 && v >= 0.0 && u < static_cast<double>(g.columns) &&
        v < static_cast<double>(g.rows))) {
    // Appended piece by piece (GCC 12 sees a false -Wrestrict in chains of operator+).
    std::string m = "route: ";
    m += point_name(which, count);
    m += " ";
    m += point_text(p[0], p[1]);
    m += " lies outside the DEM (x ";
    m += format_number(g.x_min);
    m += " to ";
    m += format_number(g.x_min + g.width());
    m += " m, y ";
    m += format_number(g.y_min());
    m += " to ";
    m += format_number(g.y_max);
    m += " m)";
    throw InputError(m);
  }
  return g.index(static_cast<std::size_t>(u), static_cast<std::size_t>(v));
}

}  // namespace

RouteMap route_map(const HeightGrid& dem, const SoilMap& soil_map, std::vector<CostTable> tables,
                   const std::vector<Rock>& rocks, std::optional<double> max_rock_height,
                   double rock_margin, std::optional<double> edge_margin) {
  const GridGeometry& g = dem.geometry;
  check_soil_map(g, soil_map, tables.size());  // a cost table per soil of the map
  RouteMap m;
  m.geometry = g;
  m.tables = std::move(tables);
  m.cells.resize(g.cells());
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    m.cells[i].soil = soil_map.cells[i];
  const auto finite = [&](std::size_t c, std::size_t r) { return std::isfinite(dem.at(c, r)); };
  // A derivative by central differences, one-sided at an edge or beside a nodata cell.
  const auto derivative = [](bool lo_ok, double lo, bool hi_ok, double hi, double mid,
                             double step) {
    if (lo_ok && hi_ok) return (hi - lo) / (2.0 * step);
    if (hi_ok) return (hi - mid) / step;
    if (lo_ok) return (mid - lo) / step;
    return 0.0;
  };
  for (std::size_t r = 0; r < g.rows; ++r) {
    for (std::size_t c = 0; c < g.columns; ++c) {
      const std::size_t i = g.index(c, r);
      if (!finite(c, r)) {
        m.cells[i].verdict = NoGo::nodata;
        continue;
      }
      RouteCell& cell = m.cells[i];
      if (cell.soil >= m.tables.size()) {
        throw InputError("the soil map's cell " + std::to_string(i) + " names soil " +
                         std::to_string(cell.soil) + " of " + std::to_string(m.tables.size()));
      }
      if (!m.tables[cell.soil].level_ok) cell.verdict = NoGo::soil;
      const double z = dem.at(c, r);
      const bool w = c > 0 && finite(c - 1, r), e = c + 1 < g.columns && finite(c + 1, r);
      const bool nn = r > 0 && finite(c, r - 1), s = r + 1 < g.rows && finite(c, r + 1);
      cell.gradient_x = static_cast<float>(
          derivative(w, w ? dem.at(c - 1, r) : 0.0, e, e ? dem.at(c + 1, r) : 0.0, z, g.cell_x));
      cell.gradient_y = static_cast<float>(
          derivative(s, s ? dem.at(c, r + 1) : 0.0, nn, nn ? dem.at(c, r - 1) : 0.0, z, g.cell_y));
    }
  }
  if (max_rock_height) {
    for (const Rock& k : rocks) {
      if (!(k.height > *max_rock_height)) continue;
      ++m.rocks_too_tall;
      for_each_cell_within(g, k.x, k.y, 0.5 * k.diameter + rock_margin,
                           [&](std::size_t c, std::size_t r, double, double) {
                             const std::size_t i = g.index(c, r);
                             if (m.cells[i].verdict == NoGo::go) m.cells[i].verdict = NoGo::rock;
                           });
    }
  }
  // Holes dilated as rocks are, by the vehicle's half-width (its configuration space), and a
  // cell more: a wheel's bilinear heights reach the next cell centre, so a route along a hole's
  // rim would stop the drive that follows it (docs/routes.md).
  const double reach = rock_margin + std::max(g.cell_x, g.cell_y);
  std::vector<std::size_t> holes;
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    if (m.cells[i].verdict == NoGo::nodata) holes.push_back(i);
  for (const std::size_t i : holes) {
    for_each_cell_within(g, g.x(i % g.columns), g.y(i / g.columns), reach,
                         [&](std::size_t c, std::size_t r, double, double) {
                           m.cells[g.index(c, r)].verdict = NoGo::nodata;
                         });
  }
  // Beyond the map's edge there is no height either: cells within the wheels' reach and a cell
  // of the edge are nodata, so that a route keeps the vehicle's wheels on the map.
  const double edge = edge_margin.value_or(rock_margin) + std::max(g.cell_x, g.cell_y);
  for (std::size_t r = 0; r < g.rows; ++r) {
    const double dr =
        std::min(static_cast<double>(r) + 0.5, static_cast<double>(g.rows - r) - 0.5) * g.cell_y;
    for (std::size_t c = 0; c < g.columns; ++c) {
      const double dc =
          std::min(static_cast<double>(c) + 0.5, static_cast<double>(g.columns - c) - 0.5) *
          g.cell_x;
      if (std::min(dr, dc) < edge) m.cells[g.index(c, r)].verdict = NoGo::nodata;
    }
  }
  return m;
}

double arrival_tolerance(const GridGeometry& g, int connectivity) {
  std::vector<double> headings;
  for (const Move& m : moves_of(g, connectivity))
    headings.push_back(m.heading);
  std::sort(headings.begin(), headings.end());
  double widest = 2.0 * std::numbers::pi - (headings.back() - headings.front());
  for (std::size_t k = 1; k < headings.size(); ++k)
    widest = std::max(widest, headings[k] - headings[k - 1]);
  return 0.5 * widest;
}

RouteResult plan_route(const HeightGrid& dem, const RouteMap& map,
                       const std::vector<std::array<double, 2>>& points, const RouteOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  if (o.connectivity != 8 && o.connectivity != 16 && o.connectivity != 32) {
    throw InputError("route: connectivity must be 8, 16 or 32, got " +
                     std::to_string(o.connectivity));
  }
  if (points.size() < 2) throw InputError("route: needs a start and a goal");
  const GridGeometry& g = map.geometry;
  if (!same_geometry(g, dem.geometry)) throw InputError("route: the DEM is not the map's");
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < points.size(); ++k)
    cells.push_back(cell_of(g, points[k], k, points.size()));
  RouteResult res;
  res.cost = o.cost;
  res.heading_at_goal = o.heading_at_goal;
  if (o.heading_at_goal) res.heading_tolerance = arrival_tolerance(g, o.connectivity);
  const auto finish = [&]() -> RouteResult {
    res.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return res;
  };
  if (!(o.snap >= 0.0 && std::isfinite(o.snap))) {
    throw InputError("route: the snap distance must be a finite length >= 0, got " +
                     format_number(o.snap));
  }
  for (std::size_t k = 0; k < cells.size() && o.snap > 0.0; ++k) {
    if (map.cells[cells[k]].verdict == NoGo::go) continue;
    std::size_t best = cells[k];
    double best_d = kInfinity;
    for_each_cell_within(
        g, points[k][0], points[k][1], o.snap,
        [&](std::size_t c, std::size_t r, double dx, double dy) {
          const std::size_t i = g.index(c, r);
          const double d = dx * dx + dy * dy;
          if (map.cells[i].verdict == NoGo::go && (d < best_d || (d == best_d && i < best))) {
            best = i;
            best_d = d;
          }
        });
    if (best_d < kInfinity) {
      cells[k] = best;
      res.moved.emplace_back(point_name(k, cells.size()),
                             std::array<double, 2>{g.x(best % g.columns), g.y(best / g.columns)});
    }
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const NoGo verdict = map.cells[cells[k]].verdict;
    if (verdict == NoGo::go) continue;
    res.reason = point_name(k, cells.size());
    res.reason += " ";
    res.reason += point_text(points[k][0], points[k][1]);
    res.reason += " is in a no-go cell: ";
    res.reason += no_go_reason(verdict);
    res.blocked_by = verdict;
    return finish();
  }
  Search search(map, o);
  const double tolerance = arrival_tolerance(g, o.connectivity);
  if (o.heading_at_goal && !std::isfinite(*o.heading_at_goal)) {
    throw InputError("route: the heading at the goal must be finite");
  }
  std::vector<std::size_t> route{cells.front()};
  for (std::size_t k = 1; k < cells.size(); ++k) {
    std::size_t nearest = cells[k - 1];
    const bool last = k + 1 == cells.size();
    const std::vector<std::size_t> leg =
        search.leg(cells[k - 1], cells[k], res.expanded, nearest,
                   last ? o.heading_at_goal : std::nullopt, tolerance);
    if (leg.empty() && last && o.heading_at_goal && search.reached(cells[k])) {
      res.reason = "the goal ";
      res.reason += point_text(points[k][0], points[k][1]);
      res.reason += " is reachable, but not along a heading within ";
      res.reason += format_number(tolerance * 180.0 / std::numbers::pi, 3);
      res.reason += " deg of ";
      res.reason += format_number(*o.heading_at_goal * 180.0 / std::numbers::pi, 4);
      res.reason += " deg (no-go terrain or a slope too steep that way)";
      res.blocked_by = NoGo::go;  // blocked by the heading asked, not by a cell
      return finish();
    }
    if (leg.empty()) {
      const double nx = g.x(nearest % g.columns), ny = g.y(nearest / g.columns);
      res.reason = point_name(k, cells.size());
      res.reason += " ";
      res.reason += point_text(points[k][0], points[k][1]);
      res.reason += " is enclosed by no-go terrain; the nearest reachable point is ";
      res.reason += point_text(nx, ny);
      res.reason += ", ";
      res.reason += format_number(std::hypot(nx - points[k][0], ny - points[k][1]));
      res.reason += " m from it";
      // What encloses it: the commonest reason of the moves out of the reached region.
      const std::array<std::size_t, 7> counts = search.blocking();
      // Every reachable region that meets the map's edge has nodata moves out of it: those
      // count only when nothing else blocks.
      std::size_t total = 0, most = 0;
      const auto nodata = static_cast<std::size_t>(NoGo::nodata);
      for (std::size_t w = 1; w < counts.size(); ++w) {
        total += counts[w];
        if (w != nodata && counts[w] > counts[most]) most = w;
      }
      if (most == 0 && counts[nodata] > 0) most = nodata;
      if (most != 0) {
        res.blocked_by = static_cast<NoGo>(most);
        res.reason += "; ";
        res.reason += std::to_string(counts[most]);
        res.reason += " of the ";
        res.reason += std::to_string(total);
        res.reason += " no-go moves out of the reachable region are ";
        res.reason += no_go_reason(*res.blocked_by);
      }
      res.nearest = std::array<double, 2>{nx, ny};
      return finish();
    }
    route.insert(route.end(), leg.begin() + 1, leg.end());
  }
  res.status = RouteStatus::found;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const std::size_t i = route[k];
    RoutePoint p;
    p.x = g.x(i % g.columns);
    p.y = g.y(i / g.columns);
    p.z = dem.heights[i];
    p.soil = map.cells[i].soil;
    if (route.size() > 1) {
      const std::size_t a = k == 0 ? route[0] : route[k - 1];
      const std::size_t b = k == 0 ? route[1] : route[k];
      const std::size_t k_move = search.move_between(a, b);
      const Move& m = search.move(k_move);
      const MoveCost mc = search.cost<true>(a, k_move);
      p.heading = std::atan2(m.uy, m.ux);
      p.pitch = std::atan(mc.mean_tan);
      p.roll = std::asin(mc.mean_lateral / std::sqrt(1.0 + mc.mean_tan * mc.mean_tan +
                                                     mc.mean_lateral * mc.mean_lateral));
      if (k > 0) {
        res.total_cost += mc.cost;
        res.energy += mc.energy;
        res.length += mc.length;
        res.time += mc.time;
        res.max_pitch = std::max(res.max_pitch, mc.max_pitch);
        res.max_roll = std::max(res.max_roll, mc.max_roll);
      }
    }
    p.cost = res.total_cost;
    res.path.push_back(p);
  }
  return finish();
}

}  // namespace terramech
