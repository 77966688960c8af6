#pragma once
// The strings of a results file are UTF-8 (the type isac writes them with),
// and summary --json and the Python module hand them on as such; a flipped
// byte can leave one that is not, which nlohmann::json refuses only when it
// dumps the summary (an exit 1, not a refusal of the file).
#include <string>
#include <string_view>

namespace isac::io {

// Well-formed UTF-8: no stray continuation byte, no overlong form, no
// surrogate, nothing past U+10FFFF.
bool is_utf8(std::string_view text);

// Returns `text`; throws ResultsFileError("<file>: is damaged: <what> is not
// UTF-8 text") if it is not.
const std::string& require_utf8(const std::string& text, const std::string& what,
                                const std::string& file);

}  // namespace isac::io
