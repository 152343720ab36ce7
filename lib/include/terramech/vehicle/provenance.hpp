#pragma once
/// @file provenance.hpp
/// Where a vehicle file's values come from (its `provenance:` section, docs/vehicles.md): the
/// words of the kinds, and the warnings that `vehicle show` and every report give for the values
/// that no source states.

#include <string>
#include <vector>

#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The word of a provenance kind as vehicle files spell it (`stated`, `derived`, `assumed`).
[[nodiscard]] const char* provenance_word(ProvenanceKind kind);

/// One line for each value of `vehicle` that is not stated by a source, in the file's order:
/// each derived value (`wheels.width = 33 cm is derived: HOW`), each assumed one (`... is
/// assumed: WHY`), each value the file leaves out because no source gives it (grousers given by
/// count alone: the models take the wheel as smooth), and the chassis's free-text `assumed`.
/// Empty for a vehicle whose every value is stated.
[[nodiscard]] std::vector<std::string> provenance_warnings(const Vehicle& vehicle);

}  // namespace terramech
