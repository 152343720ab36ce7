// Raster files of the terrain layer: round trips of DEMs and soil maps in GeoTIFF, ESRI ASCII
// and PGM, known values of hand-written files, the errors of bad files, and the file-safety
// property (nothing but the output and its sidecar is ever created, nothing on failure).
#include <catch2/catch.hpp>

#include <cpl_conv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>

#include "support.hpp"
#include "terrain/raster_internal.hpp"
#include "terramech/error.hpp"
#include "terramech/terrain/raster_io.hpp"

using Catch::Matchers::Contains;
using test_support::slurp;
using test_support::TempDir;
namespace fs = std::filesystem;
using namespace terramech;

namespace {

// A 5 x 3 DEM with non-square cells, a georeferenced origin and heights of every sign.
HeightGrid sample_dem() {
  HeightGrid g;
  g.geometry = {5, 3, 0.05, 0.1, 100.0, 200.0, {}};
  for (std::size_t i = 0; i < g.geometry.cells(); ++i)
    g.heights.push_back(-1.0 + 0.123456789 * static_cast<double>(i * i) / 3.0);
  return g;
}

HeightGrid square(HeightGrid g) {
  g.geometry.cell_y = g.geometry.cell_x;
  return g;
}

// The 64-bit FNV-1a hash of `bytes` in 16 hexadecimal digits, computed here independently of
// the library's.
std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

SoilMap sample_soils() {
  SoilMap m;
  m.geometry = {4, 2, 0.5, 0.5, -10.0, 5.0, {}};
  m.soils = {"marssim-sand", "jsc-1a", "bedrock"};
  m.cells = {0, 1, 2, 0, 2, 2, 1, 0};
  return m;
}

// The names in `dir`.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// The message of the InputError `f` throws; fails the test when it throws nothing.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return "";
}

// Checks that the error of `f` is one line naming `file`.
template <typename F>
std::string check_error(F&& f, const std::string& file) {
  const std::string message = error_of(f);
  INFO(message);
  CHECK(message.find('\n') == std::string::npos);
  CHECK_THAT(message, Contains(file));
  return message;
}

void check_same_geometry(const GridGeometry& a, const GridGeometry& b) {
  CHECK(a.columns == b.columns);
  CHECK(a.rows == b.rows);
  CHECK(a.cell_x == Approx(b.cell_x).epsilon(1e-12));
  CHECK(a.cell_y == Approx(b.cell_y).epsilon(1e-12));
  CHECK(a.x_min == Approx(b.x_min).epsilon(1e-12));
  CHECK(a.y_max == Approx(b.y_max).epsilon(1e-12));
}

// Writes a GeoTIFF with GDAL directly (for files terramech would not write).
void gdal_tiff(const fs::path& path, int columns, int rows, const double* geotransform,
               int epsg = 0) {
  GDALAllRegister();
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), columns, rows, 1,
                               GDT_Float32, nullptr);
  REQUIRE(ds != nullptr);
  if (geotransform != nullptr)
    CHECK(GDALSetGeoTransform(ds, const_cast<double*>(geotransform)) == CE_None);
  if (epsg != 0) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    REQUIRE(OSRImportFromEPSG(srs, epsg) == OGRERR_NONE);
    CHECK(GDALSetSpatialRef(ds, srs) == CE_None);
    OSRDestroySpatialReference(srs);
  }
  std::vector<float> data(static_cast<std::size_t>(columns * rows), 1.5f);
  CHECK(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, columns, rows, data.data(), columns,
                     rows, GDT_Float32, 0, 0) == CE_None);
  GDALClose(ds);
}

// The bytes of a little-endian TIFF of `columns` x `rows` Float64 cells stored in one tile of
// `tile` x `tile` cells, all zero, whose data is cut to 64 bytes when the tile is larger: baseline
// TIFF 6.0 tags (ImageWidth 256 ... SampleFormat 339, TileWidth 322 ... TileByteCounts 325).
std::string tiff_with_one_tile(std::uint32_t columns, std::uint32_t rows, std::uint32_t tile) {
  std::string out("II*\0", 4);
  auto u16 = [&](std::uint32_t v) {
    out += static_cast<char>(v & 0xff);
    out += static_cast<char>((v >> 8) & 0xff);
  };
  auto u32 = [&](std::uint32_t v) {
    u16(v & 0xffff);
    u16(v >> 16);
  };
  const std::uint32_t data_bytes = tile <= 64 ? tile * tile * 8 : 64;
  u32(8 + data_bytes);  // the directory follows the data
  out.append(data_bytes, '\0');
  // (tag, type 3 = SHORT or 4 = LONG, value), sorted by tag.
  const std::uint32_t entries[][3] = {{256, 4, columns}, {257, 4, rows},       {258, 3, 64},
                                      {259, 3, 1},       {262, 3, 1},          {277, 3, 1},
                                      {284, 3, 1},       {322, 4, tile},       {323, 4, tile},
                                      {324, 4, 8},       {325, 4, data_bytes}, {339, 3, 3}};
  u16(static_cast<std::uint32_t>(std::size(entries)));
  for (const auto& e : entries) {
    u16(e[0]);
    u16(e[1]);
    u32(1);
    if (e[1] == 3) {
      u16(e[2]);
      u16(0);
    } else {
      u32(e[2]);
    }
  }
  u32(0);
  return out;
}

}  // namespace

TEST_CASE("the format of an output comes from its extension") {
  CHECK(raster_format_for("a/site.tif", "-o") == RasterFormat::geotiff);
  CHECK(raster_format_for("site.TIFF", "-o") == RasterFormat::geotiff);
  CHECK(raster_format_for("site.asc", "-o") == RasterFormat::esri_ascii);
  CHECK(raster_format_for("site.pgm", "-o") == RasterFormat::pgm);
  CHECK(raster_sidecar_path("d/site.pgm") == fs::path("d/site.pgm.yaml"));
  const std::string message = error_of([] { (void)raster_format_for("site.png", "--dem"); });
  CHECK_THAT(message, Contains("--dem:"));
  CHECK_THAT(message, Contains(".tif, .tiff"));
  CHECK_THAT(message, Contains(".asc"));
  CHECK_THAT(message, Contains(".pgm"));
  CHECK_THAT(message, Contains("got \".png\""));
  CHECK_THAT(error_of([] { (void)raster_format_for("site", "-o"); }), Contains("got none"));
}

