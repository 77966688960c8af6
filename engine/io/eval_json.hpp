#pragma once
// The `isac eval` contract of docs/model.md §8: one slot's metrics (and a
// trajectory's flight energy) from fully explicit JSON inputs.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace isac::io {

// Bad eval input; what() is one line `WHERE: key: message`.
class EvalInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// `where` names the input in messages (its file name).
nlohmann::json evaluate_json(const nlohmann::json& input, const std::string& where);

// The most `isac eval` reads: an eval input is one slot, a few kB; the bound
// keeps /dev/zero or an endless pipe from taking all memory.
inline constexpr std::size_t kMaxEvalInputBytes = 64'000'000;

// Coordinates beyond this (metres) are refused: distances and gains of
// larger ones overflow or underflow double precision, and the metrics
// would come out as inf or NaN (a CRB of `null`) instead of an error.
inline constexpr double kMaxEvalCoordinate = 1e9;

// The text of FILE, or of standard input for "-". A directory, an
// unreadable file or one over kMaxEvalInputBytes is std::invalid_argument.
std::string read_eval_input(const std::string& file);

// Parses JSON text; a syntax error becomes one line `WHERE:LINE:COLUMN: ...`.
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

}  // namespace isac::io
