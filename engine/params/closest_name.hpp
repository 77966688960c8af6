#pragma once
// "Did you mean": the known name closest to a misspelt one.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace isac::params {

// The candidate meant by `name`: the one a name of the paper's or the
// docs' notation stands for (p_max, Gamma, d_min, DDPG, ...) when it is a
// candidate; else the closest in edit distance with case ignored, so that
// the figures' "BFWOT" finds "bfwot" (ties: the first).
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace isac::params
