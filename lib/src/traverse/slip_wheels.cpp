#include "traverse/slip_wheels.hpp"

#include <algorithm>
#include <cmath>

#include "terramech/models/slope.hpp"

namespace terramech::detail {

const std::vector<double>& SlipWheels::table_slips() {
  // Dense where the pull bends (near zero slip), coarse in the skid and at high slip.
  static const std::vector<double> slips = [] {
    std::vector<double> s;
    for (int k = -10; k < -3; ++k)
      s.push_back(0.1 * k);
    for (int k = -15; k < 15; ++k)
      s.push_back(0.02 * k);
    for (int k = 30; k <= 100; k += 5)
      s.push_back(0.01 * k);
    return s;
  }();
  return slips;
}

const std::vector<double>& SlipWheels::table_load_ratios() {
  // 0.2 to 3 times the static wheel load, each 15 % above the last.
  static const std::vector<double> ratios = [] {
    std::vector<double> r;
    for (double x = 0.2; x < 3.0 * 1.0001; x *= 1.15)
      r.push_back(x);
    return r;
  }();
  return ratios;
}

SlipWheels::SlipWheels(const Vehicle& v, const std::vector<Soil>& soils, const TestDataWheel* data,
                       bool tabulate)
    : v_(v), data_(data) {
  if (data_) return;
  const WheelSet& w = *v.wheels;
  for (const Soil& s : soils)
    wong_reece_.push_back(make_wong_reece_soil(s, v.gravity));
  if (!tabulate) return;
  const double static_load = weight(v) / w.count;
  for (const WongReeceSoil& s : wong_reece_) {
    Table t;
    std::vector<WheelTableSample> samples;
    for (const double ratio : table_load_ratios()) {
      const double load = ratio * static_load;
      std::vector<WheelTableSample> row;
      bool whole = true;
      for (const double i : table_slips()) {
        const auto r = evaluate_wong_reece_wheel(s, w.diameter, w.width, w.grousers, load, i);
        if (r.immobilised || !r.converged) {
          whole = false;
          break;
        }
        row.push_back({WheelQuantity::drawbar_pull, 1, load, i, r.forces.drawbar_pull, 0});
        row.push_back({WheelQuantity::torque, 1, load, i, r.forces.torque, 0});
        row.push_back({WheelQuantity::sinkage, 1, load, i, r.sinkage, 0});
      }
      if (!whole) break;  // heavier loads sink further: the table ends below this one
      if (t.max_load < 0.0) t.min_load = load;
      t.max_load = load;
      samples.insert(samples.end(), row.begin(), row.end());
    }
    if (t.max_load > t.min_load) t.table = WheelTable(samples, "the Wong-Reece table");
    tables_.push_back(std::move(t));
  }
}

bool SlipWheels::tabulated(int soil, double load) const {
  if (tables_.empty()) return false;
  const Table& t = tables_[static_cast<std::size_t>(soil)];
  return t.max_load > t.min_load && load >= t.min_load && load <= t.max_load;
}

double SlipWheels::drawbar_pull(int soil, double load, double slip, int pass) const {
  if (data_) return forces(soil, load, slip, pass).drawbar_pull;
  if (tabulated(soil, load)) {
    return tables_[static_cast<std::size_t>(soil)]
        .table.at(WheelQuantity::drawbar_pull, load, slip)
        .value;
  }
  const SlipWheelForces f = forces(soil, load, slip, pass);
  return f.immobilised ? -load : f.drawbar_pull;
}

SlipWheelForces SlipWheels::forces(int soil, double load, double slip, int pass) const {
  SlipWheelForces out;
  if (data_) {
    const auto r = test_data_slip_range(*data_, load, pass);
    if (!(r[0] <= r[1])) {  // no tested slip at this load: it cannot pull
      out.drawbar_pull = -load;
      return out;
    }
    const TestDataPoint p =
        evaluate_test_data_wheel(*data_, load, std::clamp(slip, r[0], r[1]), pass);
    out.drawbar_pull = p.drawbar_pull;
    out.torque = p.torque;
    out.sinkage = p.sinkage;
    return out;
  }
  if (tabulated(soil, load)) {
    const WheelTable& t = tables_[static_cast<std::size_t>(soil)].table;
    out.drawbar_pull = t.at(WheelQuantity::drawbar_pull, load, slip).value;
    out.torque = t.at(WheelQuantity::torque, load, slip).value;
    out.sinkage = t.at(WheelQuantity::sinkage, load, slip).value;
    return out;
  }
  const WheelSet& w = *v_.wheels;
  const auto r = evaluate_wong_reece_wheel(wong_reece_[static_cast<std::size_t>(soil)], w.diameter,
                                           w.width, w.grousers, load, slip);
  out.drawbar_pull = r.forces.drawbar_pull;
  out.torque = r.forces.torque;
  out.sinkage = r.sinkage;
  out.immobilised = r.immobilised;
  return out;
}

std::array<double, 2> SlipWheels::slip_range(double load, int pass) const {
  return data_ ? test_data_slip_range(*data_, load, pass) : std::array<double, 2>{-1.0, 1.0};
}

}  // namespace terramech::detail
