#include "terramech/validation/fit_document.hpp"

#include <algorithm>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "terramech/io/format.hpp"
#include "terramech/soil/soil_parameters.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech {
namespace {

// The SI unit of `kind` after a space, as describe() names it; nothing for a pure number.
std::string unit_of(QuantityKind kind) {
  const std::string d = describe(kind);
  const std::string unit = d.substr(d.rfind('[') + 1, d.size() - d.rfind('[') - 2);
  return unit == "-" ? "" : " " + unit;
}

// A value for the text output: angles in degrees, everything else SI.
std::string shown_value(const std::string& key, double v) {
  const QuantityKind kind = find_soil_parameter(key)->kind;
  if (kind == QuantityKind::angle) return format_number(v * 180.0 / std::numbers::pi) + " deg";
  return format_number(v) + unit_of(kind);
}

json::Value rmse_json(const ModelComparison& c) {
  json::Object o;
  for (std::size_t q = 0; q < 3; ++q) {
    if (error_stats(c, q).n > 0)
      o.emplace_back(std::string(kFitQuantities[q]), error_stats(c, q).rmse);
  }
  return o;
}

}  // namespace

json::Value fit_json(const FitRun& r) {
  const SoilFit& f = r.fit;
  json::Object params;
  for (const auto& p : f.parameters) {
    params.emplace_back(
        p.key, json::Object{{"value", p.value},
                            {"standard_error", p.standard_error ? json::Value(*p.standard_error)
                                                                : json::Value(nullptr)},
                            {"start", p.start},
                            {"lower", p.lower},
                            {"upper", p.upper},
                            {"at_bound", p.at_bound}});
  }
  json::Value correlation = nullptr;
  if (!f.correlation.empty()) {
    json::Array rows;
    for (const auto& row : f.correlation) {
      json::Array a;
      for (const double v : row)
        a.emplace_back(v);
      rows.emplace_back(std::move(a));
    }
    correlation = std::move(rows);
  }
  json::Object errors;
  for (std::size_t q = 0; q < 3; ++q) {
    if (error_stats(r.before, q).n == 0) continue;
    errors.emplace_back(std::string(kFitQuantities[q]),
                        json::Object{{"value", f.errors[q]}, {"given", f.errors_given[q]}});
  }
  json::Array warnings;
  for (const auto& w : f.warnings)
    warnings.emplace_back(w);
  return json::Object{
      {"model", wheel_model_name(r.model)},
      {"soil", r.start.id},
      {"data", r.tests.origin},
      {"parameters", std::move(params)},
      {"correlation", std::move(correlation)},
      {"rmse_before", rmse_json(r.before)},
      {"rmse_after", rmse_json(r.after)},
      {"identifiable", f.identifiable},
      {"warnings", std::move(warnings)},
      {"measurement_errors", std::move(errors)},
      {"residuals", f.residuals},
      {"chi_square", f.chi_square},
      {"residual_variance", f.residual_variance},
      {"reduced_chi_square", f.residual_variance},
      {"error_method", fit_error_method_name(f.error_method)},
      {"errors_from", f.errors_from_measurement ? "measurement" : "residuals"},
      {"misfit_probability",
       f.misfit_probability ? json::Value(*f.misfit_probability) : json::Value(nullptr)},
      {"resamples", f.resamples},
      {"starts", f.starts},
      {"starts_at_optimum", f.starts_at_optimum},
      {"evaluations", f.evaluations},
      {"output", r.written.empty() ? json::Value(nullptr) : json::Value(r.written)}};
}

std::string fit_text(const FitRun& r) {
  const SoilFit& f = r.fit;
  std::ostringstream o;
  o << "terramech fit: " << f.parameters.size() << " parameters of " << r.start.id << " ("
    << wheel_model_name(r.model) << ") to " << r.tests.points.size() << " points of "
    << r.tests.origin << "\n";
  o << "  measurement errors:";
  for (std::size_t q = 0; q < 3; ++q) {
    if (error_stats(r.before, q).n == 0) continue;
    o << " " << kFitQuantities[q] << " " << format_number(f.errors[q]) << " "
      << kFitQuantityUnits[q] << (f.errors_given[q] ? " (given)" : " (spread of the data)") << ";";
  }
  o << "\n  " << f.residuals << " measured values, chi-square " << format_number(f.chi_square)
    << ", reduced chi-square s^2 " << format_number(f.residual_variance) << "; "
    << f.starts_at_optimum << " of " << f.starts << " starts at the optimum, " << f.evaluations
    << " evaluations of the file\n";
  o << "  standard errors: " << fit_error_method_name(f.error_method);
  if (f.error_method == FitErrorMethod::jackknife) {
    o << " (" << f.resamples << " refits, each without one tested slip)";
  } else if (f.error_method == FitErrorMethod::bootstrap) {
    o << " (" << f.resamples << " refits of the tests resampled with replacement)";
  } else if (f.errors_from_measurement) {
    o << ", (J^T J)^-1 in the given measurement errors";
  } else {
    o << ", s^2 (J^T J)^-1: scaled by the residuals (no measurement error given for every "
         "quantity)";
  }
  if (f.misfit_probability) {
    o << "; P(chi^2 >= " << format_number(f.chi_square, 4)
      << ") = " << format_number(*f.misfit_probability, 3);
  }
  o << "\n\n";
  std::size_t w = 3;
  for (const auto& p : f.parameters)
    w = std::max(w, p.key.size());
  o << "Parameters\n";
  o << fmt::format("  {:<{}}  {:>22}  {:>22}  {:>22}\n", "key", w, "start", "fitted",
                   "standard error");
  for (const auto& p : f.parameters) {
    const std::string se =
        p.standard_error ? shown_value(p.key, *p.standard_error) : std::string("not identifiable");
    o << fmt::format("  {:<{}}  {:>22}  {:>22}  {:>22}{}\n", p.key, w, shown_value(p.key, p.start),
                     shown_value(p.key, p.value), se, p.at_bound ? "  (at a bound)" : "");
  }
  if (!f.correlation.empty() && f.parameters.size() > 1) {
    o << "\nCorrelations\n";
    for (std::size_t i = 0; i < f.parameters.size(); ++i) {
      o << fmt::format("  {:<{}}", f.parameters[i].key, w);
      for (const double c : f.correlation[i])
        o << fmt::format(" {:7.3f}", c);
      o << "\n";
    }
  }
  o << "\nRoot mean square error, predicted minus measured\n"
    << "  quantity      unit     n      before       after\n";
  for (std::size_t q = 0; q < 3; ++q) {
    const auto& b = error_stats(r.before, q);
    const auto& a = error_stats(r.after, q);
    if (b.n == 0 && a.n == 0) continue;
    o << fmt::format("  {:<13} {:<5} {:4} {:>11} {:>11}\n", kFitQuantities[q], kFitQuantityUnits[q],
                     a.n, format_number(b.rmse), format_number(a.rmse));
  }
  o << "\nidentifiable: " << (f.identifiable ? "yes" : "no") << "\n";
  for (const auto& warning : f.warnings)
    o << "Warning: " << warning << "\n";
  if (!r.written.empty()) o << "wrote " << r.written << "\n";
  return o.str();
}

}  // namespace terramech
