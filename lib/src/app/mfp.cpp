#include "terramech/app/mfp.hpp"

#include <charconv>

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/error.hpp"
#include "terramech/io/message.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/rocks/mfp_document.hpp"
#include "terramech/rocks/rock_site.hpp"

namespace terramech::app {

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
  MfpRun run;
  run.site = site;
  run.mode = mode;
  run.law = law_for(site, mode);
  run.diagonal = diagonal;
  run.length = length;
  run.min_diameter = d0;
  run.rock_height = *max_height;
  run.area = area;
  run.mfp = mean_free_path(run.law, mode, diagonal, d0);
  if (o.table) run.table = mfp_table(site, mode, diagonal, run.area);
  if (o.scale_sweep) run.scale_sweep = mfp_scale_sweep(site, mode, diagonal, length, *max_height);
  if (monte_carlo > 0) {
    if (mode == MfpMode::seed) {
      throw InputError(spelled("monte_carlo") + " checks the physical mean free path; drop " +
                       spelled("mode") + " seed");
    }
    run.monte_carlo = monte_carlo_mean_free_path(run.law, diagonal, d0, monte_carlo, seed);
  }
  if (format == "json") return document_in(format, mfp_json(run), {});
  return document_in(format, {}, format == "csv" ? mfp_csv(run) : mfp_text(run));
}

}  // namespace terramech::app
