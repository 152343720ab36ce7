#include "terramech/app/face.hpp"

#include <array>
#include <atomic>
#include <cctype>
#include <utility>

namespace terramech::app {
namespace {

std::atomic<Face> g_face{Face::cli};

// Library phrase, its words on the command line. Longer phrases come before the phrases they
// contain. The Python face spells each `--option` of the second column as its keyword.
constexpr std::array<std::pair<std::string_view, std::string_view>, 19> kWords{{
    {"PerformanceOptions::model = wong_reece", "--model wong-reece"},
    {"PerformanceOptions::model = bekker", "--model bekker"},
    {"DriveOptions::distance, DriveOptions::duration or DriveOptions::waypoints",
     "--distance, --duration or --waypoints"},
    {"DriveOptions::performance.speed", "--speed"},
    {"DriveOptions::dt", "--dt"},
    {"DriveOptions::distance", "--distance"},
    {"DriveOptions::duration", "--duration"},
    {"FitOptions::errors", "--error"},
    {"(import with replace to overwrite)", "(use --replace to overwrite)"},
    {"wait longer (SoilDatabase lock_wait_seconds)", "wait longer with --wait SECONDS"},
    {"RockSite spec", "--rocks"},
    {"MfpMode::seed", "--mode seed"},
    {"SweepAxis spec", "--sweep"},
    {"SweepOptions::rows", "--sweep-output"},
    {"synthesis report format", "--format"},
    {"CraterLaw spec", "--craters"},
    {"SiteOptions::rock_min", "--min-rock-diameter"},
    {"SiteOptions::crater_min", "--crater-min"},
    {"FbmOptions::hurst", "--hurst"},
}};

bool is_positional(std::string_view name) {
  bool upper = false;
  for (const char c : name) {
    if (std::islower(static_cast<unsigned char>(c))) return false;
    upper = upper || std::isupper(static_cast<unsigned char>(c));
  }
  return upper;
}

// The words of the second column of kWords, each `--option` spelled by the face.
std::string face_words(std::string_view cli_words) {
  if (face() == Face::cli) return std::string(cli_words);
  std::string out;
  for (std::size_t at = 0; at < cli_words.size();) {
    if (cli_words.substr(at, 2) == "--") {
      std::size_t end = at + 2;
      while (end < cli_words.size() &&
             (std::isalnum(static_cast<unsigned char>(cli_words[end])) || cli_words[end] == '-'))
        ++end;
      out += spelled(cli_words.substr(at, end - at));
      at = end;
    } else {
      out.push_back(cli_words[at++]);
    }
  }
  return out;
}

}  // namespace

void set_face(Face face) {
  g_face.store(face);
}

Face face() {
  return g_face.load();
}

std::string spelled(std::string_view logical) {
  const bool python = face() == Face::python;
  std::string name;
  if (logical.starts_with("-") && !logical.starts_with("--")) return std::string(logical);  // -o
  if (logical.starts_with("--")) {
    if (!python) return std::string(logical);
    name = logical.substr(2);
    for (char& c : name)
      if (c == '-') c = '_';
    return name;
  }
  if (is_positional(logical)) {
    name = logical;
    if (python)
      for (char& c : name)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return name;
  }
  name = logical;
  if (python) return name;
  for (char& c : name)
    if (c == '_') c = '-';
  return "--" + name;
}

std::string in_face_words(std::string message) {
  for (const auto& [library, cli] : kWords) {
    const std::string words = face_words(cli);
    for (std::size_t at = message.find(library); at != std::string::npos;
         at = message.find(library, at + words.size())) {
      message.replace(at, library.size(), words);
    }
  }
  return message;
}

}  // namespace terramech::app
