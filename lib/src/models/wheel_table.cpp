#include "terramech/models/wheel_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech {

const char* wheel_quantity_name(WheelQuantity q) {
  switch (q) {
    case WheelQuantity::drawbar_pull:
      return "drawbar_pull";
    case WheelQuantity::torque:
      return "torque";
    case WheelQuantity::sinkage:
      return "sinkage";
  }
  return "drawbar_pull";
}

WheelTable::WheelTable(const std::vector<WheelTableSample>& samples, const std::string& origin) {
  // quantity -> pass -> groups of (load, points); loads within 1e-6 relative are one load.
  struct Group {
    double load = 0.0;
    std::vector<const WheelTableSample*> points;
  };
  std::array<std::map<int, std::vector<Group>>, kWheelQuantities> grouped;
  for (const WheelTableSample& s : samples) {
    auto& groups = grouped[index(s.quantity)][s.pass];
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return std::abs(g.load - s.load) <= 1e-6 * std::max(std::abs(g.load), std::abs(s.load));
    });
    if (it == groups.end()) {
      groups.push_back({s.load, {}});
      it = groups.end() - 1;
    }
    it->points.push_back(&s);
  }
  for (std::size_t q = 0; q < kWheelQuantities; ++q) {
    for (auto& [pass, groups] : grouped[q]) {
      PassCurves pc;
      pc.pass = pass;
      std::sort(groups.begin(), groups.end(),
                [](const Group& a, const Group& b) { return a.load < b.load; });
      for (Group& g : groups) {
        std::stable_sort(g.points.begin(), g.points.end(),
                         [](const auto* a, const auto* b) { return a->slip < b->slip; });
        const auto name = std::string(wheel_quantity_name(static_cast<WheelQuantity>(q)));
        const std::string at =
            " at load " + format_number(g.load) + " N, pass " + std::to_string(pass);
        for (std::size_t k = 1; k < g.points.size(); ++k) {
          if (g.points[k]->slip == g.points[k - 1]->slip) {
            throw InputError(origin + ": lines " + std::to_string(g.points[k - 1]->line) + " and " +
                             std::to_string(g.points[k]->line) + ": two " + name +
                             " values at slip " + format_number(g.points[k]->slip) + at +
                             " (one value per point; average repeated runs)");
          }
        }
        if (g.points.size() < 2) {
          throw InputError(origin + ": line " + std::to_string(g.points.front()->line) + ": " +
                           name + at + " is measured at one slip only; a curve needs two");
        }
        std::vector<double> x, y;
        for (const auto* p : g.points) {
          x.push_back(p->slip);
          y.push_back(p->value);
        }
        pc.loads.push_back({g.load, PchipCurve(std::move(x), std::move(y)), std::nullopt});
      }
      passes_[q].push_back(std::move(pc));
    }
  }
  bool first = true, shared = true;
  for (const auto& quantity : passes_) {
    for (const PassCurves& pc : quantity) {
      for (const LoadCurve& lc : pc.loads) {
        if (first) shared_slips_ = lc.curve.nodes();
        shared = shared && lc.curve.nodes() == shared_slips_;
        first = false;
      }
    }
  }
  if (!shared) shared_slips_.clear();
  // Each curve at zero slip, as at() evaluates it there.
  const bool zero_shared =
      !shared_slips_.empty() && shared_slips_.front() <= 0.0 && shared_slips_.back() >= 0.0;
  for (auto& quantity : passes_) {
    for (PassCurves& pc : quantity) {
      for (LoadCurve& lc : pc.loads) {
        if (!lc.curve.covers(0.0)) continue;
        if (!shared_slips_.empty() && !zero_shared) continue;
        lc.at_zero = zero_shared ? lc.curve.on_interval(shared_interval(0.0), 0.0) : lc.curve(0.0);
      }
    }
  }
}

std::size_t WheelTable::shared_interval(double slip) const {
  return static_cast<std::size_t>(
             std::upper_bound(shared_slips_.begin(), shared_slips_.end() - 1, slip) -
             shared_slips_.begin()) -
         1;
}

const WheelTable::PassCurves* WheelTable::curves(WheelQuantity q, int pass) const {
  const auto& ps = passes_[index(q)];
  if (ps.empty()) return nullptr;
  const PassCurves* best = &ps.front();
  for (const PassCurves& p : ps) {
    if (p.pass <= pass) best = &p;
  }
  return best;
}

int WheelTable::pass_used(WheelQuantity q, int pass) const {
  const PassCurves* p = curves(q, pass);
  return p ? p->pass : 0;
}

std::vector<double> WheelTable::loads(WheelQuantity q, int pass) const {
  std::vector<double> out;
  if (const PassCurves* p = curves(q, pass)) {
    for (const LoadCurve& c : p->loads)
      out.push_back(c.load);
  }
  return out;
}

