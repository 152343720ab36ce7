// ESRI ASCII grids: written by terramech, and read without GDAL in their plain form (GDAL's
// AAIGrid driver reads every other one). Loading GDAL costs about 55 ms before a byte is read
// (issue "Speed"); a small grid is read in well under a millisecond here.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "terrain/raster_internal.hpp"
#include "terramech/io/input_file.hpp"

namespace terramech::detail {

std::string encode_esri_ascii(const GridGeometry& geometry, const std::vector<double>& values) {
  std::string out;
  out.reserve(80 + values.size() * 8);
  out += "ncols " + std::to_string(geometry.columns) + "\n";
  out += "nrows " + std::to_string(geometry.rows) + "\n";
  out += "xllcorner " + shortest(geometry.x_min) + "\n";
  out += "yllcorner " + shortest(geometry.y_min()) + "\n";
  out += "cellsize " + shortest(geometry.cell_x) + "\n";
  // NaN values are holes: written as a NODATA_value below every value (-9999 when it is).
  std::string nodata;
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) {
    double lowest = 0.0;
    for (const double v : values)
      if (!std::isnan(v)) lowest = std::min(lowest, v);
    nodata = shortest(std::min(-9999.0, std::floor(lowest) - 1.0));
    out += "NODATA_value " + nodata + "\n";
  }
  for (std::size_t row = 0; row < geometry.rows; ++row) {
    for (std::size_t column = 0; column < geometry.columns; ++column) {
      if (column > 0) out += ' ';
      const double v = values[geometry.index(column, row)];
      out += std::isnan(v) ? nodata : shortest(v);
    }
    out += '\n';
  }
  return out;
}

