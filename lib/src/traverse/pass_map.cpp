#include "terramech/traverse/pass_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "terramech/error.hpp"

namespace terramech {
std::optional<std::size_t> pass_cell(const GridGeometry& g, double x, double y) {
  const double fc = std::floor((x - g.x_min) / g.cell_x);
  const double fr = std::floor((g.y_max - y) / g.cell_y);
  if (!(fc >= 0.0 && fr >= 0.0 && fc < static_cast<double>(g.columns) &&
        fr < static_cast<double>(g.rows))) {
    return std::nullopt;
  }
  return g.index(static_cast<std::size_t>(fc), static_cast<std::size_t>(fr));
}

namespace {

// The cell as stored, or as the earlier traverses left it.
PassMap::Cell cell_at(const PassMap& m, std::size_t c) {
  if (const auto it = m.touched.find(c); it != m.touched.end()) return it->second;
  PassMap::Cell fresh;
  if (m.prior && (*m.prior)[c] > 0) {
    fresh.passes = (*m.prior)[c];
    fresh.rut_depth = fresh.before_last = std::numeric_limits<float>::quiet_NaN();
  }
  return fresh;
}

}  // namespace

PassMap make_pass_map(const GridGeometry& geometry, std::vector<std::uint16_t> prior) {
  PassMap m;
  m.geometry = geometry;
  if (!prior.empty()) {
    if (prior.size() != geometry.cells()) {
      throw InputError("pass map: " + std::to_string(prior.size()) + " cells, the DEM has " +
                       std::to_string(geometry.cells()));
    }
    m.prior = std::make_shared<const std::vector<std::uint16_t>>(std::move(prior));
  }
  return m;
}

int pass_number(const PassMap& map, double x, double y, std::uint32_t wheel) {
  const auto c = pass_cell(map.geometry, x, y);
  if (!c) return 1;
  const PassMap::Cell k = cell_at(map, *c);
  return 1 + k.passes - (k.last == wheel ? 1 : 0);
}

double pass_rut_depth(const PassMap& map, double x, double y, std::uint32_t wheel,
                      double own_sinkage) {
  const auto c = pass_cell(map.geometry, x, y);
  if (!c) return 0.0;
  const PassMap::Cell k = cell_at(map, *c);
  const float d = k.last == wheel ? k.before_last : k.rut_depth;
  return std::isnan(d) ? own_sinkage : static_cast<double>(d);
}

void mark_pass(PassMap& map, double x, double y, double yaw, double width, double sinkage,
               std::uint32_t wheel) {
  const GridGeometry& g = map.geometry;
  const double step = 0.5 * std::min(g.cell_x, g.cell_y);
  const int half = static_cast<int>(std::floor(0.5 * width / step));
  const double lx = -std::sin(yaw), ly = std::cos(yaw);  // across the wheel
  for (int k = -half; k <= half; ++k) {
    const auto c = pass_cell(g, x + k * step * lx, y + k * step * ly);
    if (!c) continue;
    auto it = map.touched.find(*c);
    if (it == map.touched.end()) it = map.touched.emplace(*c, cell_at(map, *c)).first;
    PassMap::Cell& m = it->second;
    const bool virgin = m.passes == 0;
    if (m.last != wheel) {
      // What the wheels before this one left: the rut this one runs in while it stays here.
      m.last = wheel;
      m.before_last = m.rut_depth;
      if (m.passes < 0xffff) ++m.passes;
    }
    // NaN, an unrecorded depth, stands for the cell's rut only on virgin soil; a recorded one
    // replaces an unrecorded one and keeps the deeper of two recorded ones.
    const auto s = static_cast<float>(sinkage);
    if (std::isnan(s)) {
      if (virgin) m.rut_depth = s;
    } else {
      m.rut_depth = std::isnan(m.rut_depth) ? s : std::max(m.rut_depth, s);
    }
  }
}

void mark_approach(PassMap& map, double x0, double y0, double x1, double y1, double width,
                   double sinkage, std::uint32_t wheel) {
  const GridGeometry& g = map.geometry;
  const double step = 0.5 * std::min(g.cell_x, g.cell_y);
  const double length = std::hypot(x1 - x0, y1 - y0);
  if (!(length > 0.0)) {
    mark_pass(map, x0, y0, 0.0, width, sinkage, wheel);
    return;
  }
  const double back = std::hypot(g.cell_x, g.cell_y);
  const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
  const double total = length + back;
  const int n = static_cast<int>(std::ceil(total / step));
  const double yaw = std::atan2(uy, ux);
  for (int k = 0; k <= n; ++k) {
    const double along = static_cast<double>(k) / n * total - back;
    mark_pass(map, x0 + along * ux, y0 + along * uy, yaw, width, sinkage, wheel);
  }
}

std::vector<std::uint16_t> pass_counts(const PassMap& map) {
  std::vector<std::uint16_t> out =
      map.prior ? *map.prior : std::vector<std::uint16_t>(map.geometry.cells(), 0);
  for (const auto& [c, k] : map.touched)
    out[c] = k.passes;
  return out;
}

}  // namespace terramech
