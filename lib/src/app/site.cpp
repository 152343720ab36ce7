#include <string>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/error.hpp"
#include "terramech/rocks/rock_site.hpp"
#include "terramech/terrain/soil_rules.hpp"

namespace terramech::app {

Fields fields(SiteInputs& o) {
  return {{.name = "size",
           .kind = FieldKind::quantity,
           .target = &o.size,
           .help = "East-west extent (and north-south unless --size-y)",
           .quantity = QuantityKind::length,
           .shown_default = "64 m"},
          {.name = "size_y",
           .kind = FieldKind::quantity,
           .target = &o.size_y,
           .help = "North-south extent",
           .quantity = QuantityKind::length},
          {.name = "resolution",
           .kind = FieldKind::quantity,
           .target = &o.resolution,
           .help = "Cell size",
           .quantity = QuantityKind::length,
           .shown_default = "5 cm"},
          {.name = "hurst",
           .kind = FieldKind::number,
           .target = &o.hurst,
           .help = "Hurst exponent H in (0, 1) (fractal dimension 3 - H)",
           .shown_default = "0.7"},
          {.name = "rms",
           .kind = FieldKind::quantity,
           .target = &o.rms,
           .help = "RMS height of the fBm base about its mean plane",
           .quantity = QuantityKind::length,
           .shown_default = "20 cm"},
          {.name = "seed",
           .kind = FieldKind::whole,
           .target = &o.seed,
           .help = "Seed: the same seed and options give the same bytes",
           .shown_default = "7"},
          {.name = "craters",
           .target = &o.craters,
           .help = "none, moon, or sfd:c=C,b=B (N(>=D) = c D^-b per m^2)",
           .shown_default = "none"},
          {.name = "crater_min",
           .kind = FieldKind::quantity,
           .target = &o.crater_min,
           .help = "Smallest crater diameter",
           .quantity = QuantityKind::length,
           .shown_default = "1 m"},
          {.name = "crater_max",
           .kind = FieldKind::quantity,
           .target = &o.crater_max,
           .help = "Largest crater diameter",
           .quantity = QuantityKind::length,
           .shown_default = "20 m"},
          {.name = "rocks",
           .target = &o.rocks,
           .help = "none, lunar, vl1, vl2, golombek:k=K (the mfp laws)",
           .shown_default = "none"},
          {.name = "min_rock_diameter",
           .kind = FieldKind::quantity,
           .target = &o.rock_min,
           .help = "Smallest rock diameter",
           .quantity = QuantityKind::length,
           .shown_default = "10 cm"},
          {.name = "max_rock_diameter",
           .kind = FieldKind::quantity,
           .target = &o.rock_max,
           .help = "Largest rock diameter",
           .quantity = QuantityKind::length,
           .shown_default = "3 m"},
          {.name = "soil_map",
           .kind = FieldKind::path,
           .target = &o.soil_rules,
           .help = "Soil-map rules (YAML)"},
          {.name = "soil_dir",
           .kind = FieldKind::path,
           .target = &o.soil_dir,
           .help = "Soil directory (the rules' soils must be in it)"}};
}

SiteOptions site_options(SiteInputs o) {
  check(fields(o));
  SiteOptions s;
  constexpr double kMaxSize = 100'000.0;  // 100 km
  s.fbm.size_x = option_in_range(spelled("--size"), o.size, QuantityKind::length, 0.0, kMaxSize);
  s.fbm.size_y = o.size_y.empty() ? s.fbm.size_x
                                  : option_in_range(spelled("--size-y"), o.size_y,
                                                    QuantityKind::length, 0.0, kMaxSize);
  s.fbm.resolution =
      option_in_range(spelled("--resolution"), o.resolution, QuantityKind::length, 0.0, kMaxSize);
  s.fbm.hurst = o.hurst;
  s.fbm.rms = option_in_range(spelled("--rms"), o.rms, QuantityKind::length, 0.0, 10'000.0, true);
  s.fbm.seed = whole_number_option(spelled("--seed"), o.seed, 0, ~0ULL);
  if (o.craters != "none") {
    s.craters = parse_crater_law(o.craters);
    s.crater_spec = o.craters;
    s.crater_min =
        option_in_range(spelled("--crater-min"), o.crater_min, QuantityKind::length, 0.0, kMaxSize);
    s.crater_max =
        option_in_range(spelled("--crater-max"), o.crater_max, QuantityKind::length, 0.0, kMaxSize);
  }
  if (o.rocks != "none") {
    s.rocks = parse_rock_site(o.rocks);
    s.rock_min = option_in_range(spelled("--min-rock-diameter"), o.rock_min, QuantityKind::length,
                                 0.0, 100.0);
    s.rock_max = option_in_range(spelled("--max-rock-diameter"), o.rock_max, QuantityKind::length,
                                 0.0, 100.0);
  }
  if (!o.soil_rules.empty()) {
    note_input(o.soil_rules);
    s.soil_rules = read_soil_rules(o.soil_rules);
    for (const std::string& id : soils_named(*s.soil_rules))
      (void)find_soil(id, o.soil_dir);
  }
  return s;
}

}  // namespace terramech::app
