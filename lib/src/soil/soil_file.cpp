#include "terramech/soil/soil_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech {
namespace {

using detail::Fields;

constexpr double kDeg = std::numbers::pi / 180.0;

// The parameters that can be marked as assumed or given an uncertainty.
const std::vector<std::string> kParameterKeys = {"density",
                                                 "bekker.n",
                                                 "bekker.k_c",
                                                 "bekker.k_phi",
                                                 "shear.cohesion",
                                                 "shear.friction_angle",
                                                 "shear.shear_deformation_modulus"};

double exponent(Fields& f, const std::string& key) {
  const double n = f.quantity(key, QuantityKind::dimensionless);
  f.require(n > 0.0 && n < 3.0, key, "in (0, 3)", format_number(n));
  return n;
}

double non_negative(Fields& f, const std::string& key, QuantityKind kind,
                    std::optional<double> n = std::nullopt) {
  const double v = f.quantity(key, kind, n);
  f.require(v >= 0.0, key, "zero or positive", format_number(v));
  return v;
}

// Physical upper bounds (SI): far above any measured soil, low enough that no result
// overflows.
constexpr double kMaxModulus = 1e12;
constexpr double kMaxCohesion = 1e8;

double bounded(Fields& f, const std::string& key, double v, double max, const std::string& unit) {
  f.require(v <= max, key, "at most " + format_number(max) + " " + unit,
            format_number(v) + " " + unit);
  return v;
}

BekkerModuli read_bekker(Fields f) {
  BekkerModuli b;
  b.n = exponent(f, "n");
  b.k_c = bounded(f, "k_c", non_negative(f, "k_c", QuantityKind::cohesive_modulus, b.n),
                  kMaxModulus, "N/m^(n+1)");
  b.k_phi = bounded(f, "k_phi", non_negative(f, "k_phi", QuantityKind::frictional_modulus, b.n),
                    kMaxModulus, "N/m^(n+2)");
  f.require(b.k_c > 0.0 || b.k_phi > 0.0, "k_phi", "positive when k_c is zero", "0");
  if (const auto w = f.optional_quantity("width", QuantityKind::length)) {
    f.require(*w > 0.0 && *w <= 100.0, "width", "in (0, 100] m", format_number(*w) + " m");
    b.width = *w;
  }
  f.finish();
  return b;
}

ShearStrength read_shear(Fields f) {
  ShearStrength s;
  s.cohesion = bounded(f, "cohesion", non_negative(f, "cohesion", QuantityKind::pressure),
                       kMaxCohesion, "Pa");
  s.friction_angle = f.quantity("friction_angle", QuantityKind::angle);
  // Terzaghi's bearing-capacity factors, which the bulldozing term needs, are tabulated to
  // 50 deg; no published soil of the database comes near it (docs/soils.md).
  f.require(s.friction_angle >= 0.0 && s.friction_angle <= 50.0 * kDeg, "friction_angle",
            "in [0, 50] deg", format_number(s.friction_angle / kDeg) + " deg");
  s.shear_deformation_modulus = f.quantity("shear_deformation_modulus", QuantityKind::length);
  f.require(s.shear_deformation_modulus > 0.0, "shear_deformation_modulus", "positive",
            format_number(s.shear_deformation_modulus) + " m");
  f.require(s.shear_deformation_modulus >= 1e-6 && s.shear_deformation_modulus <= 10.0,
            "shear_deformation_modulus", "from 1 um to 10 m",
            format_number(s.shear_deformation_modulus) + " m");
  f.finish();
  return s;
}

ReeceModuli read_reece(Fields f) {
  ReeceModuli r;
  r.n = exponent(f, "n");
  const bool primes = f.has("k_c_prime") || f.has("k_phi_prime");
  const bool combined = f.has("k_1") || f.has("k_2");
  if (primes == combined) {
    f.fail("k_c_prime",
           "give either k_c_prime and k_phi_prime (dimensionless) or k_1 (a "
           "pressure) and k_2 (a force per volume), not " +
               std::string(primes ? "both" : "neither"));
  }
  if (primes) {
    r.k_c_prime = non_negative(f, "k_c_prime", QuantityKind::dimensionless);
    r.k_phi_prime = non_negative(f, "k_phi_prime", QuantityKind::dimensionless);
  } else {
    r.k_1 = non_negative(f, "k_1", QuantityKind::pressure);
    r.k_2 = non_negative(f, "k_2", QuantityKind::force_per_volume);
  }
  f.finish({"k_c_prime", "k_phi_prime", "k_1", "k_2"});
  return r;
}

WongReeceCoefficients read_wong_reece(Fields f) {
  WongReeceCoefficients w;
  // The two make one line (c1 + c2 i): one without the other is not a misspelling of it.
  if (f.has("c1") != f.has("c2")) {
    const std::string given = f.has("c1") ? "c1" : "c2";
    const std::string other = f.has("c1") ? "c2" : "c1";
    f.fail(given, "must come with wong_reece." + other +
                      " (c1 and c2 go together, each a number in [0, 1]), got " + given + " alone");
  }
  w.c1 = f.quantity("c1", QuantityKind::dimensionless);
  f.require(w.c1 >= 0.0 && w.c1 <= 1.0, "c1", "in [0, 1]", format_number(w.c1));
  w.c2 = f.quantity("c2", QuantityKind::dimensionless);
  f.require(w.c2 >= 0.0 && w.c2 <= 1.0, "c2", "in [0, 1]", format_number(w.c2));
  if (auto rebound = f.optional_quantity("rebound", QuantityKind::dimensionless)) {
    f.require(*rebound >= 0.0 && *rebound < 1.0, "rebound", "in [0, 1)", format_number(*rebound));
    w.rebound = *rebound;
  }
  f.finish();
  return w;
}

std::map<std::string, std::string> read_assumed(Fields f, const YAML::Node& node) {
  const std::vector<std::string>& kAssumable = kParameterKeys;
  std::map<std::string, std::string> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(kAssumable.begin(), kAssumable.end(), key) == kAssumable.end()) {
      const std::string suggestion = detail::nearest(key, kAssumable);
      f.fail(key, "not a parameter that can be assumed" +
                      (suggestion.empty() ? std::string(" (allowed: density, bekker.n, ...)")
                                          : "; did you mean \"" + suggestion + "\"?"));
    }
    out[key] = f.string(key);
  }
  return out;
}