TEST_CASE("a DEM round-trips through GeoTIFF exactly in Float32, geometry included") {
  const TempDir dir;
  const HeightGrid dem = sample_dem();
  const fs::path file = dir.path() / "site.tif";
  write_dem(file, dem, "-o");
  CHECK(slurp(file).substr(0, 4) == std::string("II*\0", 4));
  const HeightGrid back = read_dem(file);
  check_same_geometry(back.geometry, dem.geometry);
  CHECK(back.geometry.cell_x == dem.geometry.cell_x);
  CHECK(back.geometry.y_max == dem.geometry.y_max);
  REQUIRE(back.heights.size() == dem.heights.size());
  for (std::size_t i = 0; i < dem.heights.size(); ++i)
    CHECK(back.heights[i] == static_cast<double>(static_cast<float>(dem.heights[i])));
  CHECK(listing(dir.path()) == std::set<std::string>{"site.tif"});
}

TEST_CASE("a DEM round-trips through ESRI ASCII as printed (exactly), square cells only") {
  const TempDir dir;
  const HeightGrid dem = square(sample_dem());
  const fs::path file = dir.path() / "site.asc";
  write_dem(file, dem, "-o");
  const std::string text = slurp(file);
  CHECK(text.rfind("ncols 5\nnrows 3\nxllcorner 100\nyllcorner 199.85\ncellsize 0.05\n-1 ", 0) ==
        0);
  const HeightGrid back = read_dem(file);
  check_same_geometry(back.geometry, dem.geometry);
  CHECK(back.heights == dem.heights);  // shortest round-trip text, read as Float64

  const fs::path other = dir.path() / "other.asc";
  const std::string message =
      check_error([&] { write_dem(other, sample_dem(), "-o"); }, "other.asc");
  CHECK_THAT(message, Contains("square cells, got 0.05 m by 0.1 m"));
  CHECK(listing(dir.path()) == std::set<std::string>{"site.asc"});
}

TEST_CASE("a DEM round-trips through PGM within half a step, with its sidecar") {
  const TempDir dir;
  const HeightGrid dem = sample_dem();
  const fs::path file = dir.path() / "site.pgm";
  write_dem(file, dem, "-o");
  CHECK(listing(dir.path()) == std::set<std::string>{"site.pgm", "site.pgm.yaml"});
  const std::string pgm = slurp(file);
  CHECK(pgm.rfind("P5\n5 3\n65535\n", 0) == 0);
  CHECK(pgm.size() == 13 + 2 * 15);
  CHECK(pgm.substr(13, 2) == std::string("\0\0", 2));      // the lowest height: count 0
  CHECK(pgm.substr(41, 2) == std::string("\xff\xff", 2));  // the highest: 65535, big-endian
  const std::string sidecar = slurp(dir.path() / "site.pgm.yaml");
  CHECK_THAT(sidecar, Contains("format: terramech-pgm-dem\n"));
  CHECK_THAT(sidecar, Contains("cell_size_x: 0.05 m\n"));
  CHECK_THAT(sidecar, Contains("cell_size_y: 0.1 m\n"));
  CHECK_THAT(sidecar, Contains("x_min: 100 m\n"));
  CHECK_THAT(sidecar, Contains("y_max: 200 m\n"));
  CHECK_THAT(sidecar, Contains("height_offset: -1 m\n"));
  CHECK_THAT(sidecar, Contains("height_step: "));
  const HeightGrid back = read_dem(file);
  CHECK(back.geometry.columns == 5);
  CHECK(back.geometry.rows == 3);
  CHECK(back.geometry.cell_x == 0.05);
  CHECK(back.geometry.cell_y == 0.1);
  CHECK(back.geometry.x_min == 100.0);
  CHECK(back.geometry.y_max == 200.0);
  const double step = (dem.heights.back() - dem.heights.front()) / 65535.0;
  for (std::size_t i = 0; i < dem.heights.size(); ++i)
    CHECK(std::fabs(back.heights[i] - dem.heights[i]) <= 0.5 * step * (1 + 1e-9));
  CHECK(back.heights.front() == dem.heights.front());
  CHECK(back.heights.back() == Approx(dem.heights.back()).epsilon(1e-14));
}

TEST_CASE("a flat DEM writes a PGM with step 0 that reads back exactly") {
  const TempDir dir;
  HeightGrid dem;
  dem.geometry = {2, 2, 1.0, 1.0, 0.0, 2.0, {}};
  dem.heights = {3.25, 3.25, 3.25, 3.25};
  write_dem(dir.path() / "flat.pgm", dem, "-o");
  CHECK_THAT(slurp(dir.path() / "flat.pgm.yaml"), Contains("height_step: 0 m\n"));
  CHECK(read_dem(dir.path() / "flat.pgm").heights == dem.heights);
}

TEST_CASE("writing the same raster twice gives identical bytes") {
  const TempDir dir;
  const HeightGrid dem = sample_dem();
  const SoilMap soils = sample_soils();
  for (const char* ext : {".tif", ".pgm"}) {
    write_dem(dir.path() / (std::string("a") + ext), dem, "-o");
    write_dem(dir.path() / (std::string("b") + ext), dem, "-o");
    INFO(ext);
    CHECK(slurp(dir.path() / (std::string("a") + ext)) ==
          slurp(dir.path() / (std::string("b") + ext)));
  }
  write_dem(dir.path() / "a.asc", square(dem), "-o");
  write_dem(dir.path() / "b.asc", square(dem), "-o");
  CHECK(slurp(dir.path() / "a.asc") == slurp(dir.path() / "b.asc"));
  write_soil_map(dir.path() / "sa.tif", soils, "-o");
  write_soil_map(dir.path() / "sb.tif", soils, "-o");
  CHECK(slurp(dir.path() / "sa.tif") == slurp(dir.path() / "sb.tif"));
  CHECK(slurp(dir.path() / "a.pgm.yaml") == slurp(dir.path() / "b.pgm.yaml"));
  const std::vector<std::uint8_t> rgb(4 * 3 * 3, 77);
  CHECK(encode_png_rgb(4, 3, rgb) == encode_png_rgb(4, 3, rgb));
}

