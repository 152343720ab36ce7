#include "terramech/soil/soil_parameters.hpp"

#include <algorithm>
#include <numbers>
#include <type_traits>

#include "terramech/error.hpp"

namespace terramech {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

// Ranges: docs/fit.md, "Bounds". Wide enough for every soil of docs/soils.md and the
// literature it cites, narrow enough that a wheel model stays finite.
const std::vector<SoilParameter>& soil_parameters() {
  static const std::vector<SoilParameter> kParameters = {
      {"density", QuantityKind::density, 500.0, 3000.0, 0.0, false, true},
      {"bekker.n", QuantityKind::dimensionless, 0.1, 2.5, 0.0, false, true},
      {"bekker.k_c", QuantityKind::cohesive_modulus, 0.0, 1e7, 100.0, true, true},
      {"bekker.k_phi", QuantityKind::frictional_modulus, 1e2, 1e10, 0.0, true, true},
      {"shear.cohesion", QuantityKind::pressure, 0.0, 1e5, 10.0, true, true},
      {"shear.friction_angle", QuantityKind::angle, 0.0, 50.0 * kDeg, 0.0, false, true},
      {"shear.shear_deformation_modulus", QuantityKind::length, 1e-4, 0.2, 0.0, true, true},
      {"reece.n", QuantityKind::dimensionless, 0.1, 2.5, 0.0, false, false},
      {"reece.k_1", QuantityKind::pressure, 0.0, 1e7, 100.0, true, false},
      {"reece.k_2", QuantityKind::force_per_volume, 0.0, 1e9, 1e3, true, false},
      {"reece.k_c_prime", QuantityKind::dimensionless, 0.0, 1e4, 1.0, true, false},
      {"reece.k_phi_prime", QuantityKind::dimensionless, 0.0, 1e5, 1.0, true, false},
      {"wong_reece.c1", QuantityKind::dimensionless, 0.0, 1.0, 0.0, false, false},
      {"wong_reece.c2", QuantityKind::dimensionless, 0.0, 1.0, 0.0, false, false},
      {"wong_reece.rebound", QuantityKind::dimensionless, 0.0, 0.9, 0.0, false, false},
  };
  return kParameters;
}

namespace {

// The field of `key` in `soil`, or nullptr when the soil has none.
template <class S>
auto* field(S& soil, std::string_view key) {
  using D = std::conditional_t<std::is_const_v<S>, const double, double>;
  auto opt = [](auto& o) -> D* { return o ? &*o : nullptr; };
  if (key == "density") return static_cast<D*>(&soil.density);
  if (key == "bekker.n") return static_cast<D*>(&soil.bekker.n);
  if (key == "bekker.k_c") return static_cast<D*>(&soil.bekker.k_c);
  if (key == "bekker.k_phi") return static_cast<D*>(&soil.bekker.k_phi);
  if (key == "shear.cohesion") return static_cast<D*>(&soil.shear.cohesion);
  if (key == "shear.friction_angle") return static_cast<D*>(&soil.shear.friction_angle);
  if (key == "shear.shear_deformation_modulus") {
    return static_cast<D*>(&soil.shear.shear_deformation_modulus);
  }
  if (key.starts_with("reece.")) {
    if (!soil.reece) return static_cast<D*>(nullptr);
    auto& r = *soil.reece;
    if (key == "reece.n") return static_cast<D*>(&r.n);
    if (key == "reece.k_1") return opt(r.k_1);
    if (key == "reece.k_2") return opt(r.k_2);
    if (key == "reece.k_c_prime") return opt(r.k_c_prime);
    if (key == "reece.k_phi_prime") return opt(r.k_phi_prime);
  }
  if (key.starts_with("wong_reece.") && soil.wong_reece) {
    auto& w = *soil.wong_reece;
    if (key == "wong_reece.c1") return static_cast<D*>(&w.c1);
    if (key == "wong_reece.c2") return static_cast<D*>(&w.c2);
    if (key == "wong_reece.rebound") return static_cast<D*>(&w.rebound);
  }
  return static_cast<D*>(nullptr);
}

}  // namespace

const SoilParameter* find_soil_parameter(std::string_view key) {
  const auto& all = soil_parameters();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const SoilParameter& p) { return p.key == key; });
  return it == all.end() ? nullptr : &*it;
}

std::string soil_parameter_list() {
  std::string out;
  for (const auto& p : soil_parameters()) {
    if (!out.empty()) out += ", ";
    out += p.key;
  }
  return out;
}

std::optional<double> soil_parameter_value(const Soil& soil, std::string_view key) {
  if (key.starts_with("wong_reece.") && !soil.wong_reece) {
    Soil with = soil;
    with.wong_reece = WongReeceCoefficients{};
    return soil_parameter_value(with, key);
  }
  const double* f = field(soil, key);
  if (f == nullptr) return std::nullopt;
  return *f;
}

void set_soil_parameter(Soil& soil, std::string_view key, double value) {
  if (find_soil_parameter(key) == nullptr) {
    throw InputError("\"" + std::string(key) +
                     "\" is not a soil parameter (allowed: " + soil_parameter_list() + ")");
  }
  if (key.starts_with("wong_reece.") && !soil.wong_reece) soil.wong_reece = WongReeceCoefficients{};
  double* f = field(soil, key);
  if (f == nullptr) {
    throw InputError(std::string(key) + ": the soil \"" + soil.id + "\" has no such value");
  }
  *f = value;
}

}  // namespace terramech
