// The library's side of the GDAL module: finds terramech_gdal.so, loads it with dlopen on the
// first raster call (so that a program that reads no raster never loads GDAL's ~110 shared
// libraries), and forwards read_gdal_raster, encode_geotiff and encode_png_rgb to it. A module
// that is missing or cannot be loaded is an InputError naming the path and why, never a crash.
#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "terrain/gdal_module.hpp"
#include "terrain/raster_internal.hpp"
#include "terramech/error.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"
#include "terramech/terrain/raster_io.hpp"

// Set by lib/CMakeLists.txt on this file only: the module's file name, and the install
// directory of libraries, relative to the prefix and absolute.
#ifndef TERRAMECH_GDAL_MODULE_NAME
#error "TERRAMECH_GDAL_MODULE_NAME (the module's file name) must be defined"
#endif
#ifndef TERRAMECH_INSTALL_LIBDIR
#error "TERRAMECH_INSTALL_LIBDIR (the library directory under the prefix) must be defined"
#endif
#ifndef TERRAMECH_INSTALL_FULL_LIBDIR
#error "TERRAMECH_INSTALL_FULL_LIBDIR (the absolute library directory) must be defined"
#endif

namespace terramech::detail {

std::vector<std::filesystem::path> gdal_module_candidates() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TERRAMECH_GDAL_MODULE"); env != nullptr && *env != '\0') {
    return {fs::path(env)};
  }
  const fs::path name = TERRAMECH_GDAL_MODULE_NAME;
  std::vector<fs::path> out;
  const auto add = [&out](const fs::path& p) {
    for (const fs::path& q : out)
      if (q == p) return;
    out.push_back(p);
  };
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // A shared libterramech: the module in terramech/ beside it (lib/libterramech.so,
  // lib/terramech/terramech_gdal.so), in the build tree as in the install.
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&gdal_module_candidates), &info) != 0 &&
      info.dli_fname != nullptr && info.dli_fname[0] == '/') {
    const fs::path object = fs::path(info.dli_fname).lexically_normal();
    if (ec || object != exe.lexically_normal()) {
      add(object.parent_path() / "terramech" / name);
      // A module that has the library linked in (the Python package's _terramech): the GDAL
      // module beside it, where that package's build and install put it.
      add(object.parent_path() / name);
    }
  }
  if (!ec) {
    const fs::path dir = exe.parent_path();
    add(dir / name);  // beside the program
    // bin/terramech and lib/terramech/terramech_gdal.so under one prefix (the build tree mirrors
    // this: cli/terramech, tests/test_x and lib/terramech/terramech_gdal.so).
    add((dir.parent_path() / TERRAMECH_INSTALL_LIBDIR / "terramech" / name).lexically_normal());
  }
  // Any other program linked to the installed library.
  add(fs::path(TERRAMECH_INSTALL_FULL_LIBDIR) / "terramech" / name);
  return out;
}

namespace {

struct LoadedModule {
  const GdalModuleApi* api = nullptr;
  std::string error;  // why there is none
};

LoadedModule load_gdal_module() {
  namespace fs = std::filesystem;
  const std::vector<fs::path> candidates = gdal_module_candidates();
  const fs::path* found = nullptr;
  for (const fs::path& p : candidates) {
    std::error_code ec;
    if (fs::exists(p, ec)) {
      found = &p;
      break;
    }
  }
  LoadedModule out;
  if (found == nullptr) {
    std::string tried;
    for (const fs::path& p : candidates) {
      if (!tried.empty()) tried.append(", ");
      tried.append(one_line(p.string()));
    }
    out.error = "the GDAL module " + std::string(TERRAMECH_GDAL_MODULE_NAME) +
                " that reads and writes rasters was not found (looked for " + tried +
                "; set TERRAMECH_GDAL_MODULE to its path)";
    return out;
  }
  const std::string where = "the GDAL module " + one_line(found->string());
  dlerror();
  // Never closed: GDAL keeps drivers and threads for the life of the process.
  void* handle = dlopen(found->c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    out.error = where + " cannot be loaded: " + one_line(why != nullptr ? why : "no reason given");
    return out;
  }
  void* entry = dlsym(handle, kGdalModuleEntry);
  if (entry == nullptr) {
    const char* why = dlerror();
    out.error = where + " is not a terramech GDAL module: " +
                one_line(why != nullptr ? why : "no entry point");
    return out;
  }
  const GdalModuleApi* api = reinterpret_cast<GdalModuleEntry>(entry)();
  if (api == nullptr || api->abi != kGdalModuleAbi || api->raster_size != sizeof(GdalRaster) ||
      api->band_size != sizeof(BandOut) || api->read_raster == nullptr ||
      api->encode_geotiff == nullptr || api->encode_png_rgb == nullptr) {
    out.error = where + " was built for another version of terramech (interface " +
                std::to_string(api != nullptr ? api->abi : 0U) + ", this library needs " +
                std::to_string(kGdalModuleAbi) + "); rebuild and reinstall both";
    return out;
  }
  out.api = api;
  return out;
}

// The module's functions, loaded once (thread-safe); `where` starts the error.
const GdalModuleApi& gdal_api(const std::string& where) {
  static const LoadedModule module = load_gdal_module();
  if (module.api == nullptr) throw InputError(where + ": " + module.error);
  return *module.api;
}

void check_status(GdalStatus status, const std::string& error) {
  if (status == GdalStatus::ok) return;
  if (status == GdalStatus::input_error) throw InputError(error);
  throw std::runtime_error(error);
}

}  // namespace

GdalRaster read_gdal_raster(const std::filesystem::path& path) {
  check_readable_file(path);
  const GdalModuleApi& api = gdal_api(one_line(path.string()));
  GdalRaster out;
  std::string error;
  check_status(api.read_raster(path, lower_extension(path) == ".asc", out, error), error);
  return out;
}

std::string encode_geotiff(const GridGeometry& geometry, bool uint16,
                           const std::vector<BandOut>& bands, std::optional<double> nodata,
                           const std::vector<std::pair<std::string, std::string>>& metadata,
                           const std::string& where) {
  const GdalModuleApi& api = gdal_api(where);
  std::string bytes;
  std::string error;
  check_status(api.encode_geotiff(geometry, uint16, bands, nodata, metadata, where, bytes, error),
               error);
  return bytes;
}

}  // namespace terramech::detail

namespace terramech {

std::string encode_png_rgb(std::size_t width, std::size_t height,
                           const std::vector<std::uint8_t>& rgb) {
  if (width == 0 || height == 0 || width > kMaxGridCells || height > kMaxGridCells ||
      width * height > kMaxGridCells) {
    throw InputError("PNG image: the size must be 1 to " + std::to_string(kMaxGridCells) +
                     " pixels, got " + std::to_string(width) + " x " + std::to_string(height));
  }
  if (rgb.size() != width * height * 3) {
    throw InputError("PNG image: " + std::to_string(width) + " x " + std::to_string(height) +
                     " RGB pixels need " + std::to_string(width * height * 3) + " bytes, got " +
                     std::to_string(rgb.size()));
  }
  const detail::GdalModuleApi& api = detail::gdal_api("PNG image");
  std::string bytes;
  std::string error;
  detail::check_status(api.encode_png_rgb(width, height, rgb, bytes, error), error);
  return bytes;
}

}  // namespace terramech