TEST_CASE("a hand-written ESRI ASCII grid reads with its known values and geometry") {
  const TempDir dir;
  const fs::path file = dir.write("known.asc",
                                  "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 0.5\n"
                                  "NODATA_value -9999\n1 2 3\n4 5 6.25\n");
  const HeightGrid dem = read_dem(file);
  CHECK(dem.geometry.columns == 3);
  CHECK(dem.geometry.rows == 2);
  CHECK(dem.geometry.cell_x == 0.5);
  CHECK(dem.geometry.cell_y == 0.5);
  CHECK(dem.geometry.x_min == 10.0);
  CHECK(dem.geometry.y_max == 21.0);
  CHECK(dem.heights == std::vector<double>{1, 2, 3, 4, 5, 6.25});
  CHECK(dem.at(2, 1) == 6.25);
  CHECK(listing(dir.path()) == std::set<std::string>{"known.asc"});  // no .aux.xml
}

namespace {

// What GDAL's AAIGrid driver reads from an ESRI ASCII grid in Float64, opened here directly
// (not through the library): the geotransform, band 1 and its nodata value.
struct GdalAscii {
  bool opened = false;
  double gt[6] = {0, 0, 0, 0, 0, 0};
  std::vector<double> values;
  std::optional<double> nodata;
  int columns = 0;
  int rows = 0;
};

GdalAscii gdal_ascii(const fs::path& path) {
  GDALAllRegister();
  GdalAscii out;
  const char* const drivers[] = {"AAIGrid", nullptr};
  const char* const options[] = {"DATATYPE=Float64", nullptr};
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetH ds =
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, drivers, options, nullptr);
  // (a header that claims more than a million cells is not read here)
  if (ds != nullptr &&
      static_cast<double>(GDALGetRasterXSize(ds)) * GDALGetRasterYSize(ds) <= 1e6) {
    out.columns = GDALGetRasterXSize(ds);
    out.rows = GDALGetRasterYSize(ds);
    out.values.resize(static_cast<std::size_t>(out.columns) * static_cast<std::size_t>(out.rows));
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    out.opened = GDALGetGeoTransform(ds, out.gt) == CE_None &&
                 GDALRasterIO(band, GF_Read, 0, 0, out.columns, out.rows, out.values.data(),
                              out.columns, out.rows, GDT_Float64, 0, 0) == CE_None;
    int has = 0;
    const double nodata = GDALGetRasterNoDataValue(band, &has);
    if (has != 0) out.nodata = nodata;
    GDALClose(ds);
  }
  CPLPopErrorHandler();
  return out;
}

// Checks that the grid read without GDAL is, to the bit, what GDAL reads.
void check_as_gdal_reads(const detail::GdalRaster& mine, const GdalAscii& gdal) {
  REQUIRE(gdal.opened);
  const GridGeometry& g = mine.geometry;
  CHECK(g.columns == static_cast<std::size_t>(gdal.columns));
  CHECK(g.rows == static_cast<std::size_t>(gdal.rows));
  CHECK(g.x_min == gdal.gt[0]);
  CHECK(g.cell_x == gdal.gt[1]);
  CHECK(gdal.gt[2] == 0.0);
  CHECK(g.y_max == gdal.gt[3]);
  CHECK(gdal.gt[4] == 0.0);
  CHECK(g.cell_y == -gdal.gt[5]);
  CHECK(mine.values == gdal.values);
  CHECK(mine.nodata == gdal.nodata);
  CHECK(mine.scale == 1.0);
  CHECK(mine.offset == 0.0);
  CHECK(mine.unit.empty());
  CHECK(mine.description.empty());
  CHECK_FALSE(mine.soils.has_value());
  CHECK(g.crs.empty());
}

}  // namespace

