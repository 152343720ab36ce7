#include "drive_command.hpp"

#include <iostream>
#include <memory>
#include <string_view>

#include "common.hpp"
#include "output_file.hpp"
#include "output_options.hpp"
#include "progress_line.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/traverse/pass_map.hpp"

namespace terramech::cli {

CLI::App* setup_drive(CLI::App& app, DriveCommandOptions& o) {
  auto* cmd = app.add_subcommand(kDriveCommand.name, kDriveCommand.description);
  add_fields(*cmd, app::fields(o.inputs));
  field_option(*cmd, "start")
      ->type_name(quantity_placeholder(QuantityKind::length) + "," +
                  quantity_placeholder(QuantityKind::length));
  with_model_check(field_option(*cmd, "model"));
  field_option(*cmd, "steps")->type_name("all|none|every:N|every:DISTANCE");
  cmd->add_option("--passes-out", o.passes_out,
                  "Write the pass map after this traverse (GeoTIFF, UInt16 band \"passes\")");
  add_output_options(*cmd, o.format, o.output, app::kDriveFormats);
  return cmd;
}

int run_drive(const DriveCommandOptions& o) {
  const std::string format = output_format({o.format, o.output}, app::kDriveFormats);
  if (!o.passes_out.empty()) {
    if (o.passes_out == o.output) throw InputError("--passes-out: the same file as -o");
    const std::string ext = lower_extension(o.passes_out);
    if (ext != ".tif" && ext != ".tiff") {
      throw InputError("--passes-out: " + o.passes_out + ": must end in .tif or .tiff (GeoTIFF)");
    }
  }
  ProgressLine bar("drive", "steps");
  app::DriveInputs inputs = o.inputs;
  inputs.on_step = [&bar](double) { bar.tick(); };
  const app::DriveRun run = app::drive(std::move(inputs));
  bar.erase();
  if (!o.output.empty()) check_not_input("-o", o.output);
  if (!o.passes_out.empty()) check_not_input("--passes-out", o.passes_out);
  // The document streamed into -o's temporary file (renamed into place once complete) or to
  // standard output: a drive's JSON is 3 kB a step, never held whole.
  std::unique_ptr<AtomicFile> file;
  if (!o.output.empty()) file = open_output_file("-o", o.output);
  std::ostream& out = file ? file->stream() : std::cout;
  app::write_drive_document(run, format, [&out](std::string_view part) {
    out.write(part.data(), static_cast<std::streamsize>(part.size()));
  });
  if (!o.passes_out.empty()) {
    RasterLayer layer{"passes", {}, true, std::nullopt};
    for (const std::uint16_t n : pass_counts(run.result.passes))
      layer.values.push_back(n);
    write_geotiff_layers(o.passes_out, run.dem.geometry, {layer}, "--passes-out");
  }
  if (file) file->commit();
  // A drive that did not arrive answered its question with "no": exit status 4 when stuck, 1
  // for the other stops, the document written all the same (docs/safety.md).
  return drive_exit_status(run.result.status);
}

}  // namespace terramech::cli
