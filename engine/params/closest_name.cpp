#include "engine/params/closest_name.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>
#include <utility>

namespace isac::params {
namespace {

// Names that docs/model.md, the paper and the figures use for what a key or
// an algorithm is called here; lower case, '-' and ' ' read as '_'.
constexpr std::array<std::pair<std::string_view, std::string_view>, 33> kAliases{{
    {"p_max", "p_max_dbm"},
    {"pmax", "p_max_dbm"},
    {"power", "p_max_dbm"},
    {"gamma", "crb_threshold"},
    {"crb", "crb_threshold"},
    {"crb_max", "crb_threshold"},
    {"alpha0", "alpha0_db"},
    {"noise", "noise_dbm"},
    {"noise_power", "noise_dbm"},
    {"sigma2", "noise_dbm"},
    {"rcs", "rcs_dbsm"},
    {"m", "antennas"},
    {"u", "uavs"},
    {"n", "slots"},
    {"t", "horizon"},
    {"e_max", "energy_budget"},
    {"d_min", "separation_min"},
    {"h_min", "altitude_min"},
    {"h_max", "altitude_max"},
    {"v_max", "speed_max"},
    {"v_min", "speed_min"},
    {"a_max", "speed_max_3d"},
    {"cluster_centers", "cluster_centres"},
    {"episodes", "rl_episodes"},
    {"agents", "rl_agents"},
    {"hidden", "rl_hidden"},
    {"realisations", "realizations"},
    {"n_realizations", "realizations"},
    {"ddpg", "proposed"},
    {"bcd", "proposed"},
    {"two_bf", "twobf"},
    {"fixed_beams", "fixed"},
    {"straight_line", "bfwot"},
}};

std::string folded(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '-' || c == ' ') c = '_';
  }
  return out;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above_cell = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above_cell;
    }
  }
  return row[b.size()];
}

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // Beyond its first characters a name is far from every candidate anyway;
  // the cut bounds the work on a hostile input (a key of megabytes).
  constexpr std::size_t kCompared = 100;
  const std::string key = folded(name.substr(0, kCompared));
  for (const auto& [alias, meant] : kAliases)
    if (key == alias && std::find(candidates.begin(), candidates.end(), meant) != candidates.end())
      return std::string(meant);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(key, folded(c));
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace isac::params
