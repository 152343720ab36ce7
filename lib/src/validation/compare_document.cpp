#include "terramech/validation/compare_document.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/validation/fit.hpp"

namespace terramech {
namespace {

json::Value stats_json(const ErrorStats& s) {
  if (s.n == 0) return nullptr;
  return json::Object{
      {"n", s.n}, {"bias", s.bias}, {"rmse", s.rmse}, {"max_abs_error", s.max_abs_error}};
}

// A CSV cell: the shortest decimal that reads back exactly (README, "Formats"); empty for none.
std::string optional_cell(std::optional<double> v) {
  return v ? round_trip_number(*v) : "";
}

std::string stats_table(const std::vector<ModelComparison>& cs) {
  std::ostringstream o;
  o << "  model       quantity      unit     n        bias        rmse   max |error|\n";
  for (const auto& c : cs) {
    for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
      const auto& s = error_stats(c, q);
      if (s.n == 0) continue;
      o << fmt::format("  {:<11} {:<13} {:<5} {:4} {:>11} {:>11} {:>13}\n",
                       wheel_model_name(c.model), kFitQuantities[q], kFitQuantityUnits[q], s.n,
                       format_number(s.bias), format_number(s.rmse),
                       format_number(s.max_abs_error));
    }
  }
  return o.str();
}

}  // namespace

json::Value compare_json(const Soil& soil, const WheelTests& t,
                         const std::vector<ModelComparison>& cs) {
  json::Array models;
  for (const auto& c : cs) {
    models.emplace_back(json::Object{{"model", wheel_model_name(c.model)},
                                     {"drawbar_pull", stats_json(c.drawbar_pull)},
                                     {"torque", stats_json(c.torque)},
                                     {"sinkage", stats_json(c.sinkage)},
                                     {"immobilised_points", c.immobilised}});
  }
  json::Array points;
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    json::Object m;
    for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
      const auto v = measured_quantity(p, q);
      m.emplace_back(kFitQuantities[q], v ? json::Value(*v) : nullptr);
    }
    json::Object pred;
    for (const auto& c : cs) {
      const auto& w = c.predictions[k];
      json::Object one;
      for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
        one.emplace_back(kFitQuantities[q], w.immobilised ? json::Value(nullptr)
                                                          : json::Value(predicted_quantity(w, q)));
      }
      one.emplace_back("valid", w.valid);
      json::Array said;
      for (const std::string& text : w.warnings)
        said.emplace_back(text);
      one.emplace_back("warnings", std::move(said));
      pred.emplace_back(wheel_model_name(c.model), std::move(one));
    }
    points.emplace_back(json::Object{{"line", p.line},
                                     {"diameter", p.diameter},
                                     {"width", p.width},
                                     {"load", p.load},
                                     {"slip", p.slip},
                                     {"grouser_count", p.grouser_count},
                                     {"grouser_height", p.grouser_height},
                                     {"gravity", p.gravity},
                                     {"pass", p.pass},
                                     {"measured", std::move(m)},
                                     {"predicted", std::move(pred)}});
  }
  json::Array source;
  for (const auto& c : t.comments)
    source.emplace_back(c);
  return json::Object{{"soil", soil.id},
                      {"data", t.origin},
                      {"source", std::move(source)},
                      {"models", std::move(models)},
                      {"points", std::move(points)}};
}

std::string compare_csv(const Soil& soil, const WheelTests& t,
                        const std::vector<ModelComparison>& cs) {
  std::ostringstream o;
  o << "# terramech compare: soil " << soil.id << ", data " << t.origin << "\n";
  for (const auto& c : t.comments)
    o << "# " << c << "\n";
  // SI units in the header, one spelling per unit (README, "Formats"): `name_unit`.
  o << "line,diameter_m,width_m,load_N,slip,measured_drawbar_pull_N,measured_torque_N_m,"
       "measured_sinkage_m";
  for (const auto& c : cs) {
    std::string m = wheel_model_name(c.model);
    std::replace(m.begin(), m.end(), '-', '_');
    o << "," << m << "_drawbar_pull_N," << m << "_torque_N_m," << m << "_sinkage_m";
  }
  o << "\n";
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    o << p.line << "," << round_trip_number(p.diameter) << "," << round_trip_number(p.width) << ","
      << round_trip_number(p.load) << "," << round_trip_number(p.slip);
    for (std::size_t q = 0; q < kFitQuantities.size(); ++q)
      o << "," << optional_cell(measured_quantity(p, q));
    for (const auto& c : cs) {
      const auto& w = c.predictions[k];
      for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
        o << "," << (w.immobilised ? "" : round_trip_number(predicted_quantity(w, q)));
      }
    }
    o << "\n";
  }
  return o.str();
}

