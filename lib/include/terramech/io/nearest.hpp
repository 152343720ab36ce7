#pragma once
/// @file nearest.hpp
/// "Did you mean ...?": the one edit distance and nearest-word rule of every suggestion (the
/// YAML loaders' key names, the soil and vehicle look-ups, the CLI's option names).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace terramech {

/// The optimal-string-alignment distance between `a` and `b`: insertions, deletions,
/// substitutions and transpositions of two adjacent characters, each 1 (`fromat` is 1 from
/// `format`).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest of `candidates` to `word` within `max_distance` edits (the first of equals), or
/// "" when none is that close. By default `max(2, |word| / 3)`.
[[nodiscard]] std::string nearest(std::string_view word, const std::vector<std::string>& candidates,
                                  std::size_t max_distance);
[[nodiscard]] std::string nearest(std::string_view word,
                                  const std::vector<std::string>& candidates);

}  // namespace terramech