TEST_CASE("a plain ESRI ASCII grid is read without GDAL exactly as GDAL reads it") {
  // 400 grids of 1 to 9 cells a side, in every variation of the plain form: keys in any case,
  // corner or centre, with and without NODATA_value, numbers as integers, decimals and
  // exponents, blanks and tabs, LF or CRLF, a leading blank on rows (GDAL writes one), blank
  // lines at the end, and no final line end.
  std::mt19937_64 rng(20261225);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const TempDir dir;
  for (int k = 0; k < 400; ++k) {
    const std::size_t columns = 1 + pick(9);
    const std::size_t rows = 1 + pick(9);
    const std::string eol = pick(2) == 0 ? "\n" : "\r\n";
    const std::string gap = std::vector<std::string>{" ", "  ", "\t", " \t "}[pick(4)];
    const auto key = [&](std::string name) {
      if (pick(3) == 0) {
        for (char& c : name)
          c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
      return name;
    };
    const auto number = [&](double v) {
      char text[64];
      switch (pick(4)) {
        case 0:
          std::snprintf(text, sizeof text, "%.0f", v);
          break;
        case 1:
          std::snprintf(text, sizeof text, "%.3f", v);
          break;
        case 2:
          std::snprintf(text, sizeof text, "%.6e", v);
          break;
        default:
          std::snprintf(text, sizeof text, "%.17g", v);
          break;
      }
      return std::string(text);
    };
    const bool centre = pick(2) == 0;
    const std::string cell =
        std::vector<std::string>{"1", "0.1", "0.37", "2.500000", "30", "1e-1", "5E2"}[pick(7)];
    std::string text = key("ncols") + gap + std::to_string(columns) + eol + key("nrows") + gap +
                       std::to_string(rows) + eol;
    text += key(centre ? "xllcenter" : "xllcorner") + gap + number(uniform(-1e6, 1e6)) + eol;
    text += key(centre ? "yllcenter" : "yllcorner") + gap + number(uniform(-1e6, 1e6)) + eol;
    text += key("cellsize") + gap + cell + eol;
    const bool nodata = pick(2) == 0;
    if (nodata) text += key("NODATA_value") + gap + "-9999" + eol;
    for (std::size_t r = 0; r < rows; ++r) {
      if (pick(4) == 0) text += ' ';
      for (std::size_t c = 0; c < columns; ++c) {
        if (c > 0) text += gap;
        text += nodata && pick(8) == 0 ? "-9999" : number(uniform(-5000.0, 5000.0));
      }
      if (pick(4) == 0) text += gap;
      if (r + 1 < rows || pick(4) != 0) text += eol;
    }
    if (text.back() == '\n' && pick(4) == 0) text += eol + eol;
    INFO("grid " << k << ":\n" << text);
    const auto mine = detail::decode_plain_esri_ascii(text);
    REQUIRE(mine.has_value());
    const fs::path file = dir.write("g" + std::to_string(k) + ".asc", text);
    check_as_gdal_reads(*mine, gdal_ascii(file));
    // The library's reader takes this path: the same grid as through the GDAL module.
    const detail::GdalRaster read = detail::read_raster_band(file);
    const detail::GdalRaster through_gdal = detail::read_gdal_raster(file);
    CHECK(read.values == through_gdal.values);
    CHECK(read.nodata == through_gdal.nodata);
    CHECK(read.geometry.x_min == through_gdal.geometry.x_min);
    CHECK(read.geometry.y_max == through_gdal.geometry.y_max);
  }
}

TEST_CASE("an ESRI ASCII grid in any other form is left to GDAL, which reads it or says why") {
  const std::string head = "ncols 2\nnrows 2\nxllcorner 1\nyllcorner 2\ncellsize 0.5\n";
  const TempDir dir;
  struct Case {
    std::string name;
    std::string text;
    bool gdal_reads;
  };
  const std::vector<Case> cases = {
      {"rows wrapped", head + "1 2 3\n4\n", true},
      {"one line of data", head + "1 2 3 4\n", true},
      {"dx and dy", "ncols 2\nnrows 2\nxllcorner 1\nyllcorner 2\ndx 0.5\ndy 0.25\n1 2\n3 4\n",
       true},
      {"keys in another order",
       "nrows 2\nncols 2\nxllcorner 1\nyllcorner 2\ncellsize 0.5\n1 2\n3 4\n", true},
      {"a plus sign", head + "+1 2\n3 4\n", true},
      {"a BOM", "\xEF\xBB\xBF" + head + "1 2\n3 4\n", false},
      {"a value short", head + "1 2\n3\n", true},
      {"a value over", head + "1 2\n3 4\n5\n", true},
      {"a word", head + "1 2\n3 x\n", true},
      {"corner and centre mixed",
       "ncols 2\nnrows 2\nxllcorner 1\nyllcenter 2\ncellsize 0.5\n1 2\n3 4\n", true},
      {"a count not whole",
       "ncols 2.0\nnrows 2\nxllcorner 1\nyllcorner 2\ncellsize 0.5\n1 2\n3 4\n", true},
      {"no cells", "ncols 0\nnrows 2\nxllcorner 1\nyllcorner 2\ncellsize 0.5\n", false},
      {"a cell size of 0", "ncols 2\nnrows 2\nxllcorner 1\nyllcorner 2\ncellsize 0\n1 2\n3 4\n",
       true},
      {"nan", head + "nan 2\n3 4\n", false},
      {"a huge count", "ncols 100000\nnrows 100000\nxllcorner 1\nyllcorner 2\ncellsize 1\n1\n",
       false},
      {"empty", "", false},
      {"a token of 600 characters", head + "1." + std::string(598, '0') + " 2\n3 4\n", false},
      {"a global grid",
       "ncols 360\nnrows 1\nxllcorner -180\nyllcorner 0\ncellsize 1\n" +
           [] {
             std::string row;
             for (int k = 0; k < 360; ++k) {
               if (k > 0) row.push_back(' ');
               row.append(std::to_string(k));
             }
             row.push_back('\n');
             return row;
           }(),
       true},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK_FALSE(detail::decode_plain_esri_ascii(c.text).has_value());
    const fs::path file = dir.write("odd.asc", c.text);
    // GDAL decides: what it reads, read_dem gives; what it refuses is one line naming the file.
    const bool opened = gdal_ascii(file).opened;
    CHECK(opened == c.gdal_reads);
    if (!opened) {
      check_error([&] { (void)read_dem(file); }, "odd.asc");
      continue;
    }
    try {
      const HeightGrid dem = read_dem(file);
      CHECK(dem.heights.size() == dem.geometry.cells());
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find('\n') == std::string::npos);  // refused by a check after
    }
  }
  // A plain grid with a projection file beside it goes to GDAL, which reads the CRS from it.
  const fs::path plain = dir.write("site.asc", head + "1 2\n3 4\n");
  CHECK(detail::decode_plain_esri_ascii(slurp(plain)).has_value());
  CHECK(read_dem(plain).geometry.crs.empty());
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  REQUIRE(OSRImportFromEPSG(srs, 32611) == OGRERR_NONE);
  char* wkt = nullptr;
  REQUIRE(OSRExportToWkt(srs, &wkt) == OGRERR_NONE);
  dir.write("site.prj", wkt);
  CPLFree(wkt);
  OSRDestroySpatialReference(srs);
  const HeightGrid projected = read_dem(plain);
  CHECK_THAT(projected.geometry.crs.name, Contains("UTM zone 11N"));
  CHECK(projected.heights == std::vector<double>{1, 2, 3, 4});
}

TEST_CASE("a GeoTIFF without georeferencing has 1 m cells and its corner at (0, 0)") {
  const TempDir dir;
  gdal_tiff(dir.path() / "plain.tif", 4, 3, nullptr);
  const HeightGrid dem = read_dem(dir.path() / "plain.tif");
  CHECK(dem.geometry.cell_x == 1.0);
  CHECK(dem.geometry.cell_y == 1.0);
  CHECK(dem.geometry.x_min == 0.0);
  CHECK(dem.geometry.y_max == 3.0);
  CHECK(dem.heights == std::vector<double>(12, 1.5));
}

