#include "terramech/soil/soil_schema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "terramech/io/format.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A member, or nullptr for an empty optional one.
template <class T>
T* present(T& x) {
  return &x;
}
template <class T>
T* present(std::optional<T>& x) {
  return x ? &*x : nullptr;
}
template <class T>
T& made(T& x) {
  return x;
}
template <class T>
T& made(std::optional<T>& x) {
  if (!x) x.emplace();
  return *x;
}

// The accessors of a field at the top of Soil, and of a field in a section of it.
template <auto Member>
double* top(Soil& s) {
  return present(s.*Member);
}
template <auto Member>
double& make_top(Soil& s) {
  return made(s.*Member);
}
template <auto Section, auto Member>
double* in(Soil& s) {
  auto* section = present(s.*Section);
  return section == nullptr ? nullptr : present(section->*Member);
}
template <auto Section, auto Member>
double& make_in(Soil& s) {
  return made(made(s.*Section).*Member);
}

constexpr ParameterRange closed(double lo, double hi) {
  return {lo, hi, false, false};
}
constexpr ParameterRange open(double lo, double hi) {
  return {lo, hi, true, true};
}
constexpr ParameterRange non_negative() {
  return {0.0, kUnbounded, false, true};
}
constexpr ParameterRange limits(double lo, double hi) {
  return {lo, hi, false, false, true};
}
constexpr FitBounds linear(double lower, double upper) {
  return {lower, upper, 0.0, false};
}
constexpr FitBounds logarithmic(double lower, double upper, double offset = 0.0) {
  return {lower, upper, offset, true};
}

using Q = QuantityKind;
using K = SoilKey;
constexpr auto kNoFit = std::nullopt;

