#include "report/report_document.hpp"

#include "terramech/io/format.hpp"
#include "terramech/io/roundoff.hpp"
#include "terramech/io/text_table.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/soil/soil_schema.hpp"
#include "terramech/units/angle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace terramech::detail {
namespace {

std::string or_dash(double v, bool ok) {
  return ok ? format_number(v) : "-";
}

// `v` for the text, round-off below 1e-9 of `scale` (the weight for a force, 1 for a ratio)
// shown as 0.
std::string scaled(double v, double scale, bool ok = true) {
  return or_dash(without_roundoff(v, scale), ok);
}

std::string vehicle_line(const Vehicle& v) {
  std::ostringstream s;
  s << format_number(v.mass) << " kg on " << v.body << " (g = " << format_number(v.gravity)
    << " m/s^2), weight " << format_number(weight(v)) << " N; ";
  if (v.wheels) {
    const auto& w = *v.wheels;
    s << w.count << " wheels " << format_number(w.diameter) << " m x " << format_number(w.width)
      << " m, " << w.driven << " driven, " << w.per_rut << " per rut";
    if (w.grousers.count > 0 && w.grousers.height > 0.0) {
      s << ", " << w.grousers.count << " grousers of " << format_number(w.grousers.height) << " m";
    } else if (w.grousers.count > 0) {
      s << ", " << w.grousers.count << " grousers of no given height (modelled smooth)";
    }
  } else if (v.tracks) {
    const auto& t = *v.tracks;
    s << t.count << " tracks " << format_number(t.contact_length) << " m x "
      << format_number(t.width) << " m";
  } else if (v.legs) {
    const auto& l = *v.legs;
    s << l.count << " legs, " << l.in_stance << " in stance, stride " << format_number(l.stride)
      << " m";
  }
  return s.str();
}

std::string options_line(const Report& r) {
  const auto& o = r.options;
  std::ostringstream s;
  s << (o.slip ? "every driven element at slip " + format_number(*o.slip)
               : std::string(o.equilibrium == Equilibrium::local
                                 ? "at the operating point (local force equilibrium: each driven "
                                   "element balances the resistance on it, as in RPAT; where one "
                                   "cannot alone, all push at one slip)"
                                 : "at the operating point (every driven element at one slip, "
                                   "together balancing every resistance)"))
    << "; multi-pass "
    << (o.multipass && effective_model(r.vehicle, o) != WheelModel::wong_reece ? "on" : "off")
    << "; slip limit " << format_number(o.slip_limit) << "; speed " << format_number(o.speed)
    << " m/s; drive efficiency " << format_number(o.efficiency);
  if (o.other_resistance_coefficient > 0) {
    s << "; other resistance " << format_number(o.other_resistance_coefficient) << " W";
  }
  return s.str();
}

// "n = 1.1, k_c = 990 N/m^(n+1), ..., rho = 1600 kg/m^3. Source: ...": the schema's summary.
std::string soil_line(const Soil& soil) {
  return soil_summary_text(soil) + ". Source: " + soil.source + ".";
}

std::string max_slope_line(const SoilSummary& s, const PerformanceOptions& o) {
  if (!s.max_slope.level_ok) {
    return "Maximum climbable slope: none; no operating point on level ground at or below the "
           "slip limit " +
           format_number(o.slip_limit) + ".";
  }
  if (!s.max_slope.bounded) {
    return "Maximum climbable slope: above 80 deg (drawbar pull stays positive).";
  }
  std::string line =
      "Maximum climbable slope: " + format_number(s.max_slope.slope / units::kRadiansPerDegree) +
      " deg (the best drawbar pull at or below the slip limit " + format_number(o.slip_limit) +
      " falls to zero there)";
  if (s.max_slope.each_balanced) {
    line += "; local equilibrium: every driven element balances alone up to " +
            format_number(*s.max_slope.each_balanced / units::kRadiansPerDegree) +
            " deg, above it they push together at one slip";
  }
  return line + ".";
}

// Skid steering on one soil, or nothing for a vehicle that does not skid-steer.
std::string skid_line(const Vehicle& v, const SoilSummary& s) {
  if (!v.steering || v.steering->kind != SteeringKind::skid) return "";
  if (!s.skid) return "Skid steering: not evaluated (" + s.steering_note + ").";
  const SkidSteering& k = *s.skid;
  std::string text = "Skid steering on level ground (mu_max " +
                     format_number(*v.steering->lateral_resistance_coefficient) + "): margin " +
                     format_number(k.margin) +
                     (k.margin >= 0.0 ? " (steerable about a locked inner side)"
                                      : " (cannot turn about a locked inner side)") +
                     "; ";
  text += k.turning_radius ? "smallest skid turn " + format_number(*k.turning_radius) +
                                 " m radius to the centre line."
                           : "no skid turn at any radius: the soil's thrust does not cover the "
                             "motion resistance.";
  return text;
}

// Every status of the one verdict (verdict.hpp), worst first, as the text outputs print it.
std::string status_text(const VehiclePerformance& p) {
  const auto& op = p.operating_point;
  std::string out;
  for (const Status s : statuses(p)) {
    if (!out.empty()) out += "; ";
    switch (s) {
      case Status::immobilised:
        out += "IMMOBILISED";
        break;
      case Status::tips_over:
        out += "TIPS OVER";
        break;
      case Status::forced_slip:
        out += "forced slip, net force " + format_number(op.net_force) + " N";
        break;
      case Status::cannot_climb:
        out += "CANNOT CLIMB (" + format_number(op.shortfall) + " N short" +
               (op.slip_needed ? ", needs slip " + format_number(*op.slip_needed) : std::string()) +
               ")";
        break;
      case Status::outside_validity:
        out += "outside validity";
        break;
      case Status::ok:
        out += "ok";
        break;
    }
  }
  return out;
}

// Power and energy: a number, "unbounded" at slip 1, or a dash.
std::string power_cell(double v, const VehiclePerformance& p) {
  if (!has_operating_figures(p)) return "-";
  return p.operating_point.power_unbounded ? "unbounded" : format_number(v);
}

Table totals_table(const VehiclePerformance& p) {
  const bool ok = !p.immobilised;
  const auto& t = p.totals;
  Table tab;
  tab.caption = "Totals";
  tab.header = {"figure", "value", "unit"};
  tab.numeric = {false, true, false};
  const double w = p.weight;
  tab.rows = {
      {"compaction resistance", scaled(t.compaction_resistance, w, ok), "N"},
      {"bulldozing resistance", scaled(t.bulldozing_resistance, w, ok), "N"},
      {"gravitational resistance", scaled(t.gravitational_resistance, w), "N"},
      {"other resistance", scaled(t.other_resistance, w), "N"},
      {"soil thrust", scaled(t.soil_thrust, w, ok), "N"},
      {"drawbar pull", scaled(t.drawbar_pull, w, ok), "N"},
      {"drawbar pull / weight", scaled(t.drawbar_pull_to_weight, 1.0, ok), "-"},
      {"best drawbar pull at or below the slip limit", scaled(t.max_drawbar_pull, w, ok), "N"},
      {"  / weight", scaled(t.max_drawbar_pull_to_weight, 1.0, ok), "-"},
  };
  return tab;
}

Table operating_table(const VehiclePerformance& p) {
  const auto& op = p.operating_point;
  const bool ok = has_operating_figures(p);
  Table tab;
  tab.caption = op.forced ? "At the forced slip (not an operating point)" : "Operating point";
  tab.header = {"figure", "value", "unit"};
  tab.numeric = {false, true, false};
  tab.rows = {
      {"status", status_text(p), ""},
      {"slip (largest)", or_dash(op.slip, ok), "-"},
      {"torque per driven wheel (largest)",
       or_dash(op.torque_per_driven_wheel.value_or(0.0), ok && op.torque_per_driven_wheel), "N m"},
      {"mechanical power", power_cell(op.mechanical_power, p), "W"},
      {"electrical power", power_cell(op.electrical_power, p), "W"},
      {"energy per metre", power_cell(op.energy_per_metre, p), "J/m"},
  };
  if (op.forced) {
    tab.rows.push_back(
        {"net force (zero at an operating point)", format_number(op.net_force), "N"});
  } else {
    tab.rows.push_back(
        {"shortfall at the slip limit", or_dash(op.shortfall, !p.immobilised && !p.tipped), "N"});
  }
  return tab;
}

Table elements_table(const VehiclePerformance& p, std::string caption = "Elements") {
  Table tab;
  tab.caption = std::move(caption);
  tab.header = {"element", "driven",    "load [N]", "sinkage [m]", "R_c [N]",
                "R_b [N]", "H_max [N]", "H [N]",    "slip [-]",    "torque [N m]"};
  tab.numeric = {false, false, true, true, true, true, true, true, true, true};
  const bool ok = !p.immobilised;
  for (const auto& e : p.elements) {
    const std::string name = element_label(e.kind, e.axle, e.rut);
    const double w = p.weight;
    tab.rows.push_back({name, e.driven ? "yes" : "no", format_number(e.normal_load),
                        or_dash(e.sinkage, ok), scaled(e.compaction_resistance, w, ok),
                        scaled(e.bulldozing_resistance, w, ok), scaled(e.max_soil_thrust, w, ok),
                        scaled(e.soil_thrust, w, ok), scaled(e.slip, 1.0, ok),
                        scaled(e.torque, w, ok && e.has_torque)});
  }
  return tab;
}

Table slope_table(const Report& r, std::size_t soil) {
  Table tab;
  tab.caption = "By slope";
  tab.header = {"slope [deg]", "best DP/W [-]", "slip [-]", "torque [N m]",
                "power [W]",   "energy [J/m]",  "status"};
  tab.numeric = {true, true, true, true, true, true, false};
  for (const auto& c : r.cases) {
    if (c.soil != soil) continue;
    const auto& p = c.performance;
    const auto& op = p.operating_point;
    const bool ok = has_operating_figures(p);
    tab.rows.push_back(
        {format_number(c.slope / units::kRadiansPerDegree),
         or_dash(p.totals.max_drawbar_pull_to_weight, !p.immobilised), or_dash(op.slip, ok),
         or_dash(op.torque_per_driven_wheel.value_or(0), ok && op.torque_per_driven_wheel),
         power_cell(op.electrical_power, p), power_cell(op.energy_per_metre, p), status_text(p)});
  }
  return tab;
}

Table comparison_table(const Report& r) {
  Table tab;
  tab.caption = "Soils compared";
  tab.header = {"figure"};
  tab.numeric = {false};
  for (const auto& s : r.soils) {
    tab.header.push_back(s.soil.id);
    tab.numeric.push_back(true);
  }
  const char* names[] = {"compaction resistance [N]",
                         "bulldozing resistance [N]",
                         "gravitational resistance [N]",
                         "best DP/W at or below the slip limit [-]",
                         "operating slip [-]",
                         "torque per driven wheel [N m]",
                         "electrical power [W]",
                         "energy per metre [J/m]",
                         "max slope [deg]",
                         "status"};
  for (std::size_t row = 0; row < std::size(names); ++row) {
    std::vector<std::string> cells{names[row]};
    for (const auto& c : r.cases) {
      const auto& p = c.performance;
      const auto& op = p.operating_point;
      const bool ok = !p.immobilised;
      const bool feasible = has_operating_figures(p);
      switch (row) {
        case 0:
          cells.push_back(or_dash(p.totals.compaction_resistance, ok));
          break;
        case 1:
          cells.push_back(or_dash(p.totals.bulldozing_resistance, ok));
          break;
        case 2:
          cells.push_back(format_number(p.totals.gravitational_resistance));
          break;
        case 3:
          cells.push_back(or_dash(p.totals.max_drawbar_pull_to_weight, ok));
          break;
        case 4:
          cells.push_back(or_dash(op.slip, feasible));
          break;
        case 5:
          cells.push_back(or_dash(op.torque_per_driven_wheel.value_or(0),
                                  feasible && op.torque_per_driven_wheel));
          break;
        case 6:
          cells.push_back(power_cell(op.electrical_power, p));
          break;
        case 7:
          cells.push_back(power_cell(op.energy_per_metre, p));
          break;
        case 8:
          cells.push_back(
              format_number(r.soils[c.soil].max_slope.slope / units::kRadiansPerDegree));
          break;
        default:
          cells.push_back(status_text(p));
          break;
      }
    }
    tab.rows.push_back(std::move(cells));
  }
  return tab;
}

// A band as "P5 / P50 / P95", a dash for a quantile not reached; `scale` divides (deg).
std::string band_cell(const Band& b, double scale = 1.0) {
  std::string out;
  for (std::size_t k = 0; k < b.q.size(); ++k) {
    if (k > 0) out += " / ";
    out += b.q[k] ? format_number(*b.q[k] / scale) : std::string("-");
  }
  return out;
}

// A parameter's value in the unit the text shows it in.
std::string parameter_text(const std::string& key, double v) {
  const SoilField* p = find_soil_field(key);
  if (p == nullptr) return format_number(v);
  return p->text_unit().empty()
             ? format_number(p->text_value(v))
             : format_number(p->text_value(v)) + " " + std::string(p->text_unit());
}

std::string sampling_text(const ReportUncertainty& u, const SoilBands& b) {
  std::string text =
      "Uncertainty: " + std::to_string(u.request.samples) + " samples (" +
      (u.request.method == SamplingMethod::monte_carlo ? "Monte Carlo" : "Latin hypercube") +
      ", seed " + std::to_string(u.request.seed) + ") of ";
  for (std::size_t k = 0; k < b.parameters.size(); ++k) {
    const SampledParameter& p = b.parameters[k];
    if (k > 0) text += ", ";
    // A range that is not the soil's source's says so (docs/soils.md, "Uncertainty").
    std::string basis;
    if (p.uncertainty.basis == UncertaintyBasis::class_default) basis = ", class default";
    if (p.uncertainty.basis == UncertaintyBasis::fit) basis = ", fit";
    text += p.key + (p.uncertainty.standard_deviation ? " (normal, sd " : " (uniform, +- ") +
            parameter_text(p.key, p.uncertainty.value) + basis + ", on [" +
            parameter_text(p.key, p.lower) + ", " + parameter_text(p.key, p.upper) + "])";
  }
  text += ". Maximum climbable slope P5 / P50 / P95: " +
          band_cell(b.max_slope, units::kRadiansPerDegree) +
          " deg. Quantiles by linear interpolation (Hyndman and Fan type 7); a sample without "
          "a figure (no operating point) counts as its worst, and a dash is a quantile that "
          "reaches such samples.";
  return text;
}

Table uncertainty_table(const Report& r, std::size_t soil) {
  const SoilBands& b = r.uncertainty->soils[soil];
  Table tab;
  tab.caption = "Uncertainty bands, P5 / P50 / P95";
  tab.header = {"slope [deg]", "best DP/W [-]", "slip [-]",    "torque [N m]",
                "power [W]",   "energy [J/m]",  "cannot climb"};
  tab.numeric = {true, true, true, true, true, true, true};
  for (std::size_t c = 0; c < b.cases.size(); ++c) {
    const CaseBands& k = b.cases[c];
    tab.rows.push_back(
        {format_number(r.cases[soil * r.slopes + c].slope / units::kRadiansPerDegree),
         band_cell(k.drawbar_pull_to_weight), band_cell(k.slip), band_cell(k.torque),
         band_cell(k.electrical_power), band_cell(k.energy_per_metre),
         format_number(100.0 * k.cannot_climb()) + " %"});
  }
  return tab;
}

std::string case_name(const Report& r, std::size_t i) {
  const ReportCase& c = r.cases[i];
  return r.soils[c.soil].soil.id + " at " + format_number(c.slope / units::kRadiansPerDegree) +
         " deg";
}

void dimensioning_blocks(const Report& r, Document& d) {
  const ReportDimensioning& dim = *r.dimensioning;
  const auto factor = factor_array(dim.factors);
  const char* names[] = {"T_max, largest torque per driven wheel",
                         "T_avg, mean torque of the driven wheels", "P_avg, electrical power",
                         "E_spec, energy per metre", "slip"};
  const char* units[] = {"N m", "N m", "W", "J/m", "-"};
  Table tab;
  tab.caption = "Dimensioning";
  tab.header = {"figure", "worst", "case", "factor", "design", "unit"};
  tab.numeric = {false, true, false, true, true, false};
  for (std::size_t k = 0; k < 5; ++k) {
    const bool ok = dim.found[k];
    tab.rows.push_back({names[k], or_dash(dim.worst[k], ok),
                        ok ? case_name(r, dim.worst_case[k]) : std::string("-"),
                        format_number(100.0 * factor[k]) + " %", or_dash(dim.design[k], ok),
                        units[k]});
  }
  d.push_back(heading(2, "Dimensioning (RPAT Table 2)"));
  std::string text = "The worst case over the report's cases of each figure";
  text += dim.quantile
              ? " at its P" + format_number(100.0 * *dim.quantile) + " over the soil samples"
              : std::string(" (nominal soils)");
  text += ", plus its uncertainty factor (T_max " + format_number(100.0 * factor[0]) +
          " %, T_avg " + format_number(100.0 * factor[1]) + " %, P_avg " +
          format_number(100.0 * factor[2]) + " %, E_spec " + format_number(100.0 * factor[3]) +
          " %, slip " + format_number(100.0 * factor[4]) + " %) and a " +
          format_number(100.0 * dim.factors.margin) +
          " % margin: design = worst (1 + factor + margin).";
  d.push_back(paragraph(text));
  d.push_back(table(std::move(tab)));
  if (!dim.left_out.empty()) {
    std::string names_out;
    for (const std::size_t i : dim.left_out) {
      if (!names_out.empty()) names_out += ", ";
      names_out += case_name(r, i);
    }
    d.push_back(
        paragraph("Warning: the design does not cover " + names_out + " (no operating point" +
                  (dim.quantile ? std::string(" at that quantile") : std::string()) + ")."));
  }
}

std::string warnings_text(const Report& r, std::size_t soil) {
  // A warning given at every slope is said once; the others say at which slope.
  std::size_t cases = 0;
  std::vector<std::pair<std::string, std::size_t>> counts;
  for (const auto& c : r.cases) {
    if (c.soil != soil) continue;
    ++cases;
    for (const auto& w : c.performance.warnings) {
      auto it =
          std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == w; });
      if (it == counts.end())
        counts.emplace_back(w, 1);
      else
        ++it->second;
    }
  }
  std::vector<std::string> lines;
  for (const auto& [w, n] : counts) {
    if (n == cases) lines.push_back(w);
  }
  for (const auto& c : r.cases) {
    if (c.soil != soil) continue;
    for (const auto& w : c.performance.warnings) {
      const auto it =
          std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == w; });
      if (it->second < cases)
        lines.push_back("at " + format_number(c.slope / units::kRadiansPerDegree) + " deg: " + w);
    }
  }
  std::string out;
  for (const auto& w : lines)
    out += (out.empty() ? "Warning: " : "\nWarning: ") + w;
  return out;
}

}  // namespace

