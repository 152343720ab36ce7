// libFuzzer target: the study loader. The study is written to a private temporary file (the
// loader reads files); vehicles and soils named by id come from the shipped data.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "terramech/io/id.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/synthesis/study.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace {

const std::filesystem::path kSource = TERRAMECH_SOURCE_DIR;

std::filesystem::path shipped(const std::string& dir, const std::string& id) {
  if (!terramech::is_valid_id(id)) throw terramech::InputError("not an id: " + id);
  return kSource / dir / (id + ".yaml");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terramech;
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("terramech-fuzz-study-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::expect_input_error_at_most([&] {
    (void)load_study_file(
        file,
        [](const std::string& id) {
          const auto path = shipped("vehicles", id);
          return std::make_pair(load_vehicle_file(path), path);
        },
        [](const std::string& id) { return load_soil_file(shipped("soils", id)); });
  });
  return 0;
}
