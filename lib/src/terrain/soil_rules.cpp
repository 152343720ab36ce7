#include "terramech/terrain/soil_rules.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/yaml_fields.hpp"
#include "terrain/spectral_field.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/message.hpp"
#include "terramech/numerics/random.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech {
namespace {

const std::string kSoilIdRule = "a soil id ([a-z0-9][a-z0-9-_.]*, at most 100 characters)";

SoilRule read_rule(detail::Fields f) {
  SoilRule r;
  r.line = f.line_of("soil");
  r.soil = f.string("soil");
  f.require(is_valid_id(r.soil), "soil", kSoilIdRule, quoted_line(r.soil));
  int conditions = 0;
  if (f.has("slope_above")) {
    r.slope_above = f.quantity("slope_above", QuantityKind::angle);
    f.require(*r.slope_above >= 0.0 && *r.slope_above < 0.5 * std::numbers::pi, "slope_above",
              "an angle in [0, 90) deg", std::to_string(*r.slope_above) + " rad");
    ++conditions;
  }
  if (f.has("inside_craters")) {
    const YAML::Node n = f.node("inside_craters");
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    f.require(v == "true", "inside_craters", "true", detail::given(n));
    r.inside_craters = true;
    ++conditions;
  }
  if (f.has("patches")) {
    detail::Fields p = f.section("patches");
    r.patch_fraction = p.quantity("fraction", QuantityKind::dimensionless);
    p.require(*r.patch_fraction > 0.0 && *r.patch_fraction < 1.0, "fraction",
              "a fraction in (0, 1) (or 0 % to 100 %)", std::to_string(*r.patch_fraction));
    r.patch_size = p.quantity("size", QuantityKind::length);
    p.require(r.patch_size > 0.0, "size", "a positive length", std::to_string(r.patch_size));
    p.finish();
    ++conditions;
  }
  f.finish({"slope_above", "inside_craters", "patches"});
  if (conditions != 1) {
    f.fail("soil", "a rule needs exactly one of slope_above, inside_craters, patches; got " +
                       std::to_string(conditions));
  }
  return r;
}

}  // namespace

SoilRules read_soil_rules(const std::filesystem::path& path) {
  detail::Fields f(detail::load_yaml_file(path), path.string(), "");
  SoilRules rules;
  rules.origin = path.string();
  rules.default_soil = f.string("default");
  f.require(is_valid_id(rules.default_soil), "default", kSoilIdRule,
            quoted_line(rules.default_soil));
  if (const auto b = f.optional_quantity("slope_baseline", QuantityKind::length)) {
    f.require(*b > 0.0, "slope_baseline", "a positive length", std::to_string(*b) + " m");
    rules.slope_baseline = *b;
  }
  if (f.has("rules")) {
    const YAML::Node list = f.node("rules");
    if (!list.IsSequence()) f.fail("rules", "must be a list of rules, got " + detail::given(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      rules.rules.push_back(
          read_rule(detail::Fields(list[i], rules.origin, "rules[" + std::to_string(i) + "]")));
    }
  }
  f.finish();
  if (soils_named(rules).size() > 65535) {
    throw InputError(rules.origin + ": at most 65535 soils in one map");
  }
  return rules;
}

std::vector<std::string> soils_named(const SoilRules& rules) {
  std::vector<std::string> ids{rules.default_soil};
  for (const SoilRule& r : rules.rules) {
    if (std::find(ids.begin(), ids.end(), r.soil) == ids.end()) ids.push_back(r.soil);
  }
  return ids;
}

SoilMap apply_soil_rules(const SoilRules& rules, const HeightGrid& grid,
                         const std::vector<Crater>& craters, std::uint64_t seed,
                         std::vector<std::string>* warnings) {
  const GridGeometry& g = grid.geometry;
  SoilMap map;
  map.geometry = g;
  map.soils = soils_named(rules);
  const auto index_of = [&](const std::string& id) {
    return static_cast<std::uint16_t>(std::find(map.soils.begin(), map.soils.end(), id) -
                                      map.soils.begin());
  };
  constexpr std::uint16_t kUndecided = 0xFFFF;
  map.cells.assign(g.cells(), kUndecided);
  std::vector<float> slopes;
  TerrainRandom random(seed, TerrainStream::soil);
  for (const SoilRule& rule : rules.rules) {
    const std::uint16_t value = index_of(rule.soil);
    if (rule.slope_above) {
      if (slopes.empty()) {
        const double b =
            rules.slope_baseline > 0.0 ? rules.slope_baseline : default_slope_baseline(g);
        slopes = slope_map(grid, b);
      }
      for (std::size_t i = 0; i < g.cells(); ++i) {
        if (map.cells[i] == kUndecided && static_cast<double>(slopes[i]) > *rule.slope_above) {
          map.cells[i] = value;
        }
      }
    } else if (rule.inside_craters) {
      for (const Crater& k : craters) {
        for_each_cell_within(g, k.x, k.y, 0.5 * k.diameter,
                             [&](std::size_t c, std::size_t r, double, double) {
                               std::uint16_t& v = map.cells[g.index(c, r)];
                               if (v == kUndecided) v = value;
                             });
      }
    } else {
      const double size = rule.patch_size;
      const double k = std::numbers::pi * size;
      const std::vector<double> field = detail::spectral_field(
          g.columns, g.rows, g.cell_x, g.cell_y,
          [k](double f2) { return std::exp(-0.5 * k * k * f2); }, random);
      // The undecided cells where the field is highest, as many as the fraction asks of the
      // whole map (ties, which a continuous field hardly has, broken by the cell's index).
      std::vector<std::size_t> free;
      for (std::size_t i = 0; i < g.cells(); ++i) {
        if (map.cells[i] == kUndecided) free.push_back(i);
      }
      const auto wanted = static_cast<std::size_t>(
          std::llround(*rule.patch_fraction * static_cast<double>(g.cells())));
      const std::size_t taken = std::min(wanted, free.size());
      if (taken > 0) {
        std::nth_element(free.begin(), free.begin() + static_cast<std::ptrdiff_t>(taken - 1),
                         free.end(), [&field](std::size_t a, std::size_t b) {
                           return field[a] > field[b] || (field[a] == field[b] && a < b);
                         });
        for (std::size_t n = 0; n < taken; ++n)
          map.cells[free[n]] = value;
      }
      if (taken < wanted && warnings != nullptr) {
        const double cells = static_cast<double>(g.cells());
        warnings->push_back(
            rules.origin + ":" + std::to_string(rule.line) + ": patches of " + rule.soil +
            " cover " + format_number(100.0 * static_cast<double>(taken) / cells, 3) +
            " % of the map, not the " + format_number(100.0 * *rule.patch_fraction, 3) +
            " % asked: earlier rules took the other cells");
      }
    }
  }
  for (std::uint16_t& v : map.cells) {
    if (v == kUndecided) v = 0;
  }
  return map;
}

}  // namespace terramech