// The schema. Valid ranges: what the loader accepts (docs/soils.md): physical, and low enough
// that no result overflows. The density's covers every soil of the database, from snow (300
// kg/m^3; fresh snow from 50) to the densest soils (a mineral's particle density is below
// 3000). Fit bounds: docs/fit.md, "Bounds": wide enough for every soil of docs/soils.md and the
// literature it cites, narrow enough that a wheel model stays finite.
const std::vector<SoilField>& table() {
  static const std::vector<SoilField> kSchema = {
      {K::density, "density", "rho", Q::density, "kg/m^3", "kg_per_m3", closed(50.0, 3000.0),
       linear(50.0, 3000.0), true, true, "bulk density rho", top<&Soil::density>,
       make_top<&Soil::density>},
      {K::bekker_n, "bekker.n", "n", Q::dimensionless, "", "", open(0.0, 3.0), linear(0.1, 2.5),
       true, true, "sinkage exponent n", in<&Soil::bekker, &BekkerModuli::n>,
       make_in<&Soil::bekker, &BekkerModuli::n>},
      {K::bekker_k_c, "bekker.k_c", "k_c", Q::cohesive_modulus, "N/m^(n+1)", "N_per_m^(n+1)",
       limits(0.0, 1e12), logarithmic(0.0, 1e7, 100.0), true, true, "cohesive modulus k_c",
       in<&Soil::bekker, &BekkerModuli::k_c>, make_in<&Soil::bekker, &BekkerModuli::k_c>},
      {K::bekker_k_phi, "bekker.k_phi", "k_phi", Q::frictional_modulus, "N/m^(n+2)",
       "N_per_m^(n+2)", limits(0.0, 1e12), logarithmic(1e2, 1e10), true, true,
       "frictional modulus k_phi", in<&Soil::bekker, &BekkerModuli::k_phi>,
       make_in<&Soil::bekker, &BekkerModuli::k_phi>},
      {K::bekker_width,
       "bekker.width",
       "b",
       Q::length,
       "m",
       "m",
       {0.0, 100.0, true, false},
       kNoFit,
       false,
       false,
       "the one plate or wheel width the Bekker moduli hold for b",
       in<&Soil::bekker, &BekkerModuli::width>,
       make_in<&Soil::bekker, &BekkerModuli::width>},
      {K::shear_cohesion, "shear.cohesion", "c", Q::pressure, "Pa", "Pa", limits(0.0, 1e8),
       logarithmic(0.0, 1e5, 10.0), true, true, "cohesion c",
       in<&Soil::shear, &ShearStrength::cohesion>, make_in<&Soil::shear, &ShearStrength::cohesion>},
      // Terzaghi's bearing-capacity factors, which the bulldozing term needs, are tabulated to
      // 50 deg; no published soil of the database comes near it (docs/soils.md).
      {K::shear_friction_angle, "shear.friction_angle", "phi", Q::angle, "rad", "deg",
       closed(0.0, 50.0 * units::kRadiansPerDegree), linear(0.0, 50.0 * units::kRadiansPerDegree),
       true, true, "internal friction angle phi", in<&Soil::shear, &ShearStrength::friction_angle>,
       make_in<&Soil::shear, &ShearStrength::friction_angle>},
      {K::shear_deformation_modulus, "shear.shear_deformation_modulus", "K", Q::length, "m", "m",
       limits(1e-6, 10.0), logarithmic(1e-4, 0.2), true, true, "shear deformation modulus K",
       in<&Soil::shear, &ShearStrength::shear_deformation_modulus>,
       make_in<&Soil::shear, &ShearStrength::shear_deformation_modulus>},
      {K::reece_n, "reece.n", "n", Q::dimensionless, "", "", open(0.0, 3.0), linear(0.1, 2.5),
       false, false, "Reece's sinkage exponent n", in<&Soil::reece, &ReeceModuli::n>,
       make_in<&Soil::reece, &ReeceModuli::n>},
      {K::reece_k_1, "reece.k_1", "k_1", Q::pressure, "Pa", "Pa", non_negative(),
       logarithmic(0.0, 1e7, 100.0), false, false, "Reece's combined modulus k_1 = c k_c'",
       in<&Soil::reece, &ReeceModuli::k_1>, make_in<&Soil::reece, &ReeceModuli::k_1>},
      {K::reece_k_2, "reece.k_2", "k_2", Q::force_per_volume, "N/m^3", "N_per_m3", non_negative(),
       logarithmic(0.0, 1e9, 1e3), false, false, "Reece's combined modulus k_2 = gamma k_phi'",
       in<&Soil::reece, &ReeceModuli::k_2>, make_in<&Soil::reece, &ReeceModuli::k_2>},
      {K::reece_k_c_prime, "reece.k_c_prime", "k_c'", Q::dimensionless, "", "", non_negative(),
       logarithmic(0.0, 1e4, 1.0), false, false, "Reece's cohesive modulus k_c'",
       in<&Soil::reece, &ReeceModuli::k_c_prime>, make_in<&Soil::reece, &ReeceModuli::k_c_prime>},
      {K::reece_k_phi_prime, "reece.k_phi_prime", "k_phi'", Q::dimensionless, "", "",
       non_negative(), logarithmic(0.0, 1e5, 1.0), false, false,
       "Reece's frictional modulus k_phi'", in<&Soil::reece, &ReeceModuli::k_phi_prime>,
       make_in<&Soil::reece, &ReeceModuli::k_phi_prime>},
      {K::wong_reece_c1, "wong_reece.c1", "c1", Q::dimensionless, "", "", closed(0.0, 1.0),
       linear(0.0, 1.0), false, false,
       "Wong-Reece coefficient c1 of the angle of maximum stress, theta_m = (c1 + c2 i) theta_1",
       in<&Soil::wong_reece, &WongReeceCoefficients::c1>,
       make_in<&Soil::wong_reece, &WongReeceCoefficients::c1>},
      {K::wong_reece_c2, "wong_reece.c2", "c2", Q::dimensionless, "", "", closed(0.0, 1.0),
       linear(0.0, 1.0), false, false,
       "Wong-Reece coefficient c2 of the angle of maximum stress, theta_m = (c1 + c2 i) theta_1",
       in<&Soil::wong_reece, &WongReeceCoefficients::c2>,
       make_in<&Soil::wong_reece, &WongReeceCoefficients::c2>},
      {K::wong_reece_rebound,
       "wong_reece.rebound",
       "rebound",
       Q::dimensionless,
       "",
       "",
       {0.0, 1.0, false, true},
       linear(0.0, 0.9),
       false,
       false,
       "Wong-Reece rebound, theta_2 = rebound theta_1",
       in<&Soil::wong_reece, &WongReeceCoefficients::rebound>,
       make_in<&Soil::wong_reece, &WongReeceCoefficients::rebound>},
      // Ding et al. (2011): n = n0 + n1 |i|; fitted to a wheel's sinkage against slip.
      {K::slip_sinkage_n1, "slip_sinkage.n1", "n1", Q::dimensionless, "", "", closed(0.0, 2.0),
       linear(0.0, 1.5), false, true,
       "slip-sinkage coefficient of the sinkage exponent, n = n0 + n1 |i|",
       in<&Soil::slip_sinkage, &SlipSinkage::n1>, make_in<&Soil::slip_sinkage, &SlipSinkage::n1>},
      // Ishigami et al. (2007): measured under a slip angle, not fitted from straight-driving
      // wheel tests.
      {K::lateral_k_y0, "lateral.k_y0", "k_y0", Q::length, "m", "m", limits(1e-6, 10.0), kNoFit,
       false, false, "lateral shear deformation modulus at slip angle 0, k_y = k_y0 + k_y1 beta",
       in<&Soil::lateral, &LateralShear::k_y0>, make_in<&Soil::lateral, &LateralShear::k_y0>},
      {K::lateral_k_y1, "lateral.k_y1", "k_y1", Q::length, "m", "m", limits(0.0, 10.0), kNoFit,
       false, false, "growth of the lateral shear deformation modulus per radian of slip angle",
       in<&Soil::lateral, &LateralShear::k_y1>, make_in<&Soil::lateral, &LateralShear::k_y1>},
  };
  return kSchema;
}

