// terramech terrain through the real executable: render (PNG and HTML) and its bad input.

#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using test_support::count;
using test_support::parse_json;
using test_support::run;
using test_support::slurp;
using test_support::TempDir;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;

test_support::RunResult cli(const std::vector<std::string>& args) {
  return run(test_support::cli_under_test(), args);
}

// A generated site in `dir`: site.tif, and with `features` craters.csv and rocks.csv, with
// `soils` soils.tif. Returns the DEM's path.
std::string generate(const TempDir& dir, const std::string& size, bool features, bool soils) {
  std::vector<std::string> args{
      "terrain", "generate", "--size", size, "--resolution",
      "5 cm",    "--seed",   "3",      "-o", (dir.path() / "site.tif").string()};
  if (features) {
    for (const std::string a : {"--craters", "moon", "--crater-min", "0.5 m", "--crater-max", "4 m",
                                "--rocks", "lunar"}) {
      args.push_back(a);
    }
    args.push_back("--craters-csv");
    args.push_back((dir.path() / "craters.csv").string());
    args.push_back("--rocks-csv");
    args.push_back((dir.path() / "rocks.csv").string());
  }
  if (soils) {
    const auto rules = dir.write("rules.yaml",
                                 "default: lunar-regolith\n"
                                 "rules:\n"
                                 "  - soil: dry-sand-lll\n"
                                 "    patches: {fraction: 30 %, size: 1 m}\n");
    for (const std::string& a :
         {std::string("--soil-map"), rules.string(), std::string("--soil-map-output"),
          (dir.path() / "soils.tif").string(), std::string("--soil-dir"), kSource + "/soils"}) {
      args.push_back(a);
    }
  }
  const auto r = cli(args);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return (dir.path() / "site.tif").string();
}

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k)
    v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

// The page without its embedded image (whose base64 may hold any letters).
std::string without_image(const std::string& html) {
  const auto at = html.find("base64,");
  if (at == std::string::npos) return html;
  return html.substr(0, at) + html.substr(html.find('"', at));
}

}  // namespace

TEST_CASE("render -o view.png writes the full-resolution shaded relief, grey or by soil") {
  TempDir dir;
  const std::string dem = generate(dir, "4 m", false, true);
  const auto png = (dir.path() / "view.png").string();
  const auto r = cli({"terrain", "render", dem, "-o", png});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  const std::string bytes = slurp(png);
  REQUIRE(bytes.size() > 33);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(bytes.substr(12, 4) == "IHDR");
  CHECK(big_endian(bytes, 16) == 80);  // 4 m at 5 cm
  CHECK(big_endian(bytes, 20) == 80);
  CHECK(static_cast<int>(bytes[24]) == 8);  // bit depth
  CHECK(static_cast<int>(bytes[25]) == 2);  // RGB

  const auto coloured = (dir.path() / "soils.png").string();
  const auto c = cli({"terrain", "render", dem, "--soil-map", (dir.path() / "soils.tif").string(),
                      "-o", coloured});
  INFO(c.err);
  REQUIRE(c.status == 0);
  const std::string cbytes = slurp(coloured);
  CHECK(big_endian(cbytes, 16) == 80);
  CHECK(cbytes != bytes);
  // Uppercase extensions are accepted.
  CHECK(cli({"terrain", "render", dem, "-o", (dir.path() / "V.PNG").string()}).status == 0);
}