// The EPSG code GDAL reads from the CRS of `path`, 0 for none.
int epsg_code(const fs::path& path) {
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  int code = 0;
  if (OGRSpatialReferenceH srs = GDALGetSpatialRef(ds); srs != nullptr) {
    if (const char* c = OSRGetAuthorityCode(srs, nullptr); c != nullptr) code = std::atoi(c);
  }
  GDALClose(ds);
  return code;
}

TEST_CASE("nodata cells are holes (NaN) and a projected CRS is read, named and written back") {
  // Issue 32: one nodata cell made a DEM unusable, and outputs carried no projection.
  const TempDir dir;
  const fs::path in = dir.path() / "utm.tif";
  const double gt[6] = {500000.0, 2.0, 0.0, 4100000.0, 0.0, -2.0};
  gdal_tiff(in, 4, 3, gt, 32633);
  {  // a nodata value, and one cell of it
    GDALDatasetH ds = GDALOpen(in.c_str(), GA_Update);
    REQUIRE(ds != nullptr);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    REQUIRE(GDALSetRasterNoDataValue(band, -32768.0) == CE_None);
    float hole = -32768.0f;
    REQUIRE(GDALRasterIO(band, GF_Write, 2, 1, 1, 1, &hole, 1, 1, GDT_Float32, 0, 0) == CE_None);
    GDALClose(ds);
  }
  const HeightGrid dem = read_dem(in);
  CHECK(dem.geometry.crs.code == "EPSG:32633");
  {  // A nodata value Float32 cannot hold exactly is matched as GDAL matches it, in Float32.
    const fs::path odd = dir.path() / "odd.tif";
    gdal_tiff(odd, 2, 2, gt, 32633);
    GDALDatasetH ds = GDALOpen(odd.c_str(), GA_Update);
    REQUIRE(ds != nullptr);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    REQUIRE(GDALSetRasterNoDataValue(band, -9999.9) == CE_None);
    float hole = -9999.9f;
    REQUIRE(GDALRasterIO(band, GF_Write, 0, 0, 1, 1, &hole, 1, 1, GDT_Float32, 0, 0) == CE_None);
    GDALClose(ds);
    const HeightGrid holed = read_dem(odd);
    CHECK(holed.nodata_count() == 1);
    CHECK_FALSE(holed.has(0, 0));
  }
  CHECK(dem.geometry.crs.name == "WGS 84 / UTM zone 33N");
  CHECK_THAT(dem.geometry.crs.wkt, Contains("PROJCS[\"WGS 84 / UTM zone 33N\""));
  CHECK(dem.nodata_count() == 1);
  CHECK_FALSE(dem.has(2, 1));
  CHECK(dem.has(1, 1));
  CHECK(dem.at(1, 1) == 1.5);

  // GeoTIFF: the CRS and the hole (NaN, the band's nodata value) come back.
  write_dem(dir.path() / "out.tif", dem, "-o");
  CHECK(epsg_code(dir.path() / "out.tif") == 32633);
  const HeightGrid back = read_dem(dir.path() / "out.tif");
  CHECK(back.geometry.crs.code == "EPSG:32633");
  CHECK(back.nodata_count() == 1);
  CHECK_FALSE(back.has(2, 1));
  // ESRI ASCII: a NODATA_value below every height; no CRS (a .asc has none without a .prj).
  write_dem(dir.path() / "out.asc", dem, "-o");
  CHECK_THAT(slurp(dir.path() / "out.asc"), Contains("NODATA_value -9999\n"));
  const HeightGrid text = read_dem(dir.path() / "out.asc");
  CHECK(text.nodata_count() == 1);
  CHECK_FALSE(text.has(2, 1));
  // A PGM has no nodata value: refused, nothing written.
  CHECK_THAT(check_error([&] { write_dem(dir.path() / "out.pgm", dem, "-o"); }, "out.pgm"),
             Contains("a PGM has no nodata value, and 1 cell has no height"));
  CHECK_FALSE(fs::exists(dir.path() / "out.pgm"));
  // Layers and soil maps on the grid carry its CRS too.
  write_geotiff_layers(dir.path() / "layers.tif", dem.geometry,
                       {{"a", std::vector<double>(12, 1.0), false, std::nullopt}}, "-o");
  CHECK(epsg_code(dir.path() / "layers.tif") == 32633);
  SoilMap soils{dem.geometry, std::vector<std::uint16_t>(12, 0), {"marssim-sand"}};
  write_soil_map(dir.path() / "soils.tif", soils, "-o");
  CHECK(epsg_code(dir.path() / "soils.tif") == 32633);
  CHECK(read_soil_map(dir.path() / "soils.tif").geometry.crs.code == "EPSG:32633");
}

