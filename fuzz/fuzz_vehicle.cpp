// libFuzzer target: the vehicle loader.
#include "fuzz_support.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  fuzz::expect_input_error_at_most([&] {
    const Vehicle v = parse_vehicle(fuzz::text_of(data, size), "fuzz.yaml");
    fuzz::require_finite(v.mass);
    fuzz::require_finite(v.gravity);
  });
  return 0;
}
