#pragma once
/// @file inputs.hpp
/// The inputs every command shares, as a user gives them (texts with units, ids or paths), and
/// how they become the library's values: quantities in SI, soils and vehicles through the
/// catalog, gravity, slip ranges, grousers and the wheel-model settings. Messages name the
/// option as the face spells it (terramech/app/face.hpp); no physics here.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/app/fields.hpp"
#include "terramech/models/bulldozing.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/units/quantity.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::app {

/// The help placeholder of an option whose value is a quantity of `kind`: `LENGTH`, `FORCE`,
/// `ANGLE`, `MASS`, `SPEED`, ... (`NUMBER` for a pure number, which may be a percentage).
[[nodiscard]] std::string quantity_placeholder(QuantityKind kind);

/// The help placeholder of an option whose value is a whole number (a count or a seed).
inline constexpr const char* kWholeNumberPlaceholder = "N";

/// Reads the value of option `name` as a quantity of `kind`; a bare number is SI (degrees for
/// angles). Errors name the option as the face spells it (`name` is "--heading" or "heading":
/// spelled() in face.hpp).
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
/// `body` (earth, mars, moon) and `gravity`, which exclude each other.
[[nodiscard]] Fields fields(GravityOptions& options);
[[nodiscard]] double resolve_gravity(const GravityOptions& options);

/// Options choosing the soil: `--soil` and `--soil-dir`.
struct SoilOptions {
  std::string soil;
  std::string soil_dir;
};
/// `soil` (required) and `soil_dir`.
[[nodiscard]] Fields fields(SoilOptions& options);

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
/// key that differs) are recorded (terramech/app/warnings.hpp).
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
/// `grousers` (a count) and `grouser_height`.
[[nodiscard]] Fields fields(GrouserOptions& options);
[[nodiscard]] Grousers parse_grousers(const GrouserOptions& options);

/// The onset named by `--bulldozing`, one of kBulldozingWords (models/bulldozing.hpp); empty:
/// kDefaultBulldozing.
[[nodiscard]] BulldozingOnset parse_bulldozing(const std::string& word);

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
/// `model`, `bulldozing`, `slip_limit` and `efficiency`.
[[nodiscard]] Fields fields(WheelModelOptions& options);
/// `model`: bekker, wong-reece or test-data:FILE.csv; empty for the default.
[[nodiscard]] Field model_field(std::string& model);
/// `bulldozing`: one of kBulldozingWords; empty for kDefaultBulldozing.
[[nodiscard]] Field bulldozing_field(std::string& bulldozing);
/// @throws InputError unless `word` is empty, bekker, wong-reece or test-data:FILE
void check_model_word(const std::string& word);
/// Sets the model, bulldozing, slip limit and efficiency of `p` from the options given.
/// Without `--model`, a vehicle whose file names wheel test data uses them.
/// @throws InputError for a value out of range, a wheel model asked of a vehicle that is not
///   wheeled, or test data of another wheel than the vehicle's
void apply_wheel_model_options(const WheelModelOptions& options, const Vehicle& vehicle,
                               PerformanceOptions& p);

/// The soil of a run over a DEM, as given: one soil everywhere, or a soil map of the DEM's grid
/// (its soils by id in the soil directory): a file, or one in memory (a generated site's, as a
/// campaign gives it).
struct SoilOrMapInputs {
  std::string soil;
  std::string soil_map;
  std::string soil_dir;
  std::optional<SoilMap> map;  ///< in memory, instead of `soil` and `soil_map` (library only)
};

/// `soil` and `soil_map` (which exclude each other) and `soil_dir`; `map_help` is the soil map's
/// help.
[[nodiscard]] Fields fields(SoilOrMapInputs& options, std::string_view map_help);

/// The positional vehicle (`VEHICLE`, an id or path), `vehicle_dir` and the `terrain` DEM of a
/// command that moves a vehicle over a DEM (drive, route), in that order.
[[nodiscard]] Fields vehicle_on_terrain_fields(std::string& vehicle, std::string& vehicle_dir,
                                               std::string& terrain);

/// The soil map and its soils on `grid`: the soil map read, or the one soil over every cell.
struct SoilsOnGrid {
  SoilMap map;
  std::vector<Soil> soils;
};
/// @param command the command, which the message for neither or both given names
/// @throws InputError unless exactly one of soil, soil_map and map is given, or for a file or id
///   that cannot be read
[[nodiscard]] SoilsOnGrid soils_on(const SoilOrMapInputs& given, const GridGeometry& grid,
                                   const std::string& command);

/// The evaluation settings as given (terramech/performance/evaluation_document.hpp): the wheel
/// model's, the speed, the equilibrium and multipass. What is not given comes from the vehicle
/// file's `evaluation:` section, else from PerformanceOptions' defaults, the one set every
/// command starts from.
struct EvaluationInputs {
  WheelModelOptions wheel;  ///< model, bulldozing, slip limit, efficiency
  std::string speed;        ///< empty: the default
  std::string equilibrium;  ///< common, local; empty: the default
  bool no_multipass = false;
  bool multipass = false;        ///< in the ruts even where the vehicle file's evaluation says not
  std::string other_resistance;  ///< a fraction of the normal load; empty: the default
};

/// `model`, `bulldozing`, `slip_limit`, `efficiency`, `speed`, `equilibrium`, `no_multipass`
/// and `multipass` (`other_resistance` is the report's alone: report.hpp).
[[nodiscard]] Fields fields(EvaluationInputs& options);

/// The default of a setting as help shows it: "0.1 m/s", "common".
[[nodiscard]] const std::string& default_speed_text();
[[nodiscard]] const std::string& default_equilibrium_text();

/// Sets `p` from `given`, where it is silent from `vehicle`'s evaluation section, else keeps
/// p's defaults (apply_wheel_model_options for the wheel model's settings).
/// @throws InputError for a value out of range
void apply_evaluation_inputs(EvaluationInputs given, const Vehicle& vehicle, PerformanceOptions& p);

}  // namespace terramech::app
