#include "terramech/app/report.hpp"

#include <algorithm>
#include <numbers>
#include <thread>
#include <vector>

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/rocks/rock_site.hpp"
#include "terramech/units/angle.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace terramech::app {

namespace {

DimensioningFactors parse_factors(const std::vector<std::string>& overrides) {
  DimensioningFactors f;
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double* target = key == "max_torque"        ? &f.max_torque
                     : key == "mean_torque"     ? &f.mean_torque
                     : key == "mean_power"      ? &f.mean_power
                     : key == "specific_energy" ? &f.specific_energy
                     : key == "slip"            ? &f.slip
                     : key == "margin"          ? &f.margin
                                                : nullptr;
    if (eq == std::string::npos || target == nullptr) {
      throw InputError(spelled("--factor") +
                       ": must be KEY=VALUE with KEY max_torque, mean_torque, "
                       "mean_power, specific_energy, slip or margin, got \"" +
                       one_line(item) + "\"");
    }
    *target = option_in_range(spelled("--factor") + " " + key, item.substr(eq + 1),
                              QuantityKind::dimensionless, 0.0, 10.0, true);
  }
  return f;
}

// One value of the vehicle file replaced by a what-if option.
struct Override {
  std::string key;  // body, gravity or mass
  json::Value file, used;
  std::string text;  // "mass 950 kg (file: 899 kg)"
};

// Applies `report --body/--gravity/--mass` to `v` (SI: gravity [m/s^2], mass [kg]); returns
// what was replaced, in that order.
// @throws InputError for a value out of range
std::vector<Override> apply_what_if(const ReportInputs& o, Vehicle& v) {
  std::vector<Override> done;
  auto gravity_changed = [&](double g, const std::string& body) {
    if (body != v.body) {
      done.push_back({"body", v.body, body, "body " + body + " (file: " + v.body + ")"});
    }
    done.push_back({"gravity", v.gravity, g,
                    "g = " + format_number(g, 6) + " m/s^2 (file: " + format_number(v.gravity, 6) +
                        " m/s^2)"});
    v.gravity = g;
    v.body = body;
  };
  if (!o.body.empty()) gravity_changed(body_gravity(o.body), o.body);
  if (!o.gravity.empty()) {
    gravity_changed(
        option_in_range(spelled("--gravity"), o.gravity, QuantityKind::acceleration, 0.0, 100.0),
        "custom");
  }
  if (!o.mass.empty()) {
    // The range of a vehicle file's mass: 1 g to 10,000 t.
    const double m =
        option_in_range(spelled("--mass"), o.mass, QuantityKind::mass, 1e-3, 1e7, true);
    done.push_back(
        {"mass", v.mass, m,
         "mass " + format_number(m, 6) + " kg (file: " + format_number(v.mass, 6) + " kg)"});
    v.mass = m;
  }
  return done;
}

// The most evaluations (samples x soils x slopes) `--uncertainty` may ask for, and the
// measured cost of one on one core of the test machine [s] (docs/models.md, section 14): a
// sampled case is a whole report case (operating point and maximum slope), so the stress
// integrals of Wong-Reece cost about 800 times the closed form's.
constexpr double kMaxSampledCases = 1e7;
constexpr double kMaxWongReeceSampledCases = 2e4;
constexpr double kSampledCaseSeconds = 6e-5;
constexpr double kWongReeceSampledCaseSeconds = 5e-2;

// `seconds` in words: "40 s", "12 min", "3.5 h".
std::string duration_words(double seconds) {
  if (seconds < 120.0) return format_number(seconds, 2) + " s";
  if (seconds < 7200.0) return format_number(seconds / 60.0, 2) + " min";
  return format_number(seconds / 3600.0, 2) + " h";
}

// Refuses `samples` over the cases of `request` when they would run longer than the documented
// bound, saying how long they would take.
void check_uncertainty_work(const ReportRequest& request, std::size_t samples) {
  const bool integrals = request.options.model == WheelModel::wong_reece;
  const double bound = integrals ? kMaxWongReeceSampledCases : kMaxSampledCases;
  const double cost = integrals ? kWongReeceSampledCaseSeconds : kSampledCaseSeconds;
  const double cases = static_cast<double>(request.soils.size() * request.slopes.size());
  const double work = static_cast<double>(samples) * cases;
  if (work <= bound) return;
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const auto count = [](std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
  };
  throw InputError(spelled("--uncertainty") + ": " + count(samples, "sample") + " x " +
                   count(request.soils.size(), "soil") + " x " +
                   count(request.slopes.size(), "slope") + " = " + format_number(work, 3) +
                   " sampled cases would take about " +
                   duration_words(work * cost / static_cast<double>(cores)) + " on " +
                   std::to_string(cores) + " cores; at most " + format_number(bound, 3) +
                   (integrals ? " with Wong-Reece wheels (" + spelled("--model") +
                                    " bekker allows " + format_number(kMaxSampledCases, 3) + ")"
                              : "") +
                   ": give fewer samples, soils or slopes");
}

}  // namespace

