#include "terramech/synthesis/synthesis_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "report/report_document.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/io/svg_region.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/synthesis/sweep.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

using detail::Block;
using detail::Document;
using detail::Table;

std::string field_unit(const std::string& field) {
  return field == "wheels.count" ? "-" : "m";
}

// Metrics as the study states them: angles in degrees (JSON stays SI).
std::string metric_unit(const std::string& name) {
  return std::string(display_unit(metric(name)));
}

double shown(const std::string& name, double v) {
  return to_display(metric(name), v);
}

// A sensitivity d objective / d limit in the display units of both.
double shown_sensitivity(const std::string& objective, const std::string& limit, double v) {
  return v * shown(objective, 1.0) / shown(limit, 1.0);
}

std::string with_unit(double v, const std::string& unit) {
  return format_number(v, 5) + (unit == "-" ? "" : " " + unit);
}

// A figure, or none where the design's value is a penalty (immobilised, no operating point):
// "-" in text, an empty CSV cell, JSON null.
std::string figure_text(const std::string& metric_name, double v, const std::string& unit) {
  return is_penalty(v) ? "-" : with_unit(shown(metric_name, v), unit);
}

std::string figure_cell(const std::string& metric_name, double v) {
  return is_penalty(v) ? "" : format_number(shown(metric_name, v), 12);
}

json::Value figure_json(double v) {
  return is_penalty(v) ? json::Value(nullptr) : json::Value(v);
}

// A robust design names its quantile and samples.
std::string robust_text(const Study& s) {
  if (!s.uncertainty) return "";
  return "; robust: each at its P" + format_number(100.0 * s.uncertainty->quantile, 5) + " (P" +
         format_number(100.0 * (1.0 - s.uncertainty->quantile), 5) + " for a minimum) over " +
         std::to_string(s.uncertainty->samples) + " Latin hypercube samples of each soil";
}

std::string requirement_label(const DesignConstraint& c) {
  return c.metric + (c.is_max ? " <= " : " >= ") +
         with_unit(shown(c.metric, c.limit), metric_unit(c.metric));
}

// The soil and slope of the worst case; the soil alone for a metric of the soil (the maximum
// slope, steering on level ground).
std::string worst_case(const ConstraintResult& c) {
  if (c.soil.empty()) return "-";
  if (metric(c.constraint.metric).scope != MetricScope::slope) return c.soil;
  return c.soil + ", " + format_number(c.slope / units::kRadiansPerDegree, 4) + " deg";
}

// Which requirements drive the design, in words.
std::string drivers(const SynthesisReport& r) {
  const auto& res = r.result;
  std::string binding;
  for (const auto& c : res.constraints) {
    if (!c.active) continue;
    binding += (binding.empty() ? "" : "; ") + requirement_label(c.constraint);
    std::vector<std::string> notes;
    if (c.constraint.metric == "operating_margin") {
      notes.push_back("an operating point on every soil and slope, held at " + worst_case(c));
    }
    const auto s = res.sensitivities.find(c.constraint.metric);
    if (s != res.sensitivities.end()) {
      notes.push_back(
          "d " + r.study->objective.metric + " / d limit = " +
          format_number(
              shown_sensitivity(r.study->objective.metric, c.constraint.metric, s->second), 5));
    }
    if (!notes.empty()) {
      binding += " (" + notes.front() + (notes.size() > 1 ? "; " + notes.back() : "") + ")";
    }
  }
  std::string bounds;
  for (const auto& [field, side] : res.at_bound)
    bounds += (bounds.empty() ? "" : ", ") + field + " at its " + side;
  std::string text;
  // The status line already says why there is no design.
  if (res.status == SynthesisStatus::infeasible) return "";
  text = binding.empty() ? "No requirement binds." : "The design is driven by: " + binding + ".";
  if (!bounds.empty()) text += " Variables at a bound: " + bounds + ".";
  return text;
}

