#include "terramech/route/route.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint8_t kNoMove = 0xFF;

// One piece of a move: the cell it crosses, relative to the move's start.
struct Piece {
  long dc = 0, dr = 0;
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

// The limits of a table as the search checks them, without trigonometry.
struct Limits {
  double tan_up = 0.0, tan_down = 0.0, tan_roll = 0.0;
  bool ok = false;
};

// What one move costs and how it goes, piece by piece.
struct MoveCost {
  bool ok = false;
  NoGo why = NoGo::go;
  double cost = 0.0, energy = 0.0, length = 0.0, time = 0.0;
  double mean_tan = 0.0, mean_lateral = 0.0;  // length-weighted slope tangents [-]
  double max_pitch = 0.0, max_roll = 0.0;     // [rad]
};

class Search {
 public:
  Search(const RouteMap& map, const RouteOptions& o)
      : map_(map), o_(o), moves_(moves_of(map.geometry, o.connectivity)) {
    for (const CostTable& t : map.tables) {
      Limits l;
      l.ok = t.level_ok;
      l.tan_up = std::tan(t.max_pitch);
      l.tan_down = std::tan(t.max_descent);
      l.tan_roll = std::tan(t.max_roll);
      limits_.push_back(l);
      if (t.level_ok) min_cost_ = std::min(min_cost_, t.min_cost_per_metre(o.cost));
    }
    if (!std::isfinite(min_cost_)) min_cost_ = 0.0;
  }

