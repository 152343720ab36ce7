// DEMs as GIS users have them (issue 32, "DEMs as GIS users expect"): a GeoTIFF in a projected
// CRS with a nodata hole goes through `terrain info`, `stats`, `traversability`, `drive` and
// `route`; the hole is no-go and stops a traverse, and the outputs carry the input's CRS. The
// input is written with GDAL directly (as gdal_translate -a_srs EPSG:32633 -a_nodata -9999
// would), the outputs are read back with GDAL directly too.
#include <catch2/catch.hpp>

#include <gdal.h>
#include <ogr_srs_api.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::with_data;

namespace {

const std::string kCli = TERRAMECH_CLI;

// The site: 60 x 40 cells of 0.5 m in WGS 84 / UTM zone 33N, its north-west corner at
// (500000 m, 4100020 m), rising 1 % to the east; a hole of 4 x 4 cells (nodata -9999) with its
// west edge at x = 500015 m and spanning y = 4100009 to 4100011 m.
constexpr double kX0 = 500000.0, kY0 = 4100020.0, kCell = 0.5;
constexpr int kColumns = 60, kRows = 40;

bool in_hole(int c, int r) {
  return c >= 30 && c < 34 && r >= 18 && r < 22;
}

void write_site(const std::string& path) {
  GDALAllRegister();
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), kColumns, kRows, 1,
                               GDT_Float32, nullptr);
  REQUIRE(ds != nullptr);
  double gt[6] = {kX0, kCell, 0.0, kY0, 0.0, -kCell};
  REQUIRE(GDALSetGeoTransform(ds, gt) == CE_None);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  REQUIRE(OSRImportFromEPSG(srs, 32633) == OGRERR_NONE);
  REQUIRE(GDALSetSpatialRef(ds, srs) == CE_None);
  OSRDestroySpatialReference(srs);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  REQUIRE(GDALSetRasterNoDataValue(band, -9999.0) == CE_None);
  std::vector<float> z;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kColumns; ++c)
      z.push_back(in_hole(c, r) ? -9999.0f : static_cast<float>(0.01 * kCell * (c + 0.5)));
  REQUIRE(GDALRasterIO(band, GF_Write, 0, 0, kColumns, kRows, z.data(), kColumns, kRows,
                       GDT_Float32, 0, 0) == CE_None);
  GDALClose(ds);
}

// The EPSG code of the GeoTIFF `path`'s CRS as GDAL reads it, 0 for none.
int epsg_of(const std::string& path) {
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  int code = 0;
  if (OGRSpatialReferenceH srs = GDALGetSpatialRef(ds); srs != nullptr) {
    if (const char* c = OSRGetAuthorityCode(srs, nullptr); c != nullptr) code = std::stoi(c);
  }
  GDALClose(ds);
  return code;
}

// Band `band` of the GeoTIFF `path`, row-major.
std::vector<double> band_of(const std::string& path, int band) {
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  const int columns = GDALGetRasterXSize(ds), rows = GDALGetRasterYSize(ds);
  std::vector<double> v(static_cast<std::size_t>(columns * rows));
  REQUIRE(GDALRasterIO(GDALGetRasterBand(ds, band), GF_Read, 0, 0, columns, rows, v.data(), columns,
                       rows, GDT_Float64, 0, 0) == CE_None);
  GDALClose(ds);
  return v;
}

}  // namespace

