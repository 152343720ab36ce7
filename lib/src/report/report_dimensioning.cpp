#include "terramech/report/report_dimensioning.hpp"

#include "terramech/report/report.hpp"

namespace terramech {

ReportDimensioning dimension_report(const Report& report, const DimensioningFactors& factors) {
  ReportDimensioning d;
  d.factors = factors;
  if (report.uncertainty) d.quantile = kBandLevels[2];
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    const ReportCase& c = report.cases[i];
    const VehiclePerformance& p = c.performance;
    const auto& op = p.operating_point;
    std::array<std::optional<double>, 5> x;
    if (report.uncertainty) {
      const CaseBands& b = report.uncertainty->soils[c.soil].cases[i % report.slopes];
      x = {b.torque.q[2], b.mean_torque.q[2], b.electrical_power.q[2], b.energy_per_metre.q[2],
           b.slip.q[2]};
      if (!b.torque.q[2] && !op.torque_per_driven_wheel && b.slip.q[2]) x[0] = x[1] = 0.0;
    } else if (has_operating_figures(p) && !op.power_unbounded) {
      const bool torque = op.torque_per_driven_wheel.has_value();
      x = {torque ? *op.torque_per_driven_wheel : 0.0, torque ? mean_driven_torque(p) : 0.0,
           op.electrical_power, op.energy_per_metre, op.slip};
    }
    bool complete = true;
    for (std::size_t k = 0; k < 5; ++k) {
      if (!x[k]) {
        complete = false;
        continue;
      }
      if (!d.found[k] || *x[k] > d.worst[k]) {
        d.worst[k] = *x[k];
        d.worst_case[k] = i;
        d.found[k] = true;
      }
    }
    if (!complete) d.left_out.push_back(i);
  }
  d.design = design_values(d.worst, factors);
  return d;
}

}  // namespace terramech
