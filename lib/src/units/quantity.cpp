#include "terramech/units/quantity.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "terramech/error.hpp"

namespace terramech {
namespace {

// Exponents of mass, length, time and plane angle. Each exponent is `constant + per_n * n`, so
// that the Bekker moduli (N/m^(n+1)) are ordinary units with a symbolic exponent.
struct Exponent {
  double constant = 0.0;
  double per_n = 0.0;
};

struct Dimension {
  std::array<Exponent, 4> e{};  // M, L, T, A
};

// A unit: SI value = number * scale * scale_per_n^n.
struct Unit {
  double scale = 1.0;
  double scale_per_n = 1.0;
  Dimension dim;
};

constexpr Dimension dims(double m, double l, double t, double a = 0.0) {
  return Dimension{{Exponent{m, 0}, Exponent{l, 0}, Exponent{t, 0}, Exponent{a, 0}}};
}

struct Atom {
  std::string_view name;
  double scale;
  Dimension dim;
};

constexpr double kInch = 0.0254;
constexpr double kPoundForce = 4.4482216152605;  // NIST SP 811
constexpr double kPoundMass = 0.45359237;

const std::array kAtoms = {
    Atom{"m", 1.0, dims(0, 1, 0)},
    Atom{"cm", 0.01, dims(0, 1, 0)},
    Atom{"mm", 0.001, dims(0, 1, 0)},
    Atom{"km", 1000.0, dims(0, 1, 0)},
    Atom{"in", kInch, dims(0, 1, 0)},
    Atom{"ft", 12 * kInch, dims(0, 1, 0)},
    Atom{"rad", 1.0, dims(0, 0, 0, 1)},
    Atom{"deg", std::numbers::pi / 180.0, dims(0, 0, 0, 1)},
    Atom{"\xC2\xB0", std::numbers::pi / 180.0, dims(0, 0, 0, 1)},
    Atom{"Pa", 1.0, dims(1, -1, -2)},
    Atom{"kPa", 1e3, dims(1, -1, -2)},
    Atom{"MPa", 1e6, dims(1, -1, -2)},
    Atom{"psi", kPoundForce / (kInch * kInch), dims(1, -1, -2)},
    Atom{"N", 1.0, dims(1, 1, -2)},
    Atom{"kN", 1e3, dims(1, 1, -2)},
    Atom{"MN", 1e6, dims(1, 1, -2)},
    Atom{"lbf", kPoundForce, dims(1, 1, -2)},
    Atom{"lb", kPoundForce, dims(1, 1, -2)},
    Atom{"kg", 1.0, dims(1, 0, 0)},
    Atom{"g", 1e-3, dims(1, 0, 0)},
    Atom{"t", 1e3, dims(1, 0, 0)},
    Atom{"lbm", kPoundMass, dims(1, 0, 0)},
    Atom{"s", 1.0, dims(0, 0, 1)},
    Atom{"min", 60.0, dims(0, 0, 1)},
    Atom{"h", 3600.0, dims(0, 0, 1)},
    Atom{"W", 1.0, dims(1, 2, -3)},
    Atom{"kW", 1e3, dims(1, 2, -3)},
    Atom{"J", 1.0, dims(1, 2, -2)},
    Atom{"kJ", 1e3, dims(1, 2, -2)},
    Atom{"Wh", 3600.0, dims(1, 2, -2)},
    Atom{"rpm", std::numbers::pi / 30.0, dims(0, 0, -1, 1)},
    Atom{"%", 0.01, dims(0, 0, 0)},
};

struct KindInfo {
  QuantityKind kind;
  const char* name;
  const char* si_unit;
  const char* example;
  Dimension dim;
};

constexpr Dimension modulus_dims(double length_constant) {
  Dimension d = dims(1, length_constant, -2);
  d.e[1].per_n = -1.0;
  return d;
}

const std::array kKinds = {
    KindInfo{QuantityKind::dimensionless, "dimensionless number", "-", "0.2", dims(0, 0, 0)},
    KindInfo{QuantityKind::length, "length", "m", "81.3 cm", dims(0, 1, 0)},
    KindInfo{QuantityKind::angle, "angle", "rad", "28 deg", dims(0, 0, 0, 1)},
    KindInfo{QuantityKind::pressure, "pressure", "Pa", "1.04 kPa", dims(1, -1, -2)},
    KindInfo{QuantityKind::force, "force", "N", "2006 lbf", dims(1, 1, -2)},
    KindInfo{QuantityKind::mass, "mass", "kg", "210 kg", dims(1, 0, 0)},
    KindInfo{QuantityKind::density, "density", "kg/m^3", "1600 kg/m^3", dims(1, -3, 0)},
    KindInfo{QuantityKind::acceleration, "acceleration", "m/s^2", "3.71 m/s^2", dims(0, 1, -2)},
    KindInfo{QuantityKind::speed, "speed", "m/s", "0.05 m/s", dims(0, 1, -1)},
    KindInfo{QuantityKind::torque, "torque", "N m", "120 N m", dims(1, 2, -2)},
    KindInfo{QuantityKind::power, "power", "W", "45 W", dims(1, 2, -3)},
    KindInfo{QuantityKind::angular_speed, "angular speed", "rad/s", "0.5 rad/s", dims(0, 0, -1, 1)},
    KindInfo{QuantityKind::energy_per_length, "energy per length", "J/m", "120 J/m",
             dims(1, 1, -2)},
    KindInfo{QuantityKind::force_per_volume, "force per volume", "N/m^3", "2.5 lbf/in^3",
             dims(1, -2, -2)},
    KindInfo{QuantityKind::area, "area", "m^2", "0.5 m^2", dims(0, 2, 0)},
    KindInfo{QuantityKind::volume, "volume", "m^3", "0.05 m^3", dims(0, 3, 0)},
    KindInfo{QuantityKind::time, "time", "s", "0.1 s", dims(0, 0, 1)},
    KindInfo{QuantityKind::cohesive_modulus, "cohesive modulus k_c", "N/m^(n+1)", "0.99 kN/m^(n+1)",
             modulus_dims(0)},
    KindInfo{QuantityKind::frictional_modulus, "frictional modulus k_phi", "N/m^(n+2)",
             "1528 kN/m^(n+2)", modulus_dims(-1)},
};

const KindInfo& info(QuantityKind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k;
  }
  throw std::logic_error("terramech: unknown QuantityKind");
}

std::string with_article(const std::string& noun) {
  const char c = noun.empty() ? 'x' : noun[0];
  const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + noun;
}

std::string quoted(std::string_view s) {
  return "\"" + std::string(s) + "\"";
}

std::string_view trim_blanks(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

bool is_unit_char(unsigned char c) {
  return std::isalpha(c) != 0 || c == '%' || c >= 0x80;
}

// Parses the inside of `^(...)`: a sum of terms, each an integer, `n`, or `<integer>n`.
Exponent parse_exponent_expression(std::string_view expr, std::string_view whole) {
  Exponent result;
  std::size_t i = 0;
  bool any = false;
  while (i < expr.size()) {
    while (i < expr.size() && expr[i] == ' ')
      ++i;
    double sign = 1.0;
    if (i < expr.size() && (expr[i] == '+' || expr[i] == '-')) {
      if (expr[i] == '-') sign = -1.0;
      ++i;
    } else if (any) {
      throw InputError("unit exponent " + quoted(expr) + " in " + quoted(whole) +
                       " is not of the form n+1, n+2, 3");
    }
    while (i < expr.size() && expr[i] == ' ')
      ++i;
    double coefficient = 1.0;
    bool has_number = false;
    std::size_t j = i;
    while (j < expr.size() &&
           (std::isdigit(static_cast<unsigned char>(expr[j])) != 0 || expr[j] == '.')) {
      ++j;
    }
    if (j > i) {
      auto [ptr, ec] = std::from_chars(expr.data() + i, expr.data() + j, coefficient);
      if (ec != std::errc{} || ptr != expr.data() + j) {
        throw InputError("bad number in unit exponent " + quoted(expr) + " in " + quoted(whole));
      }
      has_number = true;
      i = j;
    }
    if (i < expr.size() && expr[i] == 'n') {
      result.per_n += sign * coefficient;
      ++i;
    } else if (has_number) {
      result.constant += sign * coefficient;
    } else {
      throw InputError("unit exponent " + quoted(expr) + " in " + quoted(whole) +
                       " is not of the form n+1, n+2, 3");
    }
    any = true;
    while (i < expr.size() && expr[i] == ' ')
      ++i;
  }
  if (!any) throw InputError("empty unit exponent in " + quoted(whole));
  return result;
}

Unit parse_unit(std::string_view text) {
  Unit unit;
  std::size_t i = 0;
  bool divide_next = false;
  bool expect_term = true;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == ' ' || c == '*') {
      ++i;
      continue;
    }
    if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0xB7) {
      i += 2;  // middle dot
      continue;
    }
    if (c == '/') {
      if (divide_next || (expect_term && i == 0)) {
        throw InputError("misplaced \"/\" in unit " + quoted(text));
      }
      divide_next = true;
      ++i;
      continue;
    }
    if (!is_unit_char(c)) {
      throw InputError("unexpected character " + quoted(text.substr(i, 1)) + " in unit " +
                       quoted(text));
    }
    std::size_t j = i;
    while (j < text.size() && is_unit_char(static_cast<unsigned char>(text[j])) &&
           !(static_cast<unsigned char>(text[j]) == 0xC2 && j + 1 < text.size() &&
             static_cast<unsigned char>(text[j + 1]) == 0xB7)) {
      ++j;
    }
    const std::string_view name = text.substr(i, j - i);
    const Atom* atom = nullptr;
    for (const auto& a : kAtoms) {
      if (a.name == name) atom = &a;
    }
    if (atom == nullptr) {
      throw InputError("unknown unit " + quoted(name) + " in " + quoted(text) +
                       " (known: m, cm, mm, in, ft, deg, rad, Pa, kPa, psi, N, kN, lbf, kg, g, "
                       "s, W, J, %, and products, quotients and powers of them)");
    }
    i = j;
    Exponent power{1.0, 0.0};
    while (i < text.size() && text[i] == ' ')
      ++i;
    if (i < text.size() && text[i] == '^') {
      ++i;
      while (i < text.size() && text[i] == ' ')
        ++i;
      if (i < text.size() && text[i] == '(') {
        const auto close = text.find(')', i);
        if (close == std::string_view::npos) {
          throw InputError("missing \")\" in unit " + quoted(text));
        }
        power = parse_exponent_expression(text.substr(i + 1, close - i - 1), text);
        i = close + 1;
      } else {
        std::size_t k = i;
        if (k < text.size() && (text[k] == '-' || text[k] == '+')) ++k;
        while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) != 0)
          ++k;
        double value = 0.0;
        auto [ptr, ec] = std::from_chars(
            text.data() + i + (i < text.size() && text[i] == '+' ? 1 : 0), text.data() + k, value);
        if (k == i || ec != std::errc{} || ptr != text.data() + k) {
          throw InputError("bad power after \"^\" in unit " + quoted(text) +
                           " (write m^3 or m^(n+1))");
        }
        power = {value, 0.0};
        i = k;
      }
    }
    if (divide_next) {
      power.constant = -power.constant;
      power.per_n = -power.per_n;
      divide_next = false;
    }
    unit.scale *= std::pow(atom->scale, power.constant);
    unit.scale_per_n *= std::pow(atom->scale, power.per_n);
    for (std::size_t d = 0; d < 4; ++d) {
      unit.dim.e[d].constant += atom->dim.e[d].constant * power.constant;
      unit.dim.e[d].per_n += atom->dim.e[d].constant * power.per_n;
    }
    expect_term = false;
  }
  if (divide_next) throw InputError("unit " + quoted(text) + " ends with \"/\"");
  return unit;
}