static std::string model_line(const Report& r) {
  switch (effective_model(r.vehicle, r.options)) {
    case WheelModel::wong_reece:
      return "Wong-Reece stress-integral wheels, each on virgin soil";
    case WheelModel::test_data:
      return "Wheel forces from the measured tests in " + r.options.test_data->origin +
             ", each wheel on the curve of its pass";
    case WheelModel::bekker:
      break;
  }
  return "Closed-form Bekker model";
}

Document report_document(const Report& r, bool with_plots) {
  Document d;
  d.push_back(heading(1, "terramech report: " + r.vehicle.name));
  d.push_back(paragraph("Vehicle " + r.vehicle.id + ": " + vehicle_line(r.vehicle) + "."));
  d.push_back(
      paragraph("Evaluated " + options_line(r) + ". " + model_line(r) + "; see docs/models.md."));
  if (r.vehicle.steering && r.vehicle.steering->kind != SteeringKind::skid) {
    const bool four = r.vehicle.steering->kind == SteeringKind::four_wheel;
    d.push_back(paragraph(
        std::string("Steering: ") + (four ? "four-wheel" : "Ackermann") + ", inner wheel up to " +
        format_number(*r.vehicle.steering->max_steer_angle / units::kRadiansPerDegree) + " deg: " +
        (r.steered_turning_radius ? "turning radius " + format_number(*r.steered_turning_radius) +
                                        " m to the centre line."
                                  : "turning radius not computed (" + r.steering_note + ").")));
  }
  if (r.mean_free_path) {
    const auto& m = *r.mean_free_path;
    d.push_back(paragraph(
        "Mean free path among rocks (" + r.rocks.name + ", " +
        (r.mfp_mode == MfpMode::seed ? "seed" : "physical") +
        " density): " + format_number(m.mfp.mean_free_path) +
        " m = " + format_number(m.in_lengths) + " vehicle lengths; rocks of diameter " +
        format_number(m.min_diameter) + " m and more (height " + format_number(m.max_rock_height) +
        " m) block the vehicle, whose diagonal is " + format_number(m.diagonal) + " m."));
  } else {
    d.push_back(
        paragraph("Mean free path among rocks: not computed (" + r.mean_free_path_note + ")."));
  }
  const bool one_slope = r.cases.size() == r.soils.size();
  if (r.soils.size() > 1 && one_slope) {
    d.push_back(heading(2, "Soils compared at " +
                               format_number(r.cases.front().slope / units::kRadiansPerDegree) +
                               " deg"));
    d.push_back(table(comparison_table(r)));
  }
  if (with_plots) {
    Block plots;
    plots.kind = Block::Kind::plots;
    d.push_back(heading(2, "Plots"));
    d.push_back(plots);
  }
  for (std::size_t s = 0; s < r.soils.size(); ++s) {
    const SoilSummary& summary = r.soils[s];
    d.push_back(heading(2, "On " + summary.soil.id + ": " + summary.soil.name));
    d.push_back(paragraph("Soil: " + soil_line(summary.soil)));
    d.push_back(paragraph(max_slope_line(summary, r.options)));
    if (const std::string skid = skid_line(r.vehicle, summary); !skid.empty()) {
      d.push_back(paragraph(skid));
    }
    if (one_slope) {
      const ReportCase* c = nullptr;
      for (const auto& k : r.cases) {
        if (k.soil == s) c = &k;
      }
      d.push_back(
          paragraph("Slope " + format_number(c->slope / units::kRadiansPerDegree) + " deg."));
      d.push_back(table(totals_table(c->performance)));
      d.push_back(table(operating_table(c->performance)));
      d.push_back(table(elements_table(c->performance)));
    } else {
      d.push_back(table(slope_table(r, s)));
      for (const auto& c : r.cases) {
        if (c.soil == s) {
          d.push_back(table(elements_table(
              c.performance,
              "Elements at " + format_number(c.slope / units::kRadiansPerDegree) + " deg")));
        }
      }
    }
    if (r.uncertainty) {
      d.push_back(paragraph(sampling_text(*r.uncertainty, r.uncertainty->soils[s])));
      d.push_back(table(uncertainty_table(r, s)));
    }
    const std::string warnings = warnings_text(r, s);
    if (!warnings.empty()) d.push_back(paragraph(warnings));
  }
  if (r.dimensioning) dimensioning_blocks(r, d);
  return d;
}

