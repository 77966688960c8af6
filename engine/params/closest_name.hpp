#pragma once
// "Did you mean": the known name closest to a misspelt one.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace isac::params {

// The candidate closest to `name` in edit distance (ties: the first).
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace isac::params
