// 16-bit binary PGM (P5) and the YAML sidecars of terramech's PGM rasters.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "io/yaml_fields.hpp"
#include "terrain/raster_internal.hpp"
#include "terramech/error.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace {

const std::string kDemFormat = "terramech-pgm-dem";
const std::string kSoilFormat = "terramech-soil-map";
// The largest |coordinate| and |height| a sidecar may give [m].
constexpr double kMaxCoordinate = 1e8;
constexpr double kMaxHeight = 1e7;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads the header of a PGM: whitespace and `#` comments between decimal numbers.
class Header {
 public:
  Header(std::string_view bytes, const std::string& origin) : bytes_(bytes), origin_(origin) {}

  std::size_t number(const char* what, std::size_t max) {
    skip();
    std::size_t value = 0;
    const std::size_t start = at_;
    while (at_ < bytes_.size() && bytes_[at_] >= '0' && bytes_[at_] <= '9') {
      value = value * 10 + static_cast<std::size_t>(bytes_[at_] - '0');
      if (value > max) {
        throw InputError(origin_ + ": the PGM " + what + " must be at most " + std::to_string(max));
      }
      ++at_;
    }
    if (at_ == start) {
      throw InputError(origin_ + ": not a PGM image: the header has no " + what);
    }
    return value;
  }
  // The single whitespace byte after maxval; returns the offset of the pixel data.
  std::size_t data_start() {
    if (at_ >= bytes_.size() || !is_space(bytes_[at_])) {
      throw InputError(origin_ + ": not a PGM image: no whitespace after maxval");
    }
    return at_ + 1;
  }

 private:
  void skip() {
    while (at_ < bytes_.size()) {
      if (is_space(bytes_[at_])) {
        ++at_;
      } else if (bytes_[at_] == '#') {
        while (at_ < bytes_.size() && bytes_[at_] != '\n')
          ++at_;
      } else {
        break;
      }
    }
  }
  std::string_view bytes_;
  const std::string& origin_;
  std::size_t at_ = 2;
};

// A length read from a sidecar, for messages.
std::string shortest_or_text(double metres) {
  return std::isfinite(metres) ? shortest(metres) + " m" : "a value that is not finite";
}

// The geometry keys of a PGM sidecar.
GridGeometry read_grid_geometry(Fields& f, std::size_t columns, std::size_t rows) {
  GridGeometry g;
  g.columns = columns;
  g.rows = rows;
  g.cell_x = f.quantity("cell_size_x", QuantityKind::length);
  f.require(std::isfinite(g.cell_x) && g.cell_x > 0 && g.cell_x <= kMaxCoordinate, "cell_size_x",
            "a length above 0 m and at most 1e8 m", shortest_or_text(g.cell_x));
  g.cell_y = f.quantity("cell_size_y", QuantityKind::length);
  f.require(std::isfinite(g.cell_y) && g.cell_y > 0 && g.cell_y <= kMaxCoordinate, "cell_size_y",
            "a length above 0 m and at most 1e8 m", shortest_or_text(g.cell_y));
  g.x_min = f.quantity("x_min", QuantityKind::length);
  f.require(std::isfinite(g.x_min) && std::fabs(g.x_min) <= kMaxCoordinate, "x_min",
            "a length from -1e8 m to 1e8 m", shortest_or_text(g.x_min));
  g.y_max = f.quantity("y_max", QuantityKind::length);
  f.require(std::isfinite(g.y_max) && std::fabs(g.y_max) <= kMaxCoordinate, "y_max",
            "a length from -1e8 m to 1e8 m", shortest_or_text(g.y_max));
  return g;
}

void check_format(Fields& f, const std::string& expected) {
  const std::string format = f.string("format");
  if (format != expected) {
    std::string message = "must be \"";
    message += expected;
    message += "\", got \"";
    message += one_line(format);
    message += "\"";
    f.fail("format", message);
  }
}