TEST_CASE("terrain info says a DEM's size, extent, CRS, holes and heights, as gdalinfo does") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "utm.tif").string();
  write_site(dem);
  const auto r = run(kCli, {"terrain", "info", dem, "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  CHECK(j.at("columns").get<int>() == kColumns);
  CHECK(j.at("rows").get<int>() == kRows);
  CHECK(j.at("cell_x").get<double>() == kCell);
  CHECK(j.at("x_min").get<double>() == kX0);
  CHECK(j.at("x_max").get<double>() == kX0 + kColumns * kCell);
  CHECK(j.at("y_max").get<double>() == kY0);
  CHECK(j.at("y_min").get<double>() == kY0 - kRows * kCell);
  CHECK(j.at("nodata_cells").get<int>() == 16);
  CHECK(j.at("crs").at("code").get<std::string>() == "EPSG:32633");
  CHECK_THAT(j.at("crs").at("name").get<std::string>(), Contains("UTM zone 33N"));
  CHECK_THAT(j.at("crs").at("wkt").get<std::string>(), Contains("UTM zone 33N"));
  // Heights from 0.0025 m (first column) to 0.2975 m (last): the hole's -9999 is not one.
  CHECK(j.at("min_height").get<double>() == Approx(0.0025).epsilon(1e-6));
  CHECK(j.at("max_height").get<double>() == Approx(0.2975).epsilon(1e-6));
  const auto t = run(kCli, {"terrain", "info", dem});
  REQUIRE(t.status == 0);
  CHECK_THAT(t.out, Contains("WGS 84 / UTM zone 33N (EPSG:32633)"));
  CHECK_THAT(t.out, Contains("16 cells (0.667 %), holes"));
  // Statistics leave the hole out: the mean of the 2384 cells that have a height.
  const auto s = run(kCli, {"terrain", "stats", dem, "--format", "json"});
  INFO(s.err);
  REQUIRE(s.status == 0);
  const Json st = parse_json(s.out);
  CHECK(st.at("nodata_cells").get<int>() == 16);
  double sum = 0.0;
  for (int r2 = 0; r2 < kRows; ++r2)
    for (int c = 0; c < kColumns; ++c)
      if (!in_hole(c, r2)) sum += static_cast<double>(static_cast<float>(0.01 * kCell * (c + 0.5)));
  CHECK(st.at("mean_height").get<double>() == Approx(sum / 2384.0).epsilon(1e-9));
  // A plane: no roughness about it, whatever the hole.
  CHECK(st.at("rms_height").get<double>() == Approx(0.0).margin(1e-6));
  CHECK(st.at("slope_max").get<double>() == Approx(std::atan(0.01)).epsilon(1e-4));
}

TEST_CASE("a nodata hole is no-go in traversability, and the map carries the DEM's CRS") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "utm.tif").string();
  write_site(dem);
  const std::string map = (dir.path() / "go.tif").string();
  const auto r =
      run(kCli, with_data({"terrain", "traversability", dem, "--vehicle", "curiosity", "--soil",
                           "marssim-sand", "--model", "bekker", "-o", map, "--format", "json"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  const int holes = j.at("cells").at("nodata").get<int>();
  // The 16 cells of the hole and every cell whose slope stencil reaches into it.
  CHECK(holes > 16);
  CHECK(j.at("cells").at("go").get<int>() + holes == kColumns * kRows);
  CHECK(epsg_of(map) == 32633);
  const std::vector<double> verdict = band_of(map, 3);
  const std::vector<double> go = band_of(map, 1);
  for (int r2 = 0; r2 < kRows; ++r2) {
    for (int c = 0; c < kColumns; ++c) {
      const auto k = static_cast<std::size_t>(r2 * kColumns + c);
      if (in_hole(c, r2)) {
        CHECK(verdict[k] == 4.0);  // CellVerdict::nodata
        CHECK(go[k] == 0.0);
      }
    }
  }
}

TEST_CASE("a drive that reaches a hole stops before it with that reason and exits 1") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "utm.tif").string();
  write_site(dem);
  const std::string out = (dir.path() / "drive.json").string();
  // East along y = 4100010 m, the hole's middle, from 10 m west of it.
  const auto r = run(
      kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--model",
                       "bekker", "--start", "500005,4100010", "--distance", "20m", "-o", out}));
  INFO(r.err);
  CHECK(r.status == 1);
  const Json j = parse_json(test_support::slurp(out));
  const Json& s = j.at("summary");
  CHECK(s.at("status").get<std::string>() == "reached nodata");
  CHECK_THAT(s.at("reason").get<std::string>(), Contains("a hole in the DEM"));
  // The heights between cell centres are bilinear, so the terrain has no height east of the
  // last centre before the hole, x = 500014.75 m. The front wheels' rims (half the 2.2 m
  // wheelbase ahead of the body, radius 0.25 m) reach it when the body is at 500013.4 m, within
  // a step (1 cm at 0.1 m/s and 0.1 s).
  const double x = s.at("stopped_at").at("x").get<double>();
  CHECK(x == Approx(500014.75 - 1.1 - 0.25).margin(0.011));
}

