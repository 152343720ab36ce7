#pragma once
// The library's errors name its own options (DriveOptions::speed, SweepAxis spec, ...); the tool
// says them in its own words (--speed, --sweep, ...). The one table of that translation.

#include <string>

namespace terramech::cli {

/// `message` with every library option it names replaced by the command-line option that sets
/// it (for example "DriveOptions::dt" by "--dt").
[[nodiscard]] std::string in_cli_words(std::string message);

}  // namespace terramech::cli