std::string render_text(const Document& doc) {
  std::ostringstream s;
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::Kind::heading:
        s << (b.level == 1 ? "" : "\n") << b.text << "\n"
          << std::string(b.text.size(), b.level == 1 ? '=' : '-') << "\n";
        break;
      case Block::Kind::paragraph:
        s << b.text << "\n";
        break;
      case Block::Kind::plots:
        break;
      case Block::Kind::table: {
        const Table& t = b.table;
        s << "\n" << t.caption << "\n" << render_text_table({t.header, t.rows, t.numeric});
        break;
      }
    }
  }
  return s.str();
}

std::string render_markdown(const Document& doc) {
  std::ostringstream s;
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::Kind::heading:
        s << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n\n";
        break;
      case Block::Kind::paragraph: {
        std::string text = b.text;
        for (std::size_t at = text.find('\n'); at != std::string::npos;
             at = text.find('\n', at + 3)) {
          text.replace(at, 1, "  \n");
        }
        s << text << "\n\n";
        break;
      }
      case Block::Kind::plots:
        break;
      case Block::Kind::table: {
        const Table& t = b.table;
        s << "**" << t.caption << "**\n\n|";
        for (const auto& h : t.header)
          s << " " << h << " |";
        s << "\n|";
        for (std::size_t c = 0; c < t.header.size(); ++c)
          s << (t.numeric[c] ? " ---: |" : " --- |");
        s << "\n";
        for (const auto& row : t.rows) {
          s << "|";
          for (const auto& cell : row)
            s << " " << cell << " |";
          s << "\n";
        }
        s << "\n";
        break;
      }
    }
  }
  return s.str();
}

}  // namespace terramech::detail

namespace terramech {

std::string report_text(const Report& report) {
  return detail::render_text(detail::report_document(report, false));
}

std::string report_markdown(const Report& report) {
  return detail::render_markdown(detail::report_document(report, false));
}

}  // namespace terramech
