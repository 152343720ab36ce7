// libFuzzer target: the soil CSV reader of `soil import`, and the soil each row makes.
#include "fuzz_support.hpp"
#include "terramech/soil/soil_database.hpp"
#include "terramech/soil/soil_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  fuzz::expect_input_error_at_most([&] {
    const auto rows = parse_csv(std::string(fuzz::text_of(data, size)), "fuzz.csv");
    if (rows.size() < 2) return;
    for (std::size_t r = 1; r < rows.size() && r < 8; ++r) {
      Assignments pairs;
      for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) {
        if (!rows[0][c].empty() && !rows[r][c].empty()) pairs.emplace_back(rows[0][c], rows[r][c]);
      }
      fuzz::expect_input_error_at_most(
          [&] { (void)parse_soil(yaml_from_assignments(pairs), "fuzz.csv"); });
    }
  });
  return 0;
}
