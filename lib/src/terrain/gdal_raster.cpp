// The GDAL module (terramech_gdal.so), the only code that uses GDAL: quietly and in memory,
// reading band 1 of a raster, encoding GeoTIFF and PNG bytes in /vsimem/. GDAL's errors are
// captured (never printed) and become InputError messages, returned to the library through
// GdalModuleApi (gdal_module.hpp); the library loads the module on first use (gdal_loader.cpp).
#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "terrain/gdal_module.hpp"
#include "terrain/raster_internal.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace {

// GDALAllRegister once, with the settings terramech relies on: no .aux.xml sidecars (PAM), no
// Python in VRTs, and no printing from threads that have no handler of ours.
void gdal_init() {
  static std::once_flag once;
  std::call_once(once, [] {
    CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
    CPLSetConfigOption("GDAL_VRT_ENABLE_PYTHON", "NO");
    CPLSetErrorHandler(CPLQuietErrorHandler);
    GDALAllRegister();
  });
}

// Captures GDAL's errors on this thread for its lifetime (CPLPushErrorHandlerEx is per thread).
class GdalErrors {
 public:
  GdalErrors() {
    CPLErrorReset();
    CPLPushErrorHandlerEx(&GdalErrors::handle, this);
  }
  ~GdalErrors() { CPLPopErrorHandler(); }
  GdalErrors(const GdalErrors&) = delete;
  GdalErrors& operator=(const GdalErrors&) = delete;

  [[nodiscard]] bool failed() const { return failed_; }
  // GDAL's last error message, on one line.
  [[nodiscard]] std::string message() const {
    if (last_.empty()) return "GDAL gave no reason";
    std::string text = last_;
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    if (text.size() > 300) text = text.substr(0, 300) + "...";
    return one_line(text);
  }

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum /*number*/, const char* text) {
    auto* self = static_cast<GdalErrors*>(CPLGetErrorHandlerUserData());
    if (self == nullptr || level == CE_None || level == CE_Debug) return;
    if (level == CE_Warning && self->failed_) return;  // keep the failure's message
    self->last_ = text != nullptr ? text : "";
    if (level == CE_Failure || level == CE_Fatal) self->failed_ = true;
  }
  std::string last_;
  bool failed_ = false;
};