TEST_CASE("bad rasters are refused with one line naming the file") {
  const TempDir dir;
  const fs::path good = dir.path() / "good.tif";
  write_dem(good, sample_dem(), "-o");
  const std::string bytes = slurp(good);

  SECTION("missing, a directory") {
    CHECK_THAT(check_error([&] { (void)read_dem(dir.path() / "none.tif"); }, "none.tif"),
               Contains("no such file"));
    fs::create_directory(dir.path() / "d.tif");
    CHECK_THAT(check_error([&] { (void)read_dem(dir.path() / "d.tif"); }, "d.tif"),
               Contains("a directory"));
  }
  SECTION("a truncated GeoTIFF") {
    const fs::path cut = dir.write("cut.tif", bytes.substr(0, bytes.size() / 2));
    check_error([&] { (void)read_dem(cut); }, "cut.tif");
    const fs::path header = dir.write("header.tif", bytes.substr(0, 8));
    CHECK_THAT(check_error([&] { (void)read_dem(header); }, "header.tif"),
               Contains("not a raster terramech reads"));
  }
  SECTION("a text file") {
    const fs::path text = dir.write("notes.tif", "hello, not a raster\nsecond line\n");
    CHECK_THAT(check_error([&] { (void)read_dem(text); }, "notes.tif"),
               Contains("not a raster terramech reads (the formats read are GeoTIFF"));
  }
  SECTION("an ESRI ASCII grid of nodata only") {
    const fs::path nan = dir.write("nan.asc",
                                   "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
                                   "NODATA_value -1\n-1 -1\n-1 -1\n");
    CHECK_THAT(check_error([&] { (void)read_dem(nan); }, "nan.asc"),
               Contains("every one of its 4 cells is nodata"));
  }
  SECTION("rotated, in degrees") {
    const double rotated[6] = {0, 1, 0.2, 10, 0, -1};
    gdal_tiff(dir.path() / "rotated.tif", 2, 2, rotated);
    CHECK_THAT(check_error([&] { (void)read_dem(dir.path() / "rotated.tif"); }, "rotated.tif"),
               Contains("rotated or sheared"));
    const double degrees[6] = {10, 0.001, 0, 50, 0, -0.001};
    gdal_tiff(dir.path() / "wgs84.tif", 2, 2, degrees, 4326);
    CHECK_THAT(check_error([&] { (void)read_dem(dir.path() / "wgs84.tif"); }, "wgs84.tif"),
               Contains("in degrees"));
  }
  SECTION("a tiny GeoTIFF that claims tiles of gigabytes is refused before GDAL allocates them") {
    // 16 x 16 cells in one 32768 x 32768 tile of Float64: GDAL would allocate 8 GiB for it.
    const fs::path huge = dir.write("huge-tile.tif", tiff_with_one_tile(16, 16, 32768));
    CHECK_THAT(check_error([&] { (void)read_dem(huge); }, "huge-tile.tif"),
               Contains("blocks (tiles or strips) of 32768 x 32768 cells, 8589934592 bytes each; "
                        "at most 536870912 bytes"));
    CHECK_THAT(check_error([&] { (void)read_soil_map(huge); }, "huge-tile.tif"),
               Contains("32768 x 32768 cells"));
    // The same file with tiles of 16 x 16 cells reads as far as its missing data.
    const fs::path small = dir.write("small-tile.tif", tiff_with_one_tile(16, 16, 16));
    const HeightGrid g = read_dem(small);
    CHECK(g.geometry.columns == 16);
    CHECK(g.heights[0] == 0.0);
  }
  SECTION("a PGM without its sidecar, a sidecar without a unit, of the wrong format") {
    write_dem(dir.path() / "site.pgm", sample_dem(), "-o");
    const std::string sidecar = slurp(dir.path() / "site.pgm.yaml");
    fs::remove(dir.path() / "site.pgm.yaml");
    CHECK_THAT(
        check_error([&] { (void)read_dem(dir.path() / "site.pgm"); }, "site.pgm"),
        Contains("the sidecar \"" + (dir.path() / "site.pgm.yaml").string() + "\" is missing"));
    std::string no_unit = sidecar;
    no_unit.replace(no_unit.find("cell_size_x: 0.05 m"), 19, "cell_size_x: 0.05");
    dir.write("site.pgm.yaml", no_unit);
    const std::string message = check_error([&] { (void)read_dem(dir.path() / "site.pgm"); },
                                            "site.pgm.yaml:4: cell_size_x:");
    CHECK_THAT(message, Contains("unit"));
    std::string soil = sidecar;
    soil.replace(soil.find("terramech-pgm-dem"), 17, "terramech-soil-map");
    dir.write("site.pgm.yaml", soil);
    CHECK_THAT(
        check_error([&] { (void)read_dem(dir.path() / "site.pgm"); }, "site.pgm.yaml:3: format:"),
        Contains("must be \"terramech-pgm-dem\", got \"terramech-soil-map\""));
    dir.write("site.pgm.yaml", sidecar);
    dir.write("site.pgm", slurp(dir.path() / "site.pgm").substr(0, 30));
    CHECK_THAT(check_error([&] { (void)read_dem(dir.path() / "site.pgm"); }, "site.pgm"),
               Contains("truncated"));
  }
  SECTION("a wrong extension, an invalid grid") {
    CHECK_THAT(
        check_error([&] { write_dem(dir.path() / "site.png", sample_dem(), "-o"); }, "site.png"),
        Contains("-o: the file extension must be"));
    HeightGrid bad = sample_dem();
    bad.heights[7] = std::numeric_limits<double>::infinity();
    CHECK_THAT(check_error([&] { write_dem(dir.path() / "bad.tif", bad, "-o"); }, "bad.tif"),
               Contains("1 height is infinite or beyond Float32, the first at column 2, row 1"));
    HeightGrid holes = sample_dem();
    std::fill(holes.heights.begin(), holes.heights.end(), std::nan(""));
    CHECK_THAT(check_error([&] { write_dem(dir.path() / "holes.tif", holes, "-o"); }, "holes.tif"),
               Contains("every cell is nodata"));
    bad.heights.pop_back();
    CHECK_THAT(check_error([&] { write_dem(dir.path() / "bad.tif", bad, "-o"); }, "bad.tif"),
               Contains("14 heights for 15 cells"));
  }
}

TEST_CASE("GDAL never prints: its errors come back as InputError only") {
  const TempDir dir;
  const fs::path text = dir.write("junk.tif", "II*\0garbage garbage garbage");
  const fs::path log = dir.path() / "stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  REQUIRE(std::freopen(log.c_str(), "w", stderr) != nullptr);
  std::string message;
  try {
    (void)read_dem(text);
  } catch (const InputError& e) {
    message = e.what();
  }
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  CHECK_THAT(message, Contains("junk.tif"));
  CHECK(slurp(log).empty());
}