// The `soils:` table: a mapping from index 0..n-1 to soil ids.
std::vector<std::string> read_soils(Fields& f) {
  const YAML::Node table = f.node("soils");
  if (!table.IsDefined() || table.IsNull()) {
    throw InputError(f.origin() + ":" + std::to_string(f.line_of("format")) +
                     ": soils: missing required section (index: soil id)");
  }
  if (!table.IsMap() || table.size() == 0) {
    f.fail("soils", "must be a mapping from index (0, 1, ...) to soil id, got " + given(table));
  }
  if (table.size() > 65536)
    f.fail("soils", "at most 65536 soils, got " + std::to_string(table.size()));
  std::vector<std::string> soils(table.size());
  std::vector<bool> seen(table.size(), false);
  for (auto it = table.begin(); it != table.end(); ++it) {
    const std::string line = std::to_string(it->first.Mark().line + 1);
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    std::size_t index = 0;
    bool ok = !key.empty() && key.size() <= 5;
    for (const char c : key) {
      ok = ok && c >= '0' && c <= '9';
      if (ok) index = index * 10 + static_cast<std::size_t>(c - '0');
    }
    if (!ok || index >= soils.size()) {
      throw InputError(f.origin() + ":" + line + ": soils: the indices must be 0 to " +
                       std::to_string(soils.size() - 1) + ", each once, got " + given(it->first));
    }
    if (seen[index]) {
      throw InputError(f.origin() + ":" + line + ": soils." + key + ": index given twice");
    }
    seen[index] = true;
    const std::string id = it->second.IsScalar() ? it->second.Scalar() : std::string();
    if (!is_valid_id(id)) {
      throw InputError(f.origin() + ":" + line + ": soils." + key +
                       ": must be a soil id ([a-z0-9][a-z0-9-_.]*, at most 100 characters), got " +
                       given(it->second));
    }
    soils[index] = id;
  }
  return soils;
}

std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

std::uint64_t fnv1a(std::uint64_t hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

std::string identity_text(const RasterIdentity& raster) {
  return "# raster_bytes and raster_fnv1a identify the raster written with this file: a raster\n"
         "# that differs (one of the two replaced without the other) is refused.\n"
         "raster_bytes: " +
         std::to_string(raster.bytes) + "\nraster_fnv1a: \"" + hex64(raster.fnv1a) + "\"\n";
}

// Throws unless the raster identity the sidecar records, if any, is `raster`'s.
void check_identity(Fields& f, const RasterIdentity& raster, const std::string& raster_origin) {
  const std::optional<std::string> bytes = f.optional_string("raster_bytes");
  const std::optional<std::string> hash = f.optional_string("raster_fnv1a");
  if (!bytes && !hash) return;  // written by hand: nothing to check
  if (!bytes || !hash) {
    f.fail(bytes ? "raster_bytes" : "raster_fnv1a",
           "raster_bytes and raster_fnv1a are given together or not at all; the other is missing");
  }
  RasterIdentity recorded;
  const auto [bytes_end, bytes_ec] =
      std::from_chars(bytes->data(), bytes->data() + bytes->size(), recorded.bytes);
  f.require(bytes_ec == std::errc{} && bytes_end == bytes->data() + bytes->size(), "raster_bytes",
            "a whole number of bytes", quoted_line(*bytes));
  const auto [hash_end, hash_ec] =
      std::from_chars(hash->data(), hash->data() + hash->size(), recorded.fnv1a, 16);
  f.require(hash->size() == 16 && hash_ec == std::errc{} && hash_end == hash->data() + 16,
            "raster_fnv1a", "16 hexadecimal digits", quoted_line(*hash));
  if (recorded.bytes != raster.bytes || recorded.fnv1a != raster.fnv1a) {
    f.fail("raster_fnv1a",
           "the sidecar was written with a raster of " + std::to_string(recorded.bytes) +
               " bytes (FNV-1a " + hex64(recorded.fnv1a) + "), but \"" + one_line(raster_origin) +
               "\" has " + std::to_string(raster.bytes) + " bytes (FNV-1a " + hex64(raster.fnv1a) +
               "): the pair is from two different writes (one interrupted?); "
               "write the raster again");
  }
}

}  // namespace

