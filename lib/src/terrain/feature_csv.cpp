#include "terramech/terrain/feature_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "terramech/error.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech {
namespace {

constexpr const char* kCraterHeader = "x [m],y [m],diameter [m],depth [m]";
constexpr const char* kRockHeader = "x [m],y [m],diameter [m],height [m]";

std::string preamble(const char* what, const FeatureProvenance& p) {
  std::string s = std::string("# terramech terrain: ") + what + "\n";
  if (!p.law.empty()) {
    s += "# law: " + p.law + "\n# area: " + json::number(p.area) +
         " m^2\n# diameters: " + json::number(p.d_min) + " m to " + json::number(p.d_max) + " m\n";
  }
  return s;
}

std::string row(double a, double b, double c, double d) {
  return json::number(a) + "," + json::number(b) + "," + json::number(c) + "," + json::number(d) +
         "\n";
}

struct FeatureTable {
  FeatureProvenance provenance;
  std::vector<std::array<double, 4>> rows;
};

// The `#` lines, the header and the rows of a feature list.
FeatureTable read_table(const std::filesystem::path& path, const char* header) {
  const std::string text = read_input_file(path);
  const std::string file = path.string();
  FeatureTable t;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool seen_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file + ":" + std::to_string(number) + ": ";
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto value = [&](const std::string& key) -> std::optional<std::string> {
        const std::string prefix = "# " + key + ": ";
        if (line.rfind(prefix, 0) != 0) return std::nullopt;
        return line.substr(prefix.size());
      };
      if (auto law = value("law")) t.provenance.law = *law;
      if (auto area = value("area")) {
        t.provenance.area = parse_quantity(*area, QuantityKind::area, BareNumber::rejected);
      }
      if (auto range = value("diameters")) {
        const std::size_t to = range->find(" to ");
        if (to == std::string::npos) {
          throw InputError(where + "diameters: expected \"1 m to 20 m\", got \"" +
                           one_line(*range) + "\"");
        }
        t.provenance.d_min =
            parse_quantity(range->substr(0, to), QuantityKind::length, BareNumber::rejected);
        t.provenance.d_max =
            parse_quantity(range->substr(to + 4), QuantityKind::length, BareNumber::rejected);
      }
      continue;
    }
    if (!seen_header) {
      if (line != header) {
        throw InputError(where + "expected the header \"" + std::string(header) + "\", got \"" +
                         one_line(line) + "\"");
      }
      seen_header = true;
      continue;
    }
    std::array<double, 4> v{};
    std::size_t pos = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t end = k < 3 ? line.find(',', pos) : line.size();
      if (end == std::string::npos) {
        throw InputError(where + "expected 4 columns, got \"" + one_line(line) + "\"");
      }
      const char* first = line.data() + pos;
      const char* last = line.data() + end;
      const auto [ptr, ec] = std::from_chars(first, last, v[k]);
      if (ec != std::errc{} || ptr != last || !std::isfinite(v[k])) {
        throw InputError(where + "column " + std::to_string(k + 1) + ": \"" +
                         one_line(std::string(first, last)) + "\" is not a number");
      }
      pos = end + 1;
    }
    if (!(v[2] > 0.0) || !(v[3] >= 0.0)) {
      throw InputError(where +
                       "diameter must be positive and the last column zero or positive, got \"" +
                       one_line(line) + "\"");
    }
    t.rows.push_back(v);
  }
  if (!seen_header) throw InputError(file + ": no header \"" + std::string(header) + "\"");
  if (!t.provenance.law.empty() && !(t.provenance.area > 0.0 && t.provenance.d_min > 0.0 &&
                                     t.provenance.d_max > t.provenance.d_min)) {
    throw InputError(file + ": # law needs a positive # area and # diameters lo to hi, lo < hi");
  }
  return t;
}

}  // namespace

std::string craters_csv(const std::vector<Crater>& craters, const FeatureProvenance& p) {
  std::string s = preamble("craters", p) + kCraterHeader + "\n";
  for (const Crater& c : craters)
    s += row(c.x, c.y, c.diameter, c.depth);
  return s;
}

std::string rocks_csv(const std::vector<Rock>& rocks, const FeatureProvenance& p) {
  std::string s = preamble("rocks", p) + kRockHeader + "\n";
  for (const Rock& r : rocks)
    s += row(r.x, r.y, r.diameter, r.height);
  return s;
}

CraterList read_craters_csv(const std::filesystem::path& path) {
  const FeatureTable t = read_table(path, kCraterHeader);
  CraterList list;
  list.provenance = t.provenance;
  for (const auto& v : t.rows) {
    list.craters.push_back({v[0], v[1], v[2], v[3], crater_rim_height(v[2])});
  }
  return list;
}

RockList read_rocks_csv(const std::filesystem::path& path) {
  const FeatureTable t = read_table(path, kRockHeader);
  RockList list;
  list.provenance = t.provenance;
  for (const auto& v : t.rows)
    list.rocks.push_back({v[0], v[1], v[2], v[3]});
  return list;
}

std::vector<std::array<double, 2>> read_waypoints_csv(const std::filesystem::path& path) {
  const std::string origin = one_line(path.string());
  const std::string text = read_input_file(path);
  std::istringstream in(text);
  std::string line;
  std::vector<std::array<double, 2>> points;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = origin + ":" + std::to_string(number) + ": ";
    if (!header) {
      if (line != "x [m],y [m]") {
        throw InputError(where + "expected the header \"x [m],y [m]\", got \"" + one_line(line) +
                         "\"");
      }
      header = true;
      continue;
    }
    const std::size_t comma = line.find(',');
    std::array<double, 2> p{};
    const auto number_at = [&](std::size_t from, std::size_t to, double& v) {
      const auto [ptr, ec] = std::from_chars(line.data() + from, line.data() + to, v);
      return ec == std::errc{} && ptr == line.data() + to && std::isfinite(v);
    };
    if (comma == std::string::npos || !number_at(0, comma, p[0]) ||
        !number_at(comma + 1, line.size(), p[1])) {
      throw InputError(where + "expected two numbers x,y in metres, got \"" + one_line(line) +
                       "\"");
    }
    points.push_back(p);
  }
  if (points.empty()) throw InputError(origin + ": no waypoints");
  return points;
}

}  // namespace terramech
