#include "terramech/io/json.hpp"

#include "terramech/io/format.hpp"

namespace terramech::json {
namespace {

// nlohmann/json writes a NaN or an infinity as null without a word; a non-finite result is an
// error here (docs/json.md: numbers are finite).
void check_finite(const Value& v) {
  switch (v.type()) {
    case Value::value_t::number_float:
      terramech::require_finite(v.get<double>());
      break;
    case Value::value_t::array:
      for (const Value& item : v.get_ref<const Array&>())
        check_finite(item);
      break;
    case Value::value_t::object:
      for (const auto& member : v.get_ref<const Object&>())
        check_finite(member.second);
      break;
    default:
      break;
  }
}

// Two spaces per level; bytes that are not UTF-8 become U+FFFD rather than an exception.
std::string write(const Value& v) {
  return v.dump(2, ' ', false, Value::error_handler_t::replace);
}

}  // namespace

void require_finite(const Value& v) {
  check_finite(v);
}

std::string dump(const Value& v) {
  check_finite(v);
  std::string out = write(v);
  out.push_back('\n');
  return out;
}

void dump_to(std::string& out, const Value& v, int indent) {
  check_finite(v);
  const std::string text = write(v);
  const std::size_t pad = static_cast<std::size_t>(indent > 0 ? indent : 0) * 2;
  // A newline only ever separates lines of the layout (inside strings it is written as \n).
  std::size_t from = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', from)) {
    out.append(text, from, nl + 1 - from);
    out.append(pad, ' ');
    from = nl + 1;
  }
  out.append(text, from, std::string::npos);
}

std::string number(double x) {
  return round_trip_number(x);  // "0" also for -0
}

}  // namespace terramech::json