RasterIdentity raster_identity(std::string_view bytes) {
  return {bytes.size(), fnv1a(kFnvOffset, bytes)};
}

RasterIdentity file_identity(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  RasterIdentity out{0, kFnvOffset};
  std::vector<char> buffer(std::size_t{1} << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    out.fnv1a = fnv1a(out.fnv1a, std::string_view(buffer.data(), n));
    out.bytes += n;
  }
  if (in.bad() || !in.eof()) {
    throw InputError(one_line(path.string()) + ": cannot read the raster to check its sidecar");
  }
  return out;
}

std::string encode_pgm(std::size_t columns, std::size_t rows,
                       const std::vector<std::uint16_t>& values) {
  std::string out = "P5\n";
  out.append(std::to_string(columns)).append(" ").append(std::to_string(rows));
  out.append("\n65535\n");
  const std::size_t header = out.size();
  out.resize(header + 2 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[header + 2 * i] = static_cast<char>(values[i] >> 8);
    out[header + 2 * i + 1] = static_cast<char>(values[i] & 0xff);
  }
  return out;
}

PgmImage decode_pgm(std::string_view bytes, const std::string& origin) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(origin + ": not a PGM image (it must start with \"P5\")");
  }
  if (bytes[1] == '2') {
    throw InputError(origin + ": a text PGM (P2); only binary PGM (P5) is read");
  }
  Header header(bytes, origin);
  PgmImage image;
  image.columns = header.number("width", kMaxGridCells);
  image.rows = header.number("height", kMaxGridCells);
  image.maxval = static_cast<unsigned>(header.number("maxval", 65535));
  if (image.columns == 0 || image.rows == 0 || image.maxval == 0) {
    throw InputError(origin + ": the PGM width, height and maxval must be at least 1, got " +
                     std::to_string(image.columns) + ", " + std::to_string(image.rows) + ", " +
                     std::to_string(image.maxval));
  }
  if (image.columns * image.rows > kMaxGridCells) {
    throw InputError(origin + ": " + std::to_string(image.columns) + " x " +
                     std::to_string(image.rows) + " cells, more than the " +
                     std::to_string(kMaxGridCells) + " a raster may have");
  }
  const std::size_t start = header.data_start();
  const std::size_t sample = image.maxval < 256 ? 1 : 2;
  const std::size_t cells = image.columns * image.rows;
  const std::size_t expected = cells * sample;
  const std::size_t got = bytes.size() - std::min(start, bytes.size());
  if (got != expected) {
    throw InputError(origin + ": the PGM has " + std::to_string(got) +
                     " bytes of pixel data, expected " + std::to_string(expected) + " (" +
                     std::to_string(image.columns) + " x " + std::to_string(image.rows) + " x " +
                     std::to_string(sample) +
                     (got < expected ? "): truncated" : "): trailing bytes"));
  }
  image.values.resize(cells);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + start);
  for (std::size_t i = 0; i < cells; ++i) {
    const unsigned v = sample == 1 ? data[i] : (unsigned{data[2 * i]} << 8) | data[2 * i + 1];
    if (v > image.maxval) {
      throw InputError(origin + ": column " + std::to_string(i % image.columns) + ", row " +
                       std::to_string(i / image.columns) + " is " + std::to_string(v) +
                       ", above the maxval " + std::to_string(image.maxval));
    }
    image.values[i] = static_cast<std::uint16_t>(v);
  }
  return image;
}

