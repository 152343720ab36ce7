#pragma once
/// @file text_table.hpp
/// Plain-text tables for the text outputs: columns padded to their widest cell (numbers right-
/// aligned), and a table wider than the page split into sections of columns that fit, each
/// repeating the first column.

#include <cstddef>
#include <string>
#include <vector>

namespace terramech {

/// A table of text cells.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header
  std::vector<bool> numeric;                   ///< per column: right-aligned
};

/// The table's lines, each at most `max_width` characters when the first column and any one
/// other fit (sections after the first are headed "(continued)"), indented by two spaces; every
/// line ends in a newline.
[[nodiscard]] std::string render_text_table(const TextTable& table, std::size_t max_width = 100);

}  // namespace terramech