Fields fields(ReportInputs& o) {
  return {{.name = "VEHICLE",
           .kind = FieldKind::path,
           .target = &o.vehicle,
           .help = "Vehicle id (in the vehicle directory) or path",
           .required = true},
          {.name = "vehicle_dir",
           .kind = FieldKind::path,
           .target = &o.vehicle_dir,
           .help = "Vehicle directory (default: $TERRAMECH_VEHICLE_DIR, then the project's "
                   "vehicles/)"},
          {.name = "body",
           .target = &o.body,
           .help = "What-if: the vehicle on this body (its gravity) instead of the vehicle file's",
           .choices = {"earth", "mars", "moon"},
           .excludes = {"gravity"}},
          {.name = "gravity",
           .kind = FieldKind::quantity,
           .target = &o.gravity,
           .help = "What-if: this gravity instead of the vehicle file's, e.g. 3.71 m/s^2 (bare "
                   "number: m/s^2)",
           .quantity = QuantityKind::acceleration,
           .excludes = {"body"}},
          {.name = "mass",
           .kind = FieldKind::quantity,
           .target = &o.mass,
           .help = "What-if: this mass instead of the vehicle file's, e.g. 950 kg (bare: kg)",
           .quantity = QuantityKind::mass},
          {.name = "soil",
           .kind = FieldKind::path,
           .target = &o.soils,
           .help = "Soil id or path; repeat to compare soils",
           .required = true},
          {.name = "soil_dir",
           .kind = FieldKind::path,
           .target = &o.soil_dir,
           .help = "Soil directory (default: $TERRAMECH_SOIL_DIR, then the project's soils/)"},
          {.name = "slope",
           .kind = FieldKind::quantity,
           .target = &o.slope,
           .help = "Uphill slope, or a range start:stop:step (bare: deg)",
           .quantity = QuantityKind::angle,
           .shown_default = "0"},
          {.name = "speed",
           .kind = FieldKind::quantity,
           .target = &o.speed,
           .help = "Vehicle speed for power (bare: m/s)",
           .quantity = QuantityKind::speed,
           .shown_default = default_speed_text()},
          {.name = "slip",
           .kind = FieldKind::quantity,
           .target = &o.slip,
           .help = "Evaluate every driven element at this slip instead of the operating point"},
          {.name = "slip_limit",
           .kind = FieldKind::quantity,
           .target = &o.slip_limit,
           .help = "Largest operating slip: an operating point needs a balance at or below it, "
                   "and the maximum slope is where that stops",
           .shown_default = "0.8"},
          {.name = "efficiency",
           .kind = FieldKind::quantity,
           .target = &o.efficiency,
           .help = "Drive efficiency, mechanical to electrical",
           .shown_default = "1"},
          {.name = "other_resistance",
           .kind = FieldKind::quantity,
           .target = &o.other_resistance,
           .help = "Other motion resistance as a fraction of the normal load (e.g. 0.05)",
           .shown_default = "0"},
          {.name = "no_multipass",
           .kind = FieldKind::flag,
           .target = &o.no_multipass,
           .help = "Evaluate following wheels on virgin soil (no rut compaction)",
           .excludes = {"multipass"}},
          {.name = "multipass",
           .kind = FieldKind::flag,
           .target = &o.multipass,
           .help = "Following wheels in the ruts of those ahead: the default, and over a vehicle "
                   "file's evaluation section that says otherwise; Bekker and measured (test-data) "
                   "wheels only: the default wong-reece model has no ruts, every wheel on virgin "
                   "soil",
           .excludes = {"no_multipass"}},
          {.name = "equilibrium",
           .target = &o.equilibrium,
           .help = "Operating point: common (one slip for every driven element) or local (each "
                   "driven element balances the resistance on it, as in RPAT; where one cannot "
                   "alone, all push at one slip)",
           .choices = {"common", "local"},
           .shown_default = default_equilibrium_text()},
          model_field(o.model),
          bulldozing_field(o.bulldozing),
          {.name = "rocks",
           .target = &o.rocks,
           .help = "Rock distribution for the mean free path (as in mfp); default vl2 for a "
                   "vehicle on Mars, none elsewhere"},
          {.name = "uncertainty",
           .kind = FieldKind::whole,
           .target = &o.uncertainty,
           .help = "Sample the soil's uncertainty entries N times (2 to 1000000) and report the "
                   "P5, P50 and P95 of every figure; every soil needs uncertainty entries"},
          {.name = "seed",
           .kind = FieldKind::whole,
           .target = &o.seed,
           .help = "Seed of the uncertainty sampling (0 to 2^53)",
           .shown_default = "1"},
          {.name = "sampling",
           .target = &o.sampling,
           .help = "Uncertainty sampling: latin-hypercube or monte-carlo",
           .choices = {"latin-hypercube", "monte-carlo"},
           .shown_default = "latin-hypercube"},
          {.name = "dimensioning",
           .kind = FieldKind::flag,
           .target = &o.dimensioning,
           .help = "Add RPAT's dimensioning: the worst case over the cases (the P95 with "
                   "--uncertainty) plus RPAT Table 2's uncertainty factors and a 15 % margin"},
          {.name = "factor",
           .target = &o.factors,
           .help = "Override a dimensioning factor, KEY=VALUE with KEY max_torque, mean_torque, "
                   "mean_power, specific_energy, slip or margin (e.g. max_torque=30%); repeat"}};
}

