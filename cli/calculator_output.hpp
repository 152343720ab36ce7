#pragma once
// Rendering of the wheel and track calculators' results as text, JSON and CSV (docs/json.md). The
// results are computed by the library; this only lays them out.

#include <string>
#include <vector>

#include "common.hpp"
#include "terramech/io/json.hpp"

namespace terramech::cli {

/// One output figure of a calculator.
struct Figure {
  std::string key;          ///< JSON key, snake_case
  std::string label;        ///< text label
  double value = 0.0;       ///< SI
  std::string unit;         ///< text unit
  double text_scale = 1.0;  ///< multiplies value for the text output (rad to deg)
  bool per_slip = false;    ///< depends on slip
  bool absent = false;      ///< not part of the model: null in JSON, "-" in text
};

/// One evaluated point of a calculator.
struct CalculatorPoint {
  double slip = 0.0;
  std::vector<Figure> figures;
};

/// Everything a calculator prints.
struct CalculatorOutput {
  std::string model;                     ///< "bekker"
  std::string title;                     ///< first line of the text output
  json::Object inputs;                   ///< the inputs in SI
  std::vector<std::string> input_lines;  ///< the inputs, for text
  SlipSpec slip;
  bool slip_given = false;
  std::vector<CalculatorPoint> points;  ///< one per slip (one point at slip 0 without --slip)
  bool valid = true;
  bool immobilised = false;
  std::vector<std::string> warnings;
};

/// The `slip` of the inputs: null, a number, or {start, stop, step}.
[[nodiscard]] json::Value slip_json(const SlipSpec& spec, bool given);

/// The slip for the text output.
[[nodiscard]] std::string slip_text(const SlipSpec& spec, bool given);

/// The soil's parameters on one line, for the text output.
[[nodiscard]] std::string soil_text(const Soil& soil);

/// The JSON contract of the calculators.
[[nodiscard]] json::Value to_json(const CalculatorOutput& out);

/// The readable text table.
[[nodiscard]] std::string to_text(const CalculatorOutput& out);

/// The calculators' formats: text (the default), json, csv.
[[nodiscard]] const std::vector<std::string>& calculator_formats();

/// `out` in `format` (one of calculator_formats()).
[[nodiscard]] std::string render(const CalculatorOutput& out, const std::string& format);

/// One rectangular CSV table: `#` lines with the title, inputs, status and warnings, a header
/// with each figure's key and SI unit, and a row per slip; every number round-trips (the shortest
/// decimal that reads back exactly); empty cells for figures the model does not give.
[[nodiscard]] std::string to_csv(const CalculatorOutput& out);

}  // namespace terramech::cli
