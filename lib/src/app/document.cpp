#include "terramech/app/document.hpp"

#include <utility>

namespace terramech::app {

std::string rendered(const Document& document) {
  return document.format == "json" ? json::dump(document.json) : document.text;
}

Document document_in(const std::string& format, json::Value json, std::string text) {
  if (format == "json") return {format, std::move(json), {}};
  return {format, {}, std::move(text)};
}

}  // namespace terramech::app