struct DatasetCloser {
  void operator()(void* dataset) const { GDALClose(static_cast<GDALDatasetH>(dataset)); }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

// A directory of /vsimem/ of its own, removed with everything in it at scope exit.
class MemDir {
 public:
  MemDir() {
    static std::atomic<unsigned long> counter{0};
    path_ = "/vsimem/terramech-" + std::to_string(counter.fetch_add(1));
  }
  ~MemDir() { VSIRmdirRecursive(path_.c_str()); }
  MemDir(const MemDir&) = delete;
  MemDir& operator=(const MemDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// The bytes of a /vsimem/ file.
std::string mem_file_bytes(const std::string& name) {
  vsi_l_offset length = 0;
  const GByte* data = VSIGetMemFileBuffer(name.c_str(), &length, FALSE);
  if (data == nullptr) return {};
  return {reinterpret_cast<const char*>(data), static_cast<std::size_t>(length)};
}

int as_int(std::size_t n) {
  return static_cast<int>(n);
}  // n <= kMaxGridCells

// The GDAL drivers a raster is read with (docs/safety.md, "Inputs"): formats that hold their
// data in the file named or, for the planetary labels, in files beside it. WMS, WCS, HTTP, VRT
// and the like, which can reach the network or write caches, are never tried.
const char* const kReadDrivers[] = {"GTiff", "AAIGrid", "PDS", "PDS4", "ISIS3", nullptr};
const char* const kReadFormats =
    "GeoTIFF, ESRI ASCII grid, PGM with its sidecar, or a PDS3, PDS4 or ISIS3 label";

// GDAL configuration options set on this thread for its lifetime (the values before are put
// back): the read path's network and caches off, without changing other users of GDAL in the
// process (the Python package's host program).
class ThreadConfig {
 public:
  ThreadConfig() {
    // /vsicurl/ and the cloud file systems refuse every name (none ends with this), so a
    // label that names a URL is not fetched; HTTP requests of any driver give up at once.
    set("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".terramech-no-network");
    set("GDAL_HTTP_TIMEOUT", "1");
    set("GDAL_HTTP_CONNECTTIMEOUT", "1");
    set("GDAL_HTTP_MAX_RETRY", "0");
    set("GDAL_PAM_ENABLED", "NO");
    set("GDAL_VRT_ENABLE_PYTHON", "NO");
    // An ESRI ASCII grid in Float64 whatever the environment says (the plain reader's type).
    set("AAIGRID_DATATYPE", "Float64");
  }
  ~ThreadConfig() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
      CPLSetThreadLocalConfigOption(it->first.c_str(), it->second ? it->second->c_str() : nullptr);
    }
  }
  ThreadConfig(const ThreadConfig&) = delete;
  ThreadConfig& operator=(const ThreadConfig&) = delete;

 private:
  void set(const char* key, const char* value) {
    const char* old = CPLGetThreadLocalConfigOption(key, nullptr);
    saved_.emplace_back(key, old != nullptr ? std::optional<std::string>(old) : std::nullopt);
    CPLSetThreadLocalConfigOption(key, value);
  }
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// Throws unless the ESRI ASCII grid `path` holds enough bytes for the cells its header claims
// (each value is at least one digit and a separator), before anything is allocated for them.
void check_ascii_size(const std::filesystem::path& path, const std::string& where,
                      std::size_t columns, std::size_t rows) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::uintmax_t cells = static_cast<std::uintmax_t>(columns) * rows;
  const std::uintmax_t needed = 2 * cells - 1;
  if (!ec && bytes < needed) {
    throw InputError(where + ": the ESRI ASCII header claims " + std::to_string(columns) + " x " +
                     std::to_string(rows) + " cells (ncols x nrows), which need at least " +
                     std::to_string(needed) + " bytes of values; the file has " +
                     std::to_string(bytes) + " bytes in all: truncated, or a wrong ncols or nrows");
  }
}

// The most bytes GDAL may allocate for one block (a tile or strip, and for a pixel-interleaved
// file all its bands) of a raster read: a whole raster of kMaxGridCells Float64 cells in one
// strip, 512 MiB. A file of a few hundred bytes can claim tiles of gigabytes, which GDAL
// allocates before it finds the data missing.
constexpr std::uint64_t kMaxBlockBytes = std::uint64_t{8} * kMaxGridCells;

// Throws unless the blocks GDAL reads band 1 of `ds` in fit kMaxBlockBytes.
void check_block_size(GDALDatasetH ds, GDALRasterBandH band, const std::string& where) {
  int bx = 0;
  int by = 0;
  GDALGetBlockSize(band, &bx, &by);
  const char* interleave = GDALGetMetadataItem(ds, "INTERLEAVE", "IMAGE_STRUCTURE");
  const bool pixel = interleave != nullptr && std::string_view(interleave) == "PIXEL";
  const std::uint64_t bands = pixel ? static_cast<std::uint64_t>(GDALGetRasterCount(ds)) : 1;
  const std::uint64_t bytes =
      static_cast<std::uint64_t>(std::max(bx, 0)) * static_cast<std::uint64_t>(std::max(by, 0)) *
      static_cast<std::uint64_t>(GDALGetDataTypeSizeBytes(GDALGetRasterDataType(band))) * bands;
  if (bx <= 0 || by <= 0 || bytes > kMaxBlockBytes) {
    throw InputError(where + ": the raster is stored in blocks (tiles or strips) of " +
                     std::to_string(bx) + " x " + std::to_string(by) + " cells" +
                     (bands > 1 ? " of " + std::to_string(bands) + " bands" : std::string()) +
                     ", " + std::to_string(bytes) + " bytes each; at most " +
                     std::to_string(kMaxBlockBytes) +
                     " bytes are read at a time: rewrite it (gdal_translate -co TILED=YES)");
  }
}

// read_gdal_raster of a file the library has checked is readable.
GdalRaster read_raster(const std::filesystem::path& given, bool asc) {
  const std::string where = one_line(given.string());
  const std::string name = given.string();
  if (name.rfind("/vsi", 0) == 0 || name.find("://") != std::string::npos) {
    throw InputError(where +
                     ": a GDAL virtual file system or URL is not read; give the path of "
                     "a local file");
  }
  // Absolute, so that a file a label names is looked for beside the label, never taken as a
  // GDAL special name ("/vsicurl/...", "MEM:::...") of its own.
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::absolute(given, ec);
  if (ec) throw InputError(where + ": cannot make the path absolute: " + ec.message());
  gdal_init();
  const ThreadConfig config;
  GdalErrors errors;
  const char* const asc_drivers[] = {"AAIGrid", nullptr};
  const char* const asc_options[] = {"DATATYPE=Float64", nullptr};
  const Dataset dataset(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                 asc ? asc_drivers : kReadDrivers, asc ? asc_options : nullptr, nullptr));
  if (!dataset) {
    throw InputError(where + ": not a raster terramech reads" +
                     (asc ? std::string(" (as an ESRI ASCII grid)")
                          : " (the formats read are " + std::string(kReadFormats) + ")") +
                     ": " + errors.message());
  }
  GDALDatasetH ds = dataset.get();
  const std::string driver = GDALGetDriverShortName(GDALGetDatasetDriver(ds));
  if (GDALGetRasterCount(ds) < 1) throw InputError(where + ": the raster has no band");
  GdalRaster out;
  GridGeometry& g = out.geometry;
  const int columns = GDALGetRasterXSize(ds);
  const int rows = GDALGetRasterYSize(ds);
  if (columns <= 0 || rows <= 0) {
    throw InputError(where + ": the raster is empty (" + std::to_string(columns) + " x " +
                     std::to_string(rows) + " cells)");
  }
  g.columns = static_cast<std::size_t>(columns);
  g.rows = static_cast<std::size_t>(rows);
  if (g.cells() > kMaxGridCells) {
    throw InputError(where + ": " + std::to_string(g.columns) + " x " + std::to_string(g.rows) +
                     " cells, more than the " + std::to_string(kMaxGridCells) +
                     " a raster may have; cut it (gdal_translate -srcwin) or coarsen it");
  }

