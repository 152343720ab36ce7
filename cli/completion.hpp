#pragma once
// The bash completion script of the command line, generated from the CLI11 app itself so that
// it offers exactly the commands and options the tool has (`terramech --bash-completion`; the
// build writes it to terramech.bash and `cmake --install` to share/bash-completion).

#include <CLI/CLI.hpp>

#include <string>

namespace terramech::cli {

/// A bash script defining the completion of `app`'s program name: after each command path
/// (`terramech`, `terramech soil`, `terramech soil list`) it offers that command's subcommands
/// and options; option values complete as file names.
[[nodiscard]] std::string bash_completion(const CLI::App& app);

}  // namespace terramech::cli
