#include <boost/math/special_functions/expint.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/rocks/mean_free_path.hpp"
#include "terramech/rocks/rock_distribution.hpp"

namespace terramech {
namespace {

constexpr double kPi = std::numbers::pi;

double e1(double x) {
  return boost::math::expint(1, x);
}

// Int_{d0}^inf D^k exp(-q D) dD for k = 0, 1, 2.
RockMoments exponential_moments(double c, double q, double d0) {
  const double e = c * std::exp(-q * d0);
  return {e / q, e * (d0 / q + 1.0 / (q * q)),
          e * (d0 * d0 / q + 2.0 * d0 / (q * q) + 2.0 / (q * q * q))};
}

using RockTable = std::vector<std::pair<double, double>>;

// Exponent of segment i of a power table: N = N_i (D / D_i)^-b.
double segment_exponent(const RockTable& t, std::size_t i) {
  return std::log(t[i].second / t[i + 1].second) / std::log(t[i + 1].first / t[i].first);
}

// The segment a diameter falls in; the first and last extend to 0 and infinity.
std::size_t segment_of(const RockTable& t, double d) {
  std::size_t i = 0;
  while (i + 2 < t.size() && d >= t[i + 1].first)
    ++i;
  return i;
}

// Int_{lo}^{inf} D^k n(D) dD for a power table, lo > 0.
double power_table_moment(const RockTable& t, int k, double lo) {
  double sum = 0.0;
  for (std::size_t i = segment_of(t, lo); i + 1 < t.size(); ++i) {
    const double b = segment_exponent(t, i);
    const double a = std::max(lo, i == 0 ? 0.0 : t[i].first);
    const bool last = i + 2 == t.size();
    const double c = last ? std::numeric_limits<double>::infinity() : t[i + 1].first;
    // n(D) = b N_i D_i^b D^(-b-1); its k-th moment over [a, c].
    const double scale = b * t[i].second * std::pow(t[i].first, b);
    const double e = static_cast<double>(k) - b;
    if (last && !(e < 0.0)) return std::numeric_limits<double>::infinity();
    const double part = std::abs(e) < 1e-12 ? std::log(c / a)
                                            : ((last ? 0.0 : std::pow(c, e)) - std::pow(a, e)) / e;
    sum += scale * part;
  }
  return sum;
}

}  // namespace

RockDistribution lunar_rock_law() {
  RockDistribution r;
  r.law = RockDistribution::Law::power_table;
  r.name = "lunar";
  // Heights 6, 25 and 50 cm by the VL2 law D = (H - 0.008) / 0.506; counts per m^2 of
  // (100 + 3.5 + 0.6), (3.5 + 0.6) and 0.6 per 100 m^2.
  const RockHeightLaw h = viking_height_law(2);
  for (const auto& [height, count] : {std::pair{0.06, 104.1}, {0.25, 4.1}, {0.50, 0.6}}) {
    r.table.emplace_back((height - h.offset) / h.slope, count / 100.0);
  }
  r.coefficient = r.table.front().second;
  r.exponent = segment_exponent(r.table, r.table.size() - 2);
  return r;
}

RockDistribution viking_number_law(int lander) {
  if (lander == 1) return {RockDistribution::Law::number, 5.61, 12.05, "vl1", {}};
  if (lander == 2) return {RockDistribution::Law::number, 6.84, 8.30, "vl2", {}};
  throw InputError("Viking lander must be 1 or 2, got " + std::to_string(lander));
}

RockDistribution viking_area_law(int lander) {
  if (lander == 1) return {RockDistribution::Law::area, 0.069, 4.08, "vl1-area", {}};
  if (lander == 2) return {RockDistribution::Law::area, 0.176, 2.73, "vl2-area", {}};
  throw InputError("Viking lander must be 1 or 2, got " + std::to_string(lander));
}

RockDistribution golombek_law(double k) {
  if (!(k > 0.0 && k < 1.0)) {
    throw InputError("rock abundance k must be in (0, 1), got " + format_number(k));
  }
  return {RockDistribution::Law::area, k, 1.79 + 0.152 / k, "golombek k=" + format_number(k), {}};
}

double cumulative_number(const RockDistribution& r, double d) {
  const double c = r.coefficient;
  const double q = r.exponent;
  if (r.law == RockDistribution::Law::number) return c * std::exp(-q * d);
  if (!(d > 0.0)) return std::numeric_limits<double>::infinity();
  if (r.law == RockDistribution::Law::power_table) {
    const std::size_t i = segment_of(r.table, d);
    return r.table[i].second * std::pow(d / r.table[i].first, -segment_exponent(r.table, i));
  }
  return 4.0 * c * q / kPi * (std::exp(-q * d) / d - q * e1(q * d));
}

double cumulative_area(const RockDistribution& r, double d) {
  const double c = r.coefficient;
  const double s = r.exponent;
  if (r.law == RockDistribution::Law::area) return c * std::exp(-s * d);
  if (r.law == RockDistribution::Law::power_table) {
    return d > 0.0 ? 0.25 * kPi * power_table_moment(r.table, 2, d)
                   : std::numeric_limits<double>::infinity();
  }
  return kPi * c * std::exp(-s * d) * (s * s * d * d + 2.0 * s * d + 2.0) / (4.0 * s * s);
}

double number_density(const RockDistribution& r, double d) {
  const double c = r.coefficient;
  const double q = r.exponent;
  if (r.law == RockDistribution::Law::number) return c * q * std::exp(-q * d);
  if (r.law == RockDistribution::Law::power_table) {
    return segment_exponent(r.table, segment_of(r.table, d)) * cumulative_number(r, d) / d;
  }
  return c * q * std::exp(-q * d) / (0.25 * kPi * d * d);
}

RockHeightLaw viking_height_law(int lander) {
  if (lander == 1) return {0.365, 0.008, "vl1"};
  if (lander == 2) return {0.506, 0.008, "vl2"};
  throw InputError("Viking lander must be 1 or 2, got " + std::to_string(lander));
}

double mfp_density(const RockDistribution& rocks, MfpMode mode, double d) {
  if (mode == MfpMode::seed) return rocks.coefficient * std::exp(-rocks.exponent * d);
  return number_density(rocks, d);
}

RockMoments rock_moments(const RockDistribution& rocks, MfpMode mode, double d0) {
  const double c = rocks.coefficient;
  const double q = rocks.exponent;
  if (mode == MfpMode::seed) return exponential_moments(c, q, d0);
  if (rocks.law == RockDistribution::Law::number) return exponential_moments(c * q, q, d0);
  if (rocks.law == RockDistribution::Law::power_table && d0 > 0.0) {
    const auto& t = rocks.table;
    return {power_table_moment(t, 0, d0), power_table_moment(t, 1, d0),
            power_table_moment(t, 2, d0)};
  }
  if (!(d0 > 0.0)) {
    throw InputError("limiting diameter " + format_number(d0) +
                     " m: with an area law or the lunar law the number of "
                     "rocks diverges as the diameter goes to 0; give a positive limiting "
                     "diameter (or a larger negotiable rock height)");
  }
  const double a = 4.0 * c * q / kPi;
  const double e = std::exp(-q * d0);
  return {a * (e / d0 - q * e1(q * d0)), a * e1(q * d0), a * e / q};
}

MeanFreePath mean_free_path(const RockDistribution& rocks, MfpMode mode, double diagonal,
                            double d0) {
  if (!(diagonal > 0.0) || !std::isfinite(diagonal)) {
    throw InputError("vehicle diagonal must be positive, got " + format_number(diagonal) + " m");
  }
  if (!(d0 >= 0.0) || !std::isfinite(d0)) {
    throw InputError("limiting rock diameter must be zero or positive, got " + format_number(d0) +
                     " m");
  }
  MeanFreePath m;
  m.moments = rock_moments(rocks, mode, d0);
  m.hazards_at_start = 0.5 * diagonal * m.moments.m1 + 0.5 * m.moments.m2;
  m.hazards_per_metre = diagonal * m.moments.m0 + m.moments.m1;
  if (!(m.hazards_per_metre > 0.0) || !std::isfinite(m.hazards_per_metre)) {
    throw InputError("the rock density integral diverges or vanishes at D0 = " + format_number(d0) +
                     " m");
  }
  m.mean_free_path = std::max(0.0, (1.0 - m.hazards_at_start) / m.hazards_per_metre);
  m.poisson_mean_distance = std::exp(-m.hazards_at_start) / m.hazards_per_metre;
  return m;
}

double limiting_diameter(const RockHeightLaw& heights, double max_rock_height) {
  return std::max(0.0, (max_rock_height - heights.offset) / heights.slope);
}

MonteCarloResult monte_carlo_mean_free_path(const RockDistribution& rocks, double diagonal,
                                            double d0, std::int64_t rock_count,
                                            std::uint64_t seed) {
  if (rocks.law == RockDistribution::Law::power_table) {
    throw InputError("the Monte Carlo check draws from exponential laws only, not \"" + rocks.name +
                     "\"");
  }
  if (rock_count < 1000 || rock_count > 100'000'000) {
    throw InputError("Monte Carlo rock count must be in [1000, 1e8], got " +
                     std::to_string(rock_count));
  }
  const MeanFreePath analytic = mean_free_path(rocks, MfpMode::physical, diagonal, d0);
  const double density = analytic.moments.m0;  // hazard rocks per m^2
  const double q = rocks.exponent;
  const double big = d0 + 12.0 / q;  // larger rocks have probability below exp(-12)
  const double start = big;
  const double length = start + 30.0 * analytic.poisson_mean_distance + big;
  const double lane = diagonal + 2.0 * big;
  const double width = static_cast<double>(rock_count) / (density * length);
  const auto lanes = static_cast<std::int64_t>(width / lane);
  if (lanes < 10) throw InputError("Monte Carlo: too few rocks for ten traverses");

  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> ux(0.0, length);
  std::uniform_real_distribution<double> uy(0.0, width);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::exponential_distribution<double> tail(q);
  std::poisson_distribution<std::int64_t> count(density * length * width);
  const std::int64_t n = count(random);
  std::vector<double> first(static_cast<std::size_t>(lanes), length - start);
  for (std::int64_t k = 0; k < n; ++k) {
    // Diameter >= D0 from the law's density: exponential for the number law; for the area
    // law, exponential proposals accepted with probability (D0/D)^2.
    double d = d0 + tail(random);
    if (rocks.law == RockDistribution::Law::area) {
      while (u01(random) > (d0 / d) * (d0 / d))
        d = d0 + tail(random);
    }
    const double x = ux(random);
    const double y = uy(random);
    // Eq. 16 counts the rocks whose centres lie ahead of the start line (the vehicle rests on
    // hazard-free ground); one within D/2 ahead is touched at once.
    if (x < start) continue;
    const double hit = std::max(0.0, x - start - 0.5 * d);
    const double reach = 0.5 * (diagonal + d);
    const auto lo = static_cast<std::int64_t>(std::ceil((y - reach) / lane - 0.5));
    const auto hi = static_cast<std::int64_t>(std::floor((y + reach) / lane - 0.5));
    for (std::int64_t l = std::max<std::int64_t>(0, lo); l <= std::min(lanes - 1, hi); ++l) {
      auto& f = first[static_cast<std::size_t>(l)];
      f = std::min(f, hit);
    }
  }
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const double f : first) {
    sum += f;
    sum_sq += f * f;
  }
  MonteCarloResult r;
  r.samples = lanes;
  r.rocks = n;
  r.mean = sum / static_cast<double>(lanes);
  const double var = (sum_sq / static_cast<double>(lanes) - r.mean * r.mean) *
                     static_cast<double>(lanes) / static_cast<double>(lanes - 1);
  r.stderr_ = std::sqrt(std::max(0.0, var) / static_cast<double>(lanes));
  return r;
}

}  // namespace terramech
