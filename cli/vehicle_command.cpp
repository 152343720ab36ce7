#include "vehicle_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "common.hpp"
#include "output_options.hpp"
#include "terramech/error.hpp"
#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/soil/soil_database.hpp"
#include "terramech/units/angle.hpp"
#include "terramech/vehicle/provenance.hpp"
#include "terramech/vehicle/vehicle_file.hpp"
#include "terramech/vehicle/vehicle_json.hpp"

namespace terramech::cli {
namespace {

std::vector<std::filesystem::path> vehicle_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError("vehicle directory \"" + one_line(dir.string()) + "\" is not a directory");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml" && e.path().filename().string().front() != '.') {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string running_gear(const Vehicle& v) {
  if (v.wheels) {
    return std::to_string(v.wheels->count) + " wheels " + format_number(v.wheels->diameter) +
           " m x " + format_number(v.wheels->width) + " m";
  }
  if (v.tracks) {
    return std::to_string(v.tracks->count) + " tracks " + format_number(v.tracks->contact_length) +
           " m x " + format_number(v.tracks->width) + " m";
  }
  return std::to_string(v.legs->count) + " legs";
}

std::string grousers_text(const Grousers& g) {
  if (g.count == 0) return "none";
  return std::to_string(g.count) + (g.height > 0.0 ? " of " + format_number(g.height) + " m"
                                                   : std::string(" of no given height"));
}

// `vehicle show` as text: every field of the file, one line each.
std::string vehicle_text(const Vehicle& v) {
  std::string out = fmt::format(
      "{}: {}\n  source     {}\n  mass       {} kg on {} (g = {} m/s^2)\n  running    {}\n", v.id,
      v.name, v.source, format_number(v.mass), v.body, format_number(v.gravity), running_gear(v));
  if (v.wheels) {
    const WheelSet& w = *v.wheels;
    out += fmt::format("  driven     {} of {} wheels\n  per rut    {}\n  grousers   {}\n", w.driven,
                       w.count, w.per_rut, grousers_text(w.grousers));
    if (w.motor) {
      out += "  motor      " + format_number(w.motor->stall_torque) + " N m at stall";
      if (w.motor->no_load_speed) {
        out += ", falling to 0 at " + format_number(*w.motor->no_load_speed) + " rad/s";
      }
      if (w.motor->max_power) out += ", at most " + format_number(*w.motor->max_power) + " W";
      out += " (at each driven wheel)\n";
    }
  } else if (v.tracks) {
    out += fmt::format("  grousers   {}\n", grousers_text(v.tracks->grousers));
  } else if (v.legs) {
    const LegSet& l = *v.legs;
    out += fmt::format("  in stance  {} of {} legs\n  stride     {} m\n", l.in_stance, l.count,
                       format_number(l.stride));
    if (l.foot_diameter) out += "  foot       round, " + format_number(*l.foot_diameter) + " m\n";
    if (l.foot_length && l.foot_width) {
      out += "  foot       " + format_number(*l.foot_length) + " m x " +
             format_number(*l.foot_width) + " m\n";
    }
  }
  const auto& g = v.geometry;
  const std::pair<const char*, std::optional<double>> geometry[] = {
      {"wheelbase", g.wheelbase},        {"track width", g.track_width}, {"cg height", g.cg_height},
      {"clearance", g.ground_clearance}, {"length", g.length},           {"width", g.width}};
  for (const auto& [label, value] : geometry) {
    if (value) out += fmt::format("  {:<10} {} m\n", label, format_number(*value));
  }
  if (v.steering) {
    const Steering& st = *v.steering;
    out += std::string("  steering   ") + steering_word(st.kind);
    if (st.max_steer_angle) {
      out += ", inner wheel up to " +
             format_number(*st.max_steer_angle / units::kRadiansPerDegree) + " deg";
    }
    if (st.lateral_resistance_coefficient) {
      out +=
          ", lateral resistance coefficient " + format_number(*st.lateral_resistance_coefficient);
    }
    out += "\n";
  } else {
    out += "  steering   none given\n";
  }
  if (v.chassis) {
    const Chassis& c = *v.chassis;
    out += std::string("  chassis    ") + suspension_word(c.suspension);
    if (c.rocker_pivot) out += ", rocker pivot at x = " + format_number(*c.rocker_pivot) + " m";
    if (c.bogie_pivot) out += ", bogie pivot at x = " + format_number(*c.bogie_pivot) + " m";
    out += "\n";
    if (!c.wheel_positions.empty()) {
      out += "  wheels at  ";
      for (std::size_t k = 0; k < c.wheel_positions.size(); ++k) {
        out += (k > 0 ? ", (" : "(") + format_number(c.wheel_positions[k][0]) + ", " +
               format_number(c.wheel_positions[k][1]) + ")";
      }
      out += " m (x forward, y left)\n";
    }
    if (!c.assumed.empty()) out += "  assumed    " + c.assumed + "\n";
  } else if (v.wheels) {
    out += "  chassis    none given\n";
  }
  if (v.wheel_test_data) out += "  test data  " + *v.wheel_test_data + "\n";
  if (!v.notes.empty()) out += "  notes      " + v.notes + "\n";
  if (v.provenance.given) {
    out += "  provenance where each value comes from\n";
    for (const ProvenanceEntry& e : v.provenance.entries) {
      out += "    ";
      out += e.key;
      out += ": ";
      out += provenance_word(e.kind);
      out += ": ";
      out += e.text;
      out += "\n";
    }
  } else {
    out +=
        "  provenance none given (the file's source is all it says of where its values come "
        "from)\n";
  }
  // The values that no source states, as every report warns of them.
  for (const std::string& w : provenance_warnings(v)) {
    out += "warning: ";
    out += w;
    out += "\n";
  }
  return out;
}

// `vehicle validate`: each file's warnings, or its error; the count of invalid ones.
int validate_files(const std::vector<std::filesystem::path>& files) {
  int invalid = 0;
  for (const auto& f : files) {
    try {
      const LoadedVehicle loaded = read_vehicle_file(f);
      for (const std::string& w : loaded.warnings)
        std::cout << "warning: " << one_line(w) << "\n";
      if (!loaded.vehicle.provenance.given) {
        std::cout << "warning: " << one_line(f.string())
                  << ": no provenance section, so nothing says which of its values are stated, "
                     "derived or assumed (docs/vehicles.md, \"Provenance\")\n";
      }
    } catch (const InputError& e) {
      std::cout << e.what() << "\n";
      ++invalid;
    }
  }
  return invalid;
}

}  // namespace

