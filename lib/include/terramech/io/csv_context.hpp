#pragma once
/// @file csv_context.hpp
/// The `#` context lines that open every CSV the tool writes (README, "Formats"): what was
/// computed, on what, with which settings, before the one rectangular table. Readers skip lines
/// that begin with `#`.

#include <string>
#include <string_view>
#include <vector>

namespace terramech {

/// `lines` as CSV context lines: each as "# " + line + "\n", a line break inside a line
/// starting a new `#` line (so that no context line can be read as a row of the table).
[[nodiscard]] inline std::string csv_context(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) {
    out += "# ";
    for (const char c : line) {
      out += c;
      if (c == '\n') out += "# ";
    }
    out += '\n';
  }
  return out;
}

}  // namespace terramech
