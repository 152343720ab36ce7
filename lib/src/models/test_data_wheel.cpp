#include "terramech/models/test_data_wheel.hpp"

#include <algorithm>
#include <cmath>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech {
namespace {

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

TestDataWheel make_test_data_wheel(const WheelTests& tests) {
  if (tests.points.empty()) throw InputError(tests.origin + ": no test points");
  TestDataWheel w;
  w.origin = tests.origin;
  w.comments = tests.comments;
  const WheelTestPoint& first = tests.points.front();
  w.diameter = first.diameter;
  w.width = first.width;
  w.grouser_count = first.grouser_count;
  w.grouser_height = first.grouser_height;
  w.gravity = first.gravity;
  w.min_load = w.max_load = first.load;
  std::vector<WheelTableSample> samples;
  for (const WheelTestPoint& p : tests.points) {
    const std::string where = tests.origin + ": line " + std::to_string(p.line) + ": ";
    if (!same(p.diameter, w.diameter) || !same(p.width, w.width) ||
        p.grouser_count != w.grouser_count || !same(p.grouser_height, w.grouser_height)) {
      throw InputError(where + "a second wheel geometry (diameter " + format_number(p.diameter) +
                       " m, width " + format_number(p.width) + " m) after the first's (" +
                       format_number(w.diameter) + " m, " + format_number(w.width) +
                       " m); a test data model is one wheel");
    }
    if (!same(p.gravity, w.gravity)) {
      throw InputError(where + "gravity " + format_number(p.gravity) +
                       " m/s^2 differs from the first point's " + format_number(w.gravity));
    }
    w.min_load = std::min(w.min_load, p.load);
    w.max_load = std::max(w.max_load, p.load);
    if (p.drawbar_pull) {
      samples.push_back(
          {WheelQuantity::drawbar_pull, p.pass, p.load, p.slip, *p.drawbar_pull, p.line});
    }
    if (p.torque)
      samples.push_back({WheelQuantity::torque, p.pass, p.load, p.slip, *p.torque, p.line});
    if (p.sinkage) {
      samples.push_back({WheelQuantity::sinkage, p.pass, p.load, p.slip, *p.sinkage, p.line});
    }
  }
  w.table = WheelTable(samples, tests.origin);
  if (!w.table.has(WheelQuantity::drawbar_pull)) {
    throw InputError(tests.origin +
                     ": no drawbar_pull measured; a test data wheel model needs the drawbar "
                     "pull against slip");
  }
  return w;
}

std::shared_ptr<const TestDataWheel> load_test_data_wheel(const std::filesystem::path& path) {
  return std::make_shared<const TestDataWheel>(make_test_data_wheel(load_wheel_tests(path)));
}

TestDataPoint evaluate_test_data_wheel(const TestDataWheel& w, double load, double slip, int pass) {
  TestDataPoint out;
  const WheelTable& t = w.table;
  const WheelTable::SlipPoint at_slip = t.locate(slip);  // one search for the three quantities
  const WheelTableValue dp = t.at(WheelQuantity::drawbar_pull, load, at_slip, pass);
  if (!dp.in_range) return out;
  out.drawbar_pull = dp.value;
  out.load_extrapolated = dp.load_extrapolated;
  const WheelTableValue towed = t.at_zero_slip(WheelQuantity::drawbar_pull, load, pass);
  out.towed_resistance = towed.in_range ? -towed.value : 0.0;
  out.resistance = out.towed_resistance;
  if (t.has(WheelQuantity::sinkage)) {
    const WheelTableValue z = t.at(WheelQuantity::sinkage, load, at_slip, pass);
    if (!z.in_range) return out;
    out.sinkage = z.value;
    out.sinkage_measured = true;
    // The resistance grows with the rut the wheel digs (chosen against Ding et al. 2011's
    // measured torques, docs/models.md).
    const WheelTableValue z0 = t.at_zero_slip(WheelQuantity::sinkage, load, pass);
    if (towed.in_range && z0.in_range && z0.value > 0.0 && z.value >= 0.0) {
      out.resistance = out.towed_resistance * z.value / z0.value;
      out.resistance_from_sinkage = true;
    }
  }
  if (t.has(WheelQuantity::torque)) {
    const WheelTableValue tq = t.at(WheelQuantity::torque, load, at_slip, pass);
    if (!tq.in_range) return out;
    out.torque = tq.value;
  } else {
    if (!towed.in_range) return out;
    out.torque_estimated = true;
    out.torque = effective_radius(w.diameter, w.grouser_height) * (dp.value + out.resistance);
  }
  out.in_range = true;
  return out;
}

std::array<double, 2> test_data_slip_range(const TestDataWheel& w, double load, int pass) {
  const WheelTable& t = w.table;
  std::array<double, 2> r = t.slip_range(WheelQuantity::drawbar_pull, load, pass);
  const auto narrow = [&](const std::array<double, 2>& o) {
    r[0] = std::max(r[0], o[0]);
    r[1] = std::min(r[1], o[1]);
  };
  if (t.has(WheelQuantity::torque)) {
    narrow(t.slip_range(WheelQuantity::torque, load, pass));
  } else if (!(r[0] <= 0.0 && r[1] >= 0.0)) {
    return {1.0, 0.0};
  }
  if (t.has(WheelQuantity::sinkage)) narrow(t.slip_range(WheelQuantity::sinkage, load, pass));
  return r;
}

void check_test_data_geometry(const TestDataWheel& w, const WheelSet& ws,
                              const std::string& vehicle_id) {
  const auto close = [](double a, double b) {
    return std::abs(a - b) <= std::max(0.005 * std::max(std::abs(a), std::abs(b)), 1e-4);
  };
  const bool grousers_match = ws.grousers.count == w.grouser_count &&
                              std::abs(ws.grousers.height - w.grouser_height) <= 1e-4;
  if (!close(ws.diameter, w.diameter) || !close(ws.width, w.width) || !grousers_match) {
    throw InputError(w.origin + ": the tested wheel (diameter " + format_number(w.diameter) +
                     " m, width " + format_number(w.width) + " m, " +
                     std::to_string(w.grouser_count) + " grousers of " +
                     format_number(w.grouser_height) + " m) is not the wheel of vehicle \"" +
                     vehicle_id + "\" (diameter " + format_number(ws.diameter) + " m, width " +
                     format_number(ws.width) + " m, " + std::to_string(ws.grousers.count) +
                     " grousers of " + format_number(ws.grousers.height) + " m)");
  }
}

}  // namespace terramech
