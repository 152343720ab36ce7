#pragma once
/// @file message.hpp
/// Values echoed in error messages stay on one line: line breaks, control characters, ESC,
/// DEL, U+2028/U+2029 and bytes that are not UTF-8 are shown escaped (`\n`, `\x1b`, `\u2028`).

#include <string>
#include <string_view>

namespace terramech {

/// `text` with everything that could break or style a terminal line escaped.
[[nodiscard]] std::string one_line(std::string_view text);

/// `text` on one line (one_line()) in double quotes.
[[nodiscard]] std::string quoted_line(std::string_view text);

/// Byte offset of the first byte of `text` that is not part of valid UTF-8, or npos.
[[nodiscard]] std::size_t invalid_utf8_at(std::string_view text);

}  // namespace terramech
