#pragma once
/// @file wheel_tests.hpp
/// Measured single-wheel tests: the CSV format of `terramech compare` (docs/json.md, "Wheel test
/// data"), read into SI values.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace terramech {

/// One measured point of a single-wheel test. SI units.
struct WheelTestPoint {
  int line = 0;                        ///< line of the file it came from
  double diameter = 0.0;               ///< [m]
  double width = 0.0;                  ///< [m]
  double load = 0.0;                   ///< normal load [N]
  double slip = 0.0;                   ///< [-], in [-1, 1]
  int grouser_count = 0;               ///< [-]
  double grouser_height = 0.0;         ///< [m]
  double gravity = 9.80665;            ///< of the test rig [m/s^2]; default Earth
  int pass = 1;                        ///< pass number over the same soil [-]
  std::optional<double> drawbar_pull;  ///< measured [N]
  std::optional<double> torque;        ///< measured [N m]
  std::optional<double> sinkage;       ///< measured [m]
};

/// A test data file: its `#` comment lines (the source) and its points.
struct WheelTests {
  std::string origin;                 ///< the file's path, for messages
  std::vector<std::string> comments;  ///< the `#` lines without the `#`
  std::vector<WheelTestPoint> points;
};

/// Parses the CSV text `text` read from `origin`. The header names each column with its unit
/// in brackets (`load [N]`, `diameter [mm]`, `slip [-]`) in any unit the quantity parser takes;
/// diameter, width, load and slip are required; grouser_count, grouser_height, gravity and pass
/// optional; at least one of drawbar_pull, torque and sinkage measured; an empty cell is not
/// measured.
/// @throws InputError naming the file, line and column of an unknown column, a missing unit, a
///         bad number or a value out of range
[[nodiscard]] WheelTests parse_wheel_tests(std::string_view text, const std::string& origin);

/// Reads and parses a test data file.
/// @throws InputError when it cannot be read or does not parse
[[nodiscard]] WheelTests load_wheel_tests(const std::filesystem::path& path);

}  // namespace terramech
