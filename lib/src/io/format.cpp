#include "terramech/io/format.hpp"

#include <fmt/format.h>

#include <iterator>

namespace terramech {

std::string format_number(double v, int digits) {
  require_finite(v);
  if (v == 0.0) return "0";
  return fmt::format("{:.{}g}", v, digits);
}

std::string round_trip_number(double v) {
  std::string out;
  append_round_trip_number(out, v);
  return out;
}

void append_round_trip_number(std::string& out, double v) {
  require_finite(v);
  if (v == 0.0) {
    out.push_back('0');
    return;
  }
  fmt::format_to(std::back_inserter(out), "{}", v);
}

}  // namespace terramech
