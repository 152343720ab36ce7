#pragma once
/// @file sweep_document.hpp
/// The documents of a forward sweep of a design study (`synth STUDY --sweep`, docs/json.md):
/// JSON and text. The rows of every design are written by sweep_study itself
/// (SweepOptions::rows).

#include <string>

#include "terramech/io/json.hpp"
#include "terramech/synthesis/study.hpp"
#include "terramech/synthesis/sweep.hpp"

namespace terramech {

/// The sweep `result` of `study` as JSON: the study, its evaluation, the axes, counts of designs
/// and evaluations, the wall-clock time [s] and rate [1/s], the designs failing each requirement
/// and the best feasible design (null without one). SI units.
[[nodiscard]] json::Value sweep_json(const Study& study, const SweepResult& result);

/// The sweep `result` of `study` as text: the axes, counts, rate, feasible share [%], the best
/// design and the designs failing each requirement; values in their metrics' display units
/// (angles in degrees).
[[nodiscard]] std::string sweep_text(const Study& study, const SweepResult& result);

}  // namespace terramech
