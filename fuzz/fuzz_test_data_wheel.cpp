// libFuzzer target: the test-data wheel model (`--model test-data:FILE`): a wheel-test CSV
// built into the measured wheel, evaluated at a few loads, slips and passes, and a shipped rover
// given that wheel evaluated on it. Every figure given must be finite.
#include <array>
#include <filesystem>
#include <memory>

#include "fuzz_support.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  static const std::filesystem::path kSource = TERRAMECH_SOURCE_DIR;
  static const Soil soil = load_soil_file(kSource / "soils" / "ding2011-simulant.yaml");
  static const Vehicle rover = load_vehicle_file(kSource / "vehicles" / "curiosity.yaml");
  fuzz::expect_input_error_at_most([&] {
    WheelTests tests = parse_wheel_tests(fuzz::text_of(data, size), "fuzz.csv");
    auto wheel = std::make_shared<const TestDataWheel>(make_test_data_wheel(tests));
    for (const double v : {wheel->diameter, wheel->width, wheel->grouser_height, wheel->gravity,
                           wheel->min_load, wheel->max_load})
      fuzz::require_finite(v);
    const double mid = 0.5 * (wheel->min_load + wheel->max_load);
    for (const double load :
         {wheel->min_load, mid, wheel->max_load, 0.5 * wheel->min_load, 2.0 * wheel->max_load}) {
      for (const int pass : {1, 2, 5}) {
        const std::array<double, 2> range = test_data_slip_range(*wheel, load, pass);
        for (const double slip :
             {range[0], range[1], 0.5 * (range[0] + range[1]), -0.5, 0.0, 0.2, 1.0}) {
          const TestDataPoint p = evaluate_test_data_wheel(*wheel, load, slip, pass);
          fuzz::require_finite(p.drawbar_pull);
          fuzz::require_finite(p.torque);
          fuzz::require_finite(p.sinkage);
          fuzz::require_finite(p.resistance);
        }
      }
    }
    // The vehicle path: the rover on the tested wheels, as `report --model test-data:FILE`.
    Vehicle v = rover;
    v.wheels->diameter = wheel->diameter;
    v.wheels->width = wheel->width;
    v.wheels->grousers.count = wheel->grouser_count;
    v.wheels->grousers.height = wheel->grouser_height;
    check_test_data_geometry(*wheel, *v.wheels, v.id);
    PerformanceOptions o;
    o.model = WheelModel::test_data;
    o.test_data = wheel;
    const VehiclePerformance r = evaluate_vehicle(v, soil, o);
    fuzz::require_finite(r.totals.drawbar_pull);
    fuzz::require_finite(r.totals.max_drawbar_pull);
    fuzz::require_finite(r.operating_point.slip);
    if (r.operating_point.torque_per_driven_wheel)
      fuzz::require_finite(*r.operating_point.torque_per_driven_wheel);
  });
  return 0;
}