TEST_CASE("render -o view.html is one self-contained page: relief, statistics and plots") {
  TempDir dir;
  const std::string dem = generate(dir, "16 m", true, true);
  const auto html_path = (dir.path() / "view.html").string();
  const auto r = cli({"terrain", "render", dem, "--soil-map", (dir.path() / "soils.tif").string(),
                      "--craters-csv", (dir.path() / "craters.csv").string(), "--rocks-csv",
                      (dir.path() / "rocks.csv").string(), "-o", html_path});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  const std::string html = slurp(html_path);
  CHECK_THAT(html, StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(html, Contains("<title>site.tif</title>"));
  CHECK_THAT(html, Contains("<img class=\"relief\" width=\"320\" height=\"320\""));
  CHECK_THAT(html, Contains("src=\"data:image/png;base64,iVBORw0KGgo"));  // the PNG signature
  // The soil legend: both soils of the rules, in the palette's first two colours.
  CHECK_THAT(html, Contains("data-soil=\"lunar-regolith\"") && Contains("#E69F00") &&
                       Contains("data-soil=\"dry-sand-lll\"") && Contains("#56B4E9"));
  // The statistics as terrain stats computes them.
  const auto stats = cli({"terrain", "stats", dem, "--format", "json"});
  REQUIRE(stats.status == 0);
  const auto j = parse_json(stats.out);
  char hurst[32];
  std::snprintf(hurst, sizeof hurst, "%.3g", j.at("hurst").get<double>());
  CHECK_THAT(html, Contains("<tr data-quantity=\"hurst\"><th>Hurst exponent H</th><td "
                            "class=\"num\">" +
                            std::string(hurst) + "</td></tr>"));
  for (const char* key : {"size", "cells", "heights", "rms_height", "hurst_lags", "slope_p50",
                          "slope_p95", "slope_max", "craters", "rocks"}) {
    INFO(key);
    CHECK_THAT(html, Contains(std::string("data-quantity=\"") + key + "\""));
  }
  // Five plots, each with its axis titles.
  CHECK(count(html, "<svg") == 5);
  for (const char* text :
       {"Height distribution", "height [m]", "cells [-]", "Variogram", "lag L [m]",
        "RMS height difference [m]", "Slope distribution", "slope [deg]",
        "Crater cumulative size-frequency", "Rock cumulative size-frequency", "diameter D [m]",
        "N(&gt;=D) [1/m^2]", "law moon", "law lunar"}) {
    INFO(text);
    CHECK_THAT(html, Contains(text));
  }
  CHECK(count(html, "class=\"bar\"") > 10);
  CHECK(count(html, "class=\"marker\"") > 10);
  // Nothing external, nothing non-finite.
  // The 3-D view: its scene data holds the mesh and no non-finite number.
  const auto [page, scene] = test_support::split_view3d(html);
  REQUIRE_FALSE(scene.empty());
  CHECK_THAT(scene, Contains("{terrain:{columns:"));
  for (const char* bad : {"nan", "inf", "NaN", "Infinity"}) {
    INFO(bad);
    CHECK(scene.find(bad) == std::string::npos);
  }
  const std::string text = without_image(page);
  for (const char* bad : {"<script", "<link", "href=", "src=\"http", "nan", "inf"}) {
    INFO(bad);
    CHECK(text.find(bad) == std::string::npos);
  }
}

TEST_CASE("render -o view.html downsamples the relief to at most 1024 pixels a side") {
  TempDir dir;
  const std::string dem = generate(dir, "60 m", false, false);  // 1200 x 1200 cells
  const auto html_path = (dir.path() / "view.html").string();
  const auto r = cli({"terrain", "render", dem, "-o", html_path});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string html = slurp(html_path);
  CHECK_THAT(html, Contains("<img class=\"relief\" width=\"600\" height=\"600\""));
  CHECK_THAT(html, Contains("one pixel is the mean height of 2 x 2 cells"));
  // Without lists: the three terrain plots only.
  CHECK(count(html, "<svg") == 3);
  CHECK(html.find("<table class=\"legend\"") == std::string::npos);
}

TEST_CASE("render refuses bad input: exit 2, one line, no output") {
  TempDir dir;
  const std::string dem = generate(dir, "4 m", true, false);
  TempDir other;
  generate(other, "3 m", false, true);
  const auto corrupt = dir.write("corrupt.tif", "II*\0this is not a GeoTIFF");
  const auto bad_csv = dir.write("bad.csv", "x [m],y [m],diameter [m],depth [m]\n1,2,zero,3\n");
  const auto png = (dir.path() / "view.png").string();
  const auto html = (dir.path() / "view.html").string();
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"missing DEM", {"terrain", "render", (dir.path() / "none.tif").string(), "-o", png}},
      {"corrupt DEM", {"terrain", "render", corrupt.string(), "-o", png}},
      {"soil map of another size",
       {"terrain", "render", dem, "--soil-map", (other.path() / "soils.tif").string(), "-o", png}},
      {"bad crater list",
       {"terrain", "render", dem, "--craters-csv", bad_csv.string(), "-o", html}},
      {"bad rock list", {"terrain", "render", dem, "--rocks-csv", bad_csv.string(), "-o", html}},
      {"missing rock list",
       {"terrain", "render", dem, "--rocks-csv", (dir.path() / "none.csv").string(), "-o", html}},
      {"lists with a PNG",
       {"terrain", "render", dem, "--craters-csv", (dir.path() / "craters.csv").string(), "-o",
        png}},
      {"unknown extension", {"terrain", "render", dem, "-o", (dir.path() / "view.jpg").string()}},
  };
  for (const auto& [what, args] : cases) {
    INFO(what);
    const auto r = cli(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, StartsWith("terramech: "));
    CHECK(count(r.err, "\n") == 1);
    CHECK_FALSE(std::filesystem::exists(png));
    CHECK_FALSE(std::filesystem::exists(html));
    CHECK_FALSE(std::filesystem::exists(dir.path() / "view.jpg"));
  }
  const auto ext = cli({"terrain", "render", dem, "-o", (dir.path() / "view.jpg").string()});
  CHECK_THAT(ext.err, Contains(".png") && Contains(".html"));
  const auto size = cli(
      {"terrain", "render", dem, "--soil-map", (other.path() / "soils.tif").string(), "-o", png});
  CHECK_THAT(size.err, Contains("60 x 60 cells") && Contains("80 x 80 cells"));
  // The DEM is untouched and nothing else appeared beside it.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
    ++files;
  CHECK(files == 5);  // site.tif, craters.csv, rocks.csv, corrupt.tif, bad.csv
}

