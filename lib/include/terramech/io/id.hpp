#pragma once
/// @file id.hpp
/// Soil and vehicle ids are names, never paths: `[a-z0-9][a-z0-9-_.]*`, at most 100 characters,
/// without `..`. A valid id joined to a directory as `ID.yaml` always names a file inside it.

#include <string>
#include <string_view>

namespace terramech {

/// True when `id` is a valid soil or vehicle id.
[[nodiscard]] bool is_valid_id(std::string_view id);

/// Throws unless `id` is valid; `what` names it in the message ("soil id", "VEHICLE").
/// @throws InputError saying what an id may contain and what was given
void check_id(std::string_view id, const std::string& what);

}  // namespace terramech
