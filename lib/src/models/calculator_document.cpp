#include "terramech/models/calculator_document.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/roundoff.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/io/text_table.hpp"
#include "terramech/soil/soil_schema.hpp"
#include "terramech/units/angle.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {
namespace {

json::Value figure_value(const CalculatorFigure& f, bool immobilised) {
  if (immobilised || f.absent) return nullptr;
  return f.value;
}

std::string status(const CalculatorOutput& out) {
  if (out.immobilised) return "immobilised";
  return out.valid ? "ok" : "outside_validity";
}

// A figure's value for the text output: round-off (below 1e-9 of the largest figure of the same
// unit at that point) shows as 0.
std::string text_value(const CalculatorFigure& f, const CalculatorPoint& p) {
  if (f.absent) return "-";
  double scale = 0.0;
  for (const CalculatorFigure& g : p.figures) {
    if (!g.absent && g.unit == f.unit) scale = std::max(scale, std::abs(g.value));
  }
  return format_number(without_roundoff(f.value, scale) * f.text_scale, 4);
}

// The unit of a figure as a CSV header suffix ("_N_m", "_deg"; none when dimensionless): SI, and
// angles in degrees as in every text and CSV (README, "Formats").
std::string csv_suffix(const CalculatorFigure& f) {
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

std::vector<CalculatorFigure> bekker_wheel_figures(const BekkerWheelResult& r, double diameter,
                                                   double grouser_height) {
  return {{"sinkage", "sinkage", r.sinkage, "m"},
          {"entry_angle", "entry angle", r.entry_angle, "deg", 180.0 / std::numbers::pi},
          {"contact_length", "contact length", r.contact_length, "m"},
          {"compaction_resistance", "compaction resistance", r.compaction_resistance, "N"},
          {"bulldozing_resistance", "bulldozing resistance", r.bulldozing_resistance, "N"},
          {"max_soil_thrust", "max soil thrust", r.max_soil_thrust, "N"},
          {"soil_thrust", "soil thrust", r.soil_thrust, "N", 1.0, true},
          {"drawbar_pull", "drawbar pull", r.drawbar_pull, "N", 1.0, true},
          {"torque", "torque", r.soil_thrust * effective_radius(diameter, grouser_height), "N m",
           1.0, true}};
}

std::vector<CalculatorFigure> wong_reece_wheel_figures(const WongReeceResult& r, double diameter,
                                                       double grouser_height) {
  const double radius = effective_radius(diameter, grouser_height);
  const double deg = 180.0 / std::numbers::pi;
  const auto& f = r.forces;
  return {{"sinkage", "sinkage", r.sinkage, "m", 1.0, true},
          {"entry_angle", "entry angle", r.angles.theta_1, "deg", deg, true},
          {"max_stress_angle", "max stress angle", r.angles.theta_m, "deg", deg, true},
          {"exit_angle", "exit angle", r.angles.theta_2, "deg", deg, true},
          {"contact_length", "contact length",
           radius * (std::sin(r.angles.theta_1) - std::sin(r.angles.theta_2)), "m", 1.0, true},
          {"compaction_resistance", "compaction resistance", f.resistance, "N", 1.0, true},
          {"bulldozing_resistance", "bulldozing resistance", 0.0, "N", 1.0, true, true},
          {"soil_thrust", "soil thrust", f.thrust, "N", 1.0, true},
          {"max_soil_thrust", "max soil thrust", 0.0, "N", 1.0, true, true},
          {"drawbar_pull", "drawbar pull", f.drawbar_pull, "N", 1.0, true},
          {"torque", "torque", f.torque, "N m", 1.0, true},
          {"tractive_efficiency", "tractive efficiency", r.tractive_efficiency.value_or(0.0), "-",
           1.0, true, !r.tractive_efficiency.has_value()},
          {"vertical_force_residual", "vertical force residual", r.vertical_force_residual, "-",
           1.0, true}};
}

std::vector<CalculatorFigure> test_data_wheel_figures(const TestDataPoint& p) {
  return {{"sinkage", "sinkage", p.sinkage, "m", 1.0, true, !p.sinkage_measured},
          {"towed_resistance", "towed resistance", p.towed_resistance, "N", 1.0, true},
          {"resistance", "resistance", p.resistance, "N", 1.0, true},
          {"drawbar_pull", "drawbar pull", p.drawbar_pull, "N", 1.0, true},
          {"torque", "torque", p.torque, "N m", 1.0, true}};
}

std::vector<CalculatorFigure> track_figures(const TrackResult& r) {
  return {{"ground_pressure", "ground pressure", r.ground_pressure, "Pa"},
          {"sinkage", "sinkage", r.sinkage, "m"},
          {"contact_length", "contact length", r.contact_length, "m"},
          {"compaction_resistance", "compaction resistance", r.compaction_resistance, "N"},
          {"bulldozing_resistance", "bulldozing resistance", r.bulldozing_resistance, "N"},
          {"max_soil_thrust", "max soil thrust", r.max_soil_thrust, "N"},
          {"soil_thrust", "soil thrust", r.soil_thrust, "N", 1.0, true},
          {"drawbar_pull", "drawbar pull", r.drawbar_pull, "N", 1.0, true}};
}

std::string calculator_soil_line(const Soil& soil) {
  return "soil      " + soil_summary_text(soil);
}

json::Value calculator_json(const CalculatorOutput& out) {
  json::Object o;
  o.emplace_back("model", out.model);
  o.emplace_back("inputs", out.inputs);
  const CalculatorPoint& first = out.points.front();
  for (const CalculatorFigure& f : first.figures) {
    if (out.slip_range && f.per_slip) continue;
    o.emplace_back(f.key, figure_value(f, out.immobilised));
  }
  if (out.slip_range) {
    json::Array points;
    for (const CalculatorPoint& p : out.points) {
      json::Object point;
      point.emplace_back("slip", p.slip);
      for (const CalculatorFigure& f : p.figures) {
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

std::string calculator_text(const CalculatorOutput& out) {
  std::ostringstream s;
  s << out.title << "\n";
  for (const auto& line : out.input_lines)
    s << "  " << line << "\n";
  s << "\n";
  if (out.immobilised) {
    s << "  IMMOBILISED: no figures are given.\n";
  } else {
    std::size_t width = 0;
    for (const CalculatorFigure& f : out.points.front().figures)
      width = std::max(width, f.label.size());
    for (const CalculatorFigure& f : out.points.front().figures) {
      if (out.slip_range && f.per_slip) continue;
      s << "  " << f.label << std::string(width - f.label.size() + 2, ' ')
        << text_value(f, out.points.front()) << " " << f.unit << "\n";
    }
    if (out.slip_range) {
      // A table with one row per slip and a column per slip-dependent figure, in sections
      // that fit 100 columns.
      TextTable table;
      table.header.push_back("slip [-]");
      for (const CalculatorFigure& f : out.points.front().figures) {
        if (f.per_slip) table.header.push_back(f.label + " [" + f.unit + "]");
      }
      table.numeric.assign(table.header.size(), true);
      for (const CalculatorPoint& p : out.points) {
        std::vector<std::string> cells{format_number(p.slip, 4)};
        for (const CalculatorFigure& f : p.figures) {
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

namespace {

// The slips whose stresses the page draws: all, or kMaxStressCurves evenly spread.
std::vector<std::size_t> drawn_stresses(std::size_t n) {
  std::vector<std::size_t> out;
  if (n <= kMaxStressCurves) {
    for (std::size_t k = 0; k < n; ++k)
      out.push_back(k);
    return out;
  }
  for (std::size_t k = 0; k < kMaxStressCurves; ++k)
    out.push_back((k * (n - 1) + (kMaxStressCurves - 1) / 2) / (kMaxStressCurves - 1));
  return out;
}

// The figure with key `key` at point `p`, if the model gives it.
const CalculatorFigure* find_figure(const CalculatorPoint& p, const std::string& key) {
  for (const CalculatorFigure& f : p.figures) {
    if (f.key == key && !f.absent) return &f;
  }
  return nullptr;
}

}  // namespace

std::string calculator_html(const CalculatorOutput& out) {
  using io::escape_html;
  std::ostringstream o;
  o << io::html_page_start(out.title) << "<h1>" << escape_html(out.title) << "</h1>\n";
  for (const auto& w : out.warnings)
    o << "<p class=\"warning\">warning: " << escape_html(w) << "</p>\n";
  o << "<p>status: " << status(out) << "</p>\n<pre>";
  for (const auto& line : out.input_lines)
    o << escape_html(line) << "\n";
  o << "</pre>\n";
  if (out.immobilised) {
    o << "<p>Immobilised: no figures are given.</p>\n" << io::html_page_end();
    return o.str();
  }
  const CalculatorPoint& first = out.points.front();
  o << "<table class=\"figures\">\n";
  for (const CalculatorFigure& f : first.figures) {
    if (out.slip_range && f.per_slip) continue;
    o << "<tr data-figure=\"" << f.key << "\"><th>" << escape_html(f.label)
      << "</th><td class=\"num\">" << text_value(f, first) << "</td><td>" << escape_html(f.unit)
      << "</td></tr>\n";
  }
  o << "</table>\n";
  if (out.slip_range) {
    o << "<div class=\"scroll\"><table class=\"points\">\n<tr><th>slip [-]</th>";
    for (const CalculatorFigure& f : first.figures) {
      if (f.per_slip) o << "<th>" << escape_html(f.label + " [" + f.unit + "]") << "</th>";
    }
    o << "</tr>\n";
    for (const CalculatorPoint& p : out.points) {
      o << "<tr><td class=\"num\">" << format_number(p.slip, 4) << "</td>";
      for (const CalculatorFigure& f : p.figures) {
        if (f.per_slip) o << "<td class=\"num\">" << text_value(f, p) << "</td>";
      }
      o << "</tr>\n";
    }
    o << "</table></div>\n<div class=\"plots\">\n";
    const std::pair<const char*, const char*> plots[] = {
        {"drawbar_pull", "Drawbar pull against slip"},
        {"torque", "Torque against slip"},
        {"sinkage", "Sinkage against slip"}};
    for (const auto& [key, title] : plots) {
      const CalculatorFigure* f0 = find_figure(first, key);
      if (f0 == nullptr) continue;
      io::PlotSpec spec{title, "slip [-]", f0->label + " [" + f0->unit + "]", {}};
      spec.legend = false;
      io::PlotSeries series{f0->label, {}};
      for (const CalculatorPoint& p : out.points) {
        const CalculatorFigure* f = find_figure(p, key);
        series.points.push_back({p.slip, f != nullptr ? f->value : 0.0, f != nullptr});
      }
      spec.series.push_back(std::move(series));
      o << io::svg_plot(spec);
    }
    o << "</div>\n";
  }
  if (!out.stresses.empty()) {
    const std::vector<std::size_t> drawn = drawn_stresses(out.stresses.size());
    o << "<h2>Stresses around the rim</h2>\n<p>Against the angle from the downward vertical, "
         "positive ahead of the axle. Circles mark the exit angle theta_2, the angle of the "
         "largest normal stress theta_m and the entry angle theta_1 (Wong and Reece 1967).";
    if (drawn.size() < out.stresses.size()) {
      o << " " << drawn.size() << " of the " << out.stresses.size()
        << " slips are drawn, evenly spread.";
    }
    o << "</p>\n<div class=\"plots\">\n";
    io::PlotSpec normal{
        "Normal stress around the rim", "angle theta [deg]", "normal stress sigma [kPa]", {}};
    io::PlotSpec shear{
        "Shear stress around the rim", "angle theta [deg]", "shear stress tau [kPa]", {}};
    for (const std::size_t k : drawn) {
      const CalculatorStresses& c = out.stresses[k];
      if (c.stresses.empty()) continue;
      io::PlotSeries n{"slip " + format_number(c.slip, 4), {}};
      io::PlotSeries t = n;
      for (const RimStress& r : c.stresses) {
        n.points.push_back({r.angle * units::kDegreesPerRadian, r.normal / 1e3, true});
        t.points.push_back({r.angle * units::kDegreesPerRadian, r.shear / 1e3, true});
      }
      // The marked angles are points of the curve: theta_2 first, theta_1 last, theta_m the
      // point at that angle (where the two sides meet).
      const auto at_theta_m = std::min_element(
          c.stresses.begin(), c.stresses.end(), [&](const RimStress& a, const RimStress& b) {
            return std::abs(a.angle - c.angles.theta_m) < std::abs(b.angle - c.angles.theta_m);
          });
      for (const RimStress* r : {&c.stresses.front(), &*at_theta_m, &c.stresses.back()}) {
        n.marks.push_back({r->angle * units::kDegreesPerRadian, r->normal / 1e3, true});
        t.marks.push_back({r->angle * units::kDegreesPerRadian, r->shear / 1e3, true});
      }
      normal.series.push_back(std::move(n));
      shear.series.push_back(std::move(t));
    }
    o << io::svg_plot(normal) << io::svg_plot(shear) << "</div>\n";
  }
  o << io::html_page_end();
  return o.str();
}

std::string calculator_csv(const CalculatorOutput& out) {
  std::string csv = "# " + out.title + "\n";
  for (const auto& line : out.input_lines)
    csv += "# " + line + "\n";
  csv += "# status: " + status(out) + "\n";
  for (const auto& w : out.warnings)
    csv += "# warning: " + w + "\n";
  csv.append("slip");
  for (const CalculatorFigure& f : out.points.front().figures) {
    csv.push_back(',');
    csv.append(f.key);
    csv.append(csv_suffix(f));
  }
  csv.push_back('\n');
  for (const CalculatorPoint& p : out.points) {
    // Without --slip the one row is at slip 0 (towed); its slip cell is empty.
    if (out.slip_given) csv.append(round_trip_number(p.slip));
    for (const CalculatorFigure& f : p.figures) {
      csv.push_back(',');
      if (!f.absent && !out.immobilised) csv.append(round_trip_number(f.value * f.text_scale));
    }
    csv.push_back('\n');
  }
  return csv;
}

}  // namespace terramech
