#include "terrain_command.hpp"
#include "output_options.hpp"

#include <iostream>

#include "output_file.hpp"
#include "terramech/error.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/traversability_document.hpp"

namespace terramech::cli {

CLI::App* setup_terrain(CLI::App& app, TerrainOptions& o) {
  auto* terrain = app.add_subcommand(kTerrainCommand.name, kTerrainCommand.description);
  terrain->require_subcommand(1);

  auto& g = o.generate;
  auto* gen = terrain->add_subcommand(
      "generate", "Generate a site: fBm base, craters, rocks and a soil map (RSVE)");
  app::Fields site = app::fields(g.site);
  const app::Fields rules{site.back()};  // the soil directory, after the soil map's output
  site.pop_back();
  add_fields(*gen, site);
  auto* map_out =
      gen->add_option("--soil-map-output", g.soil_map_output, "The soil map: .tif, .asc or .pgm");
  field_option(*gen, "soil_map")->needs(map_out);
  map_out->needs(field_option(*gen, "soil_map"));
  add_fields(*gen, rules);
  gen->add_option("--rocks-csv", g.rocks_csv, "Write the rock list (x, y, diameter, height)");
  gen->add_option("--craters-csv", g.craters_csv, "Write the crater list (x, y, diameter, depth)");
  gen->add_option("-o,--output", g.output, "The DEM: .tif (GeoTIFF), .asc or .pgm")->required();
  add_format_option(*gen, g.format);

  auto& i = o.info;
  auto* info = terrain->add_subcommand(
      "info", "What a DEM is: size, cells, extent, CRS, nodata cells and heights (as gdalinfo)");
  add_fields(*info, app::fields(i.inputs));
  add_output_options(*info, i.format, i.output, app::kTerrainInfoFormats);

  auto& s = o.stats;
  auto* stats = terrain->add_subcommand(
      "stats",
      "Statistics of a DEM: RMS height, Hurst exponent, slopes, roughness, and "
      "crater and rock counts against their laws");
  add_fields(*stats, app::fields(s.inputs));
  add_output_options(*stats, s.format, s.output, app::kTerrainStatsFormats);

  auto& t = o.traversability;
  auto* trav = terrain->add_subcommand("traversability",
                                       "Go/no-go and energy-per-metre maps of a vehicle on a DEM");
  add_fields(*trav, app::fields(t.inputs));
  with_model_check(field_option(*trav, "model"));
  trav->add_option("-o,--output", t.output,
                   "The map: .tif (bands traversable, energy_per_metre, verdict), .png or .html")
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
  if (terrain.got_subcommand("info")) return run_terrain_info(o.info);
  if (terrain.got_subcommand("stats")) return run_terrain_stats(o.stats);
  if (terrain.got_subcommand("render")) return run_terrain_render(o.render);
  if (terrain.got_subcommand("traversability")) {
    return run_terrain_traversability(o.traversability);
  }
  return 2;
}

int run_terrain_info(const TerrainInfoOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kTerrainInfoFormats);
  write_output(o.output, app::rendered(app::terrain_info(o.inputs, format)));
  return 0;
}

int run_terrain_stats(const TerrainStatsOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kTerrainStatsFormats);
  const app::Document document = app::terrain_stats(o.inputs, format);
  write_output(o.output, app::rendered(document));
  return 0;
}

int run_terrain_traversability(const TerrainTraversabilityOptions& o) {
  // The map: GeoTIFF layers, a picture or a page (docs/terrain.md, "Traversability").
  const std::string ext = lower_extension(o.output);
  if (ext != ".tif" && ext != ".tiff" && ext != ".png" && ext != ".html") {
    throw InputError(
        "-o: the map's file must end in .tif or .tiff (its GeoTIFF bands), .png (a "
        "picture) or .html (a page with its legend), got " +
        (ext.empty() ? std::string("none") : "\"" + ext + "\"") + " (\"" + o.output + "\")");
  }
  const app::TraversabilityRun run = app::traversability(o.inputs);
  check_not_input("-o", o.output);
  const TraversabilityMap& map = run.map;
  if (ext == ".png") {
    write_output_file(
        "-o", o.output,
        encode_png_rgb(map.geometry.columns, map.geometry.rows, traversability_rgb(map, run.dem)));
  } else if (ext == ".html") {
    write_output_file(
        "-o", o.output,
        traversability_page(map, run.dem, run.vehicle, o.inputs.dem,
                            traversability_text(run.map, run.vehicle, run.options, o.inputs.dem,
                                                o.output, !o.inputs.rocks_csv.empty())));
  } else {
    write_geotiff_layers(o.output, map.geometry, traversability_layers(map), "-o");
  }
  if (o.format == Format::json) {
    std::cout << json::dump(
        traversability_json(run.map, run.vehicle, run.options, o.inputs.dem, o.output));
  } else {
    std::cout << traversability_text(run.map, run.vehicle, run.options, o.inputs.dem, o.output,
                                     !o.inputs.rocks_csv.empty());
  }
  return 0;
}

}  // namespace terramech::cli
