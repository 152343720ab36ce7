#include "terramech/io/html_page.hpp"

#include "terramech/io/svg_plot.hpp"

namespace terramech::io {

namespace {

// The house stylesheet: the rules of every page's elements (tables of numbers, plots, maps,
// the relief image and its soil swatches, warnings, preformatted tables).
constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:2em;max-width:72em;color:#222}\n"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    "td,th{border:1px solid #ccc;padding:0.25em 0.6em}\n"
    "th{background:#f0f0f0;text-align:left}\n"
    "td.num{text-align:right;font-variant-numeric:tabular-nums}\n"
    "caption{font-weight:bold;text-align:left;padding:0.3em 0}\n"
    "pre{background:#f4f4f4;padding:1em}\n"
    "svg{display:block;margin:1em 0}\n"
    ".plots svg{display:inline-block;margin:0.5em 1em 0.5em 0;border:1px solid #eee;"
    "vertical-align:top}\n"
    ".plots.small svg{width:400px;height:250px}\n"
    "svg.map{max-width:100%;height:auto;border:1px solid #ccc}\n"
    "img.map{max-width:100%;height:auto;border:1px solid #ccc;image-rendering:pixelated;"
    "min-width:min(100%,600px)}\n"
    "img.relief{max-width:100%;height:auto;border:1px solid #ccc;image-rendering:pixelated}\n"
    ".swatch{display:inline-block;width:1.2em;height:1.2em;border:1px solid #888}\n"
    "p.warning{color:#a00}\n"
    "div.scroll{overflow-x:auto}\n";

}  // namespace

std::string html_page_start(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escape_html(title) + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n<body>\n";
}

std::string html_page_end() {
  return "</body>\n</html>\n";
}

std::string css_colour(const std::array<std::uint8_t, 3>& rgb) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string out = "#";
  for (const std::uint8_t v : rgb) {
    out += kDigits[v >> 4];
    out += kDigits[v & 15];
  }
  return out;
}

}  // namespace terramech::io