bool same_dimension(const Dimension& a, const Dimension& b, std::optional<double> n) {
  for (std::size_t d = 0; d < 4; ++d) {
    const Exponent& x = a.e[d];
    const Exponent& y = b.e[d];
    if (n) {
      if (std::abs((x.constant + x.per_n * *n) - (y.constant + y.per_n * *n)) > 1e-9) return false;
    } else if (std::abs(x.constant - y.constant) > 1e-12 || std::abs(x.per_n - y.per_n) > 1e-12) {
      return false;
    }
  }
  return true;
}

// The kind whose dimension the parsed unit has, for a helpful message.
std::string what_unit_is(const Unit& unit, std::optional<double> n) {
  for (const auto& k : kKinds) {
    if (k.kind == QuantityKind::energy_per_length) continue;  // reads as force
    if (same_dimension(unit.dim, k.dim, n)) return with_article(k.name);
  }
  return "a unit of another dimension";
}

}  // namespace

std::string describe(QuantityKind kind) {
  const auto& k = info(kind);
  return std::string(k.name) + " [" + k.si_unit + "]";
}

std::string example_for(QuantityKind kind) {
  return info(kind).example;
}

double parse_quantity(std::string_view text, QuantityKind kind, BareNumber bare,
                      std::optional<double> sinkage_exponent) {
  const KindInfo& target = info(kind);
  const std::string_view s = trim_blanks(text);
  if (s.empty()) {
    throw InputError("empty value; expected " + with_article(describe(kind)) + ", e.g. " +
                     quoted(target.example));
  }
  double number = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, number);
  if (ec != std::errc{} || ptr == begin) {
    throw InputError(quoted(s) + " is not a number with a unit; expected " +
                     with_article(describe(kind)) + ", e.g. " + quoted(target.example));
  }
  if (!std::isfinite(number)) {
    throw InputError(quoted(s) + " is not a finite number; expected " +
                     with_article(describe(kind)));
  }
  const std::string_view unit_text =
      trim_blanks(std::string_view(ptr, static_cast<std::size_t>(end - ptr)));
  const bool needs_n =
      kind == QuantityKind::cohesive_modulus || kind == QuantityKind::frictional_modulus;
  if (needs_n && !sinkage_exponent) {
    throw std::logic_error("terramech: parse_quantity needs the sinkage exponent for " +
                           describe(kind));
  }
  if (unit_text.empty()) {
    if (kind == QuantityKind::dimensionless) return number;
    if (bare == BareNumber::rejected) {
      throw InputError(quoted(s) + " has no unit; " + with_article(describe(kind)) +
                       " must carry its unit, e.g. " + quoted(target.example));
    }
    if (kind == QuantityKind::angle) return number * std::numbers::pi / 180.0;
    return number;
  }
  const Unit unit = parse_unit(unit_text);
  if (!same_dimension(unit.dim, target.dim, sinkage_exponent)) {
    // `lb` is the pound-force (as in psi): a mass in pounds is `lbm`, which the message names.
    // Appended piece by piece (GCC 12 sees a false -Wrestrict in chains of operator+).
    std::string hint;
    std::string example(
        trim_blanks(std::string_view(s.data(), static_cast<std::size_t>(ptr - s.data()))));
    if (kind == QuantityKind::mass && (unit_text == "lb" || unit_text == "lbf")) {
      example.append(" lbm");
      hint.append("; a pound of mass is lbm (\"").append(example).append("\")");
    } else if (kind == QuantityKind::force && unit_text == "lbm") {
      example.append(" lbf");
      hint.append("; a pound of force is lbf or lb (\"").append(example).append("\")");
    }
    throw InputError(quoted(s) + " is " + what_unit_is(unit, sinkage_exponent) + ", expected " +
                     with_article(describe(kind)) + ", e.g. " + quoted(target.example) + hint);
  }
  double value = number * unit.scale;
  if (unit.scale_per_n != 1.0) {
    if (!sinkage_exponent) {
      throw InputError("unit of " + quoted(s) +
                       " has an exponent in n, which only the sinkage "
                       "moduli k_c and k_phi may have");
    }
    value *= std::pow(unit.scale_per_n, *sinkage_exponent);
  }
  if (!std::isfinite(value)) {
    throw InputError(quoted(s) + " overflows when converted to " + target.si_unit);
  }
  return value;
}

}  // namespace terramech
