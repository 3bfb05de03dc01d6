// The boundary in front of toml++ (toml_input/): what it rejects, where it says, and that it lets
// ordinary TOML through. The regression inputs come from issue 10; the code-point boundaries were
// measured by running toml++ 3.3.0 under UBSan on "a = 1 <c>\n" for each boundary character.
#include "drivers/toml_input/toml_input_check.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>

using fidseek::toml_input::check_toml_input;
using fidseek::toml_input::is_toml_non_ascii_horizontal_whitespace;
using fidseek::toml_input::is_unhandled_by_toml_whitespace_table;
using fidseek::toml_input::TomlInputDefect;

namespace {

// "line:column: message" of the first defect, or "" when the text may be parsed.
std::string defect_of(const std::string& text) {
  const std::optional<TomlInputDefect> d = check_toml_input(text);
  if (!d) {
    return "";
  }
  return std::to_string(d->line) + ":" + std::to_string(d->column) + ": " + d->message;
}

}  // namespace

SCENARIO("the issue's inputs are stopped before toml++ sees them") {
  THEN("'xé = 1' (78 c3 a9 20 3d 20 31 0a) names the character at line 1, column 2") {
    CHECK(defect_of("\x78\xc3\xa9\x20\x3d\x20\x31\x0a") ==
          "1:2: character U+00E9 outside a string or comment (TOML allows only ASCII there)");
  }
  THEN("'[=' (5b 3d) is a table header without a name at column 2") {
    CHECK(defect_of("\x5b\x3d") == "1:2: table header: expected a table name after '['");
  }
  THEN("the same after other lines counts lines and characters") {
    CHECK(defect_of("a = \"é\"\n\n[[ =]]\n") ==
          "3:4: table header: expected a table name after '['");
    CHECK(defect_of("# é\nb = 1 \xe3\x80\x81\n").rfind("2:7: character U+3001", 0) == 0);
    CHECK(defect_of("[\n").rfind("1:2: table header", 0) == 0);
    CHECK(defect_of("[#x]\n").rfind("1:2: table header", 0) == 0);
    CHECK(defect_of("[").rfind("1:2: table header", 0) == 0);
    // Found by fuzz_toml_boundary: a third '[' reached parse_key() as well.
    CHECK(defect_of("[[[x]]]\n").rfind("1:3: table header", 0) == 0);
    CHECK(defect_of("[ [[x]]\n").rfind("1:4: table header", 0) == 0);
    // Also found by it: '}' where an array value is due reaches parse_value()'s assertion.
    CHECK(defect_of("a = [}\n") == "1:6: '}' inside an array (expected a value or ']')");
    CHECK(defect_of("a = [{}, \n # c\n }").rfind("3:2: '}' inside an array", 0) == 0);
    // And a quote glued to a bare value opens no string for toml++: what follows is outside one.
    CHECK(defect_of("aa = 1=2\"\xe3\x80\x81\n").rfind("1:10: character U+3001 outside", 0) == 0);
    CHECK(defect_of("a = 1.\"\xc3\xa9\"\n").rfind("1:8: character U+00E9 outside", 0) == 0);
    CHECK(defect_of("a = +'\xc3\xa9'\n").rfind("1:7: character U+00E9 outside", 0) == 0);
    CHECK(defect_of("a.\"[x\" = 1\n[=\n").rfind("2:2: table header", 0) == 0);
    CHECK(defect_of("aa= 1--------- 1\x0b\x00]") ==
          "1:17: control character U+000B outside a string");
    // Found by fuzz_firmware_config: ten date-like characters, a space and one digit make
    // parse_value() scan on past a terminator (an assertion); column 5 is the value's start.
    const std::string lone = "1:5: a date followed by a single digit";
    CHECK(defect_of("a = 1979-05-27 1\n") ==
          "1:5: a date followed by a single digit (expected a time HH:MM:SS or nothing)");
    CHECK(defect_of("aa= 1--------- 1#").rfind(lone, 0) == 0);
    CHECK(defect_of("a = 1979-05-27 1").rfind(lone, 0) == 0);
    CHECK(defect_of("a = [1_979-05-27 2]\n").rfind("1:6: a date", 0) == 0);
    CHECK(defect_of("a = 1979-05-27 1,").rfind(lone, 0) == 0);
    // Found by fuzz_scenario: a date, its 'T' and no digit reach parse_time()'s assertion.
    CHECK(defect_of("a = 1980-05-05toq:\n") ==
          "1:5: a date-time without a time after its 'T' (expected YYYY-MM-DDTHH:MM:SS)");
    CHECK(defect_of("a = [1980-05-05T:00]\n").rfind("1:6: a date-time without", 0) == 0);
    CHECK(defect_of("a = 1980-05-05T").rfind("1:5: a date-time without", 0) == 0);  // cut short
    // A bare value runs to a terminator: '[' and quotes inside it are the token's.
    CHECK(defect_of("a = [2[\"\"\"\xc3\xa9\"\"\"]\n").rfind("1:11: character U+00E9 outside", 0) ==
          0);
  }
}

SCENARIO("text that is not UTF-8 is refused with the offending byte") {
  CHECK(defect_of("a = \"\xff\"\n") ==
        "1:6: not UTF-8 (byte 0xFF does not start a valid sequence)");
  CHECK(defect_of("a = \"\xc0\x80\"\n").rfind("1:6: not UTF-8 (byte 0xC0", 0) == 0);  // overlong
  CHECK(defect_of("a = \"\xed\xa0\x80\"\n").rfind("1:6: not UTF-8", 0) == 0);         // surrogate
  CHECK(defect_of("a = \"\xf4\x90\x80\x80\"\n").rfind("1:6: not UTF-8", 0) == 0);     // > 10FFFF
  CHECK(defect_of("a = \"\xe2\x82").rfind("1:6: not UTF-8", 0) == 0);                 // cut short
  CHECK(defect_of("# \x80\n").rfind("1:3: not UTF-8 (byte 0x80", 0) == 0);  // in a comment
}

