#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/report/curve.hpp"
#include "terramech/report/uncertainty.hpp"
#include "terramech/soil/soil_file.hpp"

namespace terramech {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Samples per block: the unit of work of a thread.
constexpr std::size_t kSampleBlock = 16;

// The figures of one case of one sample, in the column order of `case_columns`.
constexpr std::size_t kCaseColumns = 6;

// A sample's figures with the convention of Band: missing is the worst, +-infinity.
void case_columns(const VehiclePerformance& p, double* out) {
  const auto& op = p.operating_point;
  const bool ok = has_operating_figures(p);
  const bool power = ok && !op.power_unbounded;
  out[0] = p.immobilised ? -kInf : p.totals.max_drawbar_pull_to_weight;
  out[1] = ok ? op.slip : kInf;
  out[2] = ok && op.torque_per_driven_wheel ? *op.torque_per_driven_wheel : kInf;
  out[3] = power ? op.electrical_power : kInf;
  out[4] = power ? op.energy_per_metre : kInf;
  out[5] = ok && op.torque_per_driven_wheel ? mean_driven_torque(p) : kInf;
}

Band band_of(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  Band b;
  for (std::size_t k = 0; k < kBandLevels.size(); ++k) {
    const double q = quantile_type7(values, kBandLevels[k]);
    if (std::isfinite(q)) b.q[k] = q;
  }
  return b;
}

// Runs `work(k)` for every block k of `blocks` on `threads` threads; rethrows the first error.
template <class F>
void for_blocks(std::size_t blocks, unsigned threads, F&& work) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < blocks; k = next++) {
      try {
        work(k);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = blocks;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t)
    pool.emplace_back(worker);
  worker();
  for (auto& t : pool)
    t.join();
  if (error) std::rethrow_exception(error);
}

void check_samples(const UncertaintyRequest& request) {
  if (request.samples < 2) {
    throw InputError("uncertainty: the number of samples must be at least 2, got " +
                     std::to_string(request.samples));
  }
}

}  // namespace

std::vector<SampledParameter> sampled_parameters(const Soil& soil) {
  if (soil.uncertainty.empty()) {
    throw InputError("soil \"" + soil.id +
                     "\": no uncertainty entries to sample (give an uncertainty: section with "
                     "plus_minus or sd per parameter, docs/soils.md)");
  }
  std::vector<SampledParameter> out;
  Soil copy = soil;
  for (const auto& [key, u] : soil.uncertainty) {
    SampledParameter p;
    p.key = key;
    p.uncertainty = u;
    p.nominal = parameter_value(copy, key);
    const ParameterRange r = parameter_range(key);
    p.lower = r.lo;
    p.upper = r.hi;
    if (!u.standard_deviation) {
      p.lower = std::max(r.lo, p.nominal - u.value);
      p.upper = std::min(r.hi, p.nominal + u.value);
    }
    out.push_back(std::move(p));
  }
  return out;
}

double sample_value(const SampledParameter& p, double u) {
  if (p.uncertainty.value == 0.0) return p.nominal;
  double x = 0.0;
  if (p.uncertainty.standard_deviation) {
    const double s = p.uncertainty.value;
    const double fa = normal_cdf((p.lower - p.nominal) / s);
    const double fb = normal_cdf((p.upper - p.nominal) / s);
    x = p.nominal + s * normal_quantile(fa + u * (fb - fa));
  } else {
    x = p.lower + u * (p.upper - p.lower);
  }
  x = std::clamp(x, p.lower, p.upper);
  // Never an open end of the parameter's range.
  const ParameterRange r = parameter_range(p.key);
  if (r.lo_open && x <= r.lo) x = std::nextafter(r.lo, r.hi);
  if (r.hi_open && x >= r.hi) x = std::nextafter(r.hi, r.lo);
  return x;
}

Soil sampled_soil(const Soil& soil, const std::vector<SampledParameter>& parameters,
                  const double* u) {
  Soil s = soil;
  for (std::size_t d = 0; d < parameters.size(); ++d)
    parameter_value(s, parameters[d].key) = sample_value(parameters[d], u[d]);
  return s;
}

std::vector<Soil> sample_soils(const Soil& soil, const UncertaintyRequest& request) {
  check_samples(request);
  const std::vector<SampledParameter> params = sampled_parameters(soil);
  const std::vector<double> unit =
      unit_samples(request.samples, params.size(), request.method, request.seed);
  std::vector<Soil> out;
  out.reserve(request.samples);
  for (std::size_t k = 0; k < request.samples; ++k)
    out.push_back(sampled_soil(soil, params, &unit[k * params.size()]));
  return out;
}

