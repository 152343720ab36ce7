#pragma once
/// @file route_document.hpp
/// The documents of a route (docs/json.md, "route"): JSON, text, CSV and GeoJSON.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/route/route.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// What a route document says of its inputs.
struct RouteContext {
  Vehicle vehicle;                 ///< the vehicle planned for
  std::string terrain;             ///< the DEM's name
  PerformanceOptions performance;  ///< how it was evaluated (the `evaluation` object)
};

/// `{"summary": {...}, "path": [{...}, ...]}` in SI units, angles in radians; soils by id from
/// `map`'s tables.
[[nodiscard]] json::Value route_json(const RouteResult& route, const RouteMap& map,
                                     const RouteContext& context);

/// The summary and the path as text (4 significant digits, angles in degrees).
[[nodiscard]] std::string route_text(const RouteResult& route, const RouteMap& map,
                                     const RouteContext& context);

/// The path as one CSV table after `#` context lines (angles in degrees).
[[nodiscard]] std::string route_csv(const RouteResult& route, const RouteMap& map,
                                    const RouteContext& context);

/// The path as a GeoJSON FeatureCollection of one LineString in the DEM's coordinates [m], with
/// the summary as its properties (RFC 7946), and, when the DEM's CRS has an authority code, a
/// `crs` member naming it (`urn:ogc:def:crs:EPSG::32633`, the 2008 GeoJSON form GDAL and QGIS
/// read).
[[nodiscard]] json::Value route_geojson(const RouteResult& route, const RouteMap& map,
                                        const RouteContext& context);

/// A planned route as `drive --route` follows it: its points in plan [m] and its planned
/// energy [J].
struct RoutePlan {
  std::vector<std::array<double, 2>> points;  ///< x, y [m], the start first; at least two
  double energy = 0.0;                        ///< the plan's electrical energy [J]
  std::string vehicle;                        ///< the vehicle planned for ("" when not said)
  json::Value evaluation;  ///< the plan's `evaluation` object (null when not said)
};

/// Reads a route that `terramech route` wrote: its JSON (`summary.energy`, `path[].x`, `.y`)
/// or its GeoJSON (the LineString's coordinates, `properties.energy`).
/// @throws InputError naming the file and the key for anything else, a route whose status is
///   not `found`, fewer than two points, or a coordinate or energy that is not a finite number
[[nodiscard]] RoutePlan read_route_plan(const std::filesystem::path& path);

/// One self-contained page: the summary (route_text) and a 3-D view of the site with the path
/// and the vehicle posed at each of its points (io/scene_view.hpp; the terrain coloured by the
/// map's soils), coloured by the cost so far, the pitch or the roll; the time at a point is its
/// distance along the path over the planned speed.
[[nodiscard]] std::string route_page(const RouteResult& route, const RouteMap& map,
                                     const RouteContext& context, const HeightGrid& dem);

}  // namespace terramech
