// libFuzzer target: the wheel test-data CSV of `terramech compare`, and both wheel models on
// the first points it gives.
#include <filesystem>

#include "fuzz_support.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/validation/compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  static const Soil soil = load_soil_file(std::filesystem::path(TERRAMECH_SOURCE_DIR) / "soils" /
                                          "ding2011-simulant.yaml");
  fuzz::expect_input_error_at_most([&] {
    WheelTests tests = parse_wheel_tests(fuzz::text_of(data, size), "fuzz.csv");
    if (tests.points.size() > 4) tests.points.resize(4);
    for (const auto& c : compare_models(soil, tests, {WheelModel::wong_reece, WheelModel::bekker},
                                        BulldozingOnset::onset)) {
      for (const auto& p : c.predictions) {
        if (p.immobilised) continue;
        fuzz::require_finite(p.drawbar_pull);
        fuzz::require_finite(p.torque);
        fuzz::require_finite(p.sinkage);
      }
      fuzz::require_finite(c.drawbar_pull.rmse);
    }
  });
  return 0;
}
