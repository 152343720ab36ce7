#include <algorithm>
#include <cmath>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/report/report.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {

Report build_report(const ReportRequest& request) {
  validate(request.options);
  Report report;
  report.vehicle = request.vehicle;
  report.what_if = request.what_if;
  report.options = request.options;
  report.mfp_mode = request.mfp_mode;
  const bool on_mars = request.vehicle.body == "mars";
  if (request.rocks) {
    report.rocks = *request.rocks;
  } else if (on_mars) {
    report.rocks = parse_rock_site("vl2");
  }
  try {
    if (!request.rocks && !on_mars) {
      report.mean_free_path_note = "no rock law is given for a vehicle on " + request.vehicle.body +
                                   " (the default Viking Lander 2 law is of Mars; give a rock law)";
    } else {
      report.mean_free_path =
          vehicle_mean_free_path(request.vehicle, report.rocks, request.mfp_mode);
    }
    if (!report.mean_free_path && report.mean_free_path_note.empty()) {
      report.mean_free_path_note =
          "the vehicle file gives no geometry.length and "
          "geometry.width (or no negotiable rock height)";
    }
  } catch (const InputError& e) {
    report.mean_free_path_note = e.what();
  }
  if (request.vehicle.steering && request.vehicle.steering->kind != SteeringKind::skid) {
    try {
      report.steered_turning_radius = steered_turning_radius(request.vehicle);
    } catch (const InputError& e) {
      report.steering_note = e.what();
    }
  }
  for (std::size_t s = 0; s < request.soils.size(); ++s) {
    const Soil& soil = request.soils[s];
    const SoilModel model = make_soil_model(soil, request.vehicle.gravity);
    SoilSummary summary;
    summary.soil = soil;
    summary.max_slope = max_climbable_slope(request.vehicle, model, request.options);
    if (request.vehicle.steering && request.vehicle.steering->kind == SteeringKind::skid) {
      PerformanceOptions level = request.options;
      level.slope = 0.0;
      level.slip.reset();
      try {
        const VehiclePerformance p = evaluate_vehicle(request.vehicle, model, level);
        if (p.immobilised) {
          summary.steering_note = "immobilised on level ground";
        } else {
          summary.skid = skid_steering(request.vehicle, p);
        }
      } catch (const InputError& e) {
        summary.steering_note = e.what();
      }
    }
    for (const double slope : request.slopes) {
      PerformanceOptions o = request.options;
      o.slope = slope;
      report.cases.push_back({s, slope, evaluate_vehicle(request.vehicle, model, o)});
    }
    if (request.curves) {
      SoilCurves curves = soil_curves(request.vehicle, model, request.options, request.slopes);
      summary.drawbar_pull_vs_slip = std::move(curves.drawbar_pull_vs_slip);
      summary.drawbar_pull_vs_slope = std::move(curves.drawbar_pull_vs_slope);
      summary.power_vs_slope = std::move(curves.power_vs_slope);
      summary.torque_vs_slope = std::move(curves.torque_vs_slope);
      summary.drawbar_pull_vs_slip_at = std::move(curves.drawbar_pull_vs_slip_at);
    }
    report.soils.push_back(std::move(summary));
  }
  report.slopes = request.slopes.size();
  if (request.uncertainty) {
    ReportUncertainty u;
    u.request = *request.uncertainty;
    u.request.progress = nullptr;  // the caller's display, not a figure of the report
    // One count over every soil for the progress display.
    UncertaintyRequest each = *request.uncertainty;
    const std::size_t total = request.soils.size() * each.samples;
    for (std::size_t s = 0; s < request.soils.size(); ++s) {
      if (request.uncertainty->progress) {
        each.progress = [&, offset = s * each.samples](std::size_t done, std::size_t) {
          request.uncertainty->progress(offset + done, total);
        };
      }
      u.soils.push_back(soil_bands(request.vehicle, request.soils[s], request.slopes,
                                   request.options, each, request.curves));
    }
    report.uncertainty = std::move(u);
  }
  if (request.dimensioning) report.dimensioning = dimension_report(report, *request.dimensioning);
  return report;
}

SoilCurves soil_curves(const Vehicle& vehicle, const SoilModel& model,
                       const PerformanceOptions& options, const std::vector<double>& slopes) {
  SoilCurves c;
  const double w = weight(vehicle);
  PerformanceOptions o = options;
  o.slope = slopes.front();
  for (int k = 0; k <= 50; ++k) {
    const double slip = 0.02 * k;
    c.drawbar_pull_vs_slip.push_back(
        {slip, drawbar_pull_at_slip(vehicle, model, o, slip) / w, true});
  }
  // Up to five more slopes' DP/W against slip, evenly among the rest.
  const std::size_t more = std::min<std::size_t>(5, slopes.size() - 1);
  for (std::size_t m = 1; m <= more; ++m) {
    const double slope = slopes[m * (slopes.size() - 1) / more];
    o.slope = slope;
    std::vector<CurvePoint> curve;
    for (int k = 0; k <= 50; ++k) {
      const double slip = 0.02 * k;
      curve.push_back({slip, drawbar_pull_at_slip(vehicle, model, o, slip) / w, true});
    }
    c.drawbar_pull_vs_slip_at.emplace_back(slope, std::move(curve));
  }
  // Over the requested slopes (issue 32: a report asked to 20 deg was plotted to 30).
  double top_deg = 1.0;
  for (const double slope : slopes)
    top_deg = std::max(top_deg, slope / units::kRadiansPerDegree);
  const int top = static_cast<int>(std::floor(top_deg + 1e-9));
  for (int step = 0; step <= top; ++step) {
    const double deg = step;
    o.slope = deg * units::kRadiansPerDegree;
    o.slip.reset();
    c.drawbar_pull_vs_slope.push_back(
        {deg, drawbar_pull_at_slip(vehicle, model, o, o.slip_limit) / w, true});
    const VehiclePerformance p = evaluate_vehicle(vehicle, model, o);
    // Operating points beyond the slip limit are left out: their power runs away as the
    // slip approaches 1 and would hide the rest of the curve.
    const bool valid = p.operating_point.feasible && p.operating_point.slip <= o.slip_limit;
    c.power_vs_slope.push_back({deg, p.operating_point.electrical_power, valid});
    const std::optional<double> torque = p.operating_point.torque_per_driven_wheel;
    c.torque_vs_slope.push_back({deg, torque.value_or(0.0), valid && torque.has_value()});
  }
  return c;
}

}  // namespace terramech