  double gt[6] = {0, 1, 0, 0, 0, 1};
  bool flip = false;
  if (GDALGetGeoTransform(ds, gt) == CE_None) {
    if (!std::all_of(std::begin(gt), std::end(gt), [](double v) { return std::isfinite(v); })) {
      throw InputError(where + ": the geotransform is not finite");
    }
    if (gt[2] != 0.0 || gt[4] != 0.0) {
      throw InputError(where + ": the raster is rotated or sheared (geotransform terms " +
                       round_trip_number(gt[2]) + ", " + round_trip_number(gt[4]) +
                       "); only north-up rasters are read: warp it (gdalwarp)");
    }
    if (gt[1] <= 0.0 || gt[5] == 0.0) {
      throw InputError(where + ": the cell size must be positive, got " + round_trip_number(gt[1]) +
                       " by " + round_trip_number(std::fabs(gt[5])));
    }
    g.cell_x = gt[1];
    g.cell_y = std::fabs(gt[5]);
    g.x_min = gt[0];
    flip = gt[5] > 0.0;  // south-up: row 0 is the southern row
    g.y_max = flip ? gt[3] + static_cast<double>(rows) * gt[5] : gt[3];
  } else {
    // No georeferencing: 1 m cells, the lower-left corner at (0, 0).
    g.cell_x = 1.0;
    g.cell_y = 1.0;
    g.x_min = 0.0;
    g.y_max = static_cast<double>(rows);
  }
  if (OGRSpatialReferenceH srs = GDALGetSpatialRef(ds); srs != nullptr) {
    if (OSRIsGeographic(srs) != 0) {
      throw InputError(where +
                       ": the coordinates are in degrees (a geographic CRS); reproject it to a "
                       "projected CRS in metres (gdalwarp -t_srs)");
    }
    if (OSRIsProjected(srs) != 0) {
      char* unit_name = nullptr;
      const double to_metres = OSRGetLinearUnits(srs, &unit_name);
      if (std::fabs(to_metres - 1.0) > 1e-12) {
        throw InputError(where + ": the CRS's unit is " +
                         one_line(unit_name != nullptr ? unit_name : "?") + " (" +
                         round_trip_number(to_metres) +
                         " m), not metres; reproject it (gdalwarp -t_srs)");
      }
    }
    char* wkt = nullptr;
    if (OSRExportToWkt(srs, &wkt) == OGRERR_NONE && wkt != nullptr) g.crs.wkt = wkt;
    CPLFree(wkt);
    if (const char* crs_name = OSRGetName(srs); crs_name != nullptr)
      g.crs.name = one_line(crs_name);
    const char* authority = OSRGetAuthorityName(srs, nullptr);
    const char* code = OSRGetAuthorityCode(srs, nullptr);
    if (authority != nullptr && code != nullptr) {
      g.crs.code = one_line(std::string(authority) + ":" + code);
    }
  }

