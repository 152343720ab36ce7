#include "terramech/app/fit.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/soil/soil_database.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/soil/soil_parameters.hpp"
#include "terramech/validation/compare.hpp"
#include "terramech/validation/fit_document.hpp"
#include "terramech/validation/fit_soil_file.hpp"

namespace terramech::app {
namespace {

const std::array<QuantityKind, 3> kQuantityKinds = {QuantityKind::force, QuantityKind::torque,
                                                    QuantityKind::length};

std::string trimmed_key(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::vector<std::string> parse_keys(const std::string& text) {
  std::vector<std::string> keys;
  std::istringstream in(text);
  std::string key;
  while (std::getline(in, key, ',')) {
    key = trimmed_key(key);
    if (key.empty()) {
      throw InputError(spelled("--params") + ": an empty key in \"" + one_line(text) +
                       "\" (give KEY,KEY,..., e.g. shear.friction_angle,bekker.k_phi)");
    }
    if (find_soil_parameter(key) == nullptr) {
      throw InputError(spelled("--params") + ": \"" + one_line(key) +
                       "\" is not a soil parameter (allowed: " + soil_parameter_list() + ")");
    }
    keys.push_back(key);
  }
  if (keys.empty())
    throw InputError(spelled("--params") + ": no key given (e.g. shear.friction_angle)");
  return keys;
}

std::size_t quantity_index(const std::string& name) {
  for (std::size_t q = 0; q < 3; ++q) {
    if (kFitQuantities[q] == name) return q;
  }
  throw InputError(spelled("--error") + ": unknown quantity \"" + one_line(name) +
                   "\" (allowed: drawbar_pull, torque, sinkage)");
}

// The start soil file's text with --fix applied, as `soil set` applies values, and its soil.
std::pair<std::string, Soil> start_soil(const FitInputs& o, const std::vector<std::string>& keys,
                                        const std::filesystem::path& path) {
  std::string text = read_input_file(path);
  const std::string origin = path.string();
  const std::string id = path.stem().string();
  Soil soil = parse_soil(text, origin, id);
  const Assignments fixes = parse_assignments(o.fix);
  for (const auto& [key, value] : fixes) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
      throw InputError(spelled("--fix") + " " + key + ": also in " + spelled("--params") +
                       "; a parameter is fitted or fixed, "
                       "not both");
    }
  }
  try {
    text = with_assignments(text, fixes, origin);
    soil = parse_soil(text, origin, id);
  } catch (const InputError& e) {
    throw InputError(spelled("--fix") + ": " + std::string(e.what()));
  }
  return {text, soil};
}

// The id of the fitted soil: the -o file's name, which the soil reader requires.
std::string fitted_id(const std::string& output, const Soil& start) {
  if (output.empty()) return start.id;
  const std::string id = std::filesystem::path(output).stem().string();
  check_id(id, spelled("-o") + ": the file's name, the fitted soil's id,");
  return id;
}

}  // namespace

Fields fields(FitInputs& o) {
  return fields(o.soil) +
         Fields{{.name = "data",
                 .kind = FieldKind::path,
                 .target = &o.data,
                 .help = "Path to the test data CSV (the compare format, docs/json.md)",
                 .required = true},
                model_field(o.model),
                bulldozing_field(o.bulldozing),
                {.name = "params",
                 .target = &o.params,
                 .help = "Soil keys to fit, comma-separated (the keys of `soil set`), e.g. "
                         "shear.friction_angle,shear.shear_deformation_modulus",
                 .required = true},
                {.name = "fix",
                 .target = &o.fix,
                 .help = "KEY=VALUE set on the start soil before the fit, with its unit as in "
                         "`soil set` (repeatable), e.g. --fix \"shear.cohesion=0.2 kPa\""},
                {.name = "error",
                 .target = &o.errors,
                 .help = "QUANTITY=VALUE, the measurement error of drawbar_pull, torque or "
                         "sinkage with its unit (repeatable; default: the spread of the data), "
                         "e.g. --error \"drawbar_pull=1 N\""},
                {.name = "starts",
                 .kind = FieldKind::whole,
                 .target = &o.starts,
                 .help = "Local searches from different starts (1 to 100)",
                 .shown_default = "8"},
                {.name = "errors",
                 .target = &o.error_method,
                 .help = "How the standard errors are estimated: gauss-newton (the covariance "
                         "at the optimum), jackknife (leave one tested slip out) or bootstrap "
                         "(tests resampled; --samples)",
                 .choices = {"gauss-newton", "jackknife", "bootstrap"},
                 .shown_default = "gauss-newton"},
                {.name = "samples",
                 .kind = FieldKind::whole,
                 .target = &o.samples,
                 .help = "Resamples of --errors bootstrap (10 to 10000)",
                 .shown_default = "200"}};
}

