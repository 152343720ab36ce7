#include "terramech/app/mfp.hpp"

#include <charconv>

#include <chrono>
#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/rocks/rock_site.hpp"

namespace terramech::app {
namespace {

// The seed's Fig. 5 diameters [m].
const double kTableDiameters[] = {1,    0.8, 0.6,  0.55, 0.5,   0.4,  0.325, 0.3,  0.25,
                                  0.22, 0.2, 0.13, 0.1,  0.075, 0.05, 0.03,  0.015};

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

}  // namespace

Fields fields(MfpInputs& o) {
  return {
      {.name = "vehicle",
       .kind = FieldKind::path,
       .target = &o.vehicle,
       .help = "Vehicle id or path (gives the diagonal and negotiable rock height)",
       .excludes = {"diagonal"}},
      {.name = "vehicle_dir",
       .kind = FieldKind::path,
       .target = &o.vehicle_dir,
       .help = "Vehicle directory"},
      {.name = "diagonal",
       .kind = FieldKind::quantity,
       .target = &o.diagonal,
       .help = "Largest vehicle diagonal sqrt(l^2 + w^2) (bare: m)",
       .quantity = QuantityKind::length,
       .excludes = {"vehicle"}},
      {.name = "length",
       .kind = FieldKind::quantity,
       .target = &o.length,
       .help = "Vehicle length, for MFP in lengths (default: the diagonal)",
       .quantity = QuantityKind::length},
      {.name = "max_rock_height",
       .kind = FieldKind::quantity,
       .target = &o.max_rock_height,
       .help = "Largest negotiable rock height (bare: m)",
       .quantity = QuantityKind::length,
       .excludes = {"min_diameter"}},
      {.name = "min_diameter",
       .kind = FieldKind::quantity,
       .target = &o.min_diameter,
       .help = "Limiting rock diameter D0 (bare: m)",
       .quantity = QuantityKind::length,
       .excludes = {"max_rock_height"}},
      {.name = "rocks",
       .target = &o.rocks,
       .help = "vl1, vl2, lunar, golombek:k=0.1, number:L=..,s=.., area:K=..,q=..",
       .shown_default = "vl2"},
      {.name = "heights",
       .target = &o.heights,
       .help = "Rock height law: vl1 (0.365 D + 0.008) or vl2 (0.506 D + 0.008); default: the "
               "site's",
       .choices = {"vl1", "vl2"}},
      {.name = "mode",
       .target = &o.mode,
       .help = "physical (number density of the law) or seed (RMPET's rho = K exp(-q D))",
       .choices = {"physical", "seed"},
       .shown_default = "physical"},
      {.name = "friction",
       .kind = FieldKind::quantity,
       .target = &o.friction,
       .help = "Wheel-rock friction for step climbing",
       .shown_default = "0.7"},
      {.name = "table",
       .kind = FieldKind::flag,
       .target = &o.table,
       .help = "The seed's Fig. 5 layout for a list of diameters"},
      {.name = "area",
       .kind = FieldKind::quantity,
       .target = &o.area,
       .help = "Area for the number of rocks in the table (bare: m^2)",
       .quantity = QuantityKind::area,
       .shown_default = "25"},
      {.name = "scale_sweep",
       .kind = FieldKind::flag,
       .target = &o.scale_sweep,
       .help = "MFP in vehicle lengths against vehicle scale"},
      {.name = "monte_carlo",
       .kind = FieldKind::whole,
       .target = &o.monte_carlo,
       .help = "Check by Monte Carlo with N rocks"},
      {.name = "seed",
       .kind = FieldKind::whole,
       .target = &o.seed,
       .help = "Seed of the Monte Carlo generator",
       .shown_default = "1"},
  };
}

Document mfp(MfpInputs o, const std::string& format) {
  check(fields(o));
  const unsigned long long seed = whole_number_option("--seed", o.seed, 0, ~0ULL);
  long long monte_carlo = 0;
  if (!o.monte_carlo.empty()) {
    const char* end = o.monte_carlo.data() + o.monte_carlo.size();
    const auto [ptr, ec] = std::from_chars(o.monte_carlo.data(), end, monte_carlo);
    if (ec != std::errc{} || ptr != end || monte_carlo < 1000 || monte_carlo > 100'000'000) {
      throw InputError(spelled("monte_carlo") +
                       ": Monte Carlo rock count must be in [1000, 1e8] (a whole number), got \"" +
                       one_line(o.monte_carlo) + "\"");
    }
  }
  RockSite site = parse_rock_site(o.rocks);
  if (!o.heights.empty()) site.heights = viking_height_law(o.heights == "vl1" ? 1 : 2);
  const MfpMode mode = o.mode == "seed" ? MfpMode::seed : MfpMode::physical;
  const double mu = option_in_range("--friction", o.friction, QuantityKind::dimensionless, 0, 5);
  double diagonal = 0.0;
  double length = 0.0;
  std::optional<double> max_height;
  if (!o.vehicle.empty()) {
    const Vehicle v = find_vehicle(o.vehicle, o.vehicle_dir);
    const auto d = vehicle_diagonal(v);
    if (!d) {
      throw InputError(spelled("vehicle") + ": \"" + v.id +
                       "\" has no geometry.length and geometry.width; "
                       "give " +
                       spelled("diagonal") + " instead");
    }
    diagonal = *d;
    length = *v.geometry.length;
    max_height = max_negotiable_rock_height(v, mu);
  } else if (!o.diagonal.empty()) {
    diagonal = option_in_range("--diagonal", o.diagonal, QuantityKind::length, 0.0, 1000.0);
    length = diagonal;
  } else {
    throw InputError("give " + spelled("vehicle") + " V or " + spelled("diagonal") + " R");
  }
  if (!o.length.empty()) {
    length = option_in_range("--length", o.length, QuantityKind::length, 0.0, 1000.0);
  }
  double d0 = 0.0;
  if (!o.max_rock_height.empty()) {
    max_height =
        option_in_range("--max-rock-height", o.max_rock_height, QuantityKind::length, 0.0, 100.0);
  }
  if (!o.min_diameter.empty()) {
    d0 = option_in_range("--min-diameter", o.min_diameter, QuantityKind::length, 0.0, 100.0, true);
    max_height = site.heights.slope * d0 + site.heights.offset;
  } else if (max_height) {
    d0 = limiting_diameter(site.heights, *max_height);
  } else {
    throw InputError("give " + spelled("max_rock_height") + " H or " + spelled("min_diameter") +
                     " D0 (the vehicle file gives "
                     "neither wheels nor ground clearance)");
  }
  const double area = option_in_range("--area", o.area, QuantityKind::area, 0.0, 1e9);
  const RockDistribution& law = law_for(site, mode);
  const MeanFreePath mfp = mean_free_path(law, mode, diagonal, d0);
  const char* mode_name = mode == MfpMode::seed ? "seed" : "physical";

  auto out = json::object(24);
  auto rocks = json::object();
  rocks.emplace_back("name", site.name);
  if (site.number_law) rocks.emplace_back("number_law", law_json(*site.number_law));
  if (site.area_law) rocks.emplace_back("area_law", law_json(*site.area_law));
  rocks.emplace_back("used", law_json(law));
  rocks.emplace_back("height_law",
                     json::Object{{"slope", site.heights.slope}, {"offset", site.heights.offset}});
  out.emplace_back("rocks", std::move(rocks));
  out.emplace_back("mode", mode_name);
  out.emplace_back("diagonal", diagonal);
  out.emplace_back("length", length);
  out.emplace_back("min_diameter", d0);
  out.emplace_back("rock_height", *max_height);
  out.emplace_back("mean_free_path", mfp.mean_free_path);
  out.emplace_back("mean_free_path_in_lengths", mfp.mean_free_path / length);
  out.emplace_back("poisson_mean_distance", mfp.poisson_mean_distance);
  out.emplace_back("hazards_at_start", mfp.hazards_at_start);

  std::ostringstream text;
  text << "terramech mfp: mean free path among rocks (" << site.name << ", " << mode_name
       << " density)\n"
       << "  vehicle diagonal " << format_number(diagonal) << " m, length " << format_number(length)
       << " m; negotiable rock height " << format_number(*max_height)
       << " m, so rocks of diameter >= " << format_number(d0) << " m block it\n"
       << "  mean free path   " << format_number(mfp.mean_free_path)
       << " m = " << format_number(mfp.mean_free_path / length) << " vehicle lengths (eq. 17)\n"
       << "  Poisson mean     " << format_number(mfp.poisson_mean_distance)
       << " m (exact mean distance to the first hazard; " << format_number(mfp.hazards_at_start)
       << " hazards expected in contact at the start)\n";
  if (mfp.hazards_at_start >= 1.0) {
    text << "  warning: one or more hazards are expected in the vehicle's footprint at the "
            "start; the terrain is not traversable for it\n";
  }
  std::string csv;
  if (o.table) {
    json::Array rows;
    text << "\n  D0 [m]  rocks per " << format_number(area) << " m^2  height [m]  MFP [m]\n";
    csv = "min_diameter_m,number_of_rocks,rock_height_m,mean_free_path_m\n";
    for (const double d : kTableDiameters) {
      const double n = rocks_in_area(site, d, area);
      const double h = site.heights.slope * d + site.heights.offset;
      const double x = mean_free_path(law, mode, diagonal, d).mean_free_path;
      rows.push_back(json::Object{
          {"min_diameter", d}, {"number_of_rocks", n}, {"rock_height", h}, {"mean_free_path", x}});
      text << fmt::format("  {:6.3f} {:17.0f} {:11.5f} {:8.4f}\n", d, n, h, x);
      csv += round_trip_number(d) + "," + round_trip_number(n) + "," + round_trip_number(h) + "," +
             round_trip_number(x) + "\n";
    }
    out.emplace_back("rows", std::move(rows));
  }
  if (o.scale_sweep) {
    const ScaleSweep sweep = mfp_scale_sweep(site, mode, diagonal, length, *max_height);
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
      text << "\n  MFP in vehicle lengths is largest at " << format_number(sweep.best->scale)
           << " times this vehicle (" << format_number(sweep.best->in_lengths)
           << " lengths, diagonal " << format_number(sweep.best->diagonal) << " m)\n";
    } else {
      out.emplace_back("best_scale", nullptr);
      const bool rising = sweep.points.back().in_lengths > sweep.points.front().in_lengths;
      text << "\n  MFP in vehicle lengths is monotonic over 0.1 to 10 times this vehicle ("
           << (rising ? "larger is better" : "smaller is better") << ")\n";
    }
    if (csv.empty())
      csv = "scale,diagonal_m,min_diameter_m,mean_free_path_m,mean_free_path_in_lengths\n";
    for (const auto& p : sweep.points) {
      if (!o.table) {
        csv += round_trip_number(p.scale) + "," + round_trip_number(p.diagonal) + "," +
               round_trip_number(p.min_diameter) + "," + round_trip_number(p.mean_free_path) + "," +
               round_trip_number(p.in_lengths) + "\n";
      }
    }
  }
  if (monte_carlo > 0) {
    if (mode == MfpMode::seed) {
      throw InputError(spelled("monte_carlo") + " checks the physical mean free path; drop " +
                       spelled("mode") + " seed");
    }
    const auto mc = monte_carlo_mean_free_path(law, diagonal, d0, monte_carlo, seed);
    out.emplace_back("monte_carlo_mean", mc.mean);
    out.emplace_back("monte_carlo_stderr", mc.stderr_);
    out.emplace_back("samples", mc.samples);
    out.emplace_back("monte_carlo_rocks", mc.rocks);
    text << "\n  Monte Carlo      " << format_number(mc.mean) << " +- " << format_number(mc.stderr_)
         << " m over " << mc.samples << " traverses among " << mc.rocks << " rocks\n";
  }
  if (format == "csv" && csv.empty()) {
    csv = "min_diameter_m,rock_height_m,diagonal_m,mean_free_path_m,mean_free_path_in_lengths\n" +
          round_trip_number(d0) + "," + round_trip_number(*max_height) + "," +
          round_trip_number(diagonal) + "," + round_trip_number(mfp.mean_free_path) + "," +
          round_trip_number(mfp.mean_free_path / length) + "\n";
  }
  return document_in(format, json::Value(std::move(out)), format == "csv" ? csv : text.str());
}

}  // namespace terramech::app
