#pragma once
// The `isac eval` contract of docs/model.md §8: one slot's metrics (and a
// trajectory's flight energy) from fully explicit JSON inputs.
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

// The text of FILE, or of standard input for "-". A directory or an
// unreadable file is EvalInputError.
std::string read_eval_input(const std::string& file);

// Parses JSON text; a syntax error becomes one line `WHERE:LINE:COLUMN: ...`.
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

}  // namespace isac::io
