#pragma once
/// @file quantity.hpp
/// The one quantity parser of terramech: text such as `81.3 cm`, `0.99 kN/m^(n+1)`, `28 deg` or
/// `15 %` becomes an SI `double`. Every loader and every command-line option goes through it, so
/// units are converted at the edges and nowhere else.
///
/// Dimensions are checked: asking for a length and getting `28 deg` is an error. The sinkage
/// moduli of Bekker's equation have units that depend on the exponent `n`; they are written with
/// a symbolic exponent (`kN/m^(n+1)`, `lb/in^(n+2)`) and converted for the soil's `n`.
///
/// Units understood (SI prefixes k, M, c, m on m, N, Pa, g, W, J as usual):
///   length m, cm, mm, km, in, ft; angle rad, deg (also `°`); pressure Pa, kPa, MPa, psi;
///   force N, kN, lbf, lb (pound-force); mass kg, g, t, lbm; time s, min, h; speed m/s, km/h;
///   power W, kW; energy J, kJ, Wh; angular speed rad/s, deg/s, rpm; `%` (one hundredth). Products
///   are written with a space, `*` or `·` (`N m`), quotients with `/`, powers with `^` (`m^3`,
///   `m^(n+1)`).

#include <optional>
#include <string>
#include <string_view>

namespace terramech {

/// The physical kind of a value, fixing the SI unit it is converted to.
enum class QuantityKind {
  dimensionless,       ///< a pure number [-]; `%` is allowed
  length,              ///< [m]
  angle,               ///< [rad]
  pressure,            ///< [Pa]
  force,               ///< [N]
  mass,                ///< [kg]
  density,             ///< [kg/m^3]
  acceleration,        ///< [m/s^2]
  speed,               ///< [m/s]
  torque,              ///< [N m]
  power,               ///< [W]
  angular_speed,       ///< [rad/s]; `rpm` is allowed
  energy_per_length,   ///< [J/m] = [N]
  force_per_volume,    ///< [N/m^3] (Reece's k_2, a unit weight)
  area,                ///< [m^2]
  volume,              ///< [m^3]
  time,                ///< [s]
  cohesive_modulus,    ///< Bekker k_c [N/m^(n+1)]
  frictional_modulus,  ///< Bekker k_phi [N/m^(n+2)]
};

/// The name of a kind with its SI unit, for messages (`"length [m]"`).
[[nodiscard]] std::string describe(QuantityKind kind);

/// How a value without a unit is read.
enum class BareNumber {
  rejected,  ///< files: every dimensional value must carry its unit
  si,        ///< command line: a bare number is in the SI unit, except angles, which are degrees
};

/// Parses `text` as a quantity of `kind` and returns it in SI units.
/// @param text a number, optionally followed by a unit (`"81.3 cm"`, `"0.2"`, `"15 %"`)
/// @param kind what the value is; fixes the target SI unit and the allowed units
/// @param bare how a number without a unit is read
/// @param sinkage_exponent the soil's `n` [-]; needed only for the Bekker moduli, whose units
///        depend on it
/// @throws InputError naming the text, what was expected and how to write it
[[nodiscard]] double parse_quantity(std::string_view text, QuantityKind kind, BareNumber bare,
                                    std::optional<double> sinkage_exponent = std::nullopt);

/// A short example of a valid value of `kind`, for error messages (`"81.3 cm"`).
[[nodiscard]] std::string example_for(QuantityKind kind);

}  // namespace terramech