ReportRequest make_report_request(const ReportInputs& given) {
  return make_report_request(given, find_vehicle(given.vehicle, given.vehicle_dir), std::nullopt);
}

ReportRequest make_report_request(const ReportInputs& given, Vehicle vehicle,
                                  std::optional<std::vector<Soil>> soils) {
  ReportRequest request;
  request.vehicle = std::move(vehicle);
  const std::vector<Override> overrides = apply_what_if(given, request.vehicle);
  if (!overrides.empty()) {
    // The report's heading names the vehicle: it says which figures are a what-if.
    std::string changed;
    for (const Override& x : overrides)
      changed += (changed.empty() ? "" : ", ") + x.text;
    request.vehicle.name += " - what-if: " + changed + "; every figure uses these values";
    for (const Override& x : overrides)
      request.what_if.push_back({x.key, x.file, x.used});
  }
  const ReportInputs& o = given;
  if (soils) {
    request.soils = std::move(*soils);
  } else {
    for (const auto& s : o.soils)
      request.soils.push_back(find_soil(s, o.soil_dir));
  }
  request.slopes = parse_values(spelled("--slope"), o.slope, QuantityKind::angle, 100000);
  for (const double s : request.slopes) {
    if (!(s >= 0.0 && s <= 80.0 * units::kRadiansPerDegree)) {
      throw InputError(spelled("--slope") + ": must be in [0, 80] deg (uphill), got \"" + o.slope +
                       "\"");
    }
  }
  PerformanceOptions& p = request.options;
  apply_evaluation_inputs({.wheel = {o.model, o.bulldozing, o.slip_limit, o.efficiency},
                           .speed = o.speed,
                           .equilibrium = o.equilibrium,
                           .no_multipass = o.no_multipass,
                           .multipass = o.multipass,
                           .other_resistance = o.other_resistance},
                          request.vehicle, p);
  if (!o.slip.empty()) {
    p.slip =
        option_in_range(spelled("--slip"), o.slip, QuantityKind::dimensionless, 0.0, 1.0, true);
  }
  if (!o.rocks.empty()) request.rocks = parse_rock_site(o.rocks);
  if (o.uncertainty.empty() && !(o.seed.empty() && o.sampling.empty())) {
    throw InputError(std::string(o.seed.empty() ? spelled("--sampling") : spelled("--seed")) +
                     " goes with " + spelled("--uncertainty") + " N");
  }
  if (!o.uncertainty.empty()) {
    UncertaintyRequest u;
    u.samples = whole_number_option(spelled("--uncertainty"), o.uncertainty, 2, 1'000'000);
    if (!o.seed.empty()) u.seed = whole_number_option(spelled("--seed"), o.seed, 0, 1ULL << 53);
    u.method =
        o.sampling == "monte-carlo" ? SamplingMethod::monte_carlo : SamplingMethod::latin_hypercube;
    check_uncertainty_work(request, u.samples);
    request.uncertainty = u;
  }
  if (!o.factors.empty() && !o.dimensioning) {
    throw InputError(spelled("--factor") + " goes with " + spelled("--dimensioning"));
  }
  if (o.dimensioning) request.dimensioning = parse_factors(o.factors);
  return request;
}

}  // namespace terramech::app
