#include "engine/sweep/toml_guard.hpp"

#include <vector>

namespace isac::sweep {

namespace {

bool is_bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// Where the scan is: TOML code (keys, values, punctuation), or inside
// something whose content toml++ reads without its whitespace test.
enum class State { code, comment, basic, literal, multi_basic, multi_literal };

// How deep the value being read sits: toml++ builds (and destroys) a dotted
// key or table header one recursive call per segment and an inline table or
// array one per level, so 40 000 of them overflow its stack. Every segment,
// array and inline table counts one level.
class Nesting {
 public:
  // A key/value line at the top level, under the last table header.
  // A line ends a header too (an unclosed one is toml++'s to report).
  void start_line() {
    levels_ = header_levels_ + 1;
    in_key_ = true;
    in_header_ = false;
  }
  void start_header() {
    levels_ = 1;
    in_key_ = in_header_ = true;
  }
  bool top_level() const { return open_.empty(); }
  // Each returns false once the value is nested deeper than kTomlMaxNesting.
  bool dot() {
    if (in_key_) ++levels_;
    return levels_ <= kTomlMaxNesting;
  }
  void equals() {
    if (!in_header_) in_key_ = false;
  }
  bool open(char c) {
    open_.push_back({c, levels_});
    ++levels_;
    in_key_ = c == '{';
    return levels_ <= kTomlMaxNesting;
  }
  void comma() {
    if (open_.empty()) return;
    levels_ = open_.back().levels + 1;
    in_key_ = open_.back().bracket == '{';
  }
  void close() {
    if (in_header_ && open_.empty()) {
      header_levels_ = levels_;
      in_header_ = in_key_ = false;
      return;
    }
    if (open_.empty()) return;
    levels_ = open_.back().levels;
    open_.pop_back();
    in_key_ = false;
  }

 private:
  struct Open {
    char bracket;
    int levels;  // of the key the array or inline table is the value of
  };
  std::vector<Open> open_;  // at most kTomlMaxNesting: deeper is refused
  int levels_ = 1;
  int header_levels_ = 0;
  bool in_key_ = true;
  bool in_header_ = false;
};

static_assert(kTomlMaxNesting == 128, "kTooDeep names the bound");
constexpr const char* kTooDeep =
    "nested deeper than 128 levels (key segments, tables, arrays and inline tables together)";

}  // namespace

std::optional<TomlGuardProblem> toml_guard(std::string_view text) {
  State state = State::code;
  int line = 1;
  bool line_start = true;  // only whitespace so far on this line (code state)
  Nesting nesting;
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
      if (line_start && nesting.top_level()) nesting.start_line();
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
        } else if (c == '[' && was_line_start && nesting.top_level()) {
          // A table header: `[` or `[[`, then optional blanks, then a key.
          std::size_t j = i + 1;
          if (j < text.size() && text[j] == '[') ++j;
          while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
          if (j == text.size() || !(is_bare_key_char(text[j]) || text[j] == '"' || text[j] == '\''))
            return TomlGuardProblem{line, "a table header `[` must be followed by a key"};
          i = j - 1;
          nesting.start_header();
        } else if (c == '[' || c == '{') {
          if (!nesting.open(c)) return TomlGuardProblem{line, kTooDeep};
        } else if (c == ']' || c == '}') {
          nesting.close();
        } else if (c == '.') {
          if (!nesting.dot()) return TomlGuardProblem{line, kTooDeep};
        } else if (c == '=') {
          nesting.equals();
        } else if (c == ',') {
          nesting.comma();
        }
        break;
      }
    }
  }
  return std::nullopt;
}

}  // namespace isac::sweep
