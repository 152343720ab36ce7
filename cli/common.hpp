#pragma once
// Pieces shared by the subcommands: reading quantities from options, finding soils, gravity,
// slip ranges and number formatting for text output. The CLI layer only; no physics here.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "terramech/models/bulldozing.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/units/quantity.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::cli {

/// Output formats of the calculators.
enum class Format { text, json };

/// The help placeholder of an option whose value is a quantity of `kind`: `LENGTH`, `FORCE`,
/// `ANGLE`, `MASS`, `SPEED`, ... (`NUMBER` for a pure number, which may be a percentage).
[[nodiscard]] std::string quantity_placeholder(QuantityKind kind);

/// The help placeholder of an option whose value is a whole number (a count or a seed).
inline constexpr const char* kWholeNumberPlaceholder = "N";

/// Adds the option `name` whose value (a string, or a vector of them for a repeated option) is
/// a quantity of `kind`, parsed when the command runs; its help shows quantity_placeholder(kind)
/// instead of CLI11's TEXT.
template <typename T>
CLI::Option* add_quantity_option(CLI::App& app, const std::string& name, T& value,
                                 QuantityKind kind, const std::string& description) {
  return app.add_option(name, value, description)->type_name(quantity_placeholder(kind));
}

/// Reads the value of option `name` as a quantity of `kind`; a bare number is SI (degrees for
/// angles). Errors name the option.
[[nodiscard]] double option_quantity(const std::string& name, const std::string& text,
                                     QuantityKind kind);

/// The smallest physical value of a quantity that must be positive (SI units: 0.1 mm for a
/// length, 1 mN for a force, 1e-6 for a factor).
[[nodiscard]] double physical_minimum(QuantityKind kind);

/// As option_quantity, and requires `min < value <= max` (`min_inclusive` for `min <= value`);
/// above an exclusive zero the value must also be at least physical_minimum(kind).
[[nodiscard]] double option_in_range(const std::string& name, const std::string& text,
                                     QuantityKind kind, double min, double max,
                                     bool min_inclusive = false);

/// Reads the value of option `name` as a whole number in [lo, hi]; errors name the option, the
/// range and the text given.
[[nodiscard]] unsigned long long whole_number_option(const std::string& name,
                                                     const std::string& text, unsigned long long lo,
                                                     unsigned long long hi);

/// Options choosing the gravity: `--body` or `--gravity`.
struct GravityOptions {
  std::string body = "earth";
  std::string gravity;  // empty unless given
};
void add_gravity_options(CLI::App& app, GravityOptions& options);
[[nodiscard]] double resolve_gravity(const GravityOptions& options);

/// Options choosing the soil: `--soil` and `--soil-dir`.
struct SoilOptions {
  std::string soil;
  std::string soil_dir;
};
void add_soil_options(CLI::App& app, SoilOptions& options);

/// The soil directory: `--soil-dir`, then `TERRAMECH_SOIL_DIR`, then the project's `soils/`.
[[nodiscard]] std::filesystem::path soil_directory(const std::string& soil_dir_option);

/// The file of the soil named by an id (looked up in the soil directory) or a path, noted as
/// an input of the run.
/// @throws InputError for an unknown id or a missing file
[[nodiscard]] std::filesystem::path find_soil_path(const SoilOptions& options);

/// Loads the soil named by an id (looked up in the soil directory) or a path to a file (a
/// relative one from `base` when given: the folder of the study that names it).
[[nodiscard]] Soil find_soil(const SoilOptions& options);
[[nodiscard]] Soil find_soil(const std::string& spec, const std::string& soil_dir_option,
                             const std::filesystem::path& base = {});

/// The vehicle directory: `--vehicle-dir`, then `TERRAMECH_VEHICLE_DIR`, then the project's
/// `vehicles/`.
[[nodiscard]] std::filesystem::path vehicle_directory(const std::string& vehicle_dir_option);