  if (driver == "AAIGrid") check_ascii_size(path, where, g.columns, g.rows);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  check_block_size(ds, band, where);
  out.values.resize(g.cells());
  if (GDALRasterIO(band, GF_Read, 0, 0, columns, rows, out.values.data(), columns, rows,
                   GDT_Float64, 0, 0) != CE_None ||
      errors.failed()) {
    throw InputError(where + ": cannot read band 1: " + errors.message());
  }
  if (flip) {
    for (std::size_t r = 0; r < g.rows / 2; ++r) {
      std::swap_ranges(out.values.begin() + static_cast<long>(r * g.columns),
                       out.values.begin() + static_cast<long>((r + 1) * g.columns),
                       out.values.begin() + static_cast<long>((g.rows - 1 - r) * g.columns));
    }
  }
  int has = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has);
  if (has != 0) out.nodata = nodata;
  has = 0;
  const double scale = GDALGetRasterScale(band, &has);
  if (has != 0) out.scale = scale;
  has = 0;
  const double offset = GDALGetRasterOffset(band, &has);
  if (has != 0) out.offset = offset;
  if (const char* unit = GDALGetRasterUnitType(band); unit != nullptr) out.unit = unit;
  if (const char* text = GDALGetDescription(band); text != nullptr) out.description = text;
  if (const char* soils = GDALGetMetadataItem(ds, "TERRAMECH_SOILS", nullptr); soils != nullptr) {
    out.soils = soils;
  }
  return out;
}

std::string geotiff(const GridGeometry& geometry, bool uint16, const std::vector<BandOut>& bands,
                    std::optional<double> nodata,
                    const std::vector<std::pair<std::string, std::string>>& metadata,
                    const std::string& where) {
  gdal_init();
  GdalErrors errors;
  const MemDir dir;
  const std::string name = dir.file("raster.tif");
  const char* const options[] = {"COMPRESS=DEFLATE", uint16 ? "PREDICTOR=2" : "PREDICTOR=3",
                                 nullptr};
  const int columns = as_int(geometry.columns);
  const int rows = as_int(geometry.rows);
  {
    const Dataset dataset(GDALCreate(GDALGetDriverByName("GTiff"), name.c_str(), columns, rows,
                                     as_int(bands.size()), uint16 ? GDT_UInt16 : GDT_Float32,
                                     const_cast<char**>(options)));
    if (!dataset) throw InputError(where + ": cannot encode the GeoTIFF: " + errors.message());
    GDALDatasetH ds = dataset.get();
    double gt[6] = {geometry.x_min, geometry.cell_x, 0.0, geometry.y_max, 0.0, -geometry.cell_y};
    GDALSetGeoTransform(ds, gt);
    if (!geometry.crs.wkt.empty() && GDALSetProjection(ds, geometry.crs.wkt.c_str()) != CE_None) {
      throw InputError(where + ": cannot encode the GeoTIFF's CRS: " + errors.message());
    }
    for (const auto& [key, value] : metadata)
      GDALSetMetadataItem(ds, key.c_str(), value.c_str(), nullptr);
    for (std::size_t i = 0; i < bands.size(); ++i) {
      GDALRasterBandH band = GDALGetRasterBand(ds, as_int(i + 1));
      GDALSetDescription(band, bands[i].description.c_str());
      if (!bands[i].unit.empty()) GDALSetRasterUnitType(band, bands[i].unit.c_str());
      if (nodata) GDALSetRasterNoDataValue(band, *nodata);
      // GF_Write only reads the buffer.
      auto* data = const_cast<double*>(bands[i].values->data());
      if (GDALRasterIO(band, GF_Write, 0, 0, columns, rows, data, columns, rows, GDT_Float64, 0,
                       0) != CE_None) {
        throw InputError(where + ": cannot encode the GeoTIFF: " + errors.message());
      }
    }
  }  // closed: flushed into /vsimem/
  if (errors.failed()) throw InputError(where + ": cannot encode the GeoTIFF: " + errors.message());
  std::string bytes = mem_file_bytes(name);
  if (bytes.empty()) throw InputError(where + ": cannot encode the GeoTIFF: no bytes written");
  return bytes;
}

