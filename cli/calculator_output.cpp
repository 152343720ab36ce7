#include "calculator_output.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "terramech/io/format.hpp"
#include "terramech/io/text_table.hpp"

namespace terramech::cli {
namespace {

json::Value figure_value(const Figure& f, bool immobilised) {
  if (immobilised || f.absent) return nullptr;
  return f.value;
}

std::string status(const CalculatorOutput& out) {
  if (out.immobilised) return "immobilised";
  return out.valid ? "ok" : "outside_validity";
}

// A figure's value for the text output: round-off (below 1e-9 of the largest figure of the same
// unit at that point) shows as 0.
std::string text_value(const Figure& f, const CalculatorPoint& p) {
  if (f.absent) return "-";
  double scale = 0.0;
  for (const Figure& g : p.figures) {
    if (!g.absent && g.unit == f.unit) scale = std::max(scale, std::abs(g.value));
  }
  const double v = std::abs(f.value) < 1e-9 * scale ? 0.0 : f.value;
  return format_number(v * f.text_scale, 4);
}

// The unit of a figure as a CSV header suffix ("_N_m", "_deg"; none when dimensionless): SI, and
// angles in degrees as in every text and CSV (README, "Formats").
std::string csv_suffix(const Figure& f) {
  if (f.text_scale != 1.0) return "_deg";
  if (f.unit.empty() || f.unit == "-") return "";
  std::string u = "_";
  for (const char c : f.unit) {
    if (c == ' ') {
      u.push_back('_');
    } else if (c == '/') {
      u.append("_per_");
    } else {
      u.push_back(c);
    }
  }
  return u;
}

}  // namespace

json::Value slip_json(const SlipSpec& spec, bool given) {
  if (!given) return nullptr;
  if (!spec.is_range) return spec.values.front();
  return json::Object{{"start", spec.start}, {"stop", spec.stop}, {"step", spec.step}};
}

std::string slip_text(const SlipSpec& spec, bool given) {
  if (!given) return "none (towed, zero thrust)";
  if (!spec.is_range) return format_number(spec.values.front());
  return format_number(spec.start) + " to " + format_number(spec.stop) + " in steps of " +
         format_number(spec.step);
}

std::string soil_text(const Soil& soil) {
  return "soil      n = " + format_number(soil.bekker.n) +
         ", k_c = " + format_number(soil.bekker.k_c) +
         " N/m^(n+1), k_phi = " + format_number(soil.bekker.k_phi) +
         " N/m^(n+2), c = " + format_number(soil.shear.cohesion) +
         " Pa, phi = " + format_number(soil.shear.friction_angle * 180.0 / std::numbers::pi) +
         " deg, K = " + format_number(soil.shear.shear_deformation_modulus) +
         " m, rho = " + format_number(soil.density) + " kg/m^3";
}

json::Value to_json(const CalculatorOutput& out) {
  json::Object o;
  o.emplace_back("model", out.model);
  o.emplace_back("inputs", out.inputs);
  const CalculatorPoint& first = out.points.front();
  for (const Figure& f : first.figures) {
    if (out.slip.is_range && f.per_slip) continue;
    o.emplace_back(f.key, figure_value(f, out.immobilised));
  }
  if (out.slip.is_range) {
    json::Array points;
    for (const CalculatorPoint& p : out.points) {
      json::Object point;
      point.emplace_back("slip", p.slip);
      for (const Figure& f : p.figures) {
        if (f.per_slip) point.emplace_back(f.key, figure_value(f, out.immobilised));
      }
      points.emplace_back(std::move(point));
    }
    o.emplace_back("points", std::move(points));
  }
  o.emplace_back("valid", out.valid);
  o.emplace_back("status", status(out));
  json::Array warnings;
  for (const auto& w : out.warnings)
    warnings.emplace_back(w);
  o.emplace_back("warnings", std::move(warnings));
  return json::Value(std::move(o));
}

std::string to_text(const CalculatorOutput& out) {
  std::ostringstream s;
  s << out.title << "\n";
  for (const auto& line : out.input_lines)
    s << "  " << line << "\n";
  s << "\n";
  if (out.immobilised) {
    s << "  IMMOBILISED: no figures are given.\n";
  } else {
    std::size_t width = 0;
    for (const Figure& f : out.points.front().figures)
      width = std::max(width, f.label.size());
    for (const Figure& f : out.points.front().figures) {
      if (out.slip.is_range && f.per_slip) continue;
      s << "  " << f.label << std::string(width - f.label.size() + 2, ' ')
        << text_value(f, out.points.front()) << " " << f.unit << "\n";
    }
    if (out.slip.is_range) {
      // A table with one row per slip and a column per slip-dependent figure, in sections
      // that fit 100 columns.
      TextTable table;
      table.header.push_back("slip [-]");
      for (const Figure& f : out.points.front().figures) {
        if (f.per_slip) table.header.push_back(f.label + " [" + f.unit + "]");
      }
      table.numeric.assign(table.header.size(), true);
      for (const CalculatorPoint& p : out.points) {
        std::vector<std::string> cells{format_number(p.slip, 4)};
        for (const Figure& f : p.figures) {
          if (f.per_slip) cells.push_back(text_value(f, p));
        }
        table.rows.push_back(std::move(cells));
      }
      s << "\n" << render_text_table(table);
    }
  }
  if (!out.warnings.empty()) {
    s << "\n";
    for (const auto& w : out.warnings)
      s << "  warning: " << w << "\n";
  }
  return s.str();
}

std::string to_csv(const CalculatorOutput& out) {
  std::string csv = "# " + out.title + "\n";
  for (const auto& line : out.input_lines)
    csv += "# " + line + "\n";
  csv += "# status: " + status(out) + "\n";
  for (const auto& w : out.warnings)
    csv += "# warning: " + w + "\n";
  csv.append("slip");
  for (const Figure& f : out.points.front().figures) {
    csv.push_back(',');
    csv.append(f.key);
    csv.append(csv_suffix(f));
  }
  csv.push_back('\n');
  for (const CalculatorPoint& p : out.points) {
    // Without --slip the one row is at slip 0 (towed); its slip cell is empty.
    if (out.slip_given) csv.append(round_trip_number(p.slip));
    for (const Figure& f : p.figures) {
      csv.push_back(',');
      if (!f.absent && !out.immobilised) csv.append(round_trip_number(f.value * f.text_scale));
    }
    csv.push_back('\n');
  }
  return csv;
}

const std::vector<std::string>& calculator_formats() {
  static const std::vector<std::string> formats{"text", "json", "csv"};
  return formats;
}

std::string render(const CalculatorOutput& out, const std::string& format) {
  if (format == "json") return json::dump(to_json(out));
  if (format == "csv") return to_csv(out);
  return to_text(out);
}

}  // namespace terramech::cli
