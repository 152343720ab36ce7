// Start-up of the tool (issue 16): `terramech --help` maps few shared libraries and never GDAL,
// which the raster commands load on first use from the module terramech_gdal.so; a missing or
// broken module is one line on standard error and exit status 2, never a crash. The count of
// shared objects comes from the dynamic loader itself (LD_DEBUG=files: one "generating link
// map" line per object it maps, dlopen included), so the test does not depend on timing.

#include <catch2/catch.hpp>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using test_support::run;
using test_support::TempDir;

namespace {

// The shared objects `terramech --help` may map: the C and C++ runtimes (libc, libm,
// libstdc++, libgcc_s) and NLopt's C++ library, which Debian ships only as a shared library.
// yaml-cpp and FFTW3 are linked statically, GDAL is loaded only by the raster commands.
constexpr std::size_t kMaxHelpObjects = 5;

// The shared objects the dynamic loader mapped while running `args` (their names as the
// loader gives them: `libc.so.6`, or a path for a dlopen'ed module), and the run's result.
struct Mapped {
  test_support::RunResult result;
  std::vector<std::string> objects;
};

Mapped mapped_objects(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
  TempDir dir;
  const auto log = dir.path() / "ld";
  env.push_back("LD_DEBUG=files");
  env.push_back("LD_DEBUG_OUTPUT=" + log.string());  // the loader appends .PID
  Mapped m;
  m.result = run(test_support::cli_under_test(), args, env);
  const std::regex line(R"(file=(\S+) \[\d+\];  generating link map)");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    std::istringstream in(test_support::slurp(entry.path()));
    for (std::string text; std::getline(in, text);) {
      std::smatch match;
      // The sanitizers' runtimes (the sanitize preset) are the build's, not the tool's.
      if (std::regex_search(text, match, line) &&
          !std::regex_search(match[1].str(), std::regex(R"(lib(a|ub|l|t)san\.so)"))) {
        m.objects.push_back(match[1]);
      }
    }
  }
  return m;
}

bool any_contains(const std::vector<std::string>& objects, const std::string& part) {
  for (const auto& o : objects)
    if (o.find(part) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& objects) {
  std::string out;
  for (const auto& o : objects) {
    if (!out.empty()) out.append(" ");
    out.append(o);
  }
  return out;
}

// A 4 x 4 ESRI ASCII grid (the smallest terrain stats takes) in its plain form, which the
// library reads without GDAL.
std::string small_asc(const TempDir& dir) {
  return dir
      .write("site.asc",
             "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
             "1 2 3 4\n2 3 4 5\n3 4 5 6\n4 5 6 7\n")
      .string();
}

// The same grid with its rows wrapped two to a line, a form only GDAL reads.
std::string wrapped_asc(const TempDir& dir) {
  return dir
      .write("site.asc",
             "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
             "1 2 3 4 2 3 4 5\n3 4 5 6 4 5 6 7\n")
      .string();
}

}  // namespace

TEST_CASE("terramech --help maps at most five shared libraries and not GDAL") {
  const Mapped m = mapped_objects({"--help"});
  INFO("mapped: " << joined(m.objects));
  REQUIRE(m.result.status == 0);
  CHECK_THAT(m.result.out, Contains("Subcommands:"));
  CHECK(m.objects.size() <= kMaxHelpObjects);
  CHECK(any_contains(m.objects, "libc.so"));  // the loader's log was read
  CHECK_FALSE(any_contains(m.objects, "gdal"));
}

TEST_CASE("a calculator loads no GDAL either") {
  const Mapped m = mapped_objects({"wheel", "--soil", "lunar-regolith", "--diameter", "81.3cm",
                                   "--width", "23cm", "--load", "259N", "--model", "bekker",
                                   "--slip", "0.2", "--soil-dir", TERRAMECH_SOURCE_DIR "/soils"});
  INFO("mapped: " << joined(m.objects) << "\nstderr: " << m.result.err);
  REQUIRE(m.result.status == 0);
  CHECK(m.objects.size() <= kMaxHelpObjects);
  CHECK_FALSE(any_contains(m.objects, "gdal"));
}

TEST_CASE("reading a raster loads the GDAL module and GDAL on first use") {
  TempDir dir;
  const Mapped m = mapped_objects({"terrain", "stats", wrapped_asc(dir)});
  INFO("mapped: " << joined(m.objects) << "\nstderr: " << m.result.err);
  REQUIRE(m.result.status == 0);
  CHECK(any_contains(m.objects, "terramech_gdal.so"));
  CHECK(any_contains(m.objects, "libgdal.so"));
}

TEST_CASE("a plain ESRI ASCII grid is read without loading GDAL, to the same statistics") {
  TempDir dir;  // both grids are site.asc in it, so that the documents name the same file
  const Mapped m = mapped_objects({"terrain", "stats", small_asc(dir), "--format", "json"});
  INFO("mapped: " << joined(m.objects) << "\nstderr: " << m.result.err);
  REQUIRE(m.result.status == 0);
  CHECK(m.objects.size() <= kMaxHelpObjects);
  CHECK_FALSE(any_contains(m.objects, "gdal"));
  const auto through_gdal = run(test_support::cli_under_test(),
                                {"terrain", "stats", wrapped_asc(dir), "--format", "json"});
  REQUIRE(through_gdal.status == 0);
  CHECK(m.result.out == through_gdal.out);
}

TEST_CASE("a GDAL module that is not there is one error line naming the path looked for") {
  TempDir dir;
  const std::string missing = (dir.path() / "nowhere" / "terramech_gdal.so").string();
  const auto r = run(test_support::cli_under_test(), {"terrain", "stats", wrapped_asc(dir)},
                     {"TERRAMECH_GDAL_MODULE=" + missing});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, StartsWith("terramech: "));
  CHECK_THAT(r.err, Contains("site.asc"));
  CHECK_THAT(r.err, Contains("was not found"));
  CHECK_THAT(r.err, Contains(missing));
  CHECK(r.err.find('\n') == r.err.size() - 1);
}

TEST_CASE("a GDAL module that cannot be loaded gives the loader's reason, and nothing is written") {
  TempDir dir;
  // Longer than an ELF header, so that the loader reads one and refuses it.
  const std::string bad =
      dir.write("terramech_gdal.so", std::string(256, 'x') + "\nnot a shared object\n").string();
  const std::string out = (dir.path() / "site.tif").string();
  const auto r = run(test_support::cli_under_test(),
                     {"terrain", "generate", "--size", "2m", "--resolution", "0.5m", "-o", out},
                     {"TERRAMECH_GDAL_MODULE=" + bad});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("the GDAL module " + bad + " cannot be loaded: "));
  CHECK_THAT(r.err, Contains("invalid ELF header"));  // dlerror's reason
  CHECK(r.err.find('\n') == r.err.size() - 1);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("a shared library that is not the GDAL module is refused by name") {
  TempDir dir;
  const std::string other = "/lib/x86_64-linux-gnu/libm.so.6";
  if (!std::filesystem::exists(other)) {
    WARN("no " << other << " on this system: not checked");
    return;
  }
  const auto r = run(test_support::cli_under_test(), {"terrain", "stats", wrapped_asc(dir)},
                     {"TERRAMECH_GDAL_MODULE=" + other});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("the GDAL module " + other + " is not a terramech GDAL module"));
  CHECK_THAT(r.err, Contains("terramech_gdal_module_api"));  // dlerror names the symbol
}
