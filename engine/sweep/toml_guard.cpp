#include "engine/sweep/toml_guard.hpp"

namespace isac::sweep {

namespace {

bool is_bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// Where the scan is: TOML code (keys, values, punctuation), or inside
// something whose content toml++ reads without its whitespace test.
enum class State { code, comment, basic, literal, multi_basic, multi_literal };

}  // namespace

std::optional<TomlGuardProblem> toml_guard(std::string_view text) {
  State state = State::code;
  int line = 1;
  bool line_start = true;  // only whitespace so far on this line (code state)
  int depth = 0;           // open brackets and braces of a value
  const auto run_of = [&](std::size_t i, char q) {
    std::size_t n = 0;
    while (i + n < text.size() && text[i + n] == q) ++n;
    return n;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      if (state == State::comment) state = State::code;
      // A single-line string cannot span lines; toml++ reports that itself.
      if (state == State::basic || state == State::literal) state = State::code;
      line_start = state == State::code;
      continue;
    }
    switch (state) {
      case State::comment:
        break;
      case State::basic:
        if (c == '\\')
          ++i;  // the escaped character is content
        else if (c == '"')
          state = State::code;
        break;
      case State::literal:
        if (c == '\'') state = State::code;
        break;
      case State::multi_basic:
        if (c == '\\') {
          ++i;
          if (i < text.size() && text[i] == '\n') ++line;
        } else if (c == '"' && run_of(i, '"') >= 3) {
          // Up to two quotes before the closing three are content: skip the run.
          i += run_of(i, '"') - 1;
          state = State::code;
        }
        break;
      case State::multi_literal:
        if (c == '\'' && run_of(i, '\'') >= 3) {
          i += run_of(i, '\'') - 1;
          state = State::code;
        }
        break;
      case State::code: {
        if (static_cast<unsigned char>(c) >= 0x80)
          return TomlGuardProblem{line, "a non-ASCII character outside a string or comment"};
        const bool was_line_start = line_start;
        if (c != ' ' && c != '\t' && c != '\r') line_start = false;
        if (c == '#') {
          state = State::comment;
        } else if (c == '"') {
          const std::size_t n = run_of(i, '"');
          if (n >= 3) {
            state = State::multi_basic;
            i += 2;
          } else if (n == 2) {
            ++i;  // an empty string
          } else {
            state = State::basic;
          }
        } else if (c == '\'') {
          const std::size_t n = run_of(i, '\'');
          if (n >= 3) {
            state = State::multi_literal;
            i += 2;
          } else if (n == 2) {
            ++i;
          } else {
            state = State::literal;
          }
        } else if (c == '[' && was_line_start && depth == 0) {
          // A table header: `[` or `[[`, then optional blanks, then a key.
          std::size_t j = i + 1;
          if (j < text.size() && text[j] == '[') ++j;
          while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
          if (j == text.size() || !(is_bare_key_char(text[j]) || text[j] == '"' || text[j] == '\''))
            return TomlGuardProblem{line, "a table header `[` must be followed by a key"};
          i = j - 1;
        } else if (c == '[' || c == '{') {
          ++depth;
        } else if ((c == ']' || c == '}') && depth > 0) {
          --depth;
        }
        break;
      }
    }
  }
  return std::nullopt;
}

}  // namespace isac::sweep
