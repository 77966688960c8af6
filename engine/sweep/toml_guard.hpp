#pragma once
// Inputs toml++ 3.3 mishandles, refused before it sees them. Its whitespace
// test reaches `__builtin_unreachable` for most non-ASCII characters outside
// strings and comments (e.g. U+00E9, U+FD3F), and its key parser assumes a
// table header `[` is followed by a key (`[#x` breaks that assumption). Both
// are invalid TOML 1.0, so refusing them here changes no valid file.
//
// It also bounds nesting, which TOML does not: toml++ recurses once per
// segment of a dotted key or table header and once per nested array or
// inline table, so `a.a.a...= 1` with 40 000 segments overflows its stack.
// kTomlMaxNesting levels (all of those together) is far beyond any job file.
#include <optional>
#include <string_view>

namespace isac::sweep {

inline constexpr int kTomlMaxNesting = 128;

struct TomlGuardProblem {
  int line = 0;
  const char* message = "";
};

// The first such problem of `text`, if any.
std::optional<TomlGuardProblem> toml_guard(std::string_view text);

}  // namespace isac::sweep
