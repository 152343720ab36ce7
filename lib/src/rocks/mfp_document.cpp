#include "terramech/rocks/mfp_document.hpp"

#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"

namespace terramech {
namespace {

json::Value law_json(const RockDistribution& law) {
  auto o = json::object();
  if (law.law == RockDistribution::Law::power_table) {
    o.emplace_back("law", "power_table");
    json::Array knots;
    for (const auto& [d, n] : law.table) {
      knots.push_back(json::Object{{"diameter", d}, {"rocks_per_m2", n}});
    }
    o.emplace_back("knots", std::move(knots));
    return json::Value(std::move(o));
  }
  const bool number = law.law == RockDistribution::Law::number;
  o.emplace_back("law", number ? "number" : "area");
  o.emplace_back(number ? "L" : "K", law.coefficient);
  o.emplace_back(number ? "s" : "q", law.exponent);
  return json::Value(std::move(o));
}

const char* mode_name(MfpMode mode) {
  return mode == MfpMode::seed ? "seed" : "physical";
}

}  // namespace

json::Value mfp_json(const MfpRun& r) {
  const RockSite& site = r.site;
  auto out = json::object(24);
  auto rocks = json::object();
  rocks.emplace_back("name", site.name);
  if (site.number_law) rocks.emplace_back("number_law", law_json(*site.number_law));
  if (site.area_law) rocks.emplace_back("area_law", law_json(*site.area_law));
  rocks.emplace_back("used", law_json(r.law));
  rocks.emplace_back("height_law",
                     json::Object{{"slope", site.heights.slope}, {"offset", site.heights.offset}});
  out.emplace_back("rocks", std::move(rocks));
  out.emplace_back("mode", mode_name(r.mode));
  out.emplace_back("diagonal", r.diagonal);
  out.emplace_back("length", r.length);
  out.emplace_back("min_diameter", r.min_diameter);
  out.emplace_back("rock_height", r.rock_height);
  out.emplace_back("mean_free_path", r.mfp.mean_free_path);
  out.emplace_back("mean_free_path_in_lengths", r.mfp.mean_free_path / r.length);
  out.emplace_back("poisson_mean_distance", r.mfp.poisson_mean_distance);
  out.emplace_back("hazards_at_start", r.mfp.hazards_at_start);
  if (r.table) {
    json::Array rows;
    for (const MfpTableRow& row : *r.table) {
      rows.push_back(json::Object{{"min_diameter", row.min_diameter},
                                  {"number_of_rocks", row.number_of_rocks},
                                  {"rock_height", row.rock_height},
                                  {"mean_free_path", row.mean_free_path}});
    }
    out.emplace_back("rows", std::move(rows));
  }
  if (r.scale_sweep) {
    const ScaleSweep& sweep = *r.scale_sweep;
    json::Array points;
    for (const auto& p : sweep.points) {
      points.push_back(json::Object{{"scale", p.scale},
                                    {"diagonal", p.diagonal},
                                    {"min_diameter", p.min_diameter},
                                    {"mean_free_path", p.mean_free_path},
                                    {"mean_free_path_in_lengths", p.in_lengths}});
    }
    out.emplace_back("scale_sweep", std::move(points));
    if (sweep.best) {
      out.emplace_back("best_scale", sweep.best->scale);
    } else {
      out.emplace_back("best_scale", nullptr);
    }
  }
  if (r.monte_carlo) {
    const MonteCarloResult& mc = *r.monte_carlo;
    out.emplace_back("monte_carlo_mean", mc.mean);
    out.emplace_back("monte_carlo_stderr", mc.stderr_);
    out.emplace_back("samples", mc.samples);
    out.emplace_back("monte_carlo_rocks", mc.rocks);
  }
  return json::Value(std::move(out));
}

namespace {

// The first lines of the text, and the CSV's context lines: what was computed, for what.
std::vector<std::string> mfp_heading(const MfpRun& r) {
  return {"terramech mfp: mean free path among rocks (" + r.site.name + ", " + mode_name(r.mode) +
              " density)",
          "vehicle diagonal " + format_number(r.diagonal) + " m, length " +
              format_number(r.length) + " m; negotiable rock height " +
              format_number(r.rock_height) +
              " m, so rocks of diameter >= " + format_number(r.min_diameter) + " m block it"};
}

}  // namespace

std::string mfp_text(const MfpRun& r) {
  const MeanFreePath& mfp = r.mfp;
  const std::vector<std::string> heading = mfp_heading(r);
  std::ostringstream text;
  text << heading[0] << "\n"
       << "  " << heading[1] << "\n"
       << "  mean free path   " << format_number(mfp.mean_free_path)
       << " m = " << format_number(mfp.mean_free_path / r.length) << " vehicle lengths (eq. 17)\n"
       << "  Poisson mean     " << format_number(mfp.poisson_mean_distance)
       << " m (exact mean distance to the first hazard; " << format_number(mfp.hazards_at_start)
       << " hazards expected in contact at the start)\n";
  if (mfp.hazards_at_start >= 1.0) {
    text << "  warning: one or more hazards are expected in the vehicle's footprint at the "
            "start; the terrain is not traversable for it\n";
  }
  if (r.table) {
    text << "\n  D0 [m]  rocks per " << format_number(r.area) << " m^2  height [m]  MFP [m]\n";
    for (const MfpTableRow& row : *r.table) {
      text << fmt::format("  {:6.3f} {:17.0f} {:11.5f} {:8.4f}\n", row.min_diameter,
                          row.number_of_rocks, row.rock_height, row.mean_free_path);
    }
  }
  if (r.scale_sweep) {
    const ScaleSweep& sweep = *r.scale_sweep;
    if (sweep.best) {
      text << "\n  MFP in vehicle lengths is largest at " << format_number(sweep.best->scale)
           << " times this vehicle (" << format_number(sweep.best->in_lengths)
           << " lengths, diagonal " << format_number(sweep.best->diagonal) << " m)\n";
    } else {
      const bool rising = sweep.points.back().in_lengths > sweep.points.front().in_lengths;
      text << "\n  MFP in vehicle lengths is monotonic over 0.1 to 10 times this vehicle ("
           << (rising ? "larger is better" : "smaller is better") << ")\n";
    }
  }
  if (r.monte_carlo) {
    const MonteCarloResult& mc = *r.monte_carlo;
    text << "\n  Monte Carlo      " << format_number(mc.mean) << " +- " << format_number(mc.stderr_)
         << " m over " << mc.samples << " traverses among " << mc.rocks << " rocks\n";
  }
  return text.str();
}

std::string mfp_csv(const MfpRun& r) {
  std::string csv = csv_context(mfp_heading(r));
  if (r.table) {
    csv += "min_diameter_m,number_of_rocks,rock_height_m,mean_free_path_m\n";
    for (const MfpTableRow& row : *r.table) {
      csv += round_trip_number(row.min_diameter) + "," + round_trip_number(row.number_of_rocks) +
             "," + round_trip_number(row.rock_height) + "," +
             round_trip_number(row.mean_free_path) + "\n";
    }
    return csv;
  }
  if (r.scale_sweep) {
    csv += "scale,diagonal_m,min_diameter_m,mean_free_path_m,mean_free_path_in_lengths\n";
    for (const auto& p : r.scale_sweep->points) {
      csv += round_trip_number(p.scale) + "," + round_trip_number(p.diagonal) + "," +
             round_trip_number(p.min_diameter) + "," + round_trip_number(p.mean_free_path) + "," +
             round_trip_number(p.in_lengths) + "\n";
    }
    return csv;
  }
  return csv +
         "min_diameter_m,rock_height_m,diagonal_m,mean_free_path_m,mean_free_path_in_lengths\n" +
         round_trip_number(r.min_diameter) + "," + round_trip_number(r.rock_height) + "," +
         round_trip_number(r.diagonal) + "," + round_trip_number(r.mfp.mean_free_path) + "," +
         round_trip_number(r.mfp.mean_free_path / r.length) + "\n";
}

}  // namespace terramech