Document synthesis_document(const SynthesisReport& r, bool with_plots) {
  const Study& s = *r.study;
  const SynthesisResult& res = r.result;
  Document d;
  d.push_back(detail::heading(1, "terramech synth: study " + s.id));
  std::string soils;
  for (const auto& soil : s.soils)
    soils += (soils.empty() ? "" : ", ") + soil.id;
  std::string slopes;
  for (const double a : s.slopes)
    slopes +=
        (slopes.empty() ? "" : ", ") + format_number(a / units::kRadiansPerDegree, 4) + " deg";
  d.push_back(detail::paragraph(
      "Template vehicle " + s.vehicle.id + "; soils " + soils + "; slopes " + slopes + "; " +
      (!s.vehicle.wheels                           ? "closed-form Bekker model"
       : s.options.model == WheelModel::wong_reece ? "Wong-Reece wheels"
       : s.options.model == WheelModel::test_data  ? "test-data wheels"
                                                   : "closed-form Bekker model") +
      "; " + std::to_string(res.evaluations) + " evaluations, " + res.algorithm + "."));
  d.push_back(detail::paragraph("Evaluation: " + evaluation_line(s.vehicle, s.options) + "."));
  if (s.uncertainty) {
    d.push_back(detail::paragraph(
        "Robust design at the quantile " + format_number(s.uncertainty->quantile, 5) +
        ": every requirement and the objective hold at their P" +
        format_number(100.0 * s.uncertainty->quantile, 5) + " (on the low side, P" +
        format_number(100.0 * (1.0 - s.uncertainty->quantile), 5) +
        ", for a minimum or a maximised "
        "objective) over " +
        std::to_string(s.uncertainty->samples) + " Latin hypercube samples (seed " +
        std::to_string(s.uncertainty->seed) + ") of each soil's uncertainty entries."));
  }
  d.push_back(detail::paragraph("Status: " + std::string(status_name(res.status)) +
                                (res.message.empty() ? "." : ": " + res.message)));
  if (const std::string why = drivers(r); !why.empty()) d.push_back(detail::paragraph(why));
  Table objective{
      "Objective",
      {"metric", "sense", "value", "unit"},
      {{s.objective.metric, s.objective.minimize ? "minimise" : "maximise",
        is_penalty(res.objective) ? "-"
                                  : format_number(shown(s.objective.metric, res.objective), 5),
        metric_unit(s.objective.metric)}},
      {false, false, true, false}};
  d.push_back(detail::table(objective));
  Table design{"Design", {"variable", "value", "unit", "bounds", "note"}, {}, {}};
  design.numeric = {false, true, false, false, false};
  for (const auto& v : s.variables) {
    const auto bound = res.at_bound.find(v.field);
    design.rows.push_back({v.field, format_number(res.design.at(v.field), 5), field_unit(v.field),
                           format_number(v.min, 5) + " to " + format_number(v.max, 5),
                           bound == res.at_bound.end() ? "" : "at its " + bound->second});
  }
  d.push_back(detail::table(design));
  Table req{"Requirements (worst case over soils and slopes" + robust_text(s) + ")",
            {"requirement", "value", "slack", "binds", "met", "worst case"},
            {},
            {false, true, true, false, false, false}};
  for (const auto& c : res.constraints) {
    const std::string& unit = metric_unit(c.constraint.metric);
    // A slack within solver roundoff of zero is shown as zero.
    const double slack = std::abs(c.slack) <= 1e-8 * c.scale ? 0.0 : c.slack;
    const std::string& m = c.constraint.metric;
    req.rows.push_back({requirement_label(c.constraint), figure_text(m, c.value, unit),
                        figure_text(m, slack, unit), c.active ? "yes" : "",
                        c.satisfied ? "yes" : "NO", worst_case(c)});
  }
  d.push_back(detail::table(req));
  if (!res.sensitivities.empty()) {
    Table sens{
        "Sensitivity of the objective to each binding limit (re-solved with the limit "
        "relaxed by 1 % and 0.5 %, an operating margin tightened by 1 % and 0.5 % of the "
        "weight; Richardson extrapolation)",
        {"requirement", "d objective / d limit"},
        {},
        {false, true}};
    for (const auto& [metric, v] : res.sensitivities)
      sens.rows.push_back(
          {metric, format_number(shown_sensitivity(s.objective.metric, metric, v), 5)});
    d.push_back(detail::table(sens));
  }
  if (with_plots && !r.region) {
    d.push_back(detail::paragraph(
        "No feasible-region plot: it needs two continuous design variables, and this study has " +
        std::to_string(std::count_if(s.variables.begin(), s.variables.end(),
                                     [](const DesignVariable& v) { return !v.integer; })) +
        "."));
  }
  if (with_plots && (r.region || r.front.size() > 1)) {
    Block plots;
    plots.kind = Block::Kind::plots;
    d.push_back(plots);
  }
  if (r.second && r.front.size() == 1) {
    // No trade-off: the objective's optimum is already the second metric's best, one line.
    const ParetoPoint& p = r.front.front();
    d.push_back(detail::paragraph(
        "Pareto front: none; " + std::string(s.objective.minimize ? "minimising " : "maximising ") +
        s.objective.metric + " already " + (r.second->minimize ? "minimises " : "maximises ") +
        r.second->metric + ", so there is no trade-off (one design: " + s.objective.metric + " = " +
        with_unit(shown(s.objective.metric, p.objective), metric_unit(s.objective.metric)) + ", " +
        r.second->metric + " = " +
        with_unit(shown(r.second->metric, p.second), metric_unit(r.second->metric)) + ")."));
  } else if (r.second) {
    Table front{"Pareto front: " + s.objective.metric + " against " + r.second->metric,
                {s.objective.metric + " [" + metric_unit(s.objective.metric) + "]",
                 r.second->metric + " [" + metric_unit(r.second->metric) + "]", "design"},
                {},
                {true, true, false}};
    for (const auto& p : r.front) {
      std::string des;
      for (const auto& [k, v] : p.design)
        des += (des.empty() ? "" : ", ") + k + " = " + format_number(v, 5);
      front.rows.push_back({format_number(shown(s.objective.metric, p.objective), 5),
                            format_number(shown(r.second->metric, p.second), 5), des});
    }
    if (r.front.empty()) d.push_back(detail::paragraph("The Pareto front is empty."));
    d.push_back(detail::table(front));
  }
  return d;
}

