#pragma once
/// @file document.hpp
/// A command's result as a document in one format (docs/json.md): the JSON value itself, so
/// that the Python package hands it over as objects without a text round trip, or the text of
/// any other format (text, CSV, HTML).

#include <string>

#include "terramech/io/json.hpp"

namespace terramech::app {

/// One result of a command in `format`.
struct Document {
  std::string format;  ///< json, text, csv or html
  json::Value json;    ///< the document, when `format` is json
  std::string text;    ///< the document, in every other format
};

/// The document as the bytes a file or standard output gets (JSON dumped, one line).
[[nodiscard]] std::string rendered(const Document& document);

/// A document of `format` from the JSON value and the text of the other formats, of which
/// only the one asked for is kept.
[[nodiscard]] Document document_in(const std::string& format, json::Value json, std::string text);

}  // namespace terramech::app
