// libFuzzer target: the journal of an interrupted soil-database edit, as a directory received
// from someone else may hold it. The bytes are written as `.terramech.journal` (and as the lock
// file's text) beside two soils and a staged file, then the database is recovered (as `soil
// recover` and every edit do first). Bad input may only end in InputError; any file outside the
// directory touched, created or removed is a finding (docs/safety.md, "A journal is untrusted
// input").
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_support.hpp"
#include "terramech/soil/soil_database.hpp"

namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The files beside the database, by name and content: none may change.
std::string outside_state(const fs::path& root) {
  std::string state;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const fs::path rel = fs::relative(e.path(), root);
    if (*rel.begin() == "db") continue;
    state += rel.string() + "=" + (e.is_regular_file() ? slurp(e.path()) : "") + "\n";
  }
  return state;
}

struct Root {
  fs::path path;
  std::string soil;
  Root() {
    // A fixed path, so that the dictionary can spell absolute paths into it.
    path = fs::temp_directory_path() / "terramech-fuzz-journal";
    fs::remove_all(path);
    fs::create_directories(path / "victim");
    std::ofstream(path / "victim" / "important.txt") << "precious\n";
    std::ofstream(path / "victim" / "a.yaml") << "not a soil\n";
    soil = slurp(fs::path(TERRAMECH_SOURCE_DIR) / "soils" / "dry-sand-lll.yaml");
  }
  ~Root() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Root root;
  static const std::string before = outside_state(root.path);
  const fs::path db = root.path / "db";
  std::error_code ec;
  fs::remove_all(db, ec);
  fs::create_directories(db / ".backup");
  for (const char* id : {"a", "dry-sand-lll"})
    std::ofstream(db / (std::string(id) + ".yaml")) << root.soil;
  std::ofstream(db / ".a.yaml.stage.Ab12Cd") << root.soil;
  // A lock file left with whatever a holder wrote (its pid, for messages only).
  std::ofstream(db / ".terramech.lock", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  std::ofstream(db / ".terramech.journal", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  terramech::fuzz::expect_input_error_at_most([&] {
    terramech::SoilDatabase database(db, 0.0);
    (void)database.recover();
  });
  if (outside_state(root.path) != before) std::abort();
  return 0;
}