namespace {

// The Fritsch-Butland derivative at the middle of three nodes (pchip_slopes' rule).
double interior_slope(double h0, double h1, double d0, double d1) {
  if (d0 == 0.0 || d1 == 0.0 || (d0 > 0.0) != (d1 > 0.0)) return 0.0;
  const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
  return (w1 + w2) / (w1 / d0 + w2 / d1);
}

}  // namespace

template <class Covers, class Value>
WheelTableValue WheelTable::across_loads(const std::vector<LoadCurve>& c, WheelQuantity q,
                                         double load, Covers covers, Value value) {
  WheelTableValue out;
  const std::size_t n = c.size();
  if (load <= c.front().load || load >= c.back().load || n == 1) {
    const LoadCurve& near = load <= c.front().load ? c.front() : c.back();
    if (!covers(near)) return out;
    const double ratio = load / near.load;
    out.in_range = true;
    out.load_extrapolated = std::abs(ratio - 1.0) > 1e-12;
    out.value = value(near) * (q == WheelQuantity::sinkage ? std::cbrt(ratio * ratio) : ratio);
    return out;
  }
  // c[j].load < load < c[j + 1].load
  const auto it = std::upper_bound(c.begin(), c.end(), load,
                                   [](double l, const LoadCurve& lc) { return l < lc.load; });
  const auto j = static_cast<std::size_t>(std::distance(c.begin(), it)) - 1;
  if (!covers(c[j]) || !covers(c[j + 1])) return out;
  const double x0 = c[j].load, x1 = c[j + 1].load;
  const double y0 = value(c[j]), y1 = value(c[j + 1]);
  const double d = (y1 - y0) / (x1 - x0);
  double m0 = d, m1 = d;  // secants at the ends of the tabulated loads, and where a neighbour
                          // does not reach this slip
  if (j > 0 && covers(c[j - 1])) {
    const double xl = c[j - 1].load;
    m0 = interior_slope(x0 - xl, x1 - x0, (y0 - value(c[j - 1])) / (x0 - xl), d);
  }
  if (j + 2 < n && covers(c[j + 2])) {
    const double xr = c[j + 2].load;
    m1 = interior_slope(x1 - x0, xr - x1, d, (value(c[j + 2]) - y1) / (xr - x1));
  }
  out.in_range = true;
  out.value = hermite(load, x0, x1, y0, y1, m0, m1);
  return out;
}

WheelTable::SlipPoint WheelTable::locate(double slip) const {
  SlipPoint point;
  point.slip = slip;
  if (shared_slips_.empty()) return point;
  point.shared = true;
  if (!(slip >= shared_slips_.front() && slip <= shared_slips_.back())) {
    point.outside = true;
    return point;
  }
  // With shared slips, the interval and the Hermite weights serve every curve.
  point.interval = shared_interval(slip);
  point.weights =
      hermite_weights(slip, shared_slips_[point.interval], shared_slips_[point.interval + 1]);
  return point;
}

WheelTableValue WheelTable::at(WheelQuantity q, double load, double slip, int pass) const {
  return at(q, load, locate(slip), pass);
}

WheelTableValue WheelTable::at(WheelQuantity q, double load, const SlipPoint& point,
                               int pass) const {
  const PassCurves* p = curves(q, pass);
  if (!p || point.outside) return {};
  const double slip = point.slip;
  const auto covers = [slip](const LoadCurve& lc) { return lc.curve.covers(slip); };
  if (!point.shared) {
    return across_loads(p->loads, q, load, covers,
                        [slip](const LoadCurve& lc) { return lc.curve(slip); });
  }
  return across_loads(p->loads, q, load, covers, [&point](const LoadCurve& lc) {
    return lc.curve.on_interval(point.interval, point.weights);
  });
}

WheelTableValue WheelTable::at_zero_slip(WheelQuantity q, double load, int pass) const {
  const PassCurves* p = curves(q, pass);
  if (!p) return {};
  return across_loads(
      p->loads, q, load, [](const LoadCurve& lc) { return lc.at_zero.has_value(); },
      [](const LoadCurve& lc) { return *lc.at_zero; });
}

std::array<double, 2> WheelTable::slip_range(WheelQuantity q, double load, int pass) const {
  const PassCurves* p = curves(q, pass);
  if (!p) return {1.0, 0.0};
  const auto& c = p->loads;
  if (load <= c.front().load) return {c.front().curve.front(), c.front().curve.back()};
  if (load >= c.back().load) return {c.back().curve.front(), c.back().curve.back()};
  const auto it = std::upper_bound(c.begin(), c.end(), load,
                                   [](double l, const LoadCurve& lc) { return l < lc.load; });
  const auto j = static_cast<std::size_t>(std::distance(c.begin(), it)) - 1;
  return {std::max(c[j].curve.front(), c[j + 1].curve.front()),
          std::min(c[j].curve.back(), c[j + 1].curve.back())};
}

}  // namespace terramech
