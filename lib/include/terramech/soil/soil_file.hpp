#pragma once
/// @file soil_file.hpp
/// Strict loading of soil files (`soils/<id>.yaml`). The schema is in docs/soils.md.

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/soil/soil.hpp"
#include "terramech/soil/soil_schema.hpp"

namespace terramech {

/// Loads and validates one soil file.
/// @throws InputError naming the file, line and key of the first problem: bad YAML, an unknown
///         or missing key, a value without its unit or with a wrong one, a value out of range,
///         or an `id` that differs from the file name.
[[nodiscard]] Soil load_soil_file(const std::filesystem::path& path);

/// Parses and validates soil YAML text; `origin` names it in errors and `expected_id`, when not
/// empty, must equal its `id`.
/// @throws InputError as load_soil_file
[[nodiscard]] Soil parse_soil(std::string_view yaml_text, const std::string& origin,
                              const std::string& expected_id = "");

/// As parse_soil, accepting the dotted keys in `tolerated_unknown` although this version does
/// not know them (fields a newer version added, kept through an edit).
[[nodiscard]] Soil parse_soil(std::string_view yaml_text, const std::string& origin,
                              const std::string& expected_id,
                              const std::set<std::string>& tolerated_unknown);

/// The dotted keys of soil YAML text that this version does not know.
/// @throws InputError for any other problem of the text
[[nodiscard]] std::vector<std::string> unknown_soil_keys(std::string_view yaml_text,
                                                         const std::string& origin);

/// The valid range (soil_schema.hpp) of the dotted parameter `key` (`shear.friction_angle`; the
/// keys of a soil file's `uncertainty` section).
/// @throws InputError for a key that is not such a parameter
[[nodiscard]] ParameterRange parameter_range(const std::string& key);

/// The SI value of the dotted parameter `key` of `soil`, to read or set.
/// @throws InputError for a key that is not such a parameter
[[nodiscard]] double& parameter_value(Soil& soil, const std::string& key);

/// Checks the ranges of a soil built in code (the loaders call it too).
/// @throws InputError naming the parameter, its allowed range and the value
void validate(const Soil& soil);

}  // namespace terramech