TEST_CASE("soil maps round-trip in every format with their id table") {
  const TempDir dir;
  const SoilMap map = sample_soils();
  for (const char* name : {"soils.tif", "soils.asc", "soils.pgm"}) {
    INFO(name);
    write_soil_map(dir.path() / name, map, "-o");
    const SoilMap back = read_soil_map(dir.path() / name);
    check_same_geometry(back.geometry, map.geometry);
    CHECK(back.cells == map.cells);
    CHECK(back.soils == map.soils);
  }
  CHECK(listing(dir.path()) == std::set<std::string>{"soils.tif", "soils.asc", "soils.asc.yaml",
                                                     "soils.pgm", "soils.pgm.yaml"});
  CHECK(slurp(dir.path() / "soils.asc.yaml") ==
        "# The raster beside this file is a soil map: each cell is an index into `soils`.\n"
        "format: terramech-soil-map\n"
        "# raster_bytes and raster_fnv1a identify the raster written with this file: a raster\n"
        "# that differs (one of the two replaced without the other) is refused.\n"
        "raster_bytes: " +
            std::to_string(fs::file_size(dir.path() / "soils.asc")) + "\nraster_fnv1a: \"" +
            fnv1a_hex(slurp(dir.path() / "soils.asc")) +
            "\"\n"
            "soils:\n  0: marssim-sand\n  1: jsc-1a\n  2: bedrock\n");
  CHECK_THAT(slurp(dir.path() / "soils.tif"), Contains("0=marssim-sand;1=jsc-1a;2=bedrock"));
}

TEST_CASE("a sidecar names its raster: a pair from two writes is refused with one line") {
  const TempDir dir;
  SoilMap map = sample_soils();
  for (const char* name : {"soils.asc", "soils.pgm"}) {
    INFO(name);
    const fs::path raster = dir.path() / name;
    const fs::path sidecar = raster_sidecar_path(raster);
    write_soil_map(raster, map, "-o");
    const std::string old_sidecar = slurp(sidecar);
    SoilMap other = map;
    other.cells[0] = 2;
    write_soil_map(raster, other, "-o");
    // The old sidecar beside the new raster (or the other way round): refused.
    dir.write(sidecar.filename().string(), old_sidecar);
    const std::string message = check_error([&] { (void)read_soil_map(raster); }, name);
    CHECK_THAT(message, Contains(".yaml:"));
    CHECK_THAT(message, Contains(": raster_fnv1a: the sidecar was written with a raster of "));
    CHECK_THAT(message, Contains("the pair is from two different writes"));
    // A sidecar written by hand records no raster: nothing to check.
    std::string by_hand = old_sidecar;
    by_hand.erase(by_hand.find("# raster_bytes"),
                  by_hand.find("soils:") - by_hand.find("# raster_bytes"));
    dir.write(sidecar.filename().string(), by_hand);
    CHECK(read_soil_map(raster).cells == other.cells);
    // One of the two keys alone is refused.
    std::string half = old_sidecar;
    const std::size_t hash = half.find("\nraster_fnv1a") + 1;
    half.erase(hash, half.find("soils:") - hash);
    dir.write(sidecar.filename().string(), half);
    CHECK_THAT(check_error([&] { (void)read_soil_map(raster); }, name),
               Contains("raster_bytes: raster_bytes and raster_fnv1a are given together or not at "
                        "all"));
  }
}

TEST_CASE("a soil map cell that does not index the table is refused, naming it") {
  const TempDir dir;
  dir.write("map.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n0 1 0\n1 5 7\n");
  dir.write("map.asc.yaml", "format: terramech-soil-map\nsoils:\n  0: sand\n  1: rock\n");
  CHECK_THAT(check_error([&] { (void)read_soil_map(dir.path() / "map.asc"); }, "map.asc"),
             Contains("2 cells do not index the 2 soils of the id table (0 to 1), the first at "
                      "column 1, row 1 is 5"));
  dir.write("map.asc.yaml", "format: terramech-soil-map\nsoils:\n  0: sand\n  2: rock\n");
  CHECK_THAT(check_error([&] { (void)read_soil_map(dir.path() / "map.asc"); }, "map.asc.yaml:4"),
             Contains("the indices must be 0 to 1"));
  fs::remove(dir.path() / "map.asc.yaml");
  CHECK_THAT(check_error([&] { (void)read_soil_map(dir.path() / "map.asc"); }, "map.asc"),
             Contains("no soil id table"));
  SoilMap bad = sample_soils();
  bad.cells[3] = 3;
  CHECK_THAT(check_error([&] { write_soil_map(dir.path() / "bad.tif", bad, "-o"); }, "bad.tif"),
             Contains("column 3, row 0 is 3"));
  bad = sample_soils();
  bad.soils[1] = "../etc";
  CHECK_THAT(check_error([&] { write_soil_map(dir.path() / "bad.pgm", bad, "-o"); }, "bad.pgm"),
             Contains("must be a soil id"));
  CHECK(listing(dir.path()) == std::set<std::string>{"map.asc"});
}

TEST_CASE("writes leave exactly the output (and its sidecar), and nothing when they fail") {
  const TempDir dir;
  const HeightGrid dem = sample_dem();
  // Successful writes, over existing files too, and reads: no .aux.xml, no temporary files.
  write_dem(dir.path() / "a.tif", dem, "-o");
  write_dem(dir.path() / "a.tif", dem, "-o");
  write_dem(dir.path() / "b.pgm", dem, "-o");
  write_dem(dir.path() / "b.pgm", dem, "-o");
  (void)read_dem(dir.path() / "a.tif");
  (void)read_dem(dir.path() / "b.pgm");
  const std::set<std::string> expected{"a.tif", "b.pgm", "b.pgm.yaml"};
  CHECK(listing(dir.path()) == expected);

  // Failed writes: a missing directory, bad data, a raster target that is a directory (after
  // the sidecar's temporary file was opened), non-square cells for ESRI ASCII.
  CHECK_THROWS_AS(write_dem(dir.path() / "no" / "c.tif", dem, "-o"), InputError);
  HeightGrid bad = dem;
  bad.heights[0] = INFINITY;
  CHECK_THROWS_AS(write_dem(dir.path() / "c.pgm", bad, "-o"), InputError);
  fs::create_directory(dir.path() / "d.pgm");
  CHECK_THROWS_AS(write_dem(dir.path() / "d.pgm", dem, "-o"), InputError);
  CHECK_THROWS_AS(write_dem(dir.path() / "e.asc", dem, "-o"), InputError);
  CHECK_THROWS_AS(write_soil_map(dir.path() / "d.pgm", sample_soils(), "-o"), InputError);
  std::set<std::string> after = expected;
  after.insert("d.pgm");
  CHECK(listing(dir.path()) == after);
  CHECK(fs::is_empty(dir.path() / "d.pgm"));
  // The files written before are unchanged.
  const std::string before = slurp(dir.path() / "a.tif");
  CHECK_THROWS_AS(write_dem(dir.path() / "a.tif", bad, "-o"), InputError);
  CHECK(slurp(dir.path() / "a.tif") == before);
}

