// libFuzzer target: the specs options give as text, the first byte choosing which: `synth
// --sweep FIELD=FROM:TO:COUNT` (parse_sweep_axis), `fit --fix KEY=VALUE` (parse_assignments, the
// values set in a shipped soil's text as `soil set` sets them, the soil read back), and `fit
// --error QUANTITY=VALUE` and `report --factor KEY=VALUE` (parse_assignments and the unit
// parser, as the command line reads their values). The rest is the option's words, one a line.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "terramech/soil/soil_database.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/synthesis/study.hpp"
#include "terramech/synthesis/sweep.hpp"
#include "terramech/units/quantity.hpp"
#include "terramech/validation/fit.hpp"

namespace {

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    words.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return words;
}

std::string shipped_soil_text() {
  std::ifstream in(std::filesystem::path(TERRAMECH_SOURCE_DIR) / "soils" / "dry-sand-lll.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void sweep(std::string_view spec) {
  using namespace terramech;
  const SweepAxis a = parse_sweep_axis(std::string(spec));
  // What the parser promises: a design field, finite bounds within its range, 1 to 1e8 values,
  // whole numbers of wheels.
  const StudyRange range = variable_range(a.field);
  fuzz::require_finite(a.from);
  fuzz::require_finite(a.to);
  if (!(a.from <= a.to) || !range.contains(a.from) || !range.contains(a.to)) std::abort();
  if (a.count < 1 || a.count > 100'000'000) std::abort();
  if (a.field == "wheels.count" && (a.from != std::floor(a.from) || a.to != std::floor(a.to))) {
    std::abort();
  }
}

void fix(std::string_view words) {
  using namespace terramech;
  static const std::string soil = shipped_soil_text();
  const Assignments fixes = parse_assignments(lines_of(words));
  const std::string text = with_assignments(soil, fixes, "dry-sand-lll.yaml");
  const Soil s = parse_soil(text, "dry-sand-lll.yaml", "dry-sand-lll");
  fuzz::require_finite(s.density);
  fuzz::require_finite(s.bekker.n);
  fuzz::require_finite(s.bekker.k_c);
  fuzz::require_finite(s.bekker.k_phi);
  fuzz::require_finite(s.shear.cohesion);
  fuzz::require_finite(s.shear.friction_angle);
  fuzz::require_finite(s.shear.shear_deformation_modulus);
}

void error(std::string_view words) {
  using namespace terramech;
  constexpr std::array<QuantityKind, 3> kKinds = {QuantityKind::force, QuantityKind::torque,
                                                  QuantityKind::length};
  for (const auto& [name, value] : parse_assignments(lines_of(words))) {
    const auto q = std::find(kFitQuantities.begin(), kFitQuantities.end(), name);
    if (q == kFitQuantities.end()) continue;  // the command line's "unknown quantity"
    const auto k = static_cast<std::size_t>(q - kFitQuantities.begin());
    fuzz::require_finite(parse_quantity(value, kKinds[k], BareNumber::si));
  }
}

void factor(std::string_view words) {
  using namespace terramech;
  for (const auto& [key, value] : parse_assignments(lines_of(words))) {
    (void)key;
    fuzz::require_finite(parse_quantity(value, QuantityKind::dimensionless, BareNumber::si));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest = terramech::fuzz::text_of(data + 1, size - 1);
  terramech::fuzz::expect_input_error_at_most([&] {
    switch (data[0] % 4) {
      case 0:
        sweep(rest);
        break;
      case 1:
        fix(rest);
        break;
      case 2:
        error(rest);
        break;
      default:
        factor(rest);
        break;
    }
  });
  return 0;
}