// --- Rasters and terrain inputs as hostile input (issue 26) ---

namespace {

// Runs the CLI under `sh -c` after `limits` (`ulimit -f 4`), with `args` as its arguments.
test_support::RunResult cli_limited(const std::string& limits,
                                    const std::vector<std::string>& args) {
  std::vector<std::string> sh{"-c", limits + " && exec \"$0\" \"$@\"",
                              test_support::cli_under_test()};
  sh.insert(sh.end(), args.begin(), args.end());
  return run("/bin/sh", sh);
}

std::size_t lines(const std::string& text) {
  return count(text, "\n");
}

// The RMS height terrain stats reports for `dem` (JSON).
double rms_height(const std::filesystem::path& dem) {
  const auto r = cli({"terrain", "stats", dem.string(), "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  return parse_json(r.out).at("rms_height").get<double>();
}

// A generated 64 x 64 PGM DEM (8 KiB: smaller than the writer's 64 KiB buffer) of RMS `rms`.
void generate_pgm(const std::filesystem::path& path, const std::string& rms,
                  const std::string& seed) {
  const auto r = cli({"terrain", "generate", "--size", "8 m", "--resolution", "12.5 cm", "--rms",
                      rms, "--seed", seed, "-o", path.string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
}

}  // namespace

TEST_CASE("a DEM that is a GDAL WMS description is refused: no request, nothing written") {
  // A TCP listener on this machine that never accepts: a connection to it stays queued, so
  // whether terramech tried to reach the server is seen without any network.
  const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  REQUIRE(server >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  REQUIRE(::bind(server, reinterpret_cast<sockaddr*>(&address), length) == 0);
  REQUIRE(::listen(server, 8) == 0);
  REQUIRE(::getsockname(server, reinterpret_cast<sockaddr*>(&address), &length) == 0);
  const std::string url = "http://127.0.0.1:" + std::to_string(ntohs(address.sin_port)) + "/wms?";
  const TempDir dir;
  const auto cache = dir.path() / "tiles";
  // Projected in metres, so that nothing else stops a reader that opens it before it reads.
  const auto wms = dir.write(
      "site.tif",
      "<GDAL_WMS><Service name=\"WMS\"><Version>1.1.1</Version><ServerUrl>" + url +
          "</ServerUrl><Layers>dem</Layers><SRS>EPSG:3857</SRS></Service>"
          "<DataWindow><UpperLeftX>0</UpperLeftX><UpperLeftY>64</UpperLeftY>"
          "<LowerRightX>64</LowerRightX><LowerRightY>0</LowerRightY><SizeX>64</SizeX>"
          "<SizeY>64</SizeY></DataWindow><Projection>EPSG:3857</Projection><Cache><Path>" +
          cache.string() + "</Path></Cache></GDAL_WMS>\n");
  // A reader that did send the request gives up after 2 s instead of waiting for an answer.
  const auto r = run(test_support::cli_under_test(), {"terrain", "stats", wms.string()},
                     {"GDAL_HTTP_TIMEOUT=2"});
  const int client = ::accept(server, nullptr, nullptr);
  CHECK(client < 0);  // no connection was made
  if (client >= 0) ::close(client);
  ::close(server);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, StartsWith("terramech: " + wms.string() + ": not a raster terramech reads"));
  CHECK_THAT(r.err, Contains("GeoTIFF, ESRI ASCII grid, PGM with its sidecar"));
  CHECK_FALSE(std::filesystem::exists(cache));
  SECTION("nor through a GDAL virtual file system path") {
    const auto v = cli({"terrain", "stats", "/vsicurl/" + url});
    CHECK(v.status == 2);
    CHECK(v.out.empty());
    CHECK(lines(v.err) == 1);
  }
}

TEST_CASE("an ESRI ASCII grid claiming 8192^2 cells in 63 bytes is refused before allocating") {
  // 512 MB of address space is far less than the 8192^2 doubles (537 MB) the claim would need
  // on top of the program and GDAL: refused from the header, not killed or out of memory.
  // (Not under AddressSanitizer, whose shadow memory needs far more address space than any
  // limit that would show the point.)
#if defined(__SANITIZE_ADDRESS__)
  const std::string limit = "true";
#else
  const std::string limit = "ulimit -v 524288";
#endif
  const auto r =
      cli_limited(limit, {"terrain", "stats", kSource + "/tests/bad-input/huge-claim.asc"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("huge-claim.asc: the ESRI ASCII header claims 8192 x 8192 cells"));
  CHECK_THAT(r.err, Contains("the file has 63 bytes"));
}

TEST_CASE("a PGM DEM and its sidecar from two writes are refused, not read with wrong heights") {
  const TempDir dir;
  const auto site = dir.path() / "site.pgm";
  const auto sidecar = dir.path() / "site.pgm.yaml";
  generate_pgm(site, "2 cm", "5");
  const TempDir other;
  generate_pgm(other.path() / "site.pgm", "2 m", "6");
  SECTION("the new sidecar beside the old raster (a kill between the two renames)") {
    std::filesystem::copy_file(other.path() / "site.pgm.yaml", sidecar,
                               std::filesystem::copy_options::overwrite_existing);
  }
  SECTION("the new raster beside the old sidecar") {
    std::filesystem::copy_file(other.path() / "site.pgm", site,
                               std::filesystem::copy_options::overwrite_existing);
  }
  const auto r = cli({"terrain", "stats", site.string()});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, StartsWith("terramech: " + sidecar.string() + ":"));
  CHECK_THAT(r.err, Contains("raster_fnv1a: the sidecar was written with a raster of"));
  CHECK_THAT(r.err, Contains("the pair is from two different writes"));
}

TEST_CASE("a PGM DEM write that fails (file size limit) leaves the old pair as it was") {
  const TempDir dir;
  const auto site = dir.path() / "site.pgm";
  const auto sidecar = dir.path() / "site.pgm.yaml";
  generate_pgm(site, "2 cm", "5");
  const std::string pgm = slurp(site);
  const std::string yaml = slurp(sidecar);
  const double rms = rms_height(site);
  // 4 KiB: room for the sidecar, not for the 8 KiB PGM. The write fails (EFBIG, or SIGXFSZ
  // ends the process) with the new sidecar already complete.
  const auto r =
      cli_limited("ulimit -f 4", {"terrain", "generate", "--size", "8 m", "--resolution", "12.5 cm",
                                  "--rms", "2 m", "--seed", "6", "-o", site.string()});
  CHECK(r.status != 0);
  CHECK(r.out.empty());
  CHECK(slurp(site) == pgm);
  CHECK(slurp(sidecar) == yaml);
  CHECK(rms_height(site) == rms);
}

TEST_CASE("terrain stats of a DEM smaller than 2 m: the default slope baseline is shortened") {
  const TempDir dir;
  std::string asc = "ncols 8\nnrows 8\nxllcorner 0\nyllcorner 0\ncellsize 0.1\n";
  for (int row = 0; row < 8; ++row) {
    for (int column = 0; column < 8; ++column)
      asc += std::to_string(0.01 * column) + (column < 7 ? " " : "\n");
  }
  const auto dem = dir.write("small.asc", asc);
  const auto r = cli({"terrain", "stats", dem.string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("slope over 0.4 m: P50 5.71 deg"));
  CHECK_THAT(r.out, Contains("shortened to half the DEM's shorter side"));
  const auto j = cli({"terrain", "stats", dem.string(), "--format", "json"});
  REQUIRE(j.status == 0);
  CHECK(parse_json(j.out).at("slope_baseline").get<double>() == 0.4);
  SECTION("a --baseline longer than the DEM allows names the option and the limit") {
    const auto b = cli({"terrain", "stats", dem.string(), "--baseline", "1 m"});
    CHECK(b.status == 2);
    CHECK(b.out.empty());
    CHECK(lines(b.err) == 1);
    CHECK_THAT(b.err, Contains("--baseline: must be at most 0.4 m, half the shorter side of the "
                               "DEM (0.8 m x 0.8 m), got 1 m"));
  }
}
