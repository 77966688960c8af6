#include "engine/io/results_stack.hpp"

#include <cstdio>
#include <set>

#include "engine/io/results_error.hpp"

namespace isac::io {

KeyColumns::KeyColumns(const std::vector<const ResultsManifest*>& files,
                       const std::vector<std::string>& paths, StackedKeys which) {
  // Keys in the order the points store them (the order of
  // docs/job-files.md), the seed last.
  std::set<std::string> known, swept;
  std::vector<std::string> order;
  std::vector<std::vector<nlohmann::json>> points(files.size());
  for (std::size_t f = 0; f < files.size(); ++f) {
    const ResultsManifest& m = *files[f];
    for (const SweptColumn& c : m.swept) swept.insert(c.key);
    for (std::size_t p = 0; p < m.point_json.size(); ++p) {
      // Ordered for the column order; every point of a file has the same keys.
      const auto point = nlohmann::ordered_json::parse(m.point_json[p], nullptr, false);
      if (!point.is_object())
        throw ResultsFileError(paths.at(f), "is damaged: point " + std::to_string(p) +
                                                " of /point_json is not a JSON object");
      if (p == 0)
        for (const auto& item : point.items())
          if (known.insert(item.key()).second) order.push_back(item.key());
      nlohmann::json& values = points[f].emplace_back(nlohmann::json::parse(m.point_json[p]));
      values["seed"] = m.seed;
    }
  }
  order.emplace_back("seed");
  static const nlohmann::json kNull;
  const auto differs = [&](const std::string& key) {
    const nlohmann::json* first = nullptr;
    for (const auto& file : points)
      for (const auto& values : file) {
        const auto it = values.find(key);
        const nlohmann::json& v = it == values.end() ? kNull : *it;
        if (!first)
          first = &v;
        else if (v != *first)
          return true;
      }
    return false;
  };
  for (const std::string& key : order)
    if (which == StackedKeys::all || swept.count(key) || differs(key)) keys_.push_back(key);

  values_.resize(files.size());
  for (std::size_t f = 0; f < files.size(); ++f)
    for (const auto& values : points[f]) {
      std::vector<nlohmann::json>& row = values_[f].emplace_back();
      for (const std::string& key : keys_) {
        const auto it = values.find(key);
        row.push_back(it == values.end() ? kNull : *it);
      }
    }
}

const nlohmann::json& KeyColumns::value(std::size_t file, std::size_t point,
                                        std::size_t key) const {
  return values_.at(file).at(point).at(key);
}

std::string key_cell(const nlohmann::json& value, int digits) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value.get<double>());
    return buffer;
  }
  return value.dump();
}

}  // namespace isac::io
