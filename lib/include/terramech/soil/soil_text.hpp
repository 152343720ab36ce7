#pragma once
/// @file soil_text.hpp
/// Soils as text and CSV: the rows of `terramech soil show` and `soil diff`, and the table and
/// CSV of `soil list`. Built from the soil schema (soil_schema.hpp); degrees for angles.

#include <string>
#include <utility>
#include <vector>

#include "terramech/soil/soil.hpp"

namespace terramech {

/// The values of a soil as (dotted key, value with its unit) rows: name, source, every
/// parameter the soil has, its `assumed` and `uncertainty` entries and its notes.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> soil_rows(const Soil& soil);

/// The CSV of `soil list --format csv`: id, name, the summary parameters (soil_summary()) as
/// `name_unit` columns, source; every value as a round-trip number.
[[nodiscard]] std::string soil_list_csv(const std::vector<Soil>& soils);

/// The table of `soil list`: a header of two lines, then a line per soil.
[[nodiscard]] std::string soil_list_table(const std::vector<Soil>& soils);

}  // namespace terramech