QuantityKind kind_of(const std::string& key) {
  if (key == "density") return QuantityKind::density;
  if (key == "bekker.k_c") return QuantityKind::cohesive_modulus;
  if (key == "bekker.k_phi") return QuantityKind::frictional_modulus;
  if (key == "shear.cohesion") return QuantityKind::pressure;
  if (key == "shear.friction_angle") return QuantityKind::angle;
  if (key == "shear.shear_deformation_modulus") return QuantityKind::length;
  return QuantityKind::dimensionless;
}

std::map<std::string, ParameterUncertainty> read_uncertainty(Fields f, const YAML::Node& node,
                                                             double n) {
  std::map<std::string, ParameterUncertainty> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(kParameterKeys.begin(), kParameterKeys.end(), key) == kParameterKeys.end()) {
      const std::string suggestion = detail::nearest(key, kParameterKeys);
      f.fail(key, "not a soil parameter" + (suggestion.empty()
                                                ? std::string(" (allowed: density, bekker.n, ...)")
                                                : "; did you mean \"" + suggestion + "\"?"));
    }
    Fields entry = f.section(key);
    ParameterUncertainty u;
    const bool half = entry.has("plus_minus");
    const bool sd = entry.has("sd");
    if (half == sd) {
      entry.fail("plus_minus",
                 "give either plus_minus (half the published range) or sd (a "
                 "standard deviation)");
    }
    u.standard_deviation = sd;
    u.value = entry.quantity(sd ? "sd" : "plus_minus", kind_of(key), n);
    entry.require(u.value >= 0.0, sd ? "sd" : "plus_minus", "zero or positive",
                  format_number(u.value));
    entry.finish({"plus_minus", "sd"});
    out[key] = u;
  }
  return out;
}

Soil read_soil(const YAML::Node& root, const std::string& origin, const std::string& expected_id,
               detail::UnknownKeys* unknown = nullptr) {
  Fields f(root, origin, "", unknown);
  Soil soil;
  soil.id = f.string("id");
  if (!expected_id.empty() && soil.id != expected_id) {
    f.fail("id", "must equal the file name \"" + expected_id + "\", got \"" + soil.id + "\"");
  }
  soil.name = f.string("name");
  soil.source = f.string("source");
  soil.density = f.quantity("density", QuantityKind::density);
  f.require(soil.density > 0.0 && soil.density < 2e4, "density", "in (0, 20000) kg/m^3",
            format_number(soil.density) + " kg/m^3");
  soil.bekker = read_bekker(f.section("bekker"));
  soil.shear = read_shear(f.section("shear"));
  if (auto r = f.optional_section("reece")) soil.reece = read_reece(*r);
  if (auto w = f.optional_section("wong_reece")) soil.wong_reece = read_wong_reece(*w);
  if (auto a = f.optional_section("assumed")) soil.assumed = read_assumed(*a, f.node("assumed"));
  if (auto u = f.optional_section("uncertainty")) {
    soil.uncertainty = read_uncertainty(*u, f.node("uncertainty"), soil.bekker.n);
  }
  if (auto notes = f.optional_string("notes")) soil.notes = *notes;
  f.finish();
  return soil;
}

}  // namespace

