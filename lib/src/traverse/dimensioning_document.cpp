#include "terramech/traverse/dimensioning_document.hpp"

#include <sstream>

#include <fmt/format.h>

#include "terramech/io/format.hpp"
#include "terramech/performance/evaluation_document.hpp"

namespace terramech {
namespace {

const auto& kFigures = kDimensioningFigures;

std::array<double, 5> figure_array(const CaseFigures& c) {
  return {c.max_torque, c.mean_torque, c.mean_power, c.specific_energy, c.slip};
}

}  // namespace

json::Value dimension_json(const Dimensioning& d, const Vehicle& v, const Soil& s,
                           const PerformanceOptions& p) {
  json::Array cases;
  for (const CaseFigures& c : d.cases) {
    json::Object o{{"name", c.test.name},
                   {"status", std::string(drive_status_name(c.status))},
                   {"reason", c.reason}};
    const auto x = figure_array(c);
    for (std::size_t k = 0; k < 5; ++k)
      o.emplace_back(kFigures[k], x[k]);
    cases.emplace_back(std::move(o));
  }
  json::Object worst, design, factors;
  const auto f = factor_array(d.factors);
  for (std::size_t k = 0; k < 5; ++k) {
    worst.emplace_back(kFigures[k], json::Object{{"value", d.worst[k]},
                                                 {"case", d.cases[d.worst_case[k]].test.name}});
    design.emplace_back(kFigures[k], d.design[k]);
    factors.emplace_back(kFigures[k], f[k]);
  }
  factors.emplace_back("margin", d.factors.margin);
  return json::Object{{"vehicle", v.id},
                      {"soil", s.id},
                      {"model", wheel_model_name(p.model)},
                      {"evaluation", evaluation_json(v, p)},
                      {"all_arrived", d.all_arrived},
                      {"cases", std::move(cases)},
                      {"worst", std::move(worst)},
                      {"factors", std::move(factors)},
                      {"design", std::move(design)}};
}

std::string dimension_text(const Dimensioning& d, const Vehicle& v, const Soil& s,
                           const PerformanceOptions& p) {
  const WheelModel model = p.model;
  std::ostringstream t;
  t << "terramech dimension: " << v.id << " on " << s.id << " (" << wheel_model_name(model)
    << " wheels)\n  evaluation: " << evaluation_line(v, p) << "\n\n";
  t << fmt::format("  {:<16} {:<13} {:>10} {:>10} {:>9} {:>11} {:>7}\n", "case", "status", "T_max",
                   "T_avg", "P_avg", "E_spec", "slip");
  t << fmt::format("  {:<16} {:<13} {:>10} {:>10} {:>9} {:>11} {:>7}\n", "", "", "[N m]", "[N m]",
                   "[W]", "[J/m]", "[-]");
  for (const CaseFigures& c : d.cases) {
    t << fmt::format("  {:<16} {:<13} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n", c.test.name,
                     drive_status_name(c.status), c.max_torque, c.mean_torque, c.mean_power,
                     c.specific_energy, c.slip);
  }
  t << fmt::format("  {:<30} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n", "worst case",
                   d.worst[0], d.worst[1], d.worst[2], d.worst[3], d.worst[4]);
  const auto f = factor_array(d.factors);
  t << fmt::format("  {:<30} {:9.0f}% {:9.0f}% {:8.0f}% {:10.0f}% {:6.0f}%\n", "uncertainty factor",
                   100 * f[0], 100 * f[1], 100 * f[2], 100 * f[3], 100 * f[4]);
  t << fmt::format("  {:<30} {:10.4g} {:10.4g} {:9.4g} {:11.4g} {:7.3f}\n",
                   "design (+ factor + " + format_number(100 * d.factors.margin, 3) + " % margin)",
                   d.design[0], d.design[1], d.design[2], d.design[3], d.design[4]);
  for (const CaseFigures& c : d.cases) {
    if (c.status != DriveStatus::arrived) {
      t << "  warning: " << c.test.name << " not completed (" << drive_status_name(c.status) << ": "
        << c.reason << "); the design does not cover it\n";
    }
  }
  for (std::size_t k = 0; k < 5; ++k) {
    t << (k == 0 ? "\n  worst cases: " : ", ") << kFigures[k] << " "
      << d.cases[d.worst_case[k]].test.name;
  }
  t << "\n";
  return t.str();
}

}  // namespace terramech