// encode_png_rgb of a size and pixels the library has checked.
std::string png_rgb(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb) {
  gdal_init();
  GdalErrors errors;
  const MemDir dir;
  const std::string name = dir.file("image.png");
  const int w = as_int(width);
  const int h = as_int(height);
  const Dataset image(GDALCreate(GDALGetDriverByName("MEM"), "", w, h, 3, GDT_Byte, nullptr));
  if (!image) throw InputError("PNG image: cannot encode: " + errors.message());
  auto* data = const_cast<std::uint8_t*>(rgb.data());  // GF_Write only reads the buffer
  if (GDALDatasetRasterIO(image.get(), GF_Write, 0, 0, w, h, data, w, h, GDT_Byte, 3, nullptr, 3,
                          3 * w, 1) != CE_None) {
    throw InputError("PNG image: cannot encode: " + errors.message());
  }
  {
    const Dataset png(GDALCreateCopy(GDALGetDriverByName("PNG"), name.c_str(), image.get(), FALSE,
                                     nullptr, nullptr, nullptr));
    if (!png) throw InputError("PNG image: cannot encode: " + errors.message());
  }
  if (errors.failed()) throw InputError("PNG image: cannot encode: " + errors.message());
  std::string bytes = mem_file_bytes(name);
  if (bytes.empty()) throw InputError("PNG image: cannot encode: no bytes written");
  return bytes;
}

// Runs `body`, turning its exceptions into a status and a message: none crosses the module's
// boundary.
template <typename Body>
GdalStatus guarded_gdal(std::string& error, Body&& body) {
  try {
    body();
    return GdalStatus::ok;
  } catch (const InputError& e) {
    error = e.what();
    return GdalStatus::input_error;
  } catch (const std::exception& e) {
    error = e.what();
    return GdalStatus::failure;
  } catch (...) {
    error = "an unknown exception in the GDAL module";
    return GdalStatus::failure;
  }
}

const GdalModuleApi kApi{
    kGdalModuleAbi,
    sizeof(GdalRaster),
    sizeof(BandOut),
    [](const std::filesystem::path& path, bool asc, GdalRaster& out, std::string& error) {
      return guarded_gdal(error, [&] { out = read_raster(path, asc); });
    },
    [](const GridGeometry& geometry, bool uint16, const std::vector<BandOut>& bands,
       std::optional<double> nodata,
       const std::vector<std::pair<std::string, std::string>>& metadata, const std::string& where,
       std::string& bytes, std::string& error) {
      return guarded_gdal(
          error, [&] { bytes = geotiff(geometry, uint16, bands, nodata, metadata, where); });
    },
    [](std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb,
       std::string& bytes, std::string& error) {
      return guarded_gdal(error, [&] { bytes = png_rgb(width, height, rgb); });
    },
};

}  // namespace
}  // namespace terramech::detail

/// The module's entry point (kGdalModuleEntry): its functions, for the library's loader.
extern "C" __attribute__((visibility("default"))) const terramech::detail::GdalModuleApi*
terramech_gdal_module_api() {
  return &terramech::detail::kApi;
}
