// libFuzzer target: the unit parser, for every kind of quantity, bare numbers SI and rejected.
#include "fuzz_support.hpp"
#include "terramech/units/quantity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  const std::string_view text = fuzz::text_of(data, size);
  for (int k = 0; k <= static_cast<int>(QuantityKind::frictional_modulus); ++k) {
    const auto kind = static_cast<QuantityKind>(k);
    for (const BareNumber bare : {BareNumber::si, BareNumber::rejected}) {
      fuzz::expect_input_error_at_most(
          [&] { fuzz::require_finite(parse_quantity(text, kind, bare, 1.1)); });
    }
  }
  return 0;
}
