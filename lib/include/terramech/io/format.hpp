#pragma once
/// @file format.hpp
/// The project's one number formatter (on {fmt}): numbers for people with `digits` significant
/// digits, "0" for zero (messages, text reports), and the shortest round-trip decimal for files
/// read by programs (CSV, JSON, YAML written by the tool). No output ever shows `inf` or `nan`:
/// a non-finite result is an error (exit 2), not a number.

#include <cmath>
#include <string>

#include "terramech/error.hpp"

namespace terramech {

/// Returns `v`; throws when it is infinite or NaN, so that no output carries one.
/// @throws InputError saying the input is outside the range the models handle
inline double require_finite(double v) {
  if (!std::isfinite(v)) {
    throw InputError(
        "a result is not finite (infinite or NaN): the input is outside the range the models "
        "handle");
  }
  return v;
}

/// `v` with `digits` significant digits (the `g` presentation: `%g` of printf).
/// @throws InputError for an infinite or NaN `v`
[[nodiscard]] std::string format_number(double v, int digits = 4);

/// The shortest decimal text that reads back as exactly `v`; "0" for both zeros.
/// @throws InputError for an infinite or NaN `v`
[[nodiscard]] std::string round_trip_number(double v);

/// Appends round_trip_number(v) to `out` (no temporary string: for large tables).
/// @throws InputError for an infinite or NaN `v`
void append_round_trip_number(std::string& out, double v);

}  // namespace terramech
