// libFuzzer target: the waypoint list of `drive --waypoints` (read_waypoints_csv). Every point
// read must be finite, and a list that loads has at least one.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "terramech/terrain/feature_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  const auto path = std::filesystem::temp_directory_path() /
                    ("terramech-fuzz-" + std::to_string(getpid()) + "-waypoints.csv");
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  fuzz::expect_input_error_at_most([&] {
    const auto points = read_waypoints_csv(path);
    if (points.empty()) std::abort();
    for (const auto& p : points) {
      fuzz::require_finite(p[0]);
      fuzz::require_finite(p[1]);
    }
  });
  std::filesystem::remove(path);
  return 0;
}
