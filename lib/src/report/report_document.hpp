#pragma once
// The report as a document of headings, paragraphs and tables, so that the text, Markdown and
// HTML renderers show the same content. Internal to the library.

#include <functional>
#include <string>
#include <vector>

#include "terramech/report/report.hpp"

namespace terramech::detail {

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> numeric;  ///< per column: right-aligned
};

struct Block {
  enum class Kind { heading, paragraph, table, plots } kind = Kind::paragraph;
  int level = 1;     ///< headings
  std::string text;  ///< heading and paragraph text
  Table table;
  std::size_t soil = 0;  ///< plots: which soil (all soils when the report has one plot set)
};

using Document = std::vector<Block>;

inline Block heading(int level, std::string text) {
  Block b;
  b.kind = Block::Kind::heading;
  b.level = level;
  b.text = std::move(text);
  return b;
}

inline Block paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::paragraph;
  b.text = std::move(text);
  return b;
}

inline Block table(Table t) {
  Block b;
  b.kind = Block::Kind::table;
  b.table = std::move(t);
  return b;
}

/// The report's content. `with_plots` inserts plot placeholders for the HTML renderer.
[[nodiscard]] Document report_document(const Report& report, bool with_plots);

[[nodiscard]] std::string render_text(const Document& doc);
[[nodiscard]] std::string render_markdown(const Document& doc);
/// A self-contained HTML page; `plots` renders each plots block.
[[nodiscard]] std::string render_html(const Document& doc,
                                      const std::function<std::string(const Block&)>& plots);

}  // namespace terramech::detail
