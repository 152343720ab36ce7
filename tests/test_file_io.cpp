// The library's file and text guards: ids, one-line messages, UTF-8, input files that are not
// regular files or too large, atomic output files, and YAML structure.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"
#include "terramech/io/nearest.hpp"
#include "terramech/soil/soil_file.hpp"

using Catch::Matchers::Contains;
using test_support::slurp;
using test_support::TempDir;
namespace fs = std::filesystem;
using namespace terramech;

TEST_CASE("ids are names: letters, digits, '-', '_' and '.', never a path") {
  for (const char* ok : {"dry-sand-lll", "a", "0", "sand_2", "v1.2", "x.yaml"}) {
    INFO(ok);
    CHECK(is_valid_id(ok));
  }
  for (const char* bad : {"", "..", "../victim", "/etc/passwd", "a/b", "-a", "_a", ".a", "a..b",
                          "Sand", "a b", "a\nb", "caf\xc3\xa9"}) {
    INFO(bad);
    CHECK(!is_valid_id(bad));
  }
  CHECK(!is_valid_id(std::string(101, 'a')));
  CHECK_THROWS_WITH(check_id("../x", "soil id"), Contains("soil id \"../x\" must be"));
}

TEST_CASE("one_line escapes what would break or style a line") {
  CHECK(one_line("plain text, 28 deg") == "plain text, 28 deg");
  CHECK(one_line("a\nb\rc\td") == "a\\nb\\rc\\td");
  CHECK(one_line("\x1b[31mred") == "\\x1b[31mred");
  CHECK(one_line("x\xe2\x80\xa8y\xe2\x80\xa9z") == "x\\u2028y\\u2029z");
  CHECK(one_line("\xc2\x85") == "\\u0085");
  CHECK(one_line("\xff\xfe") == "\\xff\\xfe");
  CHECK(one_line("caf\xc3\xa9 \xe2\x88\x9e") == "caf\xc3\xa9 \xe2\x88\x9e");  // UTF-8 stays
}

TEST_CASE("invalid UTF-8 is found: stray, truncated, overlong and surrogate sequences") {
  CHECK(invalid_utf8_at("caf\xc3\xa9") == std::string_view::npos);
  CHECK(invalid_utf8_at("ab\xff") == 2);
  CHECK(invalid_utf8_at("ab\xc3") == 2);            // truncated
  CHECK(invalid_utf8_at("\xc0\xaf") == 0);          // overlong '/'
  CHECK(invalid_utf8_at("\xed\xa0\x80") == 0);      // a surrogate
  CHECK(invalid_utf8_at("\xf4\x90\x80\x80") == 0);  // above U+10FFFF
}

TEST_CASE("read_input_file reads regular files only, at most 16 MiB, as UTF-8") {
  TempDir dir;
  CHECK(read_input_file(dir.write("a.yaml", "id: a\n")) == "id: a\n");
  CHECK_THROWS_WITH(read_input_file("/dev/zero"), Contains("this is a character device"));
  CHECK_THROWS_WITH(read_input_file(dir.path()), Contains("this is a directory"));
  const fs::path fifo = dir.path() / "fifo.yaml";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  CHECK_THROWS_WITH(read_input_file(fifo), Contains("this is a FIFO"));
  const fs::path loop = dir.path() / "loop.yaml";
  fs::create_symlink(loop, loop);
  CHECK_THROWS_WITH(read_input_file(loop), Contains("a loop of symbolic links"));
  {
    std::ofstream big(dir.path() / "big.yaml", std::ios::binary);
    big << std::string(kMaxInputBytes + 1, '#');
  }
  CHECK_THROWS_WITH(read_input_file(dir.path() / "big.yaml"), Contains("16 MiB"));
  CHECK_THROWS_WITH(read_input_file(dir.write("bad.yaml", "a: 1\nb: \xff\n")),
                    Contains("bad.yaml:2: not valid UTF-8"));
  CHECK_THROWS_WITH(read_input_file(dir.write("u16.yaml", std::string("\xff\xfe"
                                                                      "a\0",
                                                                      4))),
                    Contains("UTF-16"));
}

TEST_CASE("an AtomicFile that is not committed leaves nothing, a committed one replaces") {
  TempDir dir;
  const fs::path target = dir.path() / "out.txt";
  {
    AtomicFile file(target, "-o");
    file.stream() << "half";
  }  // not committed: as if the write had failed
  CHECK(!fs::exists(target));
  CHECK(fs::is_empty(dir.path()));
  write_file_atomically(target, "whole\n", "-o");
  CHECK(slurp(target) == "whole\n");
  CHECK_THROWS_WITH(write_file_atomically(dir.path() / "no" / "x.txt", "x", "-o"),
                    Contains("-o: cannot write"));
  CHECK_THROWS_WITH(write_file_atomically(dir.path(), "x", "-o"), Contains("is a directory"));
  CHECK(same_file(target, target));
  CHECK(!same_file(target, dir.path() / "missing"));
}

TEST_CASE("YAML: duplicate keys, a second document and a self-containing alias are errors") {
  const std::string soil = R"(id: sand
name: Sand
source: test
density: 1600 kg/m^3
bekker: {n: 1.1, k_c: 0.99 kN/m^(n+1), k_phi: 1528 kN/m^(n+2)}
shear: {cohesion: 1 kPa, friction_angle: 28 deg, shear_deformation_modulus: 1 cm}
)";
  CHECK_NOTHROW(parse_soil(soil, "sand.yaml"));
  CHECK_NOTHROW(parse_soil("---\n" + soil + "...\n# the end\n", "sand.yaml"));
  CHECK_THROWS_WITH(parse_soil(soil + "density: 1700 kg/m^3\n", "sand.yaml"),
                    Contains("sand.yaml:7: key \"density\" is given twice (first on line 4)"));
  CHECK_THROWS_WITH(parse_soil(soil + "---\nid: other\n", "sand.yaml"),
                    Contains("sand.yaml:7: a second YAML document"));
  CHECK_THROWS_WITH(parse_soil(soil + "...\nid: other\n", "sand.yaml"),
                    Contains("sand.yaml:8: a second YAML document"));
  CHECK_THROWS_WITH(parse_soil(soil + "x: &x\n  y: *x\n", "sand.yaml"),
                    Contains("an alias refers to a mapping or list that contains it"));
  const std::string deep = "x: " + std::string(100, '[') + std::string(100, ']') + "\n";
  CHECK_THROWS_WITH(parse_soil(soil + deep, "sand.yaml"), Contains("nested deeper than 64"));
}

TEST_CASE("suggestions: the optimal-string-alignment distance and the nearest word") {
  // Textbook cases: kitten -> sitting is 3 (two substitutions and an insertion); a transposition
  // of neighbours is 1; "ca" -> "abc" is 3 under optimal string alignment (2 under unrestricted
  // Damerau-Levenshtein: no substring is edited twice).
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("--fromat", "--format") == 1);
  CHECK(edit_distance("ca", "abc") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("same", "same") == 0);
  const std::vector<std::string> words{"--format", "--output", "--soil"};
  CHECK(nearest("--fromat", words, 1) == "--format");
  CHECK(nearest("--sol", words) == "--soil");
  CHECK(nearest("--xyz", words).empty());
}
