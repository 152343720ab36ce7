#include "terramech/io/json.hpp"
#include "terramech/io/format.hpp"

#include "terramech/error.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace terramech::json {
namespace {

void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

void newline(std::string& out, int indent) {
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * 2, ' ');
}

}  // namespace

std::string number(double x) {
  if (!std::isfinite(x)) {
    throw InputError(
        "a result is not finite (infinite or NaN): the input is outside the range the models "
        "handle");
  }
  return round_trip_number(x);  // "0" also for -0
}

std::string Value::dump() const {
  std::string out;
  write(out, 0);
  out += '\n';
  return out;
}

void Value::write(std::string& out, int indent) const {
  if (std::holds_alternative<std::nullptr_t>(v_)) {
    out += "null";
  } else if (const bool* b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (const double* d = std::get_if<double>(&v_)) {
    out += number(*d);
  } else if (const std::string* s = std::get_if<std::string>(&v_)) {
    write_string(out, *s);
  } else if (const auto* a = std::get_if<std::shared_ptr<Array>>(&v_)) {
    if ((*a)->empty()) {
      out += "[]";
      return;
    }
    out += '[';
    bool first = true;
    for (const Value& item : **a) {
      if (!first) out += ',';
      first = false;
      newline(out, indent + 1);
      item.write(out, indent + 1);
    }
    newline(out, indent);
    out += ']';
  } else if (const auto* o = std::get_if<std::shared_ptr<Object>>(&v_)) {
    if ((*o)->empty()) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    for (const auto& [key, item] : **o) {
      if (!first) out += ',';
      first = false;
      newline(out, indent + 1);
      write_string(out, key);
      out += ": ";
      item.write(out, indent + 1);
    }
    newline(out, indent);
    out += '}';
  }
}

}  // namespace terramech::json