  // The cost of `move` from cell (c, r); `detail` also fills the figures of the path.
  template <bool detail>
  MoveCost cost(std::size_t c, std::size_t r, const Move& move) const {
    MoveCost mc;
    const GridGeometry& g = map_.geometry;
    const double piece = move.length / static_cast<double>(move.pieces.size());
    for (const Piece& p : move.pieces) {
      const auto cc = static_cast<std::size_t>(static_cast<long>(c) + p.dc);
      const auto rr = static_cast<std::size_t>(static_cast<long>(r) + p.dr);
      const std::size_t i = g.index(cc, rr);
      if (map_.cells[i] != NoGo::go) {
        mc.why = map_.cells[i];
        return mc;
      }
      const double gx = static_cast<double>(map_.gradient_x[i]);
      const double gy = static_cast<double>(map_.gradient_y[i]);
      const double t = gx * move.ux + gy * move.uy;   // tan(pitch)
      const double q = -gx * move.uy + gy * move.ux;  // rise to the left per metre
      const std::uint16_t s = map_.soil[i];
      const Limits& l = limits_[s];
      if (t > l.tan_up) {
        mc.why = NoGo::too_steep_up;
        return mc;
      }
      if (-t > l.tan_down) {
        mc.why = NoGo::too_steep_down;
        return mc;
      }
      // tan(roll) = q / sqrt(1 + t^2)
      const double roll_tan = map_.tables[s].roll_limit_tan(t, l.tan_roll);
      if (q * q > roll_tan * roll_tan * (1.0 + t * t)) {
        mc.why = NoGo::roll;
        return mc;
      }
      const CostTable& table = map_.tables[s];
      const double along = piece * std::sqrt(1.0 + t * t);  // [m] along the ground
      mc.cost += table.cost_per_metre(o_.cost, t) * along;
      if constexpr (detail) {
        mc.energy += table.energy_at_tan(t) * along;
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
  // expanded cell closest to the goal.
  // With `arrive`, the last move's heading must be within `tolerance` of it [rad]: the goal is
  // then a node of its own, reached from each cell one such move away at that cell's cost plus
  // the move's, and the goal cell itself is an ordinary cell on the way.
  std::vector<std::size_t> leg(std::size_t from, std::size_t to, std::size_t& expanded,
                               std::size_t& nearest, std::optional<double> arrive = std::nullopt,
                               double tolerance = 0.0) {
    const GridGeometry& g = map_.geometry;
    const std::size_t n = g.cells();
    g_.assign(n, kInf);
    parent_.assign(n, kNoMove);
    closed_.assign(n, 0);
    const double xg = g.x(to % g.columns), yg = g.y(to / g.columns);
    const auto h = [&](std::size_t i) {
      // 0 without a positive cost per metre (energy, where braking downhill can cost nothing).
      return min_cost_ > 0.0
                 ? min_cost_ * std::hypot(g.x(i % g.columns) - xg, g.y(i / g.columns) - yg)
                 : 0.0;
    };
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    g_[from] = 0.0;
    open.push({h(from), from});
    nearest = from;
    double nearest_d = kInf;
    const std::size_t goal_node = n;  // the goal reached along an allowed heading
    double goal_cost = kInf;
    std::size_t goal_parent = n;
    bool arrived = false;
    const auto allowed = [&](const Move& m) {
      return std::abs(std::remainder(m.heading - *arrive, 2.0 * std::numbers::pi)) <=
             tolerance + 1e-12;
    };
    while (!open.empty()) {
      const std::size_t i = open.top().second;
      open.pop();
      if (i == goal_node) {
        arrived = true;
        break;
      }
      if (closed_[i]) continue;
      closed_[i] = 1;
      ++expanded;
      const double d = std::hypot(g.x(i % g.columns) - xg, g.y(i / g.columns) - yg);
      if (d < nearest_d) {
        nearest_d = d;
        nearest = i;
      }
      if (i == to && !arrive) break;
      const std::size_t c = i % g.columns, r = i / g.columns;
      for (std::size_t k = 0; k < moves_.size(); ++k) {
        const Move& m = moves_[k];
        if (!inside(c, r, m)) continue;
        const std::size_t j = g.index(static_cast<std::size_t>(static_cast<long>(c) + m.dc),
                                      static_cast<std::size_t>(static_cast<long>(r) + m.dr));
        if (arrive && j == to && allowed(m)) {
          const MoveCost mc = cost<false>(c, r, m);
          if (mc.ok && g_[i] + mc.cost < goal_cost) {
            goal_cost = g_[i] + mc.cost;
            goal_parent = i;
            open.push({goal_cost, goal_node});
          }
        }
        if (closed_[j]) continue;
        const MoveCost mc = cost<false>(c, r, m);
        if (!mc.ok) continue;
        const double gj = g_[i] + mc.cost;
        if (gj < g_[j]) {
          g_[j] = gj;
          parent_[j] = static_cast<std::uint8_t>(k);
          open.push({gj + h(j), j});
        }
      }
    }
    if (arrive) {
      if (!arrived) return {};
      std::vector<std::size_t> cells{to};
      for (std::size_t i = goal_parent;;) {
        cells.push_back(i);
        if (i == from) break;
        const Move& m = moves_[parent_[i]];
        const long c = static_cast<long>(i % g.columns) - m.dc;
        const long r = static_cast<long>(i / g.columns) - m.dr;
        i = g.index(static_cast<std::size_t>(c), static_cast<std::size_t>(r));
      }
      std::reverse(cells.begin(), cells.end());
      return cells;
    }
    if (!closed_[to]) return {};
    std::vector<std::size_t> cells{to};
    for (std::size_t i = to; i != from;) {
      const Move& m = moves_[parent_[i]];
      const long c = static_cast<long>(i % g.columns) - m.dc;
      const long r = static_cast<long>(i / g.columns) - m.dr;
      i = g.index(static_cast<std::size_t>(c), static_cast<std::size_t>(r));
      cells.push_back(i);
    }
    std::reverse(cells.begin(), cells.end());
    return cells;
  }

  // Whether the last leg's search reached cell `i` by any heading.
  bool reached(std::size_t i) const { return closed_[i] != 0; }

  // After a leg that found no way: the moves from a reached cell to one the search did not
  // reach, counted by why each is no-go (indexed by NoGo; moves off the map are not counted).
  std::array<std::size_t, 7> blocking() const {
    std::array<std::size_t, 7> counts{};
    const GridGeometry& g = map_.geometry;
    for (std::size_t i = 0; i < closed_.size(); ++i) {
      if (!closed_[i]) continue;
      const std::size_t c = i % g.columns, r = i / g.columns;
      for (const Move& m : moves_) {
        if (!inside(c, r, m)) continue;
        const std::size_t j = g.index(static_cast<std::size_t>(static_cast<long>(c) + m.dc),
                                      static_cast<std::size_t>(static_cast<long>(r) + m.dr));
        if (closed_[j]) continue;
        const MoveCost mc = cost<false>(c, r, m);
        if (!mc.ok) ++counts[static_cast<std::size_t>(mc.why)];
      }
    }
    return counts;
  }

  // The move from cell a to the neighbouring cell b.
  const Move& move_between(std::size_t a, std::size_t b) const {
    const GridGeometry& g = map_.geometry;
    const long dc = static_cast<long>(b % g.columns) - static_cast<long>(a % g.columns);
    const long dr = static_cast<long>(b / g.columns) - static_cast<long>(a / g.columns);
    for (const Move& m : moves_)
      if (m.dc == dc && m.dr == dr) return m;
    throw InputError("route: cells that are not neighbours");  // cannot happen
  }

 private:
  const RouteMap& map_;
  RouteOptions o_;
  std::vector<Move> moves_;
  std::vector<Limits> limits_;
  double min_cost_ = kInf;
  std::vector<double> g_;
  std::vector<std::uint8_t> parent_;
  std::vector<std::uint8_t> closed_;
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
  m.soil = soil_map.cells;
  m.cells.assign(g.cells(), NoGo::go);
  m.gradient_x.assign(g.cells(), 0.0F);
  m.gradient_y.assign(g.cells(), 0.0F);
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
        m.cells[i] = NoGo::nodata;
        continue;
      }
      if (m.soil[i] >= m.tables.size()) {
        throw InputError("the soil map's cell " + std::to_string(i) + " names soil " +
                         std::to_string(m.soil[i]) + " of " + std::to_string(m.tables.size()));
      }
      if (!m.tables[m.soil[i]].level_ok) m.cells[i] = NoGo::soil;
      const double z = dem.at(c, r);
      const bool w = c > 0 && finite(c - 1, r), e = c + 1 < g.columns && finite(c + 1, r);
      const bool nn = r > 0 && finite(c, r - 1), s = r + 1 < g.rows && finite(c, r + 1);
      m.gradient_x[i] = static_cast<float>(
          derivative(w, w ? dem.at(c - 1, r) : 0.0, e, e ? dem.at(c + 1, r) : 0.0, z, g.cell_x));
      m.gradient_y[i] = static_cast<float>(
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
                             if (m.cells[i] == NoGo::go) m.cells[i] = NoGo::rock;
                           });
    }
  }
  // Holes dilated as rocks are, by the vehicle's half-width (its configuration space), and a
  // cell more: a wheel's bilinear heights reach the next cell centre, so a route along a hole's
  // rim would stop the drive that follows it (docs/routes.md).
  const double reach = rock_margin + std::max(g.cell_x, g.cell_y);
  std::vector<std::size_t> holes;
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    if (m.cells[i] == NoGo::nodata) holes.push_back(i);
  for (const std::size_t i : holes) {
    for_each_cell_within(g, g.x(i % g.columns), g.y(i / g.columns), reach,
                         [&](std::size_t c, std::size_t r, double, double) {
                           m.cells[g.index(c, r)] = NoGo::nodata;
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
      if (std::min(dr, dc) < edge) m.cells[g.index(c, r)] = NoGo::nodata;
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
    if (map.cells[cells[k]] == NoGo::go) continue;
    std::size_t best = cells[k];
    double best_d = kInf;
    for_each_cell_within(
        g, points[k][0], points[k][1], o.snap,
        [&](std::size_t c, std::size_t r, double dx, double dy) {
          const std::size_t i = g.index(c, r);
          const double d = dx * dx + dy * dy;
          if (map.cells[i] == NoGo::go && (d < best_d || (d == best_d && i < best))) {
            best = i;
            best_d = d;
          }
        });
    if (best_d < kInf) {
      cells[k] = best;
      res.moved.emplace_back(point_name(k, cells.size()),
                             std::array<double, 2>{g.x(best % g.columns), g.y(best / g.columns)});
    }
  }
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (map.cells[cells[k]] == NoGo::go) continue;
    res.reason = point_name(k, cells.size());
    res.reason += " ";
    res.reason += point_text(points[k][0], points[k][1]);
    res.reason += " is in a no-go cell: ";
    res.reason += no_go_reason(map.cells[cells[k]]);
    res.blocked_by = map.cells[cells[k]];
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
    p.soil = map.soil[i];
    if (route.size() > 1) {
      const std::size_t a = k == 0 ? route[0] : route[k - 1];
      const std::size_t b = k == 0 ? route[1] : route[k];
      const auto& m = search.move_between(a, b);
      const MoveCost mc = search.cost<true>(a % g.columns, a / g.columns, m);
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