constexpr std::array kSummary = {
    K::bekker_n,       K::bekker_k_c,           K::bekker_k_phi,
    K::shear_cohesion, K::shear_friction_angle, K::shear_deformation_modulus,
    K::density};

}  // namespace

const std::vector<SoilField>& soil_schema() {
  static const std::vector<SoilField>& checked = []() -> const std::vector<SoilField>& {
    const auto& t = table();
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (static_cast<std::size_t>(t[i].id) != i) {
        throw std::logic_error("soil_schema.cpp: the entries must follow the order of SoilKey");
      }
    }
    return t;
  }();
  return checked;
}

const SoilField& soil_field(SoilKey key) {
  return soil_schema().at(static_cast<std::size_t>(key));
}

const SoilField* find_soil_field(std::string_view key) {
  const auto& all = soil_schema();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const SoilField& p) { return p.key == key; });
  return it == all.end() ? nullptr : &*it;
}

std::span<const SoilKey> soil_summary() {
  return kSummary;
}

std::string soil_summary_text(const Soil& soil) {
  std::string out;
  // Appended piece by piece (GCC 12 sees a false -Wrestrict in chains of operator+).
  const auto add = [&](const SoilField& p, double v) {
    if (!out.empty()) out += ", ";
    out += p.symbol;
    out += " = ";
    out += format_number(p.text_value(v));
    if (!p.text_unit().empty()) {
      out += ' ';
      out += p.text_unit();
    }
  };
  for (const SoilKey k : kSummary)
    add(soil_field(k), *soil_field(k).get(soil));
  if (soil.slip_sinkage) add(soil_field(K::slip_sinkage_n1), soil.slip_sinkage->n1);
  return out;
}

std::string_view SoilField::section() const {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
}

std::string_view SoilField::name() const {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::optional<double> SoilField::get(const Soil& soil) const {
  // The accessor only reads through the pointer it returns here.
  const double* f =
      field(const_cast<Soil&>(soil));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  if (f == nullptr) return std::nullopt;
  return *f;
}

bool SoilField::set(Soil& soil, double value) const {
  double* f = field(soil);
  if (f == nullptr) return false;
  *f = value;
  return true;
}

std::string_view SoilField::text_unit() const {
  return kind == QuantityKind::angle ? std::string_view("deg") : unit;
}

double SoilField::text_value(double v) const {
  return kind == QuantityKind::angle ? v / units::kRadiansPerDegree : v;
}

std::string SoilField::text(double v, int digits) const {
  std::string out = format_number(text_value(v), digits);
  if (!text_unit().empty()) {
    out += ' ';
    out += text_unit();
  }
  return out;
}

std::string SoilField::allowed(double v) const {
  // Appended piece by piece (GCC 12 sees a false -Wrestrict in chains of operator+).
  std::string out;
  const bool below = !(valid.lo_open ? v > valid.lo : v >= valid.lo);
  if (std::isinf(valid.hi) || (valid.limits && below)) {
    if (valid.lo == 0.0 || (below && v <= 0.0)) {
      return valid.lo_open || valid.lo > 0.0 ? "positive" : "zero or positive";
    }
    out = valid.lo_open ? "more than " : "at least ";
    out += format_number(text_value(valid.lo));
  } else if (valid.limits) {
    out = valid.hi_open ? "less than " : "at most ";
    out += format_number(text_value(valid.hi));
  } else {
    out = valid.lo_open ? "in (" : "in [";
    out += format_number(text_value(valid.lo));
    out += ", ";
    out += format_number(text_value(valid.hi));
    out += valid.hi_open ? ')' : ']';
  }
  if (!text_unit().empty()) {
    out += ' ';
    out += text_unit();
  }
  return out;
}

}  // namespace terramech
