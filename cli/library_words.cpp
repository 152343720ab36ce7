#include "library_words.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace terramech::cli {
namespace {

// Library phrase, command-line phrase. Longer phrases come before the phrases they contain.
constexpr std::array<std::pair<std::string_view, std::string_view>, 19> kWords{{
    {"PerformanceOptions::model = wong_reece", "--model wong-reece"},
    {"PerformanceOptions::model = bekker", "--model bekker"},
    {"DriveOptions::distance, DriveOptions::duration or DriveOptions::waypoints",
     "--distance, --duration or --waypoints"},
    {"DriveOptions::speed", "--speed"},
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

}  // namespace

std::string in_cli_words(std::string message) {
  for (const auto& [library, cli] : kWords) {
    for (std::size_t at = message.find(library); at != std::string::npos;
         at = message.find(library, at + cli.size())) {
      message.replace(at, library.size(), cli);
    }
  }
  return message;
}

}  // namespace terramech::cli