SCENARIO("a multi-line basic string's backslash is followed by no character toml++ mishandles") {
  CHECK(defect_of("a = \"\"\"\\\xc3\xa9\"\"\"\n")
            .rfind("1:9: character U+00E9 after a backslash", 0) == 0);
  CHECK(defect_of("a = \"\"\"x\\\n   \xc3\xa9\"\"\"\n")
            .rfind("2:4: character U+00E9 after a backslash", 0) == 0);
  // Found by fuzz_scenario: toml++ skips U+FEFF (and U+00A0, U+3000...) as whitespace after a
  // line-ending backslash, so the é after it is asked as well.
  CHECK(defect_of("a = \"\"\"x\\\n\xef\xbb\xbf \xc3\xa9\"\"\"\n")
            .rfind("2:3: character U+00E9 after a backslash", 0) == 0);
  CHECK(defect_of("a = \"\"\"x\\\n\xc2\xa0\n\xe3\x80\x80\xc3\xa9\"\"\"\n")
            .rfind("3:2: character U+00E9 after a backslash", 0) == 0);
  CHECK(is_toml_non_ascii_horizontal_whitespace(0xFEFF));
  CHECK(is_toml_non_ascii_horizontal_whitespace(0x00A0));
  CHECK_FALSE(is_toml_non_ascii_horizontal_whitespace(0x00E9));
  CHECK_FALSE(is_toml_non_ascii_horizontal_whitespace(0x2028));  // vertical: ends the skipping
  THEN("characters the library handles pass, and so does é elsewhere in the string") {
    CHECK(defect_of("a = \"\"\"x\\\n   \xe4\xb8\xad\"\"\"\n").empty());       // U+4E2D
    CHECK(defect_of("a = \"\"\"caf\xc3\xa9 \\\\ \xc3\xa9\"\"\"\n").empty());  // "\\" then é
  }
}

SCENARIO("ordinary TOML passes, non-ASCII included where TOML allows it") {
  CHECK(defect_of("").empty());
  CHECK(defect_of("\xEF\xBB\xBF"
                  "a = 1\n")
            .empty());  // byte order mark
  CHECK(defect_of("name = \"caf\xc3\xa9\" # d\xc3\xa9j\xc3\xa0 vu\n").empty());
  CHECK(defect_of("name = 'caf\xc3\xa9'\nq = \"\\\"[=\"\nr = '''\n[=\n'''\n").empty());
  CHECK(defect_of("s = \"\"\"\n[=\"\"\"\"\"\n[t]\n").empty());  // a quote run closes it
  CHECK(
      defect_of("a = [\n  [1, 2],\n  {x = 1},\n  [+1],\n]\n[t]\n[[u]]\n[\"q\"]\n['r']\n").empty());
  CHECK(defect_of("[ t ]\n[[ u ]]\n[]\n").empty());
  CHECK(
      defect_of("d = 1979-05-27\nt = 1979-05-27 07:32:00\nu = [1979-05-27, 1979-05-27 07:32:00Z]\n"
                "v = 1979-05-27 # 1\nw = 1979-05-27T07:32:00Z\nx = 1979-05-27t07:32:00.5\n")
          .empty());  // dates, date-times with a space, none with a lone digit after them
  CHECK(defect_of("a.\"caf\xc3\xa9\".b = 1\nc = {x=\"\xc3\xa9\", 'y'.\"\xc3\xa9\" = 2}\n")
            .empty());  // '[]': toml++ reports blank keys itself
}

SCENARIO("the code points toml++ 3.3.0 cannot classify as whitespace, at each boundary") {
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0x00A0));
  CHECK(is_unhandled_by_toml_whitespace_table(0x00A1));
  CHECK(is_unhandled_by_toml_whitespace_table(0x00E9));
  CHECK(is_unhandled_by_toml_whitespace_table(0x0499));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0x049A));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0x2C5D));
  CHECK(is_unhandled_by_toml_whitespace_table(0x2C5E));
  CHECK(is_unhandled_by_toml_whitespace_table(0x2F3E));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0x3000));
  CHECK(is_unhandled_by_toml_whitespace_table(0x3001));
  CHECK(is_unhandled_by_toml_whitespace_table(0x3057));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0x3058));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0xFB25));
  CHECK(is_unhandled_by_toml_whitespace_table(0xFB26));
  CHECK(is_unhandled_by_toml_whitespace_table(0xFCF6));
  CHECK(is_unhandled_by_toml_whitespace_table(0xFEFE));
  CHECK_FALSE(is_unhandled_by_toml_whitespace_table(0xFEFF));
}

SCENARIO("every committed TOML regression input is refused by the boundary") {
  // tests/fuzz/regressions/toml: the issue's inputs and the smallest crashes a libFuzzer run
  // found against the unguarded toml++ (replayed through both readers by fuzz_replay_*).
  int inputs = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(FIDSEEK_SOURCE_DIR "/tests/fuzz/regressions/toml")) {
    // Read through a stringstream: GCC 12 at -O3 flags istreambuf_iterator's inlined streambuf
    // pointers as a potential null dereference (a false positive, -Werror here).
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    INFO(entry.path().filename().string());
    CHECK(check_toml_input(text).has_value());
    ++inputs;
  }
  CHECK(inputs >= 15);
}