namespace {

// A cursor over the text, line by line.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  [[nodiscard]] bool done() const { return pos_ >= text_.size(); }
  // The offset of the next line [bytes].
  [[nodiscard]] std::size_t offset() const { return pos_; }
  // The next line without its LF (and a CR before it); empty at the end.
  std::string_view next() {
    if (done()) return {};
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

// The tokens of `line` separated by blanks, into `out` (cleared); false when more than
// `most`.
bool split_tokens(std::string_view line, std::size_t most, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (out.size() == most) return false;
    out.push_back(line.substr(start, i - start));
  }
  return true;
}

// `token` as a whole finite number (std::from_chars: no sign '+', no "inf" or "nan" accepted
// as finite).
std::optional<double> parse_number(std::string_view token) {
  if (token.size() >= 498) return std::nullopt;  // GDAL's AAIGrid refuses such a token
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc{} || ptr != token.data() + token.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<std::size_t> count_token(std::string_view token) {
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc{} || ptr != token.data() + token.size() || v == 0) return std::nullopt;
  return v;
}

bool same_key(std::string_view token, std::string_view key) {
  return token.size() == key.size() &&
         std::equal(token.begin(), token.end(), key.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

// The value of a header line `KEY VALUE` whose key is one of `keys` (lower case), and which;
// empty when the line is not such a line.
std::optional<std::pair<std::size_t, std::string_view>> header_line(
    std::string_view line, std::initializer_list<std::string_view> keys) {
  std::vector<std::string_view> tokens;
  if (line.empty() || is_blank(line.front()) || !split_tokens(line, 2, tokens) ||
      tokens.size() != 2) {
    return std::nullopt;
  }
  std::size_t which = 0;
  for (const std::string_view key : keys) {
    if (same_key(tokens[0], key)) return std::pair{which, tokens[1]};
    ++which;
  }
  return std::nullopt;
}

}  // namespace

std::optional<GdalRaster> decode_plain_esri_ascii(std::string_view text) {
  Lines lines(text);
  const auto ncols = header_line(lines.next(), {"ncols"});
  const auto nrows = header_line(lines.next(), {"nrows"});
  const auto x = header_line(lines.next(), {"xllcorner", "xllcenter"});
  const auto y = header_line(lines.next(), {"yllcorner", "yllcenter"});
  const auto cellsize = header_line(lines.next(), {"cellsize"});
  if (!ncols || !nrows || !x || !y || !cellsize || x->first != y->first) return std::nullopt;
  const auto columns = count_token(ncols->second);
  const auto rows = count_token(nrows->second);
  const auto x0 = parse_number(x->second);
  const auto y0 = parse_number(y->second);
  const auto cell = parse_number(cellsize->second);
  // GDAL's AAIGrid refuses more than 10^7 columns or rows.
  constexpr std::size_t kMaxSide = 10'000'000;
  if (!columns || !rows || !x0 || !y0 || !cell || !(*cell > 0.0) || *columns > kMaxSide ||
      *rows > kMaxSide || *columns * *rows > kMaxGridCells) {
    return std::nullopt;
  }
  GdalRaster out;
  std::size_t data_start = lines.offset();
  std::string_view line = lines.next();
  if (const auto nodata = header_line(line, {"nodata_value"})) {
    const auto value = parse_number(nodata->second);
    if (!value) return std::nullopt;
    out.nodata = *value;
    data_start = lines.offset();
    line = lines.next();
  }
  // GDAL looks for the header and the start of the data in the first 1024 bytes.
  if (data_start > 1000) return std::nullopt;
  // Each cell's value takes at least two bytes: a count the text cannot hold is not read.
  if (*columns * *rows > text.size() / 2 + 1) return std::nullopt;
  GridGeometry& g = out.geometry;
  g.columns = *columns;
  g.rows = *rows;
  g.cell_x = *cell;
  g.cell_y = *cell;
  // The geotransform GDAL gives: the corner, or the centre less half a cell.
  const bool centre = x->first == 1;
  g.x_min = centre ? *x0 - 0.5 * *cell : *x0;
  g.y_max = (centre ? *y0 - 0.5 * *cell : *y0) + static_cast<double>(g.rows) * *cell;
  if (!std::isfinite(g.x_min) || !std::isfinite(g.y_max)) return std::nullopt;
  // A global grid (whole degrees of longitude from -180): GDAL corrects its cell size to
  // 360 / ncols, so it is left to GDAL.
  if (g.columns % 360 == 0 && std::fabs(g.x_min + 180.0) < 1e-6) return std::nullopt;
  out.values.reserve(g.cells());  // at most text.size() / 2 + 1 (above)
  std::vector<std::string_view> tokens;
  tokens.reserve(std::min(g.columns, line.size() / 2 + 1));
  for (std::size_t row = 0; row < g.rows; ++row, line = lines.next()) {
    if (!split_tokens(line, g.columns, tokens) || tokens.size() != g.columns) return std::nullopt;
    for (const std::string_view token : tokens) {
      const auto v = parse_number(token);
      if (!v) return std::nullopt;
      out.values.push_back(*v);
    }
  }
  // Nothing but blank lines after the last row.
  for (;; line = lines.next()) {
    if (!split_tokens(line, 0, tokens)) return std::nullopt;
    if (lines.done()) return out;
  }
}

namespace {

// The largest `.asc` read without GDAL [bytes].
constexpr std::size_t kMaxPlainAsciiBytes = std::size_t{64} << 20;

// Whether GDAL would look beside `path` for a projection file (`.prj`, in either case).
bool has_projection_file(const std::filesystem::path& path) {
  for (const char* ext : {".prj", ".PRJ"}) {
    std::filesystem::path prj = path;
    prj.replace_extension(ext);
    std::error_code ec;
    if (std::filesystem::exists(prj, ec) || ec) return true;
  }
  return false;
}

}  // namespace

GdalRaster read_raster_band(const std::filesystem::path& path) {
  const std::string name = path.string();
  const bool local = name.rfind("/vsi", 0) != 0 && name.find("://") == std::string::npos;
  if (local && lower_extension(path) == ".asc" && !has_projection_file(path)) {
    check_readable_file(path);
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes <= kMaxPlainAsciiBytes) {
      if (auto raster = decode_plain_esri_ascii(read_binary_file(path, kMaxPlainAsciiBytes))) {
        return std::move(*raster);
      }
    }
  }
  return read_gdal_raster(path);
}

}  // namespace terramech::detail
