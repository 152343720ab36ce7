#include <algorithm>
#include <functional>
#include <sstream>

#include "report/report_document.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

using detail::Block;
using io::escape_html;

std::string plots_html(const Report& r) {
  // A report asked on several slopes draws DP/W against slip at each (up to six), labelled.
  const bool several = r.soils.size() == 1 && !r.soils.front().drawbar_pull_vs_slip_at.empty();
  const double first_slope = r.cases.empty() ? 0.0 : r.cases.front().slope;
  io::PlotSpec vs_slip{several ? "Drawbar pull to weight against slip, at each slope"
                               : "Drawbar pull to weight against slip, at " +
                                     format_number(first_slope * units::kDegreesPerRadian) + " deg",
                       "slip [-]",
                       "drawbar pull / weight [-]",
                       {}};
  io::PlotSpec vs_slope{"Drawbar pull to weight at the slip limit against slope",
                        "slope [deg]",
                        "drawbar pull / weight [-]",
                        {}};
  io::PlotSpec power{"Operating-point electrical power (slip up to the slip limit)",
                     "slope [deg]",
                     "electrical power [W]",
                     {}};
  io::PlotSpec torque{"Torque per driven wheel at the operating point (the largest)",
                      "slope [deg]",
                      "torque [N m]",
                      {}};
  std::vector<io::PlotSeries> limits;
  std::string beyond;  // maximum slopes beyond the plotted range
  for (std::size_t k = 0; k < r.soils.size(); ++k) {
    const auto& s = r.soils[k];
    vs_slip.series.push_back(
        {several
             ? s.soil.id + " at " + format_number(first_slope * units::kDegreesPerRadian) + " deg"
             : s.soil.id,
         s.drawbar_pull_vs_slip});
    vs_slope.series.push_back({s.soil.id, s.drawbar_pull_vs_slope});
    power.series.push_back({s.soil.id, s.power_vs_slope});
    torque.series.push_back({s.soil.id, s.torque_vs_slope});
    if (r.uncertainty && r.uncertainty->soils[k].curves) {
      // The P5 to P95 band of each curve, shaded.
      const CurveBands& b = *r.uncertainty->soils[k].curves;
      vs_slip.series.back().band_low = b.drawbar_pull_vs_slip_low;
      vs_slip.series.back().band_high = b.drawbar_pull_vs_slip_high;
      vs_slope.series.back().band_low = b.drawbar_pull_vs_slope_low;
      vs_slope.series.back().band_high = b.drawbar_pull_vs_slope_high;
      power.series.back().band_low = b.power_vs_slope_low;
      power.series.back().band_high = b.power_vs_slope_high;
    }
    if (several) {
      for (const auto& [slope, curve] : s.drawbar_pull_vs_slip_at)
        vs_slip.series.push_back(
            {s.soil.id + " at " + format_number(slope * units::kDegreesPerRadian) + " deg", curve});
    }
    // The maximum climbable slope, marked where it lies in the plotted range.
    const double top = s.drawbar_pull_vs_slope.empty() ? 0.0 : s.drawbar_pull_vs_slope.back().x;
    const double max_deg = s.max_slope.slope * units::kDegreesPerRadian;
    if (s.max_slope.level_ok && max_deg <= top) {
      double lo = 0.0, hi = 0.0;
      for (const auto& p : s.drawbar_pull_vs_slope) {
        lo = std::min(lo, p.y);
        hi = std::max(hi, p.y);
      }
      limits.push_back({"maximum slope on " + s.soil.id + ": " + format_number(max_deg, 3) + " deg",
                        {{max_deg, lo, true}, {max_deg, hi, true}}});
    } else if (s.max_slope.level_ok) {
      beyond += (beyond.empty() ? "" : ", ") + s.soil.id + " " + format_number(max_deg, 3) + " deg";
    }
  }
  for (auto& l : limits)
    vs_slope.series.push_back(std::move(l));
  if (!beyond.empty()) vs_slope.title += " (maximum slope beyond the range: " + beyond + ")";
  if (r.uncertainty) {
    for (auto* spec : {&vs_slip, &vs_slope, &power})
      spec->title += " (shaded: P5 to P95)";
  }
  return "<div class=\"plots\">\n" + io::svg_plot(vs_slip) + io::svg_plot(vs_slope) +
         io::svg_plot(torque) + io::svg_plot(power) + "</div>\n";
}

}  // namespace

