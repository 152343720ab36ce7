#pragma once
// What the top-level help shows of a command: its name and one line. Each command's header
// defines its own (kWheelCommand, ...); main lists every command with them and builds the
// options only of the commands on the command line (README, "Start-up").

namespace terramech::cli {

/// A command's name and its one-line description.
struct CommandInfo {
  const char* name;
  const char* description;
};

}  // namespace terramech::cli
