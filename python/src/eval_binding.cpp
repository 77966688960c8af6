// isac._core.eval_json: `isac eval` on JSON text, through the same parser and
// evaluator as the command line, so inputs, results and messages agree.
#include <string>

#include "engine/io/eval_json.hpp"
#include "python/src/bindings.hpp"

namespace isac::python {

namespace {

std::string eval_json(const std::string& text, const std::string& where) {
  if (text.size() > io::kMaxEvalInputBytes)
    throw io::EvalInputError(where + ": more than " + std::to_string(io::kMaxEvalInputBytes) +
                             " bytes");
  const nlohmann::json input = io::parse_json_text(text, where);
  return io::evaluate_json(input, where).dump();
}

}  // namespace

void bind_eval(pybind11::module_& m) {
  m.def("eval_json", &eval_json, pybind11::arg("text"), pybind11::arg("where"),
        "One slot's metrics (JSON text) from JSON input text, as `isac eval`; `where` names the "
        "input in messages.");
}

}  // namespace isac::python