void validate(const Soil& s) {
  auto check = [&](bool ok, const std::string& what, const std::string& allowed, double v) {
    if (!ok) {
      throw InputError("soil \"" + s.id + "\": " + what + " must be " + allowed + ", got " +
                       format_number(v));
    }
  };
  check(std::isfinite(s.density) && s.density > 0.0, "density [kg/m^3]", "positive", s.density);
  check(s.bekker.n > 0.0 && s.bekker.n < 3.0, "bekker.n", "in (0, 3)", s.bekker.n);
  check(s.bekker.k_c >= 0.0, "bekker.k_c [N/m^(n+1)]", "zero or positive", s.bekker.k_c);
  check(s.bekker.k_phi >= 0.0, "bekker.k_phi [N/m^(n+2)]", "zero or positive", s.bekker.k_phi);
  check(s.bekker.k_c > 0.0 || s.bekker.k_phi > 0.0, "bekker.k_phi [N/m^(n+2)]",
        "positive when k_c is zero", s.bekker.k_phi);
  check(s.shear.cohesion >= 0.0, "shear.cohesion [Pa]", "zero or positive", s.shear.cohesion);
  check(s.shear.friction_angle >= 0.0 && s.shear.friction_angle <= 50.0 * kDeg,
        "shear.friction_angle [rad]", "in [0, 50 deg]", s.shear.friction_angle);
  check(s.shear.shear_deformation_modulus > 0.0, "shear.shear_deformation_modulus [m]", "positive",
        s.shear.shear_deformation_modulus);
}

ParameterRange parameter_range(const std::string& key) {
  if (key == "density") return {0.0, 2e4, true, true};
  if (key == "bekker.n") return {0.0, 3.0, true, true};
  if (key == "bekker.k_c" || key == "bekker.k_phi") return {0.0, kMaxModulus, false, false};
  if (key == "shear.cohesion") return {0.0, kMaxCohesion, false, false};
  if (key == "shear.friction_angle") return {0.0, 50.0 * kDeg, false, false};
  if (key == "shear.shear_deformation_modulus") return {1e-6, 10.0, false, false};
  throw InputError("\"" + key + "\" is not a soil parameter that can carry an uncertainty");
}

double& parameter_value(Soil& soil, const std::string& key) {
  if (key == "density") return soil.density;
  if (key == "bekker.n") return soil.bekker.n;
  if (key == "bekker.k_c") return soil.bekker.k_c;
  if (key == "bekker.k_phi") return soil.bekker.k_phi;
  if (key == "shear.cohesion") return soil.shear.cohesion;
  if (key == "shear.friction_angle") return soil.shear.friction_angle;
  if (key == "shear.shear_deformation_modulus") return soil.shear.shear_deformation_modulus;
  throw InputError("\"" + key + "\" is not a soil parameter that can carry an uncertainty");
}

Soil parse_soil(std::string_view yaml_text, const std::string& origin,
                const std::string& expected_id) {
  Soil soil = read_soil(detail::load_yaml_text(yaml_text, origin), origin, expected_id);
  validate(soil);
  return soil;
}

Soil parse_soil(std::string_view yaml_text, const std::string& origin,
                const std::string& expected_id, const std::set<std::string>& tolerated_unknown) {
  detail::UnknownKeys unknown;
  unknown.tolerated = tolerated_unknown;
  Soil soil = read_soil(detail::load_yaml_text(yaml_text, origin), origin, expected_id, &unknown);
  validate(soil);
  return soil;
}

std::vector<std::string> unknown_soil_keys(std::string_view yaml_text, const std::string& origin) {
  detail::UnknownKeys unknown;
  unknown.mode = detail::UnknownKeys::Mode::collect;
  (void)read_soil(detail::load_yaml_text(yaml_text, origin), origin, "", &unknown);
  return unknown.found;
}

Soil load_soil_file(const std::filesystem::path& path) {
  Soil soil = read_soil(detail::load_yaml_file(path), path.string(), path.stem().string());
  validate(soil);
  return soil;
}

}  // namespace terramech
