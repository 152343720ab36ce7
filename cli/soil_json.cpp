#include "soil_json.hpp"

#include <utility>

namespace terramech::cli {

json::Value soil_json(const Soil& s) {
  auto o = json::object();
  o.reserve(12);
  o.emplace_back("id", s.id);
  o.emplace_back("name", s.name);
  o.emplace_back("source", s.source);
  o.emplace_back("density", s.density);
  auto bekker = json::object();
  bekker.emplace_back("n", s.bekker.n);
  bekker.emplace_back("k_c", s.bekker.k_c);
  bekker.emplace_back("k_phi", s.bekker.k_phi);
  if (s.bekker.width) bekker.emplace_back("width", *s.bekker.width);
  o.emplace_back("bekker", std::move(bekker));
  auto shear = json::object();
  shear.emplace_back("cohesion", s.shear.cohesion);
  shear.emplace_back("friction_angle", s.shear.friction_angle);
  shear.emplace_back("shear_deformation_modulus", s.shear.shear_deformation_modulus);
  o.emplace_back("shear", std::move(shear));
  if (s.reece) {
    auto r = json::object();
    r.emplace_back("n", s.reece->n);
    if (s.reece->k_1) r.emplace_back("k_1", *s.reece->k_1);
    if (s.reece->k_2) r.emplace_back("k_2", *s.reece->k_2);
    if (s.reece->k_c_prime) r.emplace_back("k_c_prime", *s.reece->k_c_prime);
    if (s.reece->k_phi_prime) r.emplace_back("k_phi_prime", *s.reece->k_phi_prime);
    o.emplace_back("reece", std::move(r));
  }
  if (s.wong_reece) {
    auto w = json::object();
    w.emplace_back("c1", s.wong_reece->c1);
    w.emplace_back("c2", s.wong_reece->c2);
    w.emplace_back("rebound", s.wong_reece->rebound);
    o.emplace_back("wong_reece", std::move(w));
  }
  auto assumed = json::object();
  for (const auto& [k, v] : s.assumed)
    assumed.emplace_back(k, v);
  o.emplace_back("assumed", std::move(assumed));
  auto uncertainty = json::object();
  for (const auto& [k, u] : s.uncertainty) {
    auto e = json::object();
    e.emplace_back(u.standard_deviation ? "sd" : "plus_minus", u.value);
    uncertainty.emplace_back(k, std::move(e));
  }
  o.emplace_back("uncertainty", std::move(uncertainty));
  o.emplace_back("notes", s.notes);
  return json::Value(std::move(o));
}

}  // namespace terramech::cli
