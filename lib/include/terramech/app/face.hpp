#pragma once
/// @file face.hpp
/// The application layer's words for its parameters. The library's messages name a logical
/// parameter (`soil_dir`, `start`, `VEHICLE` for a positional argument), and each face spells
/// it in its own words: the CLI as an option (`--soil-dir`, `--start`, `VEHICLE`), the Python
/// package as a keyword (`soil_dir`, `start`, `vehicle`). A process is one face (the CLI by
/// default; the Python module sets its own when imported).

#include <string>
#include <string_view>

namespace terramech::app {

/// Who reads the library's messages.
enum class Face { cli, python };

/// Sets the face of this process (the Python module calls it once, when it is imported).
void set_face(Face face);

/// The face of this process.
[[nodiscard]] Face face();

/// The parameter `logical` as the face spells it. A lower-case name is an option
/// (`soil_dir`: `--soil-dir` or `soil_dir`); an upper-case one a positional argument
/// (`VEHICLE`: `VEHICLE` or `vehicle`).
[[nodiscard]] std::string spelled(std::string_view logical);

/// `message` with the library's own names of settings (`DriveOptions::speed`,
/// `PerformanceOptions::model = wong_reece`, ...) in the face's words (`--speed`,
/// `--model wong-reece`; `speed`, `model wong-reece`).
[[nodiscard]] std::string in_face_words(std::string message);

}  // namespace terramech::app
