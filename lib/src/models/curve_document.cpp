#include "terramech/models/curve_document.hpp"

#include <sstream>

#include <fmt/format.h>

#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/svg_plot.hpp"

namespace terramech {

std::string curve_title(const WheelCurves& c) {
  return c.wheel + " wheel, D = " + format_number(c.diameter) +
         " m, b = " + format_number(c.width) + " m, on " + c.soil;
}

json::Value curve_json(const WheelCurves& c) {
  json::Array all;
  for (const WheelCurve& curve : c.curves) {
    json::Array points;
    for (const auto& r : curve.points) {
      auto p = json::object();
      p.emplace_back("slip", r.slip);
      p.emplace_back("drawbar_pull", r.valid ? json::Value(r.drawbar_pull) : nullptr);
      p.emplace_back("torque", r.valid ? json::Value(r.torque) : nullptr);
      p.emplace_back("sinkage", r.valid ? json::Value(r.sinkage) : nullptr);
      points.emplace_back(std::move(p));
    }
    auto e = json::object();
    e.emplace_back("load", curve.load);
    e.emplace_back("points", std::move(points));
    all.emplace_back(std::move(e));
  }
  auto top = json::object();
  top.emplace_back("model", c.model);
  top.emplace_back("soil", c.soil);
  top.emplace_back("diameter", c.diameter);
  top.emplace_back("width", c.width);
  top.emplace_back("curves", std::move(all));
  return json::Value(std::move(top));
}

std::string curve_csv(const WheelCurves& c) {
  std::ostringstream out;
  out << csv_context({"terramech curve: " + curve_title(c), "model: " + c.model});
  out << "load_N,slip,drawbar_pull_N,torque_N_m,sinkage_m\n";
  for (const WheelCurve& curve : c.curves) {
    for (const auto& r : curve.points) {
      out << round_trip_number(curve.load) << ',' << round_trip_number(r.slip);
      if (r.valid) {
        out << ',' << round_trip_number(r.drawbar_pull) << ',' << round_trip_number(r.torque) << ','
            << round_trip_number(r.sinkage) << '\n';
      } else {
        out << ",,,\n";
      }
    }
  }
  return out.str();
}

std::string curve_html(const WheelCurves& c) {
  io::PlotSpec dp{"Drawbar pull against slip", "slip [-]", "drawbar pull [N]", {}};
  io::PlotSpec torque{"Torque against slip", "slip [-]", "torque [N m]", {}};
  io::PlotSpec sinkage{"Sinkage against slip", "slip [-]", "sinkage [m]", {}};
  for (const WheelCurve& curve : c.curves) {
    io::PlotSeries a{"load " + format_number(curve.load) + " N", {}};
    io::PlotSeries t = a;
    io::PlotSeries z = a;
    for (const auto& r : curve.points) {
      a.points.push_back({r.slip, r.drawbar_pull, r.valid});
      t.points.push_back({r.slip, r.torque, r.valid});
      z.points.push_back({r.slip, r.sinkage, r.valid});
    }
    dp.series.push_back(a);
    torque.series.push_back(t);
    sinkage.series.push_back(z);
  }
  const std::string title = curve_title(c);
  std::ostringstream out;
  out << io::html_page_start(title) << "<h1>" << io::escape_html(title) << "</h1>\n"
      << io::svg_plot(dp) << io::svg_plot(torque) << io::svg_plot(sinkage) << io::html_page_end();
  return out.str();
}

std::string curve_text(const WheelCurves& c) {
  std::ostringstream out;
  out << "terramech curve: " << curve_title(c) << "\n";
  for (const WheelCurve& curve : c.curves) {
    out << "\nload " << format_number(curve.load)
        << " N\n  slip [-]  drawbar pull [N]  torque [N m]  "
        << "sinkage [m]\n";
    for (const auto& r : curve.points) {
      if (r.valid) {
        out << fmt::format("  {:8.3f} {:17.4g} {:13.4g} {:12.4g}\n", r.slip,
                           require_finite(r.drawbar_pull), require_finite(r.torque),
                           require_finite(r.sinkage));
      } else {
        out << fmt::format("  {:8.3f}  immobilised\n", r.slip);
      }
    }
  }
  return out.str();
}

}  // namespace terramech