namespace detail {

std::string render_html(const Document& doc,
                        const std::function<std::string(const Block&)>& plots) {
  std::ostringstream o;
  o << io::html_page_start(doc.front().text);
  // The warnings go under the first heading, where they are read (issue 32), not at the end.
  // Each keeps the heading of its section (a soil's), since it no longer stands there; a line
  // that every soil's section gives (the vehicle's) is written once, before the sections' own.
  // The soils' sections are the level-2 headings "On SOIL: ..." (report_document.cpp).
  const auto is_warning = [](const Block& b) {
    return b.kind == Block::Kind::paragraph && b.text.rfind("Warning", 0) == 0;
  };
  struct Group {
    std::string heading;
    std::vector<std::string> lines;
  };
  std::vector<Group> groups;
  std::string heading;
  const auto soil_section = [](const std::string& h) { return h.rfind("On ", 0) == 0; };
  std::size_t soil_sections = 0;
  for (const Block& b : doc) {
    if (b.kind == Block::Kind::heading) {
      heading = b.text;
      if (soil_section(b.text)) ++soil_sections;
    }
    if (!is_warning(b)) continue;
    if (groups.empty() || groups.back().heading != heading) groups.push_back({heading, {}});
    std::size_t from = 0;
    for (std::size_t at = b.text.find('\n'); from <= b.text.size(); at = b.text.find('\n', from)) {
      const std::size_t end = at == std::string::npos ? b.text.size() : at;
      if (end > from) groups.back().lines.push_back(b.text.substr(from, end - from));
      if (at == std::string::npos) break;
      from = at + 1;
    }
  }
  std::vector<std::string> common;
  const auto soil_groups = static_cast<std::size_t>(std::count_if(
      groups.begin(), groups.end(), [&](const Group& g) { return soil_section(g.heading); }));
  if (soil_sections > 1 && soil_groups == soil_sections) {
    const auto first = std::find_if(groups.begin(), groups.end(),
                                    [&](const Group& g) { return soil_section(g.heading); });
    for (const std::string& line : first->lines) {
      const bool everywhere = std::all_of(groups.begin(), groups.end(), [&](const Group& g) {
        return !soil_section(g.heading) ||
               std::find(g.lines.begin(), g.lines.end(), line) != g.lines.end();
      });
      if (everywhere && std::find(common.begin(), common.end(), line) == common.end())
        common.push_back(line);
    }
  }
  bool warned = false;
  for (const Block& b : doc) {
    if (!warned && b.kind != Block::Kind::heading) {
      for (const std::string& line : common)
        o << "<p class=\"warning\">" << escape_html(line) << "</p>\n";
      for (const Group& g : groups) {
        std::string text;
        for (const std::string& line : g.lines) {
          if (std::find(common.begin(), common.end(), line) != common.end()) continue;
          text += (text.empty() ? "" : "<br>") + escape_html(line);
        }
        if (text.empty()) continue;
        o << "<p class=\"warning\">"
          << (groups.size() > 1 ? "<b>" + escape_html(g.heading) + "</b><br>" : std::string())
          << text << "</p>\n";
      }
      warned = true;
    }
    if (is_warning(b)) continue;
    switch (b.kind) {
      case Block::Kind::heading:
        o << "<h" << b.level << ">" << escape_html(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::paragraph: {
        const bool warning = b.text.rfind("Warning", 0) == 0;
        std::string text = escape_html(b.text);
        for (auto at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 5)) {
          text.replace(at, 1, "<br>");
        }
        o << "<p" << (warning ? " class=\"warning\"" : "") << ">" << text << "</p>\n";
        break;
      }
      case Block::Kind::plots:
        o << plots(b);
        break;
      case Block::Kind::table: {
        const auto& t = b.table;
        o << "<table>\n<caption>" << escape_html(t.caption) << "</caption>\n<tr>";
        for (const auto& h : t.header)
          o << "<th>" << escape_html(h) << "</th>";
        o << "</tr>\n";
        for (const auto& row : t.rows) {
          o << "<tr>";
          for (std::size_t c = 0; c < row.size(); ++c) {
            o << (t.numeric[c] ? "<td class=\"num\">" : "<td>") << escape_html(row[c]) << "</td>";
          }
          o << "</tr>\n";
        }
        o << "</table>\n";
        break;
      }
    }
  }
  o << io::html_page_end();
  return o.str();
}

}  // namespace detail

std::string report_html(const Report& report) {
  return detail::render_html(detail::report_document(report, true),
                             [&](const Block&) { return plots_html(report); });
}

}  // namespace terramech
