#pragma once
// The interface between the library and its GDAL module (terramech_gdal.so, built from
// gdal_raster.cpp with message.cpp and format.cpp). GDAL pulls in about 110 shared libraries,
// so the library does not link it: gdal_loader.cpp loads the module with dlopen on the first
// raster call (docs/terrain.md, "The GDAL module").
//
// The module is built by the same compiler from the same sources as the library, so the calls
// pass C++ types; kGdalModuleAbi and the sizes of the structures check that the two agree. No
// exception crosses the boundary: each call returns a status and, on failure, the message.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "terrain/raster_internal.hpp"

namespace terramech::detail {

/// Changes whenever a signature below or the layout of GdalRaster or BandOut changes (2: the
/// geometry's CRS; 3: the band's description).
inline constexpr std::uint32_t kGdalModuleAbi = 3;

/// The name of the module's one exported function, which returns its GdalModuleApi.
inline constexpr const char* kGdalModuleEntry = "terramech_gdal_module_api";

/// How a module call ended.
enum class GdalStatus : int {
  ok = 0,
  input_error = 1,  ///< bad input: the library throws InputError with the message
  failure = 2,      ///< anything else (out of memory, ...): the library throws runtime_error
};

/// The functions of the module, in the order of raster_internal.hpp.
struct GdalModuleApi {
  std::uint32_t abi = 0;          ///< kGdalModuleAbi of the module
  std::uint32_t raster_size = 0;  ///< sizeof(GdalRaster) in the module [bytes]
  std::uint32_t band_size = 0;    ///< sizeof(BandOut) in the module [bytes]
  /// read_gdal_raster of a file the library has checked is readable; `asc` reads it as an
  /// ESRI ASCII grid in Float64.
  GdalStatus (*read_raster)(const std::filesystem::path& path, bool asc, GdalRaster& out,
                            std::string& error) = nullptr;
  /// encode_geotiff, the bytes in `bytes`.
  GdalStatus (*encode_geotiff)(const GridGeometry& geometry, bool uint16,
                               const std::vector<BandOut>& bands, std::optional<double> nodata,
                               const std::vector<std::pair<std::string, std::string>>& metadata,
                               const std::string& where, std::string& bytes,
                               std::string& error) = nullptr;
  /// encode_png_rgb of a size and pixels the library has checked, the bytes in `bytes`.
  GdalStatus (*encode_png_rgb)(std::size_t width, std::size_t height,
                               const std::vector<std::uint8_t>& rgb, std::string& bytes,
                               std::string& error) = nullptr;
};

/// The type of the entry function kGdalModuleEntry.
using GdalModuleEntry = const GdalModuleApi* (*)();

}  // namespace terramech::detail
