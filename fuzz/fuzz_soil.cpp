// libFuzzer target: the soil loader, and the text edits the database makes of a soil file
// (flatten for export, set for `soil set`).
#include "fuzz_support.hpp"
#include "io/yaml_edit.hpp"
#include "terramech/soil/soil_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  const std::string text(fuzz::text_of(data, size));
  fuzz::expect_input_error_at_most([&] {
    const Soil s = parse_soil(text, "fuzz.yaml");
    fuzz::require_finite(s.density);
    fuzz::require_finite(s.bekker.k_c);
    fuzz::require_finite(s.bekker.k_phi);
    fuzz::require_finite(s.shear.cohesion);
  });
  fuzz::expect_input_error_at_most([&] { (void)detail::flatten_yaml(text, "fuzz.yaml"); });
  fuzz::expect_input_error_at_most(
      [&] { (void)detail::set_yaml_value(text, "shear.friction_angle", "29 deg", "fuzz.yaml"); });
  return 0;
}
