#pragma once
// Several results files side by side (`isac summary A.h5 B.h5`, `isac export
// A.h5 B.h5`): studies run from different job files, e.g. one per UAV count,
// line up in one table whose key columns are every parameter that differs
// between any two of their points, or that any of them sweeps.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/io/results_manifest.hpp"

namespace isac::io {

enum class StackedKeys {
  differing,  // the keys whose values differ between points, and every swept key
  all,        // every key of every point
};

// The key columns of a stack of files: each point's keys (its stored
// point_json) and the file's `seed`.
class KeyColumns {
 public:
  // `paths[f]` names file f in errors.
  KeyColumns(const std::vector<const ResultsManifest*>& files,
             const std::vector<std::string>& paths, StackedKeys which);

  const std::vector<std::string>& keys() const { return keys_; }
  // Key k's value at point p of file f; null where that file has no such key.
  const nlohmann::json& value(std::size_t file, std::size_t point, std::size_t key) const;

 private:
  std::vector<std::string> keys_;
  std::vector<std::vector<std::vector<nlohmann::json>>> values_;  // [file][point][key]
};

// A key's value as a cell: numbers with `digits` significant digits
// (integers whole), strings as they are, lists as compact JSON, "" for null.
std::string key_cell(const nlohmann::json& value, int digits);

}  // namespace isac::io
