#pragma once
// DEMs and soil maps the traverse tests share.

#include <cstddef>

#include "terramech/soil/soil.hpp"
#include "terramech/terrain/grid.hpp"

namespace test_fixtures {

/// A DEM of `columns` x `rows` cells of `cell` m from x = 0, y = 0; z = f(x, y) [m].
template <class F>
terramech::HeightGrid dem(std::size_t columns, std::size_t rows, double cell, F&& f) {
  terramech::HeightGrid g;
  g.geometry.columns = columns;
  g.geometry.rows = rows;
  g.geometry.cell_x = g.geometry.cell_y = cell;
  g.geometry.y_max = static_cast<double>(rows) * cell;
  g.heights.resize(columns * rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c)
      g.at(c, r) = f(g.geometry.x(c), g.geometry.y(r));
  return g;
}

/// The soil map of `g` with one soil, `s`, everywhere.
inline terramech::SoilMap one_soil(const terramech::HeightGrid& g, const terramech::Soil& s) {
  terramech::SoilMap m;
  m.geometry = g.geometry;
  m.cells.assign(g.geometry.cells(), 0);
  m.soils = {s.id};
  return m;
}

}  // namespace test_fixtures