std::string dem_sidecar_text(const GridGeometry& g, double height_offset, double height_step,
                             const RasterIdentity& raster) {
  std::ostringstream out;
  out << "# The PGM beside this file is a digital elevation model (16-bit counts):\n"
      << "# height = height_offset + count * height_step; row 0 is the northern row.\n"
      << "format: " << kDemFormat << "\n"
      << "cell_size_x: " << shortest(g.cell_x) << " m\n"
      << "cell_size_y: " << shortest(g.cell_y) << " m\n"
      << "x_min: " << shortest(g.x_min) << " m\n"
      << "y_max: " << shortest(g.y_max) << " m\n"
      << "height_offset: " << shortest(height_offset) << " m\n"
      << "height_step: " << shortest(height_step) << " m\n"
      << identity_text(raster);
  return out.str();
}

std::string soil_sidecar_text(const GridGeometry* g, const std::vector<std::string>& soils,
                              const RasterIdentity& raster) {
  std::ostringstream out;
  out << "# The raster beside this file is a soil map: each cell is an index into `soils`.\n"
      << "format: " << kSoilFormat << "\n";
  if (g != nullptr) {
    out << "cell_size_x: " << shortest(g->cell_x) << " m\n"
        << "cell_size_y: " << shortest(g->cell_y) << " m\n"
        << "x_min: " << shortest(g->x_min) << " m\n"
        << "y_max: " << shortest(g->y_max) << " m\n";
  }
  out << identity_text(raster) << "soils:\n";
  for (std::size_t i = 0; i < soils.size(); ++i)
    out << "  " << i << ": " << soils[i] << "\n";
  return out.str();
}

HeightGrid decode_pgm_dem(std::string_view pgm, const std::string& pgm_origin,
                          std::string_view sidecar, const std::string& sidecar_origin) {
  Fields f(load_yaml_text(sidecar, sidecar_origin), one_line(sidecar_origin), "");
  check_format(f, kDemFormat);
  const PgmImage image = decode_pgm(pgm, pgm_origin);
  check_identity(f, raster_identity(pgm), pgm_origin);
  HeightGrid grid;
  grid.geometry = read_grid_geometry(f, image.columns, image.rows);
  const double offset = f.quantity("height_offset", QuantityKind::length);
  f.require(std::isfinite(offset) && std::fabs(offset) <= kMaxHeight, "height_offset",
            "a length from -1e7 m to 1e7 m", shortest_or_text(offset));
  const double step = f.quantity("height_step", QuantityKind::length);
  f.require(std::isfinite(step) && step >= 0 && step * 65535.0 <= kMaxHeight, "height_step",
            "a length from 0 m to 152 m (65535 steps within 1e7 m)", shortest_or_text(step));
  f.finish();
  grid.heights.resize(image.values.size());
  for (std::size_t i = 0; i < image.values.size(); ++i)
    grid.heights[i] = offset + static_cast<double>(image.values[i]) * step;
  return grid;
}

std::vector<std::string> parse_soil_sidecar(std::string_view sidecar,
                                            const std::string& sidecar_origin,
                                            const RasterIdentity& raster,
                                            const std::string& raster_origin) {
  Fields f(load_yaml_text(sidecar, sidecar_origin), one_line(sidecar_origin), "");
  check_format(f, kSoilFormat);
  check_identity(f, raster, raster_origin);
  std::vector<std::string> soils = read_soils(f);
  f.finish();
  return soils;
}

SoilMap decode_pgm_soil_map(std::string_view pgm, const std::string& pgm_origin,
                            std::string_view sidecar, const std::string& sidecar_origin) {
  Fields f(load_yaml_text(sidecar, sidecar_origin), one_line(sidecar_origin), "");
  check_format(f, kSoilFormat);
  const PgmImage image = decode_pgm(pgm, pgm_origin);
  check_identity(f, raster_identity(pgm), pgm_origin);
  SoilMap map;
  map.geometry = read_grid_geometry(f, image.columns, image.rows);
  map.soils = read_soils(f);
  f.finish();
  const std::vector<double> cells(image.values.begin(), image.values.end());
  check_soil_cells(map.geometry, cells, map.soils.size(), pgm_origin);
  map.cells = image.values;
  return map;
}

}  // namespace terramech::detail
