#include "drivers/toml_input/toml_input_check.hpp"

#include <cstddef>
#include <cstdio>

namespace fidseek::toml_input {

namespace {

// One decoded character: its code point and how many bytes it took (0 = not UTF-8).
struct Decoded {
  char32_t code_point = 0;
  std::size_t length = 0;
};

// RFC 3629, section 4 (UTF8-octets): the shortest form only, no surrogates, at most U+10FFFF.
Decoded decode_utf8(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) {
    return {lead, 1};
  }
  std::size_t length = 0;
  char32_t value = 0;
  char32_t smallest = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    value = lead & 0x1Fu;
    smallest = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    value = lead & 0x0Fu;
    smallest = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    value = lead & 0x07u;
    smallest = 0x10000;
  } else {
    return {};  // a continuation byte, C0/C1 (overlong) or F5..FF
  }
  if (at + length > text.size()) {
    return {};
  }
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0u) != 0x80u) {
      return {};
    }
    value = (value << 6) | (byte(at + i) & 0x3Fu);
  }
  if (value < smallest || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) {
    return {};
  }
  return {value, length};
}

bool is_bare_key_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

std::string code_point_text(char32_t c) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(c));
  return buffer;
}

// Walks the text once, keeping only as much of TOML's structure as the checks need: whether we
// are in a comment or which kind of string, which array/inline-table brackets are open,
// and whether the next character starts a line's statement (where '[' opens a table header).
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::optional<TomlInputDefect> run() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
      advance(3);  // a UTF-8 byte order mark, which toml++ skips
    }
    while (at_ < text_.size() && !defect_) {
      const Decoded d = decode_utf8(text_, at_);
      if (d.length == 0) {
        fail("not UTF-8 (byte 0x" + hex(static_cast<unsigned char>(text_[at_])) +
             " does not start a valid sequence)");
        break;
      }
      switch (state_) {
        case State::kValue:
          value_character(d);
          break;
        case State::kComment:
          if (d.code_point == '\n') {
            state_ = State::kValue;
            continue;  // the newline is the value state's
          }
          advance(d.length);
          break;
        case State::kBasic:
        case State::kLiteral:
          single_line_string_character(d);
          break;
        case State::kMultiLineBasic:
        case State::kMultiLineLiteral:
          multi_line_string_character(d);
          break;
      }
    }
    return defect_;
  }

 private:
  enum class State { kValue, kComment, kBasic, kLiteral, kMultiLineBasic, kMultiLineLiteral };

  static std::string hex(unsigned value) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "%02X", value);
    return buffer;
  }

  void fail(std::string message) {
    if (!defect_) {
      defect_ = TomlInputDefect{line_, column_, std::move(message)};
    }
  }

  void advance(std::size_t bytes) {
    for (std::size_t end = at_ + bytes; at_ < end; ++at_) {
      const auto byte = static_cast<unsigned char>(text_[at_]);
      if (byte == '\n') {
        ++line_;
        column_ = 1;
      } else if ((byte & 0xC0u) != 0x80u) {
        ++column_;  // count code points, not continuation bytes
      }
    }
  }

  [[nodiscard]] char peek(std::size_t offset) const {
    return at_ + offset < text_.size() ? text_[at_ + offset] : '\0';
  }

  [[nodiscard]] std::size_t quote_run(char quote) const {
    std::size_t n = 0;
    while (peek(n) == quote) {
      ++n;
    }
    return n;
  }

  // A quote opens a string only where a key or a value begins; anywhere else toml++ is inside a
  // bare token (a number, date, boolean) and reads on to a terminator, asking is_whitespace()
  // of every character, so what follows must be checked as outside a string.
  [[nodiscard]] bool string_may_start(char before) const {
    return before == ' ' || before == '\t' || before == '\n' || before == '\r' || before == '=' ||
           before == '[' || before == '{' || before == ',' || (before == '.' && key_context_);
  }

  void value_character(const Decoded& d) {
    const char32_t c = d.code_point;
    const char before = prev_;
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      // Never valid outside a string; toml++ counts \v and \f as whitespace in some places and
      // not in others (an assertion in parse_value(), found by fuzz_toml_boundary).
      fail("control character " + code_point_text(c) + " outside a string");
      return;
    }
    if (in_token_ && c < 0x80 && !is_value_terminator(static_cast<char>(c))) {
      prev_ = static_cast<char>(c);  // toml++ reads a bare value up to a terminator: '[', '{'
      advance(1);                    // and quotes inside it are the token's, not structure
      return;
    }
    in_token_ = false;
    if (c < 0x80) {
      note_structure(static_cast<char>(c));
    }
    if (c >= 0x80) {
      fail("character " + code_point_text(c) +
           " outside a string or comment (TOML allows only ASCII there)");
      return;
    }
    switch (c) {
      case '\n':
        statement_start_ = open_.empty();
        advance(1);
        return;
      case ' ':
      case '\t':
      case '\r':
        advance(1);
        return;
      case '#':
        state_ = State::kComment;
        advance(1);
        return;
      case '"':
      case '\'': {
        if (!string_may_start(before)) {
          break;  // glued to a bare token ('1"', '+"'): toml++ reads it as part of that token
        }
        const bool multi_line = quote_run(static_cast<char>(c)) >= 3;
        state_ = c == '"' ? (multi_line ? State::kMultiLineBasic : State::kBasic)
                          : (multi_line ? State::kMultiLineLiteral : State::kLiteral);
        statement_start_ = false;
        advance(multi_line ? 3 : 1);
        return;
      }
      case '[':
        if (statement_start_ && open_.empty()) {
          table_header();
          return;
        }
        open_.push_back('[');
        break;
      case '{':
        open_.push_back('{');
        break;
      case '}':
        // toml++'s parse_array() hands a '}' after '[' or ',' to parse_value(), which asserts
        // it is not a value terminator; a '}' inside an array is never valid TOML.
        if (!open_.empty() && open_.back() == '[') {
          fail("'}' inside an array (expected a value or ']')");
          return;
        }
        if (!open_.empty()) {
          open_.pop_back();
        }
        break;
      case ']':
        if (!open_.empty()) {
          open_.pop_back();
        }
        break;
      case '=':
        break;
      default:
        in_token_ = !key_context_;  // a number, date, boolean... begins
        if (in_token_ && date_then_lone_digit()) {
          fail("a date followed by a single digit (expected a time HH:MM:SS or nothing)");
          return;
        }
        if (in_token_ && date_t_without_time()) {
          fail("a date-time without a time after its 'T' (expected YYYY-MM-DDTHH:MM:SS)");
          return;
        }
        break;
    }
    statement_start_ = false;
    advance(1);
  }

  // toml++ 3.3.0 parse_value(): a bare value of ten characters (underscores not counted) with
  // '-' 5th and 8th, then a space, may be a date with a space before its time; the parser takes
  // the next digit and scans on, asserting (TOML_ASSERT_ASSUME) that the character after it is
  // not a value terminator: `a = 1979-05-27 1` aborts there (found by fuzz_firmware_config).
  // A lone digit after a value is never valid TOML, so any such token is refused, at its start.
  [[nodiscard]] bool date_then_lone_digit() const {
    std::size_t length = 0;  // bytes of the token
    std::size_t counted = 0;
    bool dashes = true;
    for (; at_ + length < text_.size() && !is_value_terminator(peek(length)); ++length) {
      const char c = peek(length);
      if (c == '_') {
        continue;
      }
      if (counted == 4 || counted == 7) {
        dashes = dashes && c == '-';
      }
      ++counted;
    }
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    return counted == 10 && dashes && peek(length) == ' ' && digit(peek(length + 1)) &&
           (at_ + length + 2 >= text_.size() || is_value_terminator(peek(length + 2)));
  }

  // toml++ 3.3.0 parse_date_time(): after a valid YYYY-MM-DD and its 'T' (or 't') parse_time()
  // asserts (TOML_ASSERT_ASSUME) that a digit follows: `a = 1980-05-05toq:` aborts (found by
  // fuzz_scenario). A date-time always has a digit there, so anything else is refused.
  [[nodiscard]] bool date_t_without_time() const {
    for (std::size_t i = 0; i <= 10; ++i) {
      if (at_ + i >= text_.size() || is_value_terminator(peek(i))) {
        return false;  // the token ends before its 11th character
      }
    }
    return peek(4) == '-' && peek(7) == '-' && (peek(10) == 'T' || peek(10) == 't') &&
           !(peek(11) >= '0' && peek(11) <= '9');
  }

  static bool is_value_terminator(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ']' || c == '}' || c == ',' ||
           c == '#';
  }

  // Remembers the previous character of the value state and whether keys are being read
  // (statement start, after '{' or an inline table's ',', in a table header) or a value.
  void note_structure(char c) {
    if (c == '=') {
      key_context_ = false;
    } else if (c == '{' || (c == ',' && !open_.empty() && open_.back() == '{') ||
               (c == '\n' && open_.empty())) {
      key_context_ = true;
    }
    prev_ = c;
  }

  // '[' or '[[' then optional blanks, then what toml++'s parse_table_header() hands to
  // parse_key() unchecked unless it is ']' (which it reports itself).
  void table_header() {
    statement_start_ = false;
    key_context_ = true;
    advance(1);
    skip_blanks();
    if (peek(0) == '[') {
      advance(1);
      skip_blanks();
    }
    const char next = peek(0);
    if (at_ >= text_.size() ||
        !(is_bare_key_character(next) || next == '"' || next == '\'' || next == ']')) {
      fail("table header: expected a table name after '['");
    }
  }

  void skip_blanks() {
    while (peek(0) == ' ' || peek(0) == '\t') {
      advance(1);
    }
  }

  void single_line_string_character(const Decoded& d) {
    const char quote = state_ == State::kBasic ? '"' : '\'';
    if (d.code_point == '\n') {
      state_ = State::kValue;  // unterminated: toml++ reports it
      return;
    }
    if (d.code_point == static_cast<char32_t>(quote)) {
      state_ = State::kValue;
      prev_ = quote;
    } else if (state_ == State::kBasic && d.code_point == '\\' && peek(1) != '\n' &&
               at_ + 1 < text_.size()) {
      advance(1);  // the escaped character is content (\" does not close)
      const Decoded escaped = decode_utf8(text_, at_);
      if (escaped.length == 0) {
        return;  // reported by the next round
      }
      advance(escaped.length);
      return;
    }
    advance(d.length);
  }

  void multi_line_string_character(const Decoded& d) {
    const char quote = state_ == State::kMultiLineBasic ? '"' : '\'';
    if (d.code_point == static_cast<char32_t>(quote)) {
      const std::size_t run = quote_run(quote);
      if (run >= 3) {
        state_ = State::kValue;  // up to two more quotes belong to the string; toml++ checks
        prev_ = quote;
      }
      advance(run);
      return;
    }
    if (state_ == State::kMultiLineBasic && d.code_point == '\\') {
      advance(1);
      multi_line_escape();
      return;
    }
    advance(d.length);
  }

  // After '\' in a multi-line basic string toml++ asks is_whitespace() of the next character and,
  // for a line-ending backslash, of every character up to the first that is not whitespace.
  // The non-ASCII horizontal whitespace it knows keeps it skipping (U+FEFF, then U+00E9 reached
  // the unreachable branch: found by fuzz_scenario).
  void multi_line_escape() {
    bool line_ending = false;
    while (at_ < text_.size()) {
      const Decoded d = decode_utf8(text_, at_);
      if (d.length == 0) {
        return;  // reported by the caller's next round
      }
      if (is_unhandled_by_toml_whitespace_table(d.code_point)) {
        fail("character " + code_point_text(d.code_point) +
             " after a backslash in a multi-line string (toml++ 3.3.0 cannot classify it there)");
        return;
      }
      const bool blank = d.code_point == ' ' || d.code_point == '\t' || d.code_point == '\r' ||
                         d.code_point == '\n' ||
                         is_toml_non_ascii_horizontal_whitespace(d.code_point);
      if (!blank) {
        if (!line_ending) {
          advance(d.length);  // an escape's character is content: \" does not close
        }
        return;  // after a line-ending backslash the first non-blank is read as usual
      }
      line_ending = true;
      advance(d.length);
    }
  }

  std::string_view text_;
  std::size_t at_ = 0;
  int line_ = 1;
  int column_ = 1;
  State state_ = State::kValue;
  char prev_ = '\n';         // the value state's previous character
  bool key_context_ = true;  // reading keys (not a value)
  bool in_token_ = false;    // inside a bare value (number, date, boolean)
  std::string open_;         // the value brackets open at this point, innermost last
  bool statement_start_ = true;
  std::optional<TomlInputDefect> defect_;
};

}  // namespace