FitRun fit(FitInputs o, const std::string& output,
           const std::function<void(int done, int total)>& progress) {
  check(fields(o));
  FitRun r;
  FitOptions opts;
  if (o.model.starts_with("test-data:")) {
    throw InputError(spelled("--model") + " " + one_line(o.model) +
                     ": measured curves have no soil parameters to fit; use " + spelled("--model") +
                     " wong-reece "
                     "or bekker");
  }
  r.model = parse_model(o.model).model;
  opts.model = r.model;
  opts.bulldozing = parse_bulldozing(o.bulldozing);
  opts.keys = parse_keys(o.params);
  if (!o.starts.empty()) {
    opts.starts = static_cast<int>(option_in_range(spelled("--starts"), o.starts,
                                                   QuantityKind::dimensionless, 1.0, 100.0, true));
    if (opts.starts != std::stod(o.starts)) {
      throw InputError(spelled("--starts") + ": must be a whole number from 1 to 100, got \"" +
                       one_line(o.starts) + "\"");
    }
  }
  opts.error_method = o.error_method == "jackknife"   ? FitErrorMethod::jackknife
                      : o.error_method == "bootstrap" ? FitErrorMethod::bootstrap
                                                      : FitErrorMethod::gauss_newton;
  if (!o.samples.empty()) {
    if (opts.error_method != FitErrorMethod::bootstrap) {
      throw InputError(spelled("--samples") + ": only with " + spelled("--errors") + " bootstrap");
    }
    const double n = option_in_range(spelled("--samples"), o.samples, QuantityKind::dimensionless,
                                     10.0, 10000.0, true);
    if (n != std::floor(n)) {
      throw InputError(spelled("--samples") + ": must be a whole number from 10 to 10000, got \"" +
                       one_line(o.samples) + "\"");
    }
    opts.bootstrap_samples = static_cast<int>(n);
  }
  for (const auto& [name, value] : parse_assignments(o.errors)) {
    const std::size_t q = quantity_index(name);
    opts.errors[q] =
        option_in_range(spelled("--error") + " " + name, value, kQuantityKinds[q], 0.0, 1e9);
  }
  const std::filesystem::path soil_path = find_soil_path(o.soil);
  note_input(o.data);
  auto [start_text, start] = start_soil(o, opts.keys, soil_path);
  r.start = start;
  const std::string id = fitted_id(output, r.start);
  r.tests = load_wheel_tests(o.data);
  opts.progress = progress;
  try {
    r.fit = fit_soil(r.start, r.tests, opts);
  } catch (const InputError& e) {
    // The data's errors name its file; the others are the parameters'.
    const std::string what = e.what();
    const bool data = what.starts_with(r.tests.origin + ":");
    throw InputError((data ? spelled("--data") + " " : spelled("--params") + " ") + what);
  }
  std::string keys;
  for (const auto& k : opts.keys)
    keys += (keys.empty() ? "" : ", ") + k;
  std::string source = "terramech fit (" + model_word(r.model) + ") of ";
  source += keys;
  source += " to ";
  source += r.tests.origin;
  source += "; start: ";
  source += r.start.source;
  const std::string origin = output.empty() ? "the fitted soil" : output;
  r.fitted_text = fitted_soil_text(start_text, soil_path.string(), r.fit, id, source);
  // The statistics after the fit are those of the file as written, so that `compare` on it
  // reproduces them.
  const Soil fitted = parse_soil(r.fitted_text, origin);
  r.before = compare_models(r.start, r.tests, {r.model}, opts.bulldozing).front();
  r.after = compare_models(fitted, r.tests, {r.model}, opts.bulldozing).front();
  if (!output.empty() && r.fit.identifiable) {
    for (const auto& p : r.fit.parameters) {
      if (find_soil_parameter(p.key)->carries_uncertainty) continue;
      r.fit.warnings.push_back(p.key + ": its standard error is not written to " + output +
                               " (a soil file carries the uncertainty of density, bekker.* and "
                               "shear.* only)");
    }
  }
  if (!output.empty() && !r.fit.identifiable) {
    r.fit.warnings.push_back(spelled("-o") + ": " + output +
                             " not written: the data cannot identify the parameters");
  }
  return r;
}

Document fit_document(const FitRun& r, const std::string& format) {
  return format == "json" ? document_in(format, fit_json(r), {})
                          : document_in(format, {}, fit_text(r));
}

}  // namespace terramech::app