/// The file of the vehicle named by an id (looked up in the vehicle directory) or a path (a
/// relative one from `base` when given: the folder of the study that names it), noted as an
/// input of the run.
/// @throws InputError for an unknown id or a missing file
[[nodiscard]] std::filesystem::path find_vehicle_path(const std::string& spec,
                                                      const std::string& vehicle_dir_option,
                                                      const std::filesystem::path& base = {});

/// Loads the vehicle file `file`; its id is the file name, and the loader's warnings (an `id`
/// key that differs) go to standard error, one line each.
[[nodiscard]] Vehicle load_vehicle_reporting(const std::filesystem::path& file);

/// Loads the vehicle named by an id or a path (find_vehicle_path, load_vehicle_reporting).
[[nodiscard]] Vehicle find_vehicle(const std::string& spec, const std::string& vehicle_dir_option,
                                   const std::filesystem::path& base = {});

/// Values of a list option: one value, or an inclusive range `start:stop:step`, each a
/// quantity of `kind` (bare numbers SI, angles in degrees); at most `max_points` values.
[[nodiscard]] std::vector<double> parse_values(const std::string& option, const std::string& text,
                                               QuantityKind kind, std::size_t max_points = 100000);

/// The slips of `--slip`: one value, or an inclusive range `start:stop:step`.
struct SlipSpec {
  std::vector<double> values;
  bool is_range = false;
  double start = 0.0, stop = 0.0, step = 0.0;
};
/// `braked` also allows skid, down to -1.
[[nodiscard]] SlipSpec parse_slip(const std::string& text, bool braked = false);

/// Options for grousers: `--grousers N --grouser-height H`.
struct GrouserOptions {
  std::string count;
  std::string height;
};
void add_grouser_options(CLI::App& app, GrouserOptions& options);
[[nodiscard]] Grousers parse_grousers(const GrouserOptions& options);

/// `--format text|json`.
void add_format_option(CLI::App& app, Format& format);

/// `--bulldozing onset|threshold|none|full` (docs/models.md section 3), default onset.
void add_bulldozing_option(CLI::App& app, std::string& bulldozing);

/// The onset named by `--bulldozing`.
[[nodiscard]] BulldozingOnset parse_bulldozing(const std::string& word);

/// `--model bekker|wong-reece|test-data:FILE.csv`; the default is the project's default wheel
/// model (kDefaultWheelModel, docs/models.md "The default wheel model").
CLI::Option* add_model_option(CLI::App& app, std::string& model);

/// The wheel model named by `--model` (empty: the default), with the tested wheel of
/// `test-data:FILE`.
struct ModelChoice {
  WheelModel model = kDefaultWheelModel;
  std::shared_ptr<const TestDataWheel> test_data;
};
/// @throws InputError for a test data file that cannot be read or built
[[nodiscard]] ModelChoice parse_model(const std::string& word);

/// The CLI word of a wheel model.
[[nodiscard]] std::string model_word(WheelModel model);

/// The wheel-model options of the commands that drive a vehicle over terrain (traversability,
/// drive, dimension): `--model`, `--bulldozing`, `--slip-limit`, `--efficiency`.
struct WheelModelOptions {
  std::string model;  // empty: kDefaultWheelModel
  std::string bulldozing;
  std::string slip_limit;
  std::string efficiency;
};
void add_wheel_model_options(CLI::App& app, WheelModelOptions& options);
/// Sets the model, bulldozing, slip limit and efficiency of `p` from the options given.
/// Without `--model`, a vehicle whose file names wheel test data uses them.
/// @throws InputError for a value out of range, a wheel model asked of a vehicle that is not
///   wheeled, or test data of another wheel than the vehicle's
void apply_wheel_model_options(const WheelModelOptions& options, const Vehicle& vehicle,
                               PerformanceOptions& p);

/// Writes `text` to standard output when `path` is empty, else to the file `path`, written
/// beside it and renamed over it so a reader never sees half an output.
/// @throws InputError when it cannot be written
void write_output(const std::string& path, const std::string& text);

/// `v` with `digits` significant digits, for text output.
[[nodiscard]] std::string sig(double v, int digits = 4);

}  // namespace terramech::cli
