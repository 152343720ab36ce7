#include "terramech/app/warnings.hpp"

#include <utility>

namespace terramech::app {
namespace {

std::vector<std::string>& recorded() {
  thread_local std::vector<std::string> warnings;
  return warnings;
}

}  // namespace

void warn(std::string text) {
  recorded().push_back(std::move(text));
}

std::vector<std::string> take_warnings() {
  return std::exchange(recorded(), {});
}

}  // namespace terramech::app
