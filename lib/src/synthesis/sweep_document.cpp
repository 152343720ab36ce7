#include "terramech/synthesis/sweep_document.hpp"

#include <algorithm>
#include <sstream>

#include "terramech/io/format.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/synthesis/design_metrics.hpp"

namespace terramech {
namespace {

// As the study states it: angles in degrees.
std::string metric_with_unit(double value, const std::string& name) {
  const Metric& m = terramech::metric(name);
  const std::string unit(display_unit(m));
  return format_number(to_display(m, value), 5) + (unit == "-" ? "" : " " + unit);
}

// Evaluations per second of wall-clock time; 0 when no time was measured.
double rate(const SweepResult& r) {
  return r.seconds > 0.0 ? static_cast<double>(r.evaluations) / r.seconds : 0.0;
}

}  // namespace

json::Value sweep_json(const Study& study, const SweepResult& r) {
  auto out = json::object(13);
  out.emplace_back("study", study.id);
  out.emplace_back("evaluation", evaluation_json(study.vehicle, study.options));
  json::Array jaxes;
  for (const auto& a : r.axes) {
    auto e = json::object(4);
    e.emplace_back("field", a.field);
    e.emplace_back("from", a.from);
    e.emplace_back("to", a.to);
    e.emplace_back("count", a.count);
    jaxes.emplace_back(std::move(e));
  }
  out.emplace_back("axes", std::move(jaxes));
  out.emplace_back("designs", r.designs);
  out.emplace_back("evaluations", r.evaluations);
  out.emplace_back("closed_form", r.closed_form);
  out.emplace_back("threads", r.threads);
  out.emplace_back("seconds", r.seconds);
  out.emplace_back("evaluations_per_second", rate(r));
  out.emplace_back("feasible", r.feasible);
  auto failing = json::object(r.failing.size());
  for (std::size_t j = 0; j < r.failing.size(); ++j)
    failing.emplace_back(study.constraints[j].metric, r.failing[j]);
  out.emplace_back("failing", std::move(failing));
  if (r.has_best) {
    auto best = json::object(3);
    best.emplace_back("objective", r.best_objective);
    auto design = json::object(r.best_design.size());
    for (const auto& [k, v] : r.best_design)
      design.emplace_back(k, v);
    best.emplace_back("design", std::move(design));
    auto values = json::object(r.best_constraint_values.size());
    for (std::size_t j = 0; j < r.best_constraint_values.size(); ++j)
      values.emplace_back(study.constraints[j].metric, r.best_constraint_values[j]);
    best.emplace_back("constraints", std::move(values));
    out.emplace_back("best", std::move(best));
  } else {
    out.emplace_back("best", json::Value());
  }
  return json::Value(std::move(out));
}

std::string sweep_text(const Study& study, const SweepResult& r) {
  std::ostringstream t;
  t << "terramech synth: sweep of study " << study.id << " (" << study.vehicle.id << ", "
    << study.soils.size() << " soil(s), " << study.slopes.size() << " slope(s))\n";
  for (const auto& a : r.axes) {
    t << "  " << a.field << " from " << format_number(a.from, 5) << " to " << format_number(a.to, 5)
      << ", " << a.count << " values\n";
  }
  t << "  " << r.designs << " designs, " << r.evaluations << " vehicle evaluations in "
    << format_number(r.seconds, 3) << " s on " << r.threads
    << " thread(s): " << format_number(rate(r) / 1e6, 3) << " million evaluations/s"
    << (r.closed_form ? " (closed form)" : " (with operating points: some metric needs the slips)")
    << "\n  feasible   " << r.feasible << " ("
    << format_number(100.0 * static_cast<double>(r.feasible) / static_cast<double>(r.designs), 3)
    << " %)\n";
  if (r.has_best) {
    t << "  best       " << (study.objective.minimize ? "minimum " : "maximum ")
      << study.objective.metric << " = "
      << metric_with_unit(r.best_objective, study.objective.metric) << " at";
    for (const auto& [k, v] : r.best_design)
      t << " " << k << " = " << format_number(v, 6);
    t << "\n";
  } else {
    t << "  best       no design of the grid meets every requirement\n";
  }
  t << "  requirement (worst over soils and slopes)   designs failing it\n";
  for (std::size_t j = 0; j < r.failing.size(); ++j) {
    const auto& c = study.constraints[j];
    std::string label =
        c.metric + (c.is_max ? " <= " : " >= ") + metric_with_unit(c.limit, c.metric);
    label.resize(std::max<std::size_t>(label.size(), 44), ' ');
    t << "    " << label << r.failing[j] << "\n";
  }
  return t.str();
}

}  // namespace terramech
