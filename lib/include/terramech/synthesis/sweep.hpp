#pragma once
/// @file sweep.hpp
/// Forward parameter sweeps of a design study: every design of a grid of vehicle fields,
/// evaluated on every soil and slope of the study with the study's requirements and objective,
/// on several threads. docs/synthesis.md.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "terramech/synthesis/study.hpp"

namespace terramech {

/// One axis of a sweep: `count` evenly spaced values of `field` from `from` to `to` (SI).
struct SweepAxis {
  std::string field;
  double from = 0.0;
  double to = 0.0;
  long count = 1;
};

/// Parses `FIELD=FROM:TO:STEP` (every value from FROM in steps of STEP up to TO, as every range
/// of the project: `wheels.diameter=30cm:1.2m:1cm`) or `FIELD=FROM:TO/COUNT` (COUNT evenly
/// spaced values from FROM to TO: `wheels.diameter=30cm:1.2m/1000`); values with units, bare
/// numbers in SI.
/// @throws InputError naming the part that is wrong; a STEP larger than TO - FROM (the count
///   of an older spelling) is refused with the COUNT form to use instead
[[nodiscard]] SweepAxis parse_sweep_axis(const std::string& spec);

struct SweepOptions {
  int threads = 0;  ///< 0: one per hardware thread
  /// Called from the calling thread about ten times a second with designs done and total.
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// When set, every design as a CSV row (axes, each requirement's and the objective's value,
  /// feasible), in grid order, after a header.
  std::ostream* rows = nullptr;
  /// When set, resized to designs x (requirements + 1): each design's requirement values and
  /// objective, `values[index * (m + 1) + j]`, in grid order (the last axis fastest).
  std::vector<double>* values = nullptr;
};

struct SweepResult {
  std::vector<SweepAxis> axes;
  std::size_t designs = 0;
  std::size_t evaluations = 0;  ///< vehicle evaluations: designs x soils x slopes
  std::size_t feasible = 0;     ///< designs meeting every requirement
  /// For each requirement of the study, how many designs fail it.
  std::vector<std::size_t> failing;
  bool has_best = false;                      ///< a feasible design exists
  std::map<std::string, double> best_design;  ///< the best feasible design's axis values
  double best_objective = 0.0;
  std::vector<double> best_constraint_values;  ///< each requirement's value at the best design
  bool closed_form = true;  ///< every metric from the closed-form evaluation (the fast path)
  int threads = 1;
  double seconds = 0.0;  ///< wall-clock time of the evaluation
};

/// Evaluates every design of the grid spanned by `axes` (the other fields as in the study's
/// template). Requirements and the objective are the study's, at their worst over its soils
/// and slopes, with the same values as evaluate_metric.
/// @throws InputError for an axis field the vehicle does not have or a grid over 1e9 designs
[[nodiscard]] SweepResult sweep_study(const Study& study, const std::vector<SweepAxis>& axes,
                                      const SweepOptions& options = {});

}  // namespace terramech
