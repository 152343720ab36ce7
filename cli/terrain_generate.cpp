// `terramech terrain generate`: a synthetic site written as a DEM, with its crater and rock
// lists and soil map.

#include <filesystem>
#include <iostream>
#include <sstream>

#include "output_file.hpp"
#include "terrain_command.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/site.hpp"

namespace terramech::cli {
namespace {

// The outputs of one run, each checked against the inputs and against each other.
class Outputs {
 public:
  void add(const std::string& option, const std::string& path) {
    if (path.empty()) return;
    check_not_input(option, path);
    const std::filesystem::path p = std::filesystem::weakly_canonical(path);
    for (const auto& [other_option, other] : seen_) {
      if (other == p) {
        throw InputError(option + ": \"" + one_line(path) + "\" is also the " + other_option +
                         " output; give each output its own file");
      }
    }
    seen_.emplace_back(option, p);
  }

 private:
  std::vector<std::pair<std::string, std::filesystem::path>> seen_;
};

// A raster output and, for the formats with one, its sidecar.
void add_raster(Outputs& outputs, const std::string& option, const std::string& path) {
  if (path.empty()) return;
  outputs.add(option, path);
  if (raster_format_for(path, option) != RasterFormat::geotiff) {
    outputs.add(option + " (sidecar)", path + ".yaml");
  }
}

}  // namespace

int run_terrain_generate(const TerrainGenerateOptions& o) {
  const SiteOptions options = app::site_options(o.site);
  Outputs outputs;
  add_raster(outputs, "-o", o.output);
  add_raster(outputs, "--soil-map-output", o.soil_map_output);
  outputs.add("--craters-csv", o.craters_csv);
  outputs.add("--rocks-csv", o.rocks_csv);
  if (!o.craters_csv.empty() && !options.craters) {
    throw InputError("--craters-csv: no craters to list; give --craters moon or sfd:c=..,b=..");
  }
  if (!o.rocks_csv.empty() && !options.rocks) {
    throw InputError(
        "--rocks-csv: no rocks to list; give --rocks lunar, vl1, vl2 or golombek:k=..");
  }
  (void)raster_format_for(o.output, "-o");

  const Site site = generate_site(options);
  if (!o.craters_csv.empty()) {
    write_output_file("--craters-csv", o.craters_csv,
                      craters_csv(site.craters, site.crater_provenance));
  }
  if (!o.rocks_csv.empty()) {
    write_output_file("--rocks-csv", o.rocks_csv, rocks_csv(site.rocks, site.rock_provenance));
  }
  if (site.soil_map) write_soil_map(o.soil_map_output, *site.soil_map, "--soil-map-output");
  write_dem(o.output, site.dem, "-o");

  const GridGeometry& g = site.dem.geometry;
  if (o.format == Format::json) {
    json::Array warnings;
    for (const auto& w : site.warnings)
      warnings.emplace_back(w);
    json::Object out{{"dem", o.output},
                     {"columns", g.columns},
                     {"rows", g.rows},
                     {"cell_size", g.cell_x},
                     {"width", g.width()},
                     {"height", g.height()},
                     {"hurst", options.fbm.hurst},
                     {"rms_base", options.fbm.rms},
                     {"seed", options.fbm.seed},
                     {"craters", site.craters.size()},
                     {"rocks", site.rocks.size()},
                     {"warnings", std::move(warnings)}};
    std::cout << json::dump(std::move(out)) << "\n";
    return 0;
  }
  std::ostringstream text;
  text << "terramech terrain generate: wrote " << o.output << "\n"
       << "  " << g.columns << " x " << g.rows << " cells of " << format_number(g.cell_x) << " m ("
       << format_number(g.width()) << " m x " << format_number(g.height())
       << " m), fBm H = " << options.fbm.hurst << ", RMS " << format_number(options.fbm.rms)
       << " m, seed " << options.fbm.seed << "\n";
  if (options.craters) {
    text << "  " << site.craters.size() << " craters (" << o.site.craters << ", "
         << format_number(options.crater_min) << " to " << format_number(options.crater_max)
         << " m)\n";
  }
  if (options.rocks) {
    text << "  " << site.rocks.size() << " rocks (" << o.site.rocks << ", "
         << format_number(options.rock_min) << " to " << format_number(options.rock_max) << " m)\n";
  }
  if (site.soil_map) {
    text << "  soil map " << o.soil_map_output << ": " << site.soil_map->soils.size() << " soils\n";
  }
  for (const auto& w : site.warnings)
    text << "  warning: " << w << "\n";
  std::cout << text.str();
  return 0;
}

}  // namespace terramech::cli
