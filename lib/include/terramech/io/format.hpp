#pragma once
/// @file format.hpp
/// Numbers for people: `digits` significant digits, "0" for zero (messages, text reports).
/// No output ever shows `inf` or `nan`: a non-finite result is an error (exit 2), not a number.

#include <charconv>
#include <cmath>
#include <cstdio>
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

/// `v` with `digits` significant digits (printf `%g`).
/// @throws InputError for an infinite or NaN `v`
[[nodiscard]] inline std::string format_number(double v, int digits = 4) {
  require_finite(v);
  if (v == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// The shortest decimal text that reads back as exactly `v` (`std::to_chars`): for CSV and
/// other files read by programs.
/// @throws InputError for an infinite or NaN `v`
[[nodiscard]] inline std::string round_trip_number(double v) {
  require_finite(v);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace terramech