std::string compare_text(const Soil& soil, const WheelTests& t,
                         const std::vector<ModelComparison>& cs) {
  std::ostringstream o;
  o << "terramech compare: " << t.points.size() << " measured points of " << t.origin << " on "
    << soil.id << " (" << soil.name << ")\n";
  for (const auto& c : t.comments)
    o << "  # " << c << "\n";
  o << "\nErrors, predicted minus measured\n" << stats_table(cs);
  o << "\nPoints\n  line  slip [-]  load [N]   quantity      measured";
  for (const auto& c : cs)
    o << "  " << wheel_model_name(c.model);
  o << "\n";
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
      const auto m = measured_quantity(p, q);
      if (!m) continue;
      o << fmt::format("  {:4} {:>9} {:>9}   {:<13} {:>8}", p.line, format_number(p.slip),
                       format_number(p.load), kFitQuantities[q], format_number(*m));
      for (const auto& c : cs) {
        const auto& w = c.predictions[k];
        o << "  "
          << (w.immobilised ? std::string("immobilised") : format_number(predicted_quantity(w, q)));
      }
      o << "\n";
    }
  }
  for (const auto& c : cs) {
    if (c.immobilised > 0) {
      o << "Warning: " << wheel_model_name(c.model) << " is immobilised at " << c.immobilised
        << " points, left out of its statistics\n";
    }
    // Each of terramech wheel's warnings once per model, with the lines it applies to.
    std::vector<std::pair<std::string, std::vector<int>>> said;
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      for (const std::string& text : c.predictions[k].warnings) {
        auto it =
            std::find_if(said.begin(), said.end(), [&](const auto& s) { return s.first == text; });
        if (it == said.end()) it = said.insert(said.end(), {text, {}});
        it->second.push_back(t.points[k].line);
      }
    }
    for (const auto& [text, lines] : said) {
      o << "Warning: " << wheel_model_name(c.model) << ", line";
      o << (lines.size() > 1 ? "s " : " ");
      for (std::size_t j = 0; j < lines.size(); ++j)
        o << (j ? ", " : "") << lines[j];
      o << ": " << text << "\n";
    }
  }
  return o.str();
}

std::string compare_html(const Soil& soil, const WheelTests& t,
                         const std::vector<ModelComparison>& cs, BulldozingOnset bulldozing) {
  std::ostringstream o;
  const std::string title = "terramech compare: " + t.origin + " on " + soil.id;
  o << io::html_page_start(title) << "<h1>" << io::escape_html(title) << "</h1>\n<pre>"
    << io::escape_html(stats_table(cs)) << "</pre>\n";
  std::map<std::tuple<double, double, double, int, double, double, int>, std::vector<std::size_t>>
      groups;
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    groups[{p.diameter, p.width, p.load, p.grouser_count, p.grouser_height, p.gravity, p.pass}]
        .push_back(k);
  }
  for (const auto& [key, indices] : groups) {
    const auto& first = t.points[indices.front()];
    double lo = 0.0;
    for (const auto k : indices)
      lo = std::min(lo, t.points[k].slip);
    for (std::size_t q = 0; q < kFitQuantities.size(); ++q) {
      io::PlotSpec spec;
      spec.title = std::string(kFitQuantities[q]) + ": D " + format_number(first.diameter) +
                   " m, b " + format_number(first.width) + " m, load " + format_number(first.load) +
                   " N";
      spec.x_label = "slip [-]";
      spec.y_label = fmt::format("{} [{}]", kFitQuantities[q], kFitQuantityUnits[q]);
      io::PlotSeries meas{"measured", {}, true};
      for (const auto k : indices) {
        if (const auto m = measured_quantity(t.points[k], q))
          meas.points.push_back({t.points[k].slip, *m});
      }
      if (meas.points.empty()) continue;
      spec.series.push_back(meas);
      for (const auto& c : cs) {
        io::PlotSeries line{wheel_model_name(c.model), {}, false};
        const double start = c.model == WheelModel::bekker ? std::max(0.0, lo) : lo;
        for (int s = 0; s <= 50; ++s) {
          WheelTestPoint p = first;
          p.slip = start + (1.0 - start) * s / 50.0;
          const auto w = predict_wheel(soil, c.model, bulldozing, p);
          line.points.push_back({p.slip, predicted_quantity(w, q), !w.immobilised});
        }
        spec.series.push_back(line);
      }
      o << io::svg_plot(spec);
    }
  }
  o << io::html_page_end();
  return o.str();
}

}  // namespace terramech
