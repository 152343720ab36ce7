#pragma once
// `terramech synth STUDY`: solve a design study.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "command_info.hpp"

namespace terramech::cli {

struct SynthOptions {
  std::string study;
  std::string output;
  std::string format = "text";
  std::string vehicle_dir;
  std::string soil_dir;
  std::string pareto;
  int points = 20;
  std::vector<std::string> sweeps;  ///< FIELD=FROM:TO:STEP or FIELD=FROM:TO/COUNT
  std::string sweep_output;         ///< CSV of every design of the sweep
  int threads = 0;                  ///< 0: every hardware thread
  bool force = false;               ///< write the design of an infeasible or unbounded study
};

/// The exit status of a solved study with no design to stand behind (infeasible or
/// unbounded): the input was valid, so not 2. docs/synthesis.md, "Exit status".
inline constexpr int kNoDesignStatus = 1;

/// `terramech synth`, as the top-level help lists it.
inline constexpr CommandInfo kSynthCommand{
    "synth",
    "Solve a design study: the running gear that meets the requirements at the least objective"};

CLI::App* setup_synth(CLI::App& app, SynthOptions& options);
int run_synth(const SynthOptions& options);

}  // namespace terramech::cli
