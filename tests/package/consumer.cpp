#include <terramech/io/json.hpp>
#include <terramech/terramech.hpp>

int main() {
  const double z = terramech::parse_quantity("81.3 cm", terramech::QuantityKind::length,
                                             terramech::BareNumber::rejected);
  // The installed JSON header brings nlohmann/json along (find_dependency in the package).
  const std::string text = terramech::json::dump(terramech::json::Value(z));
  return z == 0.813 && text == "0.813\n" ? 0 : 1;
}
