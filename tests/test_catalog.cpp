// The catalog (terramech/catalog/catalog.hpp): what an argument names, where an id is looked up,
// where a relative path starts, and which id a misspelt one means (issue 27, point 1).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <functional>

#include "support.hpp"
#include "terramech/catalog/catalog.hpp"
#include "terramech/error.hpp"

using namespace terramech;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = TERRAMECH_SOURCE_DIR;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("catalog: an argument with a slash or a .yaml ending is a path, else an id") {
  CHECK(catalog::names_a_file("soils/x.yaml"));
  CHECK(catalog::names_a_file("./x"));
  CHECK(catalog::names_a_file("x.yaml"));
  CHECK_FALSE(catalog::names_a_file("marssim-sand"));
  CHECK_FALSE(catalog::names_a_file(".yaml"));  // too short to be a file name with the ending
  CHECK_FALSE(catalog::names_a_file("x.yml"));
}

TEST_CASE("catalog: the nearest id by edit distance, else one that contains the name") {
  const std::vector<std::string> ids = {"dry-sand-lll", "lunar-regolith", "marssim-sand"};
  CHECK(catalog::nearest_id("marsim-sand", ids) == "marssim-sand");  // a letter missing
  CHECK(catalog::nearest_id("lunar-regolit", ids) == "lunar-regolith");
  CHECK(catalog::nearest_id("regolith", ids) == "lunar-regolith");  // a part of it
  CHECK(catalog::nearest_id("granite", ids).empty());
  CHECK(catalog::nearest_id("ab", ids).empty());
}

TEST_CASE("catalog: ids in a directory, paths from the file that names them") {
  TempDir dir;
  fs::create_directories(dir.path() / "db");
  fs::copy_file(kSource / "soils" / "dry-sand-lll.yaml", dir.path() / "db" / "dry-sand-lll.yaml");
  dir.write("db/.hidden.yaml", "x");
  dir.write("db/notes.txt", "x");
  CHECK(catalog::ids_in(dir.path() / "db") == std::vector<std::string>{"dry-sand-lll"});
  const catalog::Words words{"--soil", "--soil-dir"};
  CHECK(catalog::resolve(catalog::Kind::soil, "dry-sand-lll", dir.path() / "db", words) ==
        dir.path() / "db" / "dry-sand-lll.yaml");
  // A relative path is taken from `base` (a study's folder) when one is given.
  CHECK(catalog::resolve(catalog::Kind::soil, "db/dry-sand-lll.yaml", {}, words, dir.path()) ==
        dir.path() / "db" / "dry-sand-lll.yaml");
  const std::string unknown = message_of([&] {
    (void)catalog::resolve(catalog::Kind::soil, "dry-sand-ll", dir.path() / "db", words);
  });
  CHECK(unknown.find("--soil: unknown soil \"dry-sand-ll\"") == 0);
  CHECK(unknown.find("did you mean \"dry-sand-lll\"?") != std::string::npos);
  const std::string none = message_of(
      [&] { (void)catalog::resolve(catalog::Kind::soil, "granite", dir.path() / "db", words); });
  CHECK(none.find("(run `terramech soil list`; 1 soils there)") != std::string::npos);
  CHECK(message_of([&] {
          (void)catalog::resolve(catalog::Kind::vehicle, "../x", dir.path(), {"VEHICLE", "-d"});
        }).find("VEHICLE: no vehicle file") == 0);
  CHECK(message_of([&] {
          (void)catalog::resolve(catalog::Kind::soil, "Bad", dir.path(), words);
        }).find("--soil: soil id") == 0);
}

TEST_CASE("catalog: the directory is the one given, else the environment's, else the project's") {
  CHECK(catalog::directory(catalog::Kind::soil, "/some/dir") == fs::path("/some/dir"));
  const char* saved = std::getenv("TERRAMECH_VEHICLE_DIR");
  const std::string kept = saved != nullptr ? saved : "";
  ::setenv("TERRAMECH_VEHICLE_DIR", "/from/env", 1);
  CHECK(catalog::directory(catalog::Kind::vehicle) == fs::path("/from/env"));
  ::unsetenv("TERRAMECH_VEHICLE_DIR");
  CHECK(catalog::directory(catalog::Kind::vehicle) == kSource / "vehicles");
  if (saved != nullptr) ::setenv("TERRAMECH_VEHICLE_DIR", kept.c_str(), 1);
}
