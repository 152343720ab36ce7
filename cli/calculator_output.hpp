#pragma once
// The wheel and track calculators' formats and the choice between them; the documents are the
// library's (terramech/models/calculator_document.hpp).

#include <string>
#include <vector>

#include "common.hpp"
#include "terramech/io/json.hpp"
#include "terramech/models/calculator_document.hpp"

namespace terramech::cli {

/// The `slip` of the inputs: null, a number, or {start, stop, step}.
[[nodiscard]] json::Value slip_json(const SlipSpec& spec, bool given);

/// The slip for the text output.
[[nodiscard]] std::string slip_text(const SlipSpec& spec, bool given);

/// The calculators' formats: text (the default), json, csv.
[[nodiscard]] const std::vector<std::string>& calculator_formats();

/// `out` in `format` (one of calculator_formats()).
[[nodiscard]] std::string render(const CalculatorOutput& out, const std::string& format);

}  // namespace terramech::cli
