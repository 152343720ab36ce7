#pragma once
/// @file mfp.hpp
/// `mfp`: the mean free path among rocks (RMPET section 3.2; docs/models.md), from a vehicle
/// or a diagonal and a rock site, with the seed's Fig. 5 table, a scale sweep and a Monte Carlo
/// check on request.

#include <string>

#include "terramech/app/document.hpp"
#include "terramech/app/fields.hpp"

namespace terramech::app {

/// The inputs of `mfp`, as given (quantities with their units).
struct MfpInputs {
  std::string vehicle;
  std::string vehicle_dir;
  std::string diagonal;
  std::string length;
  std::string max_rock_height;
  std::string min_diameter;
  std::string rocks = "vl2";
  std::string heights;
  std::string mode = "physical";
  std::string friction = "0.7";
  bool table = false;
  std::string area = "25";
  bool scale_sweep = false;
  std::string monte_carlo;  ///< empty unless a Monte Carlo check is asked for
  std::string seed = "1";   ///< a whole number, 0 to 2^64 - 1
};

/// The formats of `mfp`, the default first.
inline const std::vector<std::string> kMfpFormats{"text", "json", "csv"};

/// The table of MfpInputs.
[[nodiscard]] Fields fields(MfpInputs& inputs);

/// The mean free path as a document in `format` (one of kMfpFormats).
/// @throws InputError for bad input
[[nodiscard]] Document mfp(MfpInputs inputs, const std::string& format);

}  // namespace terramech::app