TEST_CASE("a route goes around a hole, and its GeoJSON names the DEM's CRS") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "utm.tif").string();
  write_site(dem);
  const auto r =
      run(kCli, with_data({"route", "curiosity", "--terrain", dem, "--soil", "marssim-sand",
                           "--model", "bekker", "--from", "500005,4100010", "--to",
                           "500025,4100010", "--format", "geojson"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  CHECK(j.at("crs").at("properties").at("name").get<std::string>() ==
        "urn:ogc:def:crs:EPSG::32633");
  const Json& line = j.at("features").at(0).at("geometry").at("coordinates");
  REQUIRE(line.size() >= 2);
  bool detour = false;
  for (const Json& p : line) {
    const double x = p.at(0).get<double>(), y = p.at(1).get<double>();
    // No point of the path lies in the hole's cells.
    CHECK_FALSE((x > 500015.0 && x < 500017.0 && y > 4100009.0 && y < 4100011.0));
    detour = detour || std::fabs(y - 4100010.0) > 1.0;
  }
  CHECK(detour);
  // The route keeps the vehicle's half-width and a cell from the hole, so the drive that
  // follows it passes the hole and arrives.
  const std::string plan = (dir.path() / "route.json").string();
  REQUIRE(run(kCli, with_data({"route", "curiosity", "--terrain", dem, "--soil", "marssim-sand",
                               "--model", "bekker", "--from", "500005,4100010", "--to",
                               "500025,4100010", "-o", plan}))
              .status == 0);
  const std::string out = (dir.path() / "drive.json").string();
  const auto d =
      run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand",
                           "--model", "bekker", "--route", plan, "-o", out}));
  INFO(d.err);
  CHECK(d.status == 0);
  CHECK(parse_json(test_support::slurp(out)).at("summary").at("status").get<std::string>() ==
        "arrived");
}

TEST_CASE("traversability draws its map as a PNG or a page with its legend, not as an .asc") {
  // Issue 32: -o go.png was refused with a list that named .asc and .pgm, which were then
  // refused too, and terrain render shaded the 0/1 band as heights.
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "utm.tif").string();
  write_site(dem);
  const std::vector<std::string> args{"terrain",      "traversability", dem,
                                      "--vehicle",    "curiosity",      "--soil",
                                      "marssim-sand", "--model",        "bekker"};
  const auto with_output = [&](const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", out});
    a.insert(a.end(), more.begin(), more.end());
    return run(kCli, with_data(a));
  };
  const std::string png = (dir.path() / "go.png").string();
  const auto p = with_output(png, {"--format", "json"});
  INFO(p.err);
  REQUIRE(p.status == 0);
  const Json counts = parse_json(p.out).at("cells");
  // The picture has a pixel a cell; the hole is the nodata colour (E0 00 E0, unshaded), a go
  // cell of this plane the cost colour of its one energy (the scale's middle, 21 91 8C, times
  // the plane's hillshade brightened by 0.45 + 0.55 g / 255).
  GDALDatasetH ds = GDALOpen(png.c_str(), GA_ReadOnly);
  REQUIRE(ds != nullptr);
  CHECK(GDALGetRasterXSize(ds) == kColumns);
  CHECK(GDALGetRasterYSize(ds) == kRows);
  const auto pixel = [&](int c, int r) {
    std::array<int, 3> rgb{};
    for (int b = 0; b < 3; ++b) {
      unsigned char v = 0;
      REQUIRE(GDALRasterIO(GDALGetRasterBand(ds, b + 1), GF_Read, c, r, 1, 1, &v, 1, 1, GDT_Byte, 0,
                           0) == CE_None);
      rgb[static_cast<std::size_t>(b)] = v;
    }
    return rgb;
  };
  CHECK(pixel(31, 19) == std::array<int, 3>{0xE0, 0x00, 0xE0});
  const auto go = pixel(5, 5);
  CHECK(go[1] > go[0]);  // viridis's middle: green-blue over red
  CHECK(go[2] > go[0]);
  GDALClose(ds);
  // The page: the legend counts every verdict as the JSON does.
  const std::string html = (dir.path() / "go.html").string();
  REQUIRE(with_output(html).status == 0);
  const std::string page = test_support::slurp(html);
  for (const char* verdict : {"go", "too_steep", "rock", "soil", "nodata"}) {
    const std::string row = std::string("<tr data-verdict=\"") + verdict + "\">";
    INFO(verdict);
    const auto at = page.find(row);
    REQUIRE(at != std::string::npos);
    const auto cells = page.find("<td class=\"num\">", at) + 16;
    CHECK(std::stoi(page.substr(cells)) == counts.at(verdict).get<int>());
  }
  CHECK_THAT(page, Contains("class=\"colourbar\""));
  // A raster format that cannot hold the bands is refused before anything is computed.
  const auto asc = with_output((dir.path() / "go.asc").string());
  CHECK(asc.status == 2);
  CHECK_THAT(asc.err, Contains(".tif or .tiff (its GeoTIFF bands), .png (a picture) or .html"));
  // The GeoTIFF map is not a DEM: render refuses it in one line.
  const std::string tif = (dir.path() / "go.tif").string();
  REQUIRE(with_output(tif).status == 0);
  const auto render = run(kCli, {"terrain", "render", tif, "-o", (dir.path() / "x.png").string()});
  CHECK(render.status == 2);
  CHECK_THAT(render.err, Contains("is a traversability map (band 1 is its \"traversable\" layer)"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "x.png"));
}
