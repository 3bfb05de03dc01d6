// The shared table reader's unknown-key message (drivers/toml_input/table_reader.hpp): the
// nearest known key when it is close enough to be the one meant, the list when it is short.
#include "drivers/toml_input/table_reader.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace fidseek::toml_input {
namespace {

SCENARIO("edit distance counts single-character insertions, deletions and substitutions") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("baud", "baud") == 0);
  CHECK(edit_distance("", "baud") == 4);               // four insertions
  CHECK(edit_distance("baud", "") == 4);               // four deletions
  CHECK(edit_distance("speed_ms", "speed_m_s") == 1);  // the dropped underscore
  CHECK(edit_distance("buad", "baud") == 2);           // a swapped pair: two substitutions
  CHECK(edit_distance("kitten", "sitting") == 3);      // k->s, e->i, +g
  CHECK(edit_distance("sitting", "kitten") == 3);      // symmetric
}

SCENARIO("an unknown key is answered with the key meant, and the list when it is short") {
  const std::vector<std::string> pioneer{"port", "baud", "host_stall_s", "limits"};
  GIVEN("a swapped pair of letters") {
    CHECK(unknown_key_message("buad", pioneer) ==
          "unknown key (did you mean 'baud'? expected one of: port, baud, host_stall_s, limits)");
  }
  GIVEN("a shortening of a known key, though another is two edits away") {
    CHECK(edit_distance("host", "port") == 2);
    CHECK(unknown_key_message("host", pioneer) ==
          "unknown key (did you mean 'host_stall_s'? expected one of: port, baud, host_stall_s, "
          "limits)");
  }
  GIVEN("nothing close: the nearest known key is three edits away") {
    CHECK(edit_distance("rate", "baud") == 3);
    CHECK(edit_distance("rate", "port") == 4);
    CHECK(unknown_key_message("rate", pioneer) ==
          "unknown key (expected one of: port, baud, host_stall_s, limits)");
  }
  GIVEN("two candidates: the fewer edits wins, and of equals the first read") {
    CHECK(edit_distance("sped", "speed") == 1);
    CHECK(edit_distance("sped", "seed") == 1);
    CHECK(edit_distance("seeds", "speed") == 2);
    const std::vector<std::string> keys{"speed", "seed"};
    CHECK(unknown_key_message("sped", keys) ==
          "unknown key (did you mean 'speed'? expected one of: speed, seed)");
    CHECK(unknown_key_message("seeds", keys) ==
          "unknown key (did you mean 'seed'? expected one of: speed, seed)");
  }
  GIVEN("a table of more than kMaxListedKeys keys") {
    std::vector<std::string> many;
    for (std::size_t i = 0; i < kMaxListedKeys; ++i) {
      many.push_back("key_" + std::string(1, static_cast<char>('a' + i)));
    }
    many.emplace_back("speed_m_s");
    CHECK(unknown_key_message("speed_ms", many) == "unknown key (did you mean 'speed_m_s'?)");
    THEN("with nothing close it still lists them all") {
      const std::string message = unknown_key_message("xyzzy", many);
      CHECK(message.rfind("unknown key (expected one of: key_a, key_b, ", 0) == 0);
      CHECK(message.find("speed_m_s)") != std::string::npos);
    }
  }
  GIVEN("a table that takes no keys") {
    CHECK(unknown_key_message("anything", {}) == "unknown key (this table takes none)");
  }
}

}  // namespace
}  // namespace fidseek::toml_input
