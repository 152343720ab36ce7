#include "terramech/io/text_table.hpp"

#include <algorithm>

namespace terramech {

std::string render_text_table(const TextTable& t, std::size_t max_width) {
  const std::size_t n = t.header.size();
  std::vector<std::size_t> width(n, 0);
  for (std::size_t c = 0; c < n; ++c)
    width[c] = t.header[c].size();
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size() && c < n; ++c)
      width[c] = std::max(width[c], row[c].size());
  }
  // Sections: the first column, then as many of the next as fit (at least one).
  std::vector<std::vector<std::size_t>> sections;
  for (std::size_t c = 1; c < n || sections.empty();) {
    std::vector<std::size_t> cols{0};
    std::size_t used = 1 + 1 + width[0];
    while (c < n && (cols.size() == 1 || used + 1 + width[c] <= max_width)) {
      used += 1 + width[c];
      cols.push_back(c++);
    }
    sections.push_back(std::move(cols));
    if (n <= 1) break;
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells,
                        const std::vector<std::size_t>& cols) {
    std::string l = " ";
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const std::size_t c = cols[k];
      const std::string& cell = c < cells.size() ? cells[c] : std::string();
      const std::size_t pad = width[c] - std::min(width[c], cell.size());
      l.push_back(' ');
      if (c < t.numeric.size() && t.numeric[c]) {
        l.append(pad, ' ');
        l.append(cell);
      } else {
        l.append(cell);
        if (k + 1 < cols.size()) l.append(pad, ' ');
      }
    }
    out += l + "\n";
  };
  for (std::size_t s = 0; s < sections.size(); ++s) {
    if (s > 0) out += "  (continued)\n";
    line(t.header, sections[s]);
    for (const auto& row : t.rows)
      line(row, sections[s]);
  }
  return out;
}

}  // namespace terramech