double mean_driven_torque(const VehiclePerformance& p) {
  double sum = 0.0;
  int n = 0;
  for (const auto& e : p.elements) {
    if (e.driven && e.has_torque && e.on_ground) {
      sum += e.torque;
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

SoilBands soil_bands(const Vehicle& vehicle, const Soil& soil, const std::vector<double>& slopes,
                     const PerformanceOptions& options, const UncertaintyRequest& request,
                     bool curves) {
  check_samples(request);
  SoilBands bands;
  bands.parameters = sampled_parameters(soil);
  const std::size_t n = request.samples;
  const std::size_t dims = bands.parameters.size();
  const std::vector<double> unit = unit_samples(n, dims, request.method, request.seed);
  // The curves' lengths, from the nominal soil's curves (the same points for every sample).
  SoilCurves nominal_curves;
  if (curves)
    nominal_curves = soil_curves(vehicle, make_soil_model(soil, vehicle.gravity), options, slopes);
  const std::size_t c0 = nominal_curves.drawbar_pull_vs_slip.size();
  const std::size_t c1 = nominal_curves.drawbar_pull_vs_slope.size();
  const std::size_t c2 = nominal_curves.power_vs_slope.size();
  const std::size_t cases = slopes.size();
  // One row per sample: the maximum slope, each case's columns, then the curves' points.
  const std::size_t width = 1 + cases * kCaseColumns + c0 + c1 + c2;
  std::vector<double> table(n * width);
  std::vector<Status> verdicts(n * cases);
  const auto run_sample = [&](std::size_t k) {
    const SoilModel model =
        make_soil_model(sampled_soil(soil, bands.parameters, &unit[k * dims]), vehicle.gravity);
    double* row = &table[k * width];
    row[0] = max_climbable_slope(vehicle, model, options).slope;
    PerformanceOptions o = options;
    for (std::size_t c = 0; c < cases; ++c) {
      o.slope = slopes[c];
      const VehiclePerformance p = evaluate_vehicle(vehicle, model, o);
      case_columns(p, row + 1 + c * kCaseColumns);
      verdicts[k * cases + c] = status(p);
    }
    if (curves) {
      const SoilCurves sc = soil_curves(vehicle, model, options, slopes);
      double* at = row + 1 + cases * kCaseColumns;
      for (const auto& p : sc.drawbar_pull_vs_slip)
        *at++ = p.y;
      for (const auto& p : sc.drawbar_pull_vs_slope)
        *at++ = p.y;
      for (const auto& p : sc.power_vs_slope)
        *at++ = p.valid ? p.y : kInf;
    }
  };
  const std::size_t blocks = (n + kSampleBlock - 1) / kSampleBlock;
  unsigned threads = request.threads != 0 ? request.threads : std::thread::hardware_concurrency();
  threads = static_cast<unsigned>(std::clamp<std::size_t>(threads, 1, blocks));
  std::size_t done = 0;
  std::mutex progress_mutex;
  for_blocks(blocks, threads, [&](std::size_t b) {
    const std::size_t end = std::min(n, (b + 1) * kSampleBlock);
    for (std::size_t k = b * kSampleBlock; k < end; ++k)
      run_sample(k);
    if (request.progress) {
      const std::lock_guard lock(progress_mutex);
      done += end - b * kSampleBlock;
      request.progress(done, n);
    }
  });
  std::vector<double> column(n);
  const auto band_at = [&](std::size_t j) {
    for (std::size_t k = 0; k < n; ++k)
      column[k] = table[k * width + j];
    return band_of(column);
  };
  bands.max_slope = band_at(0);
  for (std::size_t c = 0; c < cases; ++c) {
    CaseBands cb;
    const std::size_t j = 1 + c * kCaseColumns;
    cb.drawbar_pull_to_weight = band_at(j);
    cb.slip = band_at(j + 1);
    cb.torque = band_at(j + 2);
    cb.electrical_power = band_at(j + 3);
    cb.energy_per_metre = band_at(j + 4);
    cb.mean_torque = band_at(j + 5);
    for (std::size_t k = 0; k < n; ++k)
      cb.status_share[static_cast<std::size_t>(verdicts[k * cases + c])] += 1.0;
    for (double& share : cb.status_share)
      share /= static_cast<double>(n);
    bands.cases.push_back(cb);
  }
  if (curves) {
    CurveBands cv;
    std::size_t j = 1 + cases * kCaseColumns;
    const auto fill = [&](const std::vector<CurvePoint>& nominal, std::vector<CurvePoint>& low,
                          std::vector<CurvePoint>& high) {
      for (const CurvePoint& p : nominal) {
        const Band b = band_at(j++);
        low.push_back({p.x, b.q[0].value_or(0.0), b.q[0].has_value()});
        high.push_back({p.x, b.q[2].value_or(0.0), b.q[2].has_value()});
      }
    };
    fill(nominal_curves.drawbar_pull_vs_slip, cv.drawbar_pull_vs_slip_low,
         cv.drawbar_pull_vs_slip_high);
    fill(nominal_curves.drawbar_pull_vs_slope, cv.drawbar_pull_vs_slope_low,
         cv.drawbar_pull_vs_slope_high);
    fill(nominal_curves.power_vs_slope, cv.power_vs_slope_low, cv.power_vs_slope_high);
    bands.curves = std::move(cv);
  }
  return bands;
}

}  // namespace terramech
