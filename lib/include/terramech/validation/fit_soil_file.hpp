#pragma once
/// @file fit_soil_file.hpp
/// The soil file a fit writes (`terramech fit -o`): the start file's text with the fitted values
/// changed in place, in the units the start file wrote them in (docs/fit.md, "The fitted soil
/// file").

#include <string>

#include "terramech/validation/fit.hpp"

namespace terramech {

/// `start_text` (the start soil file, read from `origin`) with `id` set to `id`, `source` to
/// `source`, every fitted value of `fit` in the unit the start file wrote it in (bare numbers
/// where it had none; a missing `wong_reece` section is added with c1 and c2), and, when the fit
/// is identifiable, the standard error of every fitted parameter that can carry one
/// (SoilParameter::carries_uncertainty) as `uncertainty.<key>.sd` in the same unit (a
/// `plus_minus` entry of the start becomes `sd`). Comments, layout and every other
/// value stay as written.
/// @throws InputError when the start file cannot be edited in place (a one-line
///   `uncertainty: {...}` section that needs a new entry)
[[nodiscard]] std::string fitted_soil_text(const std::string& start_text, const std::string& origin,
                                           const SoilFit& fit, const std::string& id,
                                           const std::string& source);

}  // namespace terramech
