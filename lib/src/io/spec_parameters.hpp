#pragma once
// The parameters of a command-line law, "golombek:k=0.1" or "sfd:c=0.08,b=2": every key given
// once, none unknown, each a finite number.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace terramech::detail {

/// The values of `keys` in `list` ("a=1,b=2"), from `spec` given to `option`; `allowed` is the
/// list of forms shown in errors.
/// @throws InputError for a missing, repeated, unknown or non-numeric parameter
[[nodiscard]] std::map<std::string, double, std::less<>> spec_parameters(
    std::string_view list, const std::vector<std::string_view>& keys, std::string_view spec,
    std::string_view option, std::string_view allowed);

}  // namespace terramech::detail