std::string synthesis_plots_html(const SynthesisReport& r) {
  std::string html = "<div class=\"plots\">\n";
  const Study& s = *r.study;
  if (r.region) {
    const FeasibleRegion& g = *r.region;
    io::RegionSpec spec;
    spec.title = "Feasible region: " + g.x_field + " and " + g.y_field;
    spec.x_label = g.x_field + " [" + field_unit(g.x_field) + "]";
    spec.y_label = g.y_field + " [" + field_unit(g.y_field) + "]";
    spec.xs = g.xs;
    spec.ys = g.ys;
    spec.feasible = g.feasible;
    for (std::size_t j = 0; j < s.constraints.size(); ++j)
      spec.slacks.push_back({requirement_label(s.constraints[j]), g.slacks[j]});
    spec.objective = {s.objective.metric + " contours", g.objective};
    if (r.result.status != SynthesisStatus::infeasible) {
      spec.optimum = std::make_pair(r.result.design.at(g.x_field), r.result.design.at(g.y_field));
      spec.optimum_label = s.objective.metric + " = " +
                           format_number(shown(s.objective.metric, r.result.objective), 5) + " " +
                           metric_unit(s.objective.metric);
    }
    html += io::svg_region(spec);
  }
  if (r.second && r.front.size() > 1) {
    io::PlotSpec front{"Pareto front",
                       s.objective.metric + " [" + metric_unit(s.objective.metric) + "]",
                       r.second->metric + " [" + metric_unit(r.second->metric) + "]",
                       {}};
    io::PlotSeries series{"non-dominated designs", {}};
    for (const auto& p : r.front)
      series.points.push_back(
          {shown(s.objective.metric, p.objective), shown(r.second->metric, p.second), true});
    front.series.push_back(series);
    html += io::svg_plot(front);
  }
  return html + "</div>\n";
}

