// `terramech terrain traversability`: where a vehicle can go on a DEM, and the energy each
// metre costs.

#include "terramech/terrain/traversability.hpp"
#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/error.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"

namespace terramech::app {
namespace {

TraversabilityOptions traversability_options(const TraversabilityInputs& o, const Vehicle& v) {
  TraversabilityOptions t;
  apply_evaluation_inputs(o.evaluation, v, t.performance);
  if (!o.baseline.empty()) {
    t.baseline = option_in_range(spelled("--baseline"), o.baseline, QuantityKind::length, 0.0, 1e6);
  }
  return t;
}

// The files the run reads, which no output may overwrite.
void note_inputs(const TraversabilityInputs& o) {
  if (!o.grid) note_input(o.dem);
  if (!o.rocks_csv.empty()) note_input(o.rocks_csv);
}

}  // namespace

Fields fields(TraversabilityInputs& o) {
  return Fields{{.name = "DEM",
                 .kind = FieldKind::path,
                 .target = &o.dem,
                 .help = "The DEM",
                 .required = true},
                {.name = "vehicle",
                 .kind = FieldKind::path,
                 .target = &o.vehicle,
                 .help = "Vehicle id or path",
                 .required = true},
                {.name = "vehicle_dir",
                 .kind = FieldKind::path,
                 .target = &o.vehicle_dir,
                 .help = "Vehicle directory"}} +
         fields(o.soil, "A soil map (terrain generate)") +
         Fields{{.name = "rocks_csv",
                 .kind = FieldKind::path,
                 .target = &o.rocks_csv,
                 .help = "Rocks to check against the negotiable height"},
                {.name = "baseline",
                 .kind = FieldKind::quantity,
                 .target = &o.baseline,
                 .help = "Slope baseline (default: the wheelbase, else the vehicle length)",
                 .quantity = QuantityKind::length}} +
         fields(o.evaluation);
}

TraversabilityRun traversability(TraversabilityInputs o) {
  check(fields(o));
  note_inputs(o);
  TraversabilityRun run;
  run.dem = o.grid ? std::move(*o.grid) : read_dem(o.dem);
  const HeightGrid& dem = run.dem;
  run.vehicle = find_vehicle(o.vehicle, o.vehicle_dir);
  run.options = traversability_options(o, run.vehicle);
  const SoilsOnGrid on = soils_on(o.soil, dem.geometry, "terrain traversability");
  std::vector<Rock> rocks;
  if (!o.rocks_csv.empty()) {
    rocks = read_rocks_csv(o.rocks_csv).rocks;
  }
  run.map = traversability_map(dem, on.map, on.soils, run.vehicle, rocks, run.options);
  return run;
}

}  // namespace terramech::app
