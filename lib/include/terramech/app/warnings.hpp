#pragma once
/// @file warnings.hpp
/// Warnings of a run that belong to no result (a vehicle file whose `id` key differs from its
/// name): collected per thread, as values, and handed to the face when the run ends (the CLI
/// prints them on standard error when the run succeeds, the Python package issues them as
/// UserWarning).

#include <string>
#include <vector>

namespace terramech::app {

/// Records one warning of the running command (one line, no `terramech:` prefix).
void warn(std::string text);

/// The warnings recorded on this thread since the last call, oldest first; clears them.
[[nodiscard]] std::vector<std::string> take_warnings();

}  // namespace terramech::app