void write_json(std::ostream& out, const SynthesisReport& r) {
  const Study& s = *r.study;
  const SynthesisResult& res = r.result;
  auto o = json::object(14);
  o.emplace_back("study", s.id);
  o.emplace_back("status", status_name(res.status));
  o.emplace_back("message", res.message);
  o.emplace_back("evaluation", evaluation_json(s.vehicle, s.options));
  if (s.uncertainty) {
    o.emplace_back("uncertainty", json::Object{{"samples", s.uncertainty->samples},
                                               {"quantile", s.uncertainty->quantile},
                                               {"seed", s.uncertainty->seed}});
  } else {
    o.emplace_back("uncertainty", nullptr);
  }
  auto design = json::object(res.design.size());
  for (const auto& [k, v] : res.design)
    design.emplace_back(k, v);
  o.emplace_back("design", std::move(design));
  auto bounds = json::object(res.at_bound.size());
  for (const auto& [k, v] : res.at_bound)
    bounds.emplace_back(k, v);
  o.emplace_back("at_bound", std::move(bounds));
  auto objective = json::object(3);
  objective.emplace_back("metric", s.objective.metric);
  objective.emplace_back("sense", s.objective.minimize ? "minimize" : "maximize");
  objective.emplace_back("value", figure_json(res.objective));
  o.emplace_back("objective", std::move(objective));
  json::Array constraints;
  for (const auto& c : res.constraints) {
    auto e = json::object(9);
    e.emplace_back("metric", c.constraint.metric);
    e.emplace_back("kind", c.constraint.is_max ? "max" : "min");
    e.emplace_back("limit", c.constraint.limit);
    e.emplace_back("value", figure_json(c.value));
    e.emplace_back("slack", figure_json(c.slack));
    e.emplace_back("active", c.active);
    e.emplace_back("satisfied", c.satisfied);
    e.emplace_back("soil", c.soil);
    e.emplace_back("slope", c.slope);
    constraints.emplace_back(std::move(e));
  }
  o.emplace_back("constraints", std::move(constraints));
  o.emplace_back("evaluations", res.evaluations);
  o.emplace_back("algorithm", res.algorithm);
  auto sens = json::object(res.sensitivities.size());
  for (const auto& [k, v] : res.sensitivities)
    sens.emplace_back(k, v);
  o.emplace_back("sensitivities", std::move(sens));
  if (r.second) {
    json::Array points;
    for (const auto& p : r.front) {
      auto e = json::object(3);
      e.emplace_back(s.objective.metric, p.objective);
      e.emplace_back(r.second->metric, p.second);
      auto d = json::object(p.design.size());
      for (const auto& [k, v] : p.design)
        d.emplace_back(k, v);
      e.emplace_back("design", std::move(d));
      points.emplace_back(std::move(e));
    }
    o.emplace_back("front", std::move(points));
  }
  out << json::dump(std::move(o));
}

