#include "terramech/io/wheel_tests.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech {
namespace {

struct TestColumn {
  std::string_view name;
  QuantityKind kind;
  bool required;
};

constexpr std::array<TestColumn, 11> kTestColumns{{
    {"diameter", QuantityKind::length, true},
    {"width", QuantityKind::length, true},
    {"load", QuantityKind::force, true},
    {"slip", QuantityKind::dimensionless, true},
    {"grouser_count", QuantityKind::dimensionless, false},
    {"grouser_height", QuantityKind::length, false},
    {"gravity", QuantityKind::acceleration, false},
    {"pass", QuantityKind::dimensionless, false},
    {"drawbar_pull", QuantityKind::force, false},
    {"torque", QuantityKind::torque, false},
    {"sinkage", QuantityKind::length, false},
}};

std::string trim_cell(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
    out.push_back(trim_cell(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The unit part of example_for(kind) ("81.3 cm" -> "cm").
std::string unit_of_example(QuantityKind kind) {
  const std::string e = example_for(kind);
  const auto space = e.find(' ');
  return space == std::string::npos ? e : e.substr(space + 1);
}

// A header cell `name [unit]`: the column and the unit text.
struct HeaderCell {
  std::size_t column;
  std::string unit;
};

HeaderCell parse_header_cell(const std::string& cell, const std::string& where) {
  const auto open = cell.find('[');
  const auto close = cell.rfind(']');
  const std::string name = trim_cell(cell.substr(0, open));
  std::string allowed;
  for (const auto& c : kTestColumns)
    allowed += (allowed.empty() ? "" : ", ") + std::string(c.name);
  const auto it = std::find_if(kTestColumns.begin(), kTestColumns.end(),
                               [&](const TestColumn& c) { return c.name == name; });
  if (it == kTestColumns.end()) {
    throw InputError(where + ": unknown column \"" + name + "\" (allowed: " + allowed + ")");
  }
  if (open == std::string::npos || close == std::string::npos || close < open) {
    throw InputError(
        where + ": column \"" + name + "\" has no unit; write it as \"" + name + " [" +
        (it->kind == QuantityKind::dimensionless ? std::string("-") : unit_of_example(it->kind)) +
        "]\"");
  }
  return {static_cast<std::size_t>(it - kTestColumns.begin()),
          trim_cell(cell.substr(open + 1, close - open - 1))};
}

// The value of `cell` in the unit `unit` of its column, in SI.
double value_of(const std::string& cell, const std::string& unit, QuantityKind kind,
                const std::string& where) {
  std::string text = cell;
  if (unit == "%") {
    text += " %";
  } else if (!(unit.empty() || unit == "-")) {
    text += " " + unit;
  }
  double v = 0.0;
  try {
    v = parse_quantity(text, kind,
                       kind == QuantityKind::dimensionless ? BareNumber::si : BareNumber::rejected);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (!std::isfinite(v)) throw InputError(where + ": must be finite, got \"" + cell + "\"");
  return v;
}

void require(bool ok, const std::string& where, const std::string& allowed, double v) {
  if (!ok) throw InputError(where + ": must be " + allowed + ", got " + format_number(v));
}

int whole(double v, const std::string& where, int lo, int hi) {
  require(v == std::floor(v) && v >= lo && v <= hi, where,
          "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v);
  return static_cast<int>(v);
}

}  // namespace

WheelTests parse_wheel_tests(std::string_view text, const std::string& origin) {
  WheelTests tests;
  tests.origin = origin;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  std::vector<HeaderCell> header;
  while (std::getline(in, line)) {
    ++number;
    const std::string where_line = origin + ":" + std::to_string(number);
    const std::string t = trim_cell(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      tests.comments.push_back(trim_cell(std::string_view(t).substr(1)));
      continue;
    }
    const auto cells = split_cells(t);
    if (header.empty()) {
      std::vector<bool> seen(kTestColumns.size(), false);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const auto h =
            parse_header_cell(cells[c], where_line + ": column " + std::to_string(c + 1));
        if (seen[h.column]) {
          throw InputError(where_line + ": column \"" + std::string(kTestColumns[h.column].name) +
                           "\" appears twice");
        }
        seen[h.column] = true;
        header.push_back(h);
      }
      for (std::size_t k = 0; k < kTestColumns.size(); ++k) {
        if (kTestColumns[k].required && !seen[k]) {
          throw InputError(where_line + ": missing required column \"" +
                           std::string(kTestColumns[k].name) +
                           "\" (required: diameter, width, load, slip)");
        }
      }
      if (!seen[8] && !seen[9] && !seen[10]) {
        throw InputError(where_line +
                         ": no measured column (give at least one of drawbar_pull, torque, "
                         "sinkage)");
      }
      continue;
    }
    if (cells.size() != header.size()) {
      throw InputError(where_line + ": " + std::to_string(cells.size()) + " cells, expected " +
                       std::to_string(header.size()) + " (one per header column)");
    }
    WheelTestPoint p;
    p.line = number;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const TestColumn& col = kTestColumns[header[c].column];
      const std::string where = where_line + ": " + std::string(col.name);
      if (cells[c].empty()) {
        if (col.required) throw InputError(where + ": required, got an empty cell");
        continue;
      }
      const double v = value_of(cells[c], header[c].unit, col.kind, where);
      switch (header[c].column) {
        case 0:
          require(v > 0.0 && v <= 100.0, where, "in (0, 100] m", v);
          p.diameter = v;
          break;
        case 1:
          require(v > 0.0 && v <= 100.0, where, "in (0, 100] m", v);
          p.width = v;
          break;
        case 2:
          require(v > 0.0 && v <= 1e9, where, "in (0, 1e9] N", v);
          p.load = v;
          break;
        case 3:
          require(v >= -1.0 && v <= 1.0, where, "in [-1, 1]", v);
          p.slip = v;
          break;
        case 4:
          p.grouser_count = whole(v, where, 0, 1000);
          break;
        case 5:
          require(v >= 0.0 && v <= 1.0, where, "in [0, 1] m", v);
          p.grouser_height = v;
          break;
        case 6:
          require(v > 0.0 && v <= 100.0, where, "in (0, 100] m/s^2", v);
          p.gravity = v;
          break;
        case 7:
          p.pass = whole(v, where, 1, 1000);
          break;
        case 8:
          require(std::abs(v) <= 1e9, where, "within 1e9 N", v);
          p.drawbar_pull = v;
          break;
        case 9:
          require(std::abs(v) <= 1e9, where, "within 1e9 N m", v);
          p.torque = v;
          break;
        default:
          require(v >= 0.0 && v <= 100.0, where, "in [0, 100] m", v);
          p.sinkage = v;
          break;
      }
    }
    if ((p.grouser_count > 0) != (p.grouser_height > 0.0)) {
      throw InputError(where_line +
                       ": grouser_count and grouser_height must be both zero or both positive");
    }
    tests.points.push_back(p);
  }
  if (header.empty()) throw InputError(origin + ": no header line (and no data)");
  if (tests.points.empty()) throw InputError(origin + ": no data lines after the header");
  return tests;
}

WheelTests load_wheel_tests(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string() + ": not a readable regular file");
  }
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  if (std::filesystem::file_size(path, ec) > kMaxBytes) {
    throw InputError(path.string() + ": larger than 16 MiB, the limit for test data");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_wheel_tests(s.str(), path.string());
}

}  // namespace terramech