CLI::App* setup_vehicle(CLI::App& app, VehicleCommandOptions& o) {
  auto* vehicle = app.add_subcommand(kVehicleCommand.name, kVehicleCommand.description);
  vehicle->require_subcommand(1);
  vehicle->add_option("--vehicle-dir", o.vehicle_dir,
                      "Vehicle directory (default: $TERRAMECH_VEHICLE_DIR, then the project's "
                      "vehicles/)");
  auto* list = vehicle->add_subcommand("list", "List the vehicles");
  list->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  add_output_options(*list, o.format, o.output, {"text", "json", "csv"});
  auto* show = vehicle->add_subcommand("show", "Show one vehicle file");
  show->add_option("ID", o.id, "Vehicle id (in the vehicle directory) or path to a vehicle file")
      ->type_name("")
      ->required();
  show->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  add_output_options(*show, o.format, o.output, {"text", "json"});
  auto* validate =
      vehicle->add_subcommand("validate", "Validate one vehicle file, or every one of a directory");
  validate
      ->add_option("PATH", o.directory,
                   "A vehicle file, or a directory of them (default: the vehicle directory)")
      ->type_name("");
  validate->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  return vehicle;
}

int run_vehicle(const CLI::App& vehicle_app, const VehicleCommandOptions& o) {
  const std::string name = vehicle_app.get_subcommands().front()->get_name();
  if (name == "show") {
    const std::string format = output_format({o.format, o.output}, {"text", "json"});
    const Vehicle v = find_vehicle(o.id, o.vehicle_dir);
    emit({format, o.output}, format == "json" ? json::dump(vehicle_json(v)) : vehicle_text(v));
    return 0;
  }
  std::error_code ec;
  if (name == "validate" && !o.directory.empty() &&
      std::filesystem::is_regular_file(o.directory, ec)) {
    // One file: its warnings, or its error.
    if (validate_files({o.directory}) > 0) {
      std::cout << o.directory << " is invalid\n";
      return 1;
    }
    std::cout << o.directory << " is valid\n";
    return 0;
  }
  const std::filesystem::path dir = (name == "validate" && !o.directory.empty())
                                        ? std::filesystem::path(o.directory)
                                        : vehicle_directory(o.vehicle_dir);
  const auto files = vehicle_files(dir);
  if (name == "validate") {
    const int invalid = validate_files(files);
    if (invalid > 0) {
      std::cout << invalid << " of " << files.size() << " vehicles in " << dir.string()
                << " are invalid\n";
      return 1;
    }
    std::cout << files.size() << " vehicles in " << dir.string() << " are valid\n";
    return 0;
  }
  const std::string format = output_format({o.format, o.output}, {"text", "json", "csv"});
  std::vector<Vehicle> vehicles;
  for (const auto& f : files) {
    LoadedVehicle loaded = read_vehicle_file(f);
    for (const std::string& w : loaded.warnings)
      std::cerr << "terramech: warning: " << one_line(w) << "\n";
    vehicles.push_back(std::move(loaded.vehicle));
  }
  std::string out;
  if (format == "json") {
    json::Array all;
    for (const Vehicle& v : vehicles) {
      all.push_back(json::Object{{"id", v.id},
                                 {"name", v.name},
                                 {"mass", v.mass},
                                 {"body", v.body},
                                 {"gravity", v.gravity},
                                 {"running_gear", running_gear(v)}});
    }
    out = json::dump(std::move(all));
  } else if (format == "csv") {
    out = csv_context({"terramech vehicle list: " + std::to_string(files.size()) + " vehicles in " +
                       dir.string()});
    out += "id,name,mass_kg,body,gravity_m_per_s2,running_gear\n";
    for (const Vehicle& v : vehicles) {
      out += v.id + "," + csv_field(v.name) + "," + round_trip_number(v.mass) + "," + v.body + "," +
             round_trip_number(v.gravity) + "," + csv_field(running_gear(v)) + "\n";
    }
  } else {
    for (const Vehicle& v : vehicles) {
      out += fmt::format("{:<20} {:>8} kg  {:<5}  {:<34} {}\n", v.id, format_number(v.mass), v.body,
                         running_gear(v), v.name);
    }
    out += std::to_string(files.size()) + " vehicles in " + dir.string() + "\n";
  }
  emit({format, o.output}, out);
  return 0;
}

}  // namespace terramech::cli
