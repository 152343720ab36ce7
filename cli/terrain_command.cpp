#include "terrain_command.hpp"
#include "output_options.hpp"

namespace terramech::cli {

CLI::App* setup_terrain(CLI::App& app, TerrainOptions& o) {
  auto* terrain = app.add_subcommand(kTerrainCommand.name, kTerrainCommand.description);
  terrain->require_subcommand(1);

  auto& g = o.generate;
  auto* gen = terrain->add_subcommand(
      "generate", "Generate a site: fBm base, craters, rocks and a soil map (RSVE)");
  add_quantity_option(*gen, "--size", g.size, QuantityKind::length,
                      "East-west extent (and north-south unless --size-y)")
      ->capture_default_str();
  add_quantity_option(*gen, "--size-y", g.size_y, QuantityKind::length, "North-south extent");
  add_quantity_option(*gen, "--resolution", g.resolution, QuantityKind::length, "Cell size")
      ->capture_default_str();
  gen->add_option("--hurst", g.hurst, "Hurst exponent H in (0, 1) (fractal dimension 3 - H)")
      ->capture_default_str();
  add_quantity_option(*gen, "--rms", g.rms, QuantityKind::length,
                      "RMS height of the fBm base about its mean plane")
      ->capture_default_str();
  gen->add_option("--seed", g.seed, "Seed: the same seed and options give the same bytes")
      ->type_name(kWholeNumberPlaceholder)
      ->capture_default_str();
  gen->add_option("--craters", g.craters, "none, moon, or sfd:c=C,b=B (N(>=D) = c D^-b per m^2)")
      ->capture_default_str();
  add_quantity_option(*gen, "--crater-min", g.crater_min, QuantityKind::length,
                      "Smallest crater diameter")
      ->capture_default_str();
  add_quantity_option(*gen, "--crater-max", g.crater_max, QuantityKind::length,
                      "Largest crater diameter")
      ->capture_default_str();
  gen->add_option("--rocks", g.rocks, "none, lunar, vl1, vl2, golombek:k=K (the mfp laws)")
      ->capture_default_str();
  add_quantity_option(*gen, "--min-rock-diameter", g.rock_min, QuantityKind::length,
                      "Smallest rock diameter")
      ->capture_default_str();
  add_quantity_option(*gen, "--max-rock-diameter", g.rock_max, QuantityKind::length,
                      "Largest rock diameter")
      ->capture_default_str();
  auto* rules = gen->add_option("--soil-map", g.soil_rules, "Soil-map rules (YAML)");
  auto* map_out =
      gen->add_option("--soil-map-output", g.soil_map_output, "The soil map: .tif, .asc or .pgm");
  rules->needs(map_out);
  map_out->needs(rules);
  gen->add_option("--soil-dir", g.soil_dir, "Soil directory (the rules' soils must be in it)");
  gen->add_option("--rocks-csv", g.rocks_csv, "Write the rock list (x, y, diameter, height)");
  gen->add_option("--craters-csv", g.craters_csv, "Write the crater list (x, y, diameter, depth)");
  gen->add_option("-o,--output", g.output, "The DEM: .tif (GeoTIFF), .asc or .pgm")->required();
  add_format_option(*gen, g.format);

  auto& s = o.stats;
  auto* stats = terrain->add_subcommand(
      "stats",
      "Statistics of a DEM: RMS height, Hurst exponent, slopes, roughness, and "
      "crater and rock counts against their laws");
  stats->add_option("DEM", s.dem, "The DEM (GeoTIFF, ESRI ASCII, PGM, or any GDAL raster)")
      ->type_name("")
      ->required();
  stats->add_option("--craters-csv", s.craters_csv, "Crater list to count against its law");
  stats->add_option("--rocks-csv", s.rocks_csv, "Rock list to count against its law");
  add_quantity_option(*stats, "--baseline", s.baseline, QuantityKind::length,
                      "Slope baseline (default 1 m, or two cells when they are larger; at most "
                      "half the DEM's shorter side)");
  add_output_options(*stats, s.format, s.output, {"text", "json", "csv"});

  auto& t = o.traversability;
  auto* trav = terrain->add_subcommand("traversability",
                                       "Go/no-go and energy-per-metre maps of a vehicle on a DEM");
  trav->add_option("DEM", t.dem, "The DEM")->type_name("")->required();
  trav->add_option("--vehicle", t.vehicle, "Vehicle id or path")->required();
  trav->add_option("--vehicle-dir", t.vehicle_dir, "Vehicle directory");
  auto* soil = trav->add_option("--soil", t.soil, "One soil everywhere (id or path)");
  auto* map = trav->add_option("--soil-map", t.soil_map, "A soil map (terrain generate)");
  soil->excludes(map);
  map->excludes(soil);
  trav->add_option("--soil-dir", t.soil_dir, "Soil directory");
  trav->add_option("--rocks-csv", t.rocks_csv, "Rocks to check against the negotiable height");
  add_quantity_option(*trav, "--baseline", t.baseline, QuantityKind::length,
                      "Slope baseline (default: the wheelbase, else the vehicle length)");
  add_wheel_model_options(*trav, t.wheel);
  add_quantity_option(*trav, "--speed", t.speed, QuantityKind::speed,
                      "Vehicle speed for the energy (bare: m/s)")
      ->default_str("0.1");
  trav->add_option("-o,--output", t.output,
                   "The map: GeoTIFF, bands traversable, energy_per_metre, verdict")
      ->required();
  add_format_option(*trav, t.format);

  auto& r = o.render;
  auto* render = terrain->add_subcommand(
      "render",
      "Shaded relief of a DEM as a PNG, or an HTML page with the relief, its statistics and "
      "plots");
  render->add_option("DEM", r.dem, "The DEM")->type_name("")->required();
  render->add_option("--soil-map", r.soil_map,
                     "Colour the relief by this soil map (the DEM's grid)");
  render->add_option("--craters-csv", r.craters_csv,
                     "Plot this crater list's size-frequency against its law (HTML)");
  render->add_option("--rocks-csv", r.rocks_csv,
                     "Plot this rock list's size-frequency against its law (HTML)");
  render
      ->add_option("-o,--output", r.output,
                   "view.png (full-resolution shaded relief) or view.html (self-contained page)")
      ->required();

  return terrain;
}

int run_terrain(const CLI::App& terrain, const TerrainOptions& o) {
  if (terrain.got_subcommand("generate")) return run_terrain_generate(o.generate);
  if (terrain.got_subcommand("stats")) return run_terrain_stats(o.stats);
  if (terrain.got_subcommand("render")) return run_terrain_render(o.render);
  if (terrain.got_subcommand("traversability")) {
    return run_terrain_traversability(o.traversability);
  }
  return 2;
}

}  // namespace terramech::cli
