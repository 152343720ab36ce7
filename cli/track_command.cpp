#include "track_command.hpp"

#include <algorithm>

#include <iostream>

#include "calculator_output.hpp"
#include "output_file.hpp"
#include "output_options.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/track.hpp"

namespace terramech::cli {

CLI::App* setup_track(CLI::App& app, TrackOptions& o) {
  auto* cmd = app.add_subcommand(kTrackCommand.name, kTrackCommand.description);
  add_soil_options(*cmd, o.soil);
  add_quantity_option(*cmd, "--length", o.length, QuantityKind::length,
                      "Track contact length, e.g. 2.67 m (bare number: m)")
      ->required();
  add_quantity_option(*cmd, "--width", o.width, QuantityKind::length,
                      "Track width, e.g. 38 cm (bare number: m)")
      ->required();
  add_quantity_option(*cmd, "--load", o.load, QuantityKind::force,
                      "Normal load on the track, e.g. 50 kN (bare number: N)")
      ->required();
  add_quantity_option(*cmd, "--slip", o.slip, QuantityKind::dimensionless,
                      "Slip in [0, 1] (0.2, 20 %) or a range start:stop:step");
  add_gravity_options(*cmd, o.gravity);
  add_grouser_options(*cmd, o.grousers);
  add_output_options(*cmd, o.out, calculator_formats());
  return cmd;
}

int run_track(const TrackOptions& o) {
  (void)output_format(o.out, calculator_formats());  // a bad -o fails before any work
  const Soil soil = find_soil(o.soil);
  const double g = resolve_gravity(o.gravity);
  Track track;
  track.contact_length = option_in_range("--length", o.length, QuantityKind::length, 0.0, 100.0);
  track.width = option_in_range("--width", o.width, QuantityKind::length, 0.0, 100.0);
  track.grousers = parse_grousers(o.grousers);
  const double load = option_in_range("--load", o.load, QuantityKind::force, 0.0, 1e9);
  const bool slip_given = !o.slip.empty();
  const SlipSpec slip = slip_given ? parse_slip(o.slip) : SlipSpec{{0.0}};
  const SoilModel model = make_soil_model(soil, g);

  CalculatorOutput out;
  out.model = "bekker";
  out.title = "terramech track: Bekker track on " + soil.id + " (" + soil.name + ")";
  out.slip_range = slip.is_range;
  out.slip_given = slip_given;
  out.inputs = json::Object{{"soil", soil.id},
                            {"length", track.contact_length},
                            {"width", track.width},
                            {"load", load},
                            {"slip", slip_json(slip, slip_given)},
                            {"gravity", g},
                            {"grousers", json::Object{{"count", track.grousers.count},
                                                      {"height", track.grousers.height}}}};
  out.input_lines = {
      "track     l = " + format_number(track.contact_length) +
          " m, b = " + format_number(track.width) + " m" +
          (track.grousers.count > 0
               ? ", " + std::to_string(track.grousers.count) + " grousers of " +
                     format_number(track.grousers.height) + " m"
               : ", no grousers"),
      "load      " + format_number(load) + " N, gravity " + format_number(g) + " m/s^2",
      "slip      " + slip_text(slip, slip_given), calculator_soil_line(soil)};
  for (const double i : slip.values) {
    const TrackResult r = evaluate_track(model, track, load, i);
    if (out.points.empty() && r.width_exceeds_length) {
      out.warnings.push_back("track width " + format_number(track.width) +
                             " m exceeds its length " + format_number(track.contact_length) +
                             " m; the plate size b in k_c/b is taken as the length");
    }
    if (out.points.empty() && moduli_width_mismatch(model.bekker, track.width)) {
      out.warnings.push_back(moduli_width_warning(model.bekker, track.width));
    }
    if (out.points.empty() && r.large_sinkage) {
      out.valid = false;
      out.warnings.push_back("outside validity: sinkage " + format_number(r.sinkage) +
                             " m exceeds the plate size " +
                             format_number(std::min(track.width, track.contact_length)) +
                             " m, beyond the plate tests the pressure-sinkage law is fitted to");
    }
    out.points.push_back(CalculatorPoint{i, track_figures(r)});
  }
  emit(o.out, render(out, output_format(o.out, calculator_formats())));
  return 0;
}

}  // namespace terramech::cli
