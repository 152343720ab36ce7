#include "io/spec_parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "terramech/error.hpp"

namespace terramech::detail {

std::map<std::string, double, std::less<>> spec_parameters(
    std::string_view list, const std::vector<std::string_view>& keys, std::string_view spec,
    std::string_view option, std::string_view allowed) {
  const std::string where = std::string(option) + ": ";
  const std::string context = " in \"" + std::string(spec) + "\" (" + std::string(allowed) + ")";
  std::map<std::string, double, std::less<>> values;
  std::size_t pos = 0;
  while (!list.empty() && pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string_view item = list.substr(pos, comma - pos);
    pos = comma + 1;
    const std::size_t eq = item.find('=');
    const std::string_view key = item.substr(0, eq);
    if (eq == std::string_view::npos || std::find(keys.begin(), keys.end(), key) == keys.end()) {
      throw InputError(where + "unknown parameter \"" + std::string(item) + "\"" + context);
    }
    if (values.contains(key)) {
      throw InputError(where + "parameter " + std::string(key) + " given twice" + context);
    }
    double v = 0.0;
    const auto value = item.substr(eq + 1);
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc{} || ptr != value.data() + value.size() ||
        !std::isfinite(v)) {
      throw InputError(where + "\"" + std::string(value) + "\" is not a number" + context);
    }
    values.emplace(key, v);
  }
  for (const std::string_view key : keys) {
    if (!values.contains(key)) {
      throw InputError(where + "\"" + std::string(spec) + "\" lacks " + std::string(key) + "= (" +
                       std::string(allowed) + ")");
    }
  }
  return values;
}

}  // namespace terramech::detail