TEST_CASE("layers become the bands of one GeoTIFF, described by name") {
  const TempDir dir;
  const GridGeometry g{3, 2, 0.5, 0.25, 1.0, 2.0, {}};
  const RasterLayer go{"traversable", {1, 1, 0, 1, 0, 0}, true, std::nullopt};
  const RasterLayer cost{"cost", {0.5, 1.25, -1, 2, -1, -1}, false, -1.0};
  const fs::path file = dir.path() / "trav.tif";
  write_geotiff_layers(file, g, {go, cost}, "-o");
  CHECK(listing(dir.path()) == std::set<std::string>{"trav.tif"});
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(file.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  CHECK(GDALGetRasterCount(ds) == 2);
  GDALRasterBandH b1 = GDALGetRasterBand(ds, 1);
  GDALRasterBandH b2 = GDALGetRasterBand(ds, 2);
  CHECK(GDALGetRasterDataType(b1) == GDT_Float32);  // one type for all bands: Float32 when mixed
  CHECK(std::string(GDALGetDescription(b1)) == "traversable");
  CHECK(std::string(GDALGetDescription(b2)) == "cost");
  int has = 0;
  CHECK(GDALGetRasterNoDataValue(b2, &has) == -1.0);
  CHECK(has == 1);
  std::vector<double> values(6);
  CHECK(GDALRasterIO(b2, GF_Read, 0, 0, 3, 2, values.data(), 3, 2, GDT_Float64, 0, 0) == CE_None);
  CHECK(values == cost.values);
  double gt[6];
  CHECK(GDALGetGeoTransform(ds, gt) == CE_None);
  CHECK(gt[0] == 1.0);
  CHECK(gt[1] == 0.5);
  CHECK(gt[3] == 2.0);
  CHECK(gt[5] == -0.25);
  GDALClose(ds);

  write_geotiff_layers(dir.path() / "ints.tif", g, {go, go}, "-o");
  ds = GDALOpen((dir.path() / "ints.tif").c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  CHECK(GDALGetRasterDataType(GDALGetRasterBand(ds, 1)) == GDT_UInt16);
  GDALClose(ds);

  RasterLayer other = cost;
  other.nodata = -2.0;
  CHECK_THAT(check_error(
                 [&] {
                   write_geotiff_layers(dir.path() / "x.tif", g, {cost, other}, "-o");
                 },
                 "x.tif"),
             Contains("one nodata value for all bands"));
  RasterLayer half = go;
  half.values[2] = 0.5;
  CHECK_THAT(
      check_error([&] { write_geotiff_layers(dir.path() / "x.tif", g, {half}, "-o"); }, "x.tif"),
      Contains("whole numbers 0 to 65535, the first at column 2, row 0 is 0.5"));
  CHECK_THAT(
      check_error([&] { write_geotiff_layers(dir.path() / "x.pgm", g, {go}, "-o"); }, "x.pgm"),
      Contains(".tif or .tiff"));
  CHECK(listing(dir.path()) == std::set<std::string>{"trav.tif", "ints.tif"});
}

TEST_CASE("an RGB PNG encodes the pixels given") {
  const std::vector<std::uint8_t> rgb{255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
  const std::string png = encode_png_rgb(2, 2, rgb);
  CHECK(png.substr(0, 8) == "\x89PNG\r\n\x1a\n");
  GDALAllRegister();
  const std::string name = "/vsimem/test-raster-io.png";
  VSILFILE* f = VSIFileFromMemBuffer(
      name.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(png.data())), png.size(), FALSE);
  REQUIRE(f != nullptr);
  VSIFCloseL(f);
  GDALDatasetH ds = GDALOpen(name.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  CHECK(GDALGetRasterCount(ds) == 3);
  std::vector<std::uint8_t> back(12);
  CHECK(GDALDatasetRasterIO(ds, GF_Read, 0, 0, 2, 2, back.data(), 2, 2, GDT_Byte, 3, nullptr, 3, 6,
                            1) == CE_None);
  CHECK(back == rgb);
  GDALClose(ds);
  VSIUnlink(name.c_str());
  CHECK_THROWS_AS(encode_png_rgb(2, 2, std::vector<std::uint8_t>(11)), InputError);
  CHECK_THROWS_AS(encode_png_rgb(0, 2, {}), InputError);
}

TEST_CASE("the encoders leave nothing in GDAL's /vsimem/") {
  const TempDir dir;
  write_dem(dir.path() / "a.tif", sample_dem(), "-o");
  write_soil_map(dir.path() / "b.tif", sample_soils(), "-o");
  (void)encode_png_rgb(1, 1, {1, 2, 3});
  CHECK_THROWS_AS(write_dem(dir.path() / "no" / "c.tif", sample_dem(), "-o"), InputError);
  VSIFCloseL(VSIFOpenL("/vsimem/probe", "wb"));  // the listing works: it shows this one
  char** names = VSIReadDir("/vsimem/");
  std::set<std::string> listed;
  for (int i = 0; names != nullptr && names[i] != nullptr; ++i)
    listed.insert(names[i]);
  CSLDestroy(names);
  VSIUnlink("/vsimem/probe");
  CHECK(listed == std::set<std::string>{"probe"});
}
