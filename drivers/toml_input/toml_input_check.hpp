#pragma once
// The boundary in front of toml++: every TOML text fidseek reads (the firmware's configuration,
// the simulator's scenarios) passes check_toml_input() before toml::parse sees it, so the
// library's known defects cannot be reached from a file.
//
//   if (std::optional<TomlInputDefect> d = check_toml_input(text)) {
//     throw MyError(source + ":" + std::to_string(d->line) + ":" + std::to_string(d->column) +
//                   ": " + d->message);
//   }
//   toml::table root = toml::parse(text, source);
//
// What it rejects (README.md in this folder has the derivation):
// - text that is not UTF-8 (bad lead or continuation bytes, overlong forms, surrogates, code
//   points above U+10FFFF, a sequence cut by the end of the text);
// - any non-ASCII character outside strings and comments (TOML 1.0 allows none there; Debian's
//   toml++ 3.3.0 reaches __builtin_unreachable in is_non_ascii_horizontal_whitespace for
//   U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057 and U+FB26-U+FEFE, upstream issue 295);
// - one of those code points after a backslash in a multi-line basic string (the library asks
//   the same whitespace question there);
// - a table header whose '[' or '[[' is not followed by a key, ']' (the library's own message)
//   or a quote: toml++ 3.3.0 asserts (TOML_ASSERT_ASSUME, undefined behaviour without
//   assertions) that parse_key() starts on a key character, e.g. for "[=".
// Everything else, valid or not, is left to toml++ and its messages.

#include <optional>
#include <string>
#include <string_view>

namespace fidseek::toml_input {

struct TomlInputDefect {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in characters (code points), as toml++ counts them
  std::string message;
};

// Nothing when toml++ may be given the text; otherwise the first defect.
[[nodiscard]] std::optional<TomlInputDefect> check_toml_input(std::string_view text);

// True for the code points that toml++ 3.3.0's is_non_ascii_horizontal_whitespace() does not
// handle (see above). Exposed for the tests.
[[nodiscard]] bool is_unhandled_by_toml_whitespace_table(char32_t c);
// True for the non-ASCII code points that function calls horizontal whitespace (U+00A0, U+FEFF,
// ...): after a line-ending backslash in a multi-line string toml++ skips them. Exposed likewise.
[[nodiscard]] bool is_toml_non_ascii_horizontal_whitespace(char32_t c);

}  // namespace fidseek::toml_input
