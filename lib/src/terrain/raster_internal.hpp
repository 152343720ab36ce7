#pragma once
// The pieces of raster_io: GDAL in memory (through the module, gdal_module.hpp), PGM bytes,
// ESRI ASCII text, the YAML sidecars. Internal to the library (the PGM decoders are fuzzed from
// fuzz/).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "terramech/terrain/grid.hpp"

namespace terramech::detail {

// --- shared (raster_io.cpp) ---

/// The shortest decimal text that reads back as exactly `v` (std::to_chars); `v` finite.
[[nodiscard]] std::string shortest(double v);

/// Throws unless `path` is a regular file (or a link to one) that can be opened for reading;
/// the message names the file and why.
void check_readable_file(const std::filesystem::path& path);

/// The bytes of a regular file of at most `max_bytes` (binary: no text checks).
[[nodiscard]] std::string read_binary_file(const std::filesystem::path& path,
                                           std::size_t max_bytes);

/// Throws unless `geometry` has 1 to kMaxGridCells cells, finite positive cell sizes and a
/// finite origin. `where` starts the message (`-o: "site.tif"` or a file name).
void check_geometry(const GridGeometry& geometry, const std::string& where);

/// What a sidecar records of the raster it was written with: the raster's size [bytes] and
/// the 64-bit FNV-1a hash of its bytes. A reader refuses a pair whose raster differs (one of
/// the two replaced without the other: an interrupted write).
struct RasterIdentity {
  std::uint64_t bytes = 0;
  std::uint64_t fnv1a = 0;
};

/// The identity of raster bytes.
[[nodiscard]] RasterIdentity raster_identity(std::string_view bytes);

/// The identity of the file `path`, read in pieces (an ESRI ASCII grid may be large).
/// @throws InputError naming the file when it cannot be read
[[nodiscard]] RasterIdentity file_identity(const std::filesystem::path& path);

// --- GDAL (gdal_loader.cpp, which forwards to the module gdal_raster.cpp) ---

/// Band 1 of a raster read through GDAL, as stored (no scale or offset applied), north-up.
struct GdalRaster {
  GridGeometry geometry;
  std::vector<double> values;  ///< row-major
  std::optional<double> nodata;
  double scale = 1.0;
  double offset = 0.0;
  std::string unit;                  ///< band unit type ("m", "" when unset)
  std::string description;           ///< band 1's description ("height", "verdict", "")
  std::optional<std::string> soils;  ///< the metadata item TERRAMECH_SOILS, when present
};

/// Reads band 1 of `path` through GDAL (a `.asc` as an ESRI ASCII grid in Float64).
/// @throws InputError naming the file (missing, not a raster, VRT, rotated, in degrees, empty,
///   too large, unreadable band) with GDAL's last error as one line, or the GDAL module (missing
///   or not loadable, with the paths tried or dlerror's reason)
[[nodiscard]] GdalRaster read_gdal_raster(const std::filesystem::path& path);

/// Where the GDAL module (terramech_gdal.so) is looked for, in order: only
/// `$TERRAMECH_GDAL_MODULE` when set; else `terramech/` beside a shared libterramech (or beside
/// the module that links the library in, and that module's own directory: the Python package),
/// beside the program, `../LIBDIR/terramech/` from the program's directory (the install layout,
/// which the build tree mirrors), and the configured install `LIBDIR/terramech/`. The first that
/// exists is loaded.
[[nodiscard]] std::vector<std::filesystem::path> gdal_module_candidates();

/// One band to encode: values row-major, converted by GDAL to the band type.
struct BandOut {
  std::string description;
  const std::vector<double>* values = nullptr;
  std::string unit;  ///< band unit type, "" for none
};

/// The bytes of a DEFLATE-compressed GeoTIFF of `bands` (UInt16 when `uint16`, else Float32),
/// with the geotransform and the CRS (when it has one) of `geometry` [m], `nodata` on every band
/// and dataset metadata items `metadata`. `where` starts error messages.
/// @throws InputError when GDAL cannot encode it or the GDAL module cannot be loaded
[[nodiscard]] std::string encode_geotiff(
    const GridGeometry& geometry, bool uint16, const std::vector<BandOut>& bands,
    std::optional<double> nodata, const std::vector<std::pair<std::string, std::string>>& metadata,
    const std::string& where);

// --- PGM (pgm.cpp) ---

/// A decoded binary PGM (P5): 8- or 16-bit samples, at most kMaxGridCells.
struct PgmImage {
  std::size_t columns = 0;
  std::size_t rows = 0;
  unsigned maxval = 0;
  std::vector<std::uint16_t> values;  ///< row-major
};

/// The bytes of a P5 PGM, 16-bit big-endian, maxval 65535.
[[nodiscard]] std::string encode_pgm(std::size_t columns, std::size_t rows,
                                     const std::vector<std::uint16_t>& values);
/// Decodes a P5 PGM; `origin` names it in errors.
[[nodiscard]] PgmImage decode_pgm(std::string_view bytes, const std::string& origin);

/// The DEM sidecar of a PGM (format terramech-pgm-dem): height = offset + value * step [m],
/// and the identity of the PGM `raster` it goes with (raster_bytes, raster_fnv1a).
[[nodiscard]] std::string dem_sidecar_text(const GridGeometry& geometry, double height_offset,
                                           double height_step, const RasterIdentity& raster);
/// A soil-map sidecar (format terramech-soil-map): the id table, the geometry when given (PGM;
/// an ESRI ASCII grid has its own) and the identity of the `raster` it goes with.
[[nodiscard]] std::string soil_sidecar_text(const GridGeometry* geometry,
                                            const std::vector<std::string>& soils,
                                            const RasterIdentity& raster);

/// A DEM from the bytes of a PGM and the text of its sidecar. A sidecar that records a raster
/// identity (raster_bytes, raster_fnv1a) must match the PGM's bytes; one that records none (a
/// sidecar written by hand) is taken as it is.
[[nodiscard]] HeightGrid decode_pgm_dem(std::string_view pgm, const std::string& pgm_origin,
                                        std::string_view sidecar,
                                        const std::string& sidecar_origin);
/// A soil map from the bytes of a PGM and the text of its sidecar.
[[nodiscard]] SoilMap decode_pgm_soil_map(std::string_view pgm, const std::string& pgm_origin,
                                          std::string_view sidecar,
                                          const std::string& sidecar_origin);
/// The id table of a soil-map sidecar without geometry (an ESRI ASCII grid's); a raster
/// identity it records must match `raster` (the grid file's, named `raster_origin`).
[[nodiscard]] std::vector<std::string> parse_soil_sidecar(std::string_view sidecar,
                                                          const std::string& sidecar_origin,
                                                          const RasterIdentity& raster,
                                                          const std::string& raster_origin);

/// Throws unless every cell of `cells` (row-major over `geometry`) indexes `soils`; the message
/// names `origin`, the count, the first bad cell and its value.
void check_soil_cells(const GridGeometry& geometry, const std::vector<double>& cells,
                      std::size_t soils, const std::string& origin);

// --- ESRI ASCII (esri_ascii.cpp) ---

/// The text of an ESRI ASCII grid of `values` (square cells; the caller checks), printed
/// exactly (shortest round-trip text; integers as such).
[[nodiscard]] std::string encode_esri_ascii(const GridGeometry& geometry,
                                            const std::vector<double>& values);

/// An ESRI ASCII grid in its plain form, decoded without GDAL, exactly as GDAL's AAIGrid driver
/// reads it in Float64 (tests/test_raster_io.cpp compares the two): the header `ncols`,
/// `nrows`, `xllcorner` and `yllcorner` (or `xllcenter` and `yllcenter`), `cellsize` and an
/// optional `NODATA_value`, in that order, one per line, keys in any case; then `nrows` lines of
/// `ncols` finite decimal numbers each (std::from_chars), separated by spaces or tabs, with LF
/// or CRLF line ends. Empty for anything else (another key, a missing or odd value, a count
/// that differs, trailing text, a value that is not finite), and for what GDAL treats apart
/// (more than 10^7 columns or rows, the data starting past the first 1000 bytes, a token of 498
/// characters or more, a global grid whose cell size GDAL corrects): the caller gives such a
/// file to GDAL, which reads it or says why not. Never throws.
[[nodiscard]] std::optional<GdalRaster> decode_plain_esri_ascii(std::string_view text);

/// Band 1 of `path` as read_gdal_raster gives it, without loading GDAL when it can: a `.asc`
/// without a `.prj` beside it (the CRS is GDAL's to read), of at most 64 MiB, in the plain form
/// decode_plain_esri_ascii reads. Every other file goes to read_gdal_raster.
/// @throws InputError as read_gdal_raster does, or naming the file when it cannot be read
[[nodiscard]] GdalRaster read_raster_band(const std::filesystem::path& path);

}  // namespace terramech::detail
