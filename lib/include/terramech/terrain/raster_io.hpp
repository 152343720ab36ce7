#pragma once
/// @file raster_io.hpp
/// Raster files of the terrain layer: digital elevation models and soil maps in GeoTIFF, ESRI
/// ASCII grid and 16-bit PGM (with a YAML sidecar), and the encoders of the raster outputs
/// (multi-band GeoTIFF layers, RGB PNG). docs/terrain.md ("File formats") describes each.
///
/// - Reading goes through GDAL with an allow-list of drivers (GeoTIFF, ESRI ASCII, PDS3, PDS4 and
///   ISIS3 DTMs; never WMS, VRT, HTTP or another format that can reach the network), band 1; a
///   `.pgm` is read by terramech itself with its sidecar `FILE.pgm.yaml`. Reading never writes
///   anything (no `.aux.xml`) and GDAL never prints: its errors become InputError.
/// - Writing encodes the whole file in memory (GDAL into `/vsimem/`), then writes the bytes
///   through AtomicFile: nothing but the named output (and its documented sidecar) is created or
///   changed, and a failed write leaves nothing behind.
/// - Every error is one InputError line naming the file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "terramech/terrain/grid.hpp"

namespace terramech {

/// The raster file formats terramech writes.
enum class RasterFormat {
  geotiff,     ///< `.tif`, `.tiff`: GeoTIFF (DEFLATE-compressed)
  esri_ascii,  ///< `.asc`: ESRI ASCII grid (square cells only)
  pgm,         ///< `.pgm`: 16-bit binary PGM with a YAML sidecar `FILE.pgm.yaml`
};

/// The format of an output file, from its extension (case-insensitive).
/// @param path the output file
/// @param option names the path in errors ("-o")
/// @throws InputError naming the option, the extensions allowed and the one given
[[nodiscard]] RasterFormat raster_format_for(const std::filesystem::path& path,
                                             const std::string& option);

/// The largest |height| a DEM that is read may have [m]: Olympus Mons rises about 22 km above
/// the Martian datum and the Mariana trench is 11 km deep, so 1e5 m leaves a wide margin while
/// garbage from a corrupt raster is refused.
inline constexpr double kMaxPlausibleHeight = 1e5;

/// The sidecar of a PGM raster or an ESRI ASCII soil map: `path` with `.yaml` appended
/// (`site.pgm` -> `site.pgm.yaml`).
[[nodiscard]] std::filesystem::path raster_sidecar_path(const std::filesystem::path& path);

/// Reads a digital elevation model: heights [m] of band 1, with its geometry [m].
///
/// A `.pgm` is read with its sidecar; anything else through GDAL. Band scale and offset are
/// applied. A raster without a geotransform has 1 m cells and its lower-left corner at (0, 0).
/// A south-up raster is flipped to north-up. Cells need not be square. Nodata cells and NaN
/// heights are holes, NaN in the grid (grid.hpp); the CRS, when the file has one, is kept in
/// the geometry.
/// @throws InputError naming the file when it is missing or not a regular file, not a raster
///   GDAL reads (with GDAL's message), a VRT, rotated or sheared, in degrees or in a unit other
///   than metres, empty, larger than kMaxGridCells cells, nothing but nodata, or has an
///   infinite or implausible height (|z| above kMaxPlausibleHeight; with their count and the
///   first cell, `column C, row R`), when it is one of terramech's rasters that hold no heights
///   (a soil map, a traversability map), or when a `.pgm`'s sidecar records another raster
///   than the one beside it
[[nodiscard]] HeightGrid read_dem(const std::filesystem::path& path);

/// Writes a digital elevation model in the format of the extension of `path`: GeoTIFF Float32
/// heights [m]; ESRI ASCII grid (shortest text that reads back exactly); or PGM, heights
/// quantised linearly between the lowest and the highest in 65535 steps, with the sidecar that
/// records the PGM's size and hash (both written out in full before either is renamed, the
/// sidecar renamed first).
/// @param option names the path in errors ("-o")
/// Holes (NaN) are written as the nodata value: NaN in a GeoTIFF, a `NODATA_value` below every
/// height in an ESRI ASCII grid; a PGM has none.
/// @throws InputError naming the option and the file when the grid is invalid (size, geometry,
///   a height that is infinite or outside Float32, nothing but holes, holes in a `.pgm`), the cells
///   are not square for `.asc`, the extension is unknown, or the file cannot be written
void write_dem(const std::filesystem::path& path, const HeightGrid& grid,
               const std::string& option);

/// Reads a soil map: the cell indices of band 1 and the id table (GeoTIFF metadata item
/// `TERRAMECH_SOILS`, or the sidecar `FILE.yaml` of a `.asc` or `.pgm`).
/// @throws InputError naming the file as read_dem, when the id table is missing or malformed
///   (an invalid id, an index twice or missing), or records another raster than the one beside
///   it, or when a cell does not index the table (the first bad cell and its value)
[[nodiscard]] SoilMap read_soil_map(const std::filesystem::path& path);

/// Writes a soil map in the format of the extension of `path`: GeoTIFF UInt16 with the
/// metadata item `TERRAMECH_SOILS` (`0=marssim-sand;1=...`), or ESRI ASCII integers or PGM
/// 16-bit raw indices, each with the sidecar `FILE.yaml` that records the raster's size and hash
/// (written as write_dem writes a PGM and its sidecar).
/// @throws InputError naming the option and the file when the map is invalid (size, geometry,
///   an invalid soil id, no soils or more than 65536, a cell that does not index the table), the
///   cells are not square for `.asc`, the extension is unknown, or the file cannot be written
void write_soil_map(const std::filesystem::path& path, const SoilMap& map,
                    const std::string& option);

/// One band of a multi-band GeoTIFF (write_geotiff_layers).
struct RasterLayer {
  std::string name;              ///< the band description ("traversable", "cost")
  std::vector<double> values;    ///< row-major, one per cell of the geometry
  bool integer = false;          ///< whole numbers 0..65535
  std::optional<double> nodata;  ///< the value that marks "no data", if any
};

/// Writes `layers` as the bands of one GeoTIFF (band i + 1 = layers[i], its description the
/// layer's name). A GeoTIFF has one sample type and one nodata value for all bands: when every
/// layer is integer the bands are UInt16, otherwise all are Float32; the layers that have a
/// nodata value must share it, and a layer without one must not contain it.
/// @param option names the path in errors ("-o")
/// @throws InputError naming the option and the file for an invalid geometry, no layers or more
///   than 64, a layer of the wrong size, an empty name, a value that is not finite (other than
///   the nodata value), not a whole number 0..65535 in an integer layer or outside Float32, for
///   different nodata values, an extension other than `.tif`/`.tiff`, or a failed write
void write_geotiff_layers(const std::filesystem::path& path, const GridGeometry& geometry,
                          const std::vector<RasterLayer>& layers, const std::string& option);

/// The bytes of an 8-bit RGB PNG image (GDAL's PNG driver, in memory).
/// @param width, height the image size [pixels], > 0, at most kMaxGridCells pixels
/// @param rgb row-major pixels, 3 bytes (red, green, blue) each: width * height * 3 bytes
/// @throws InputError for a wrong size or an encoder failure
[[nodiscard]] std::string encode_png_rgb(std::size_t width, std::size_t height,
                                         const std::vector<std::uint8_t>& rgb);

}  // namespace terramech
