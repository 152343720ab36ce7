#pragma once
// The one skeleton of terramech's HTML pages (report, drive, compare, curve, terrain render):
// a self-contained document with the house stylesheet, so every page looks alike and a change
// of style is made once.

#include <array>
#include <cstdint>
#include <string>

namespace terramech::io {

/// The start of a page titled `title` (escaped here): the doctype, the head with its title and
/// the house stylesheet, and the opening of the body. The page's own content follows, then
/// html_page_end().
[[nodiscard]] std::string html_page_start(const std::string& title);

/// The end of a page begun by html_page_start.
[[nodiscard]] std::string html_page_end();

/// An 8-bit RGB colour as CSS and SVG write it: `#RRGGBB` (upper-case hex).
[[nodiscard]] std::string css_colour(const std::array<std::uint8_t, 3>& rgb);

}  // namespace terramech::io