// One table in long form: a row per figure, so that every section shares the columns.
void write_csv(std::ostream& out, const SynthesisReport& r) {
  const Study& s = *r.study;
  const SynthesisResult& res = r.result;
  out << "section,name,value,unit,limit,slack,active,satisfied,soil,slope_deg\n";
  out << "status," << status_name(res.status) << ",,,,,,,,\n";
  out << "objective," << s.objective.metric << "," << figure_cell(s.objective.metric, res.objective)
      << "," << metric_unit(s.objective.metric) << ",,,,,,\n";
  for (const auto& [k, v] : res.design)
    out << "design," << k << "," << format_number(v, 12) << "," << field_unit(k) << ",,,,,,\n";
  for (const auto& c : res.constraints) {
    const std::string& m = c.constraint.metric;
    out << "requirement," << m << "," << figure_cell(m, c.value) << "," << metric_unit(m) << ","
        << format_number(shown(m, c.constraint.limit), 12) << "," << figure_cell(m, c.slack) << ","
        << (c.active ? "true" : "false") << "," << (c.satisfied ? "true" : "false") << "," << c.soil
        << "," << format_number(c.slope / units::kRadiansPerDegree, 12) << "\n";
  }
  for (const auto& [k, v] : res.sensitivities)
    out << "sensitivity," << k << ","
        << format_number(shown_sensitivity(s.objective.metric, k, v), 12) << ",,,,,,,\n";
  for (std::size_t i = 0; i < r.front.size(); ++i) {
    const auto& p = r.front[i];
    const std::string tag = std::to_string(i + 1);
    out << "front_" << tag << "," << s.objective.metric << ","
        << format_number(shown(s.objective.metric, p.objective), 12) << ","
        << metric_unit(s.objective.metric) << ",,,,,,\n";
    out << "front_" << tag << "," << r.second->metric << ","
        << format_number(shown(r.second->metric, p.second), 12) << ","
        << metric_unit(r.second->metric) << ",,,,,,\n";
    for (const auto& [k, v] : p.design)
      out << "front_" << tag << "," << k << "," << format_number(v, 12) << "," << field_unit(k)
          << ",,,,,,\n";
  }
}

}  // namespace

std::optional<FeasibleRegion> feasible_region(const Study& study, const SynthesisResult& result,
                                              int points) {
  std::vector<const DesignVariable*> continuous;
  for (const auto& v : study.variables) {
    if (!v.integer) continuous.push_back(&v);
  }
  if (continuous.size() < 2 || points < 2) return std::nullopt;
  Study at_optimum = study;
  at_optimum.vehicle = result.vehicle;
  // The grid's last axis runs fastest, so y first gives rows of constant y.
  const DesignVariable& x = *continuous[0];
  const DesignVariable& y = *continuous[1];
  const std::vector<SweepAxis> axes = {{y.field, y.min, y.max, points},
                                       {x.field, x.min, x.max, points}};
  std::vector<double> values;
  SweepOptions options;
  options.values = &values;
  const SweepResult sweep = sweep_study(at_optimum, axes, options);
  FeasibleRegion g;
  g.x_field = x.field;
  g.y_field = y.field;
  const auto n = static_cast<std::size_t>(points);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n - 1);
    g.xs.push_back(x.min + (x.max - x.min) * t);
    g.ys.push_back(y.min + (y.max - y.min) * t);
  }
  const std::size_t m = study.constraints.size();
  g.slacks.assign(m, std::vector<double>(sweep.designs));
  g.feasible.assign(sweep.designs, 1);
  g.objective.resize(sweep.designs);
  for (std::size_t i = 0; i < sweep.designs; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const auto& c = study.constraints[j];
      const double v = values[i * (m + 1) + j];
      const double slack = c.is_max ? c.limit - v : v - c.limit;
      g.slacks[j][i] = slack;
      // The solver's tolerance, so that the optimum lies on a shaded point.
      if (slack < -1e-6 * result.constraints[j].scale) g.feasible[i] = 0;
    }
    const double f = values[i * (m + 1) + m];
    // Penalised designs (immobilised, no operating point) have no objective to contour.
    g.objective[i] = std::abs(f) >= 1e8 ? std::nan("") : f;
  }
  return g;
}

void write_synthesis_report(std::ostream& out, const SynthesisReport& r,
                            const std::string& format) {
  if (format == "json") {
    write_json(out, r);
  } else if (format == "csv") {
    write_csv(out, r);
  } else if (format == "text") {
    out << detail::render_text(synthesis_document(r, false));
  } else if (format == "markdown") {
    out << detail::render_markdown(synthesis_document(r, false));
  } else if (format == "html") {
    out << detail::render_html(synthesis_document(r, true),
                               [&](const Block&) { return synthesis_plots_html(r); });
  } else {
    throw InputError("synthesis report format: must be text, json, csv, markdown or html, got \"" +
                     format + "\"");
  }
}

}  // namespace terramech
