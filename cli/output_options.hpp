#pragma once
// `--format` and `-o` of every result command, alike (README, "Formats and -o"): the format is
// the one named, else the one `-o`'s extension names, else text; a file goes through the
// atomic writer and is never one of the run's inputs.

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace terramech::cli {

/// Where a result command writes, and in which format, as given.
struct OutputOptions {
  std::string format;  ///< empty: from -o's extension, else the command's first format
  std::string output;  ///< empty: standard output
};

/// Declares `--format` (one of `formats`, the first the default) and `-o,--output` on `app`.
void add_output_options(CLI::App& app, OutputOptions& options,
                        const std::vector<std::string>& formats);
/// The same for a command that keeps the two as separate strings.
void add_output_options(CLI::App& app, std::string& format, std::string& output,
                        const std::vector<std::string>& formats);

/// The format of a file extension (".json" -> "json", ".md" -> "markdown", ".htm" -> "html",
/// ".yml" -> "yaml", ".txt" -> "text"); empty for any other.
[[nodiscard]] std::string format_of_extension(std::string_view extension);

/// The format to write: `--format` when given; else the one -o's extension names; else the
/// first of `formats`.
/// @throws InputError for an extension that names no allowed format (without --format), or one
///   that names another format than --format
[[nodiscard]] std::string output_format(const OutputOptions& options,
                                        const std::vector<std::string>& formats);

/// Writes `text` to standard output, or to -o atomically (after checking that it is not one
/// of the run's inputs).
void emit(const OutputOptions& options, std::string_view text);

}  // namespace terramech::cli
