#pragma once
// Shared by the libFuzzer targets: bad input must end in InputError (the CLI's exit 2); any
// other exception, a crash, a hang or a sanitizer report is a finding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "terramech/error.hpp"

namespace terramech::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts (a finding) when a value that loaded is not finite.
inline void require_finite(double v) {
  if (!std::isfinite(v)) std::abort();
}

/// Runs `f`, accepting InputError, the one error bad input may give.
template <typename F>
void expect_input_error_at_most(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace terramech::fuzz