// The same function's true cases: U+00A0, U+3000, U+FEFF and the switch's blocks 5 and 7.
bool is_toml_non_ascii_horizontal_whitespace(char32_t c) {
  return c == 0x00A0 || c == 0x1680 || c == 0x180E || (c >= 0x2000 && c <= 0x200B) || c == 0x202F ||
         (c >= 0x205F && c <= 0x2060) || c == 0x3000 || c == 0xFEFF;
}

bool is_unhandled_by_toml_whitespace_table(char32_t c) {
  // toml++ 3.3.0 unicode_autogenerated.h, is_non_ascii_horizontal_whitespace(): c in
  // [U+00A0, U+FEFF] is split into blocks of 0x3FA code points, block k = (c - 0xA0) / 0x3FA;
  // the bit mask 0x7FFFFFFFFFFFF75E returns false for every block except 0, 5, 7, 11 and 63;
  // U+00A0, U+3000 and U+FEFF return true; the switch handles blocks 5 and 7 and reaches
  // TOML_UNREACHABLE for the rest of blocks 0 (U+00A0-U+0499), 11 (U+2C5E-U+3057) and 63
  // (U+FB26-U+FEFF).
  return (c >= 0x00A1 && c <= 0x0499) || (c >= 0x2C5E && c <= 0x3057 && c != 0x3000) ||
         (c >= 0xFB26 && c <= 0xFEFE);
}

std::optional<TomlInputDefect> check_toml_input(std::string_view text) {
  return Scanner(text).run();
}

}  // namespace fidseek::toml_input
