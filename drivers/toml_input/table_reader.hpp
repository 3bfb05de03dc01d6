#pragma once
// One table of a TOML file, read key by key: the reader both TOML readers share (the firmware's
// configuration, firmware/config_file.cpp; the simulator's scenarios,
// simulation/world/scenario.cpp). It remembers every key it was asked for, so the rest can be
// reported as unknown (a typo must not silently keep a default), checks each value's type and
// range, and fails with "source:line:column: key 'prefix.key': message".
//
//   toml_input::TableReader top(source, "", root);  // root: what toml::parse returned
//   if (std::optional<toml_input::TableReader> control = top.section("control")) {
//     control->number("rate_hz", config.rate_hz, toml_input::Bounds{1.0, 1000.0});
//     control->integer("retries", config.retries, 0, 10);
//     control->reject_unknown_keys();
//   }
//   top.reject_unknown_keys();
//
// A key that is absent leaves its output as it was (the caller's default). A value that is not
// what the key takes throws TableReadError, which each reader turns into its own error type:
//   t.toml:2:11: key 'control.rate_hz': expected a number from 1 to 1000, found "fast"
//   t.toml:3:1: key 'control.rate': unknown key (did you mean 'rate_hz'? expected one of: rate_hz,
//   retries)
//
// toml++ is slow to compile: only the .cpp files that read TOML include this header.

#include <toml++/toml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fidseek::toml_input {

// "source:line:column: key 'prefix.key': message".
class TableReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The numbers a key accepts; every number read must also be finite.
struct Bounds {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;  // low itself not allowed
};
inline constexpr Bounds kAny{};
inline constexpr Bounds kPositive{0.0, std::numeric_limits<double>::infinity(), true};
inline constexpr Bounds kNonNegative{0.0, std::numeric_limits<double>::infinity(), false};

class TableReader {
 public:
  // `source` names the file in messages and must outlive the reader; `prefix` is the table's
  // dotted path with a trailing '.' ("" for the root, "pioneer.limits." for a sub-table).
  TableReader(std::string_view source, std::string prefix, const toml::table& table);

  // Throws TableReadError "source:line:column: key 'prefix<key>': message".
  [[noreturn]] void fail(const toml::source_region& where, std::string_view key,
                         const std::string& message) const;

  // The sub-table `key`, or nothing when absent.
  std::optional<TableReader> section(std::string_view key);

  void number(std::string_view key, double& out, const Bounds& bounds = kAny);
  // An integer from low to high; `why`, when given, is added to the message in parentheses.
  template <typename Int>
  void integer(std::string_view key, Int& out, std::int64_t low, std::int64_t high,
               const char* why = nullptr) {
    if (const toml::node* node = find(key)) {
      out = static_cast<Int>(checked_integer(*node, key, low, high, why));
    }
  }
  void boolean(std::string_view key, bool& out);
  void text(std::string_view key, std::string& out, std::size_t max_length = 4096);
  // One of `choices`; returns its index, or nothing when the key is absent.
  std::optional<std::size_t> choice(std::string_view key,
                                    std::initializer_list<const char*> choices);
  // An array of exactly `size` numbers (size 0: one or more), or nothing when absent.
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t size,
                                             const Bounds& bounds = kAny);
  // An array of exactly `size` integers from low to high, or nothing when absent.
  std::optional<std::vector<std::int64_t>> integers(std::string_view key, std::size_t size,
                                                    std::int64_t low, std::int64_t high);

  // Every key of the table not asked for is an error, which lists the keys that were.
  void reject_unknown_keys() const;

  [[nodiscard]] const std::string& prefix() const { return prefix_; }
  [[nodiscard]] bool has(std::string_view key) const { return table_.get(key) != nullptr; }
  // Where the table itself starts.
  [[nodiscard]] const toml::source_region& where() const { return table_.source(); }
  // Where `key` is written, or the table itself when the key is absent.
  [[nodiscard]] const toml::source_region& location(std::string_view key) const;

 private:
  // The value of `key` or nullptr; either way `key` counts as known from now on.
  const toml::node* find(std::string_view key);
  // "expected <expectation>, found <what node holds>" at node.
  [[noreturn]] void fail_expected(const toml::node& node, std::string_view key,
                                  const std::string& expectation) const;
  [[nodiscard]] double checked_number(const toml::node& node, std::string_view key,
                                      const Bounds& bounds) const;
  [[nodiscard]] std::int64_t checked_integer(const toml::node& node, std::string_view key,
                                             std::int64_t low, std::int64_t high,
                                             const char* why) const;
  // The array `key` of `size` entries (0: one or more) of `what` ("numbers"), or nullptr.
  const toml::array* array(std::string_view key, std::size_t size, const char* what);

  std::string_view source_;
  std::string prefix_;
  const toml::table& table_;
  std::vector<std::string> asked_;  // in the order asked, each once
};

// The message for `key`, which the table does not take, given the keys it does (in the order
// read): the nearest of them when it is close enough to be the one meant, and the whole list
// when it is short enough to read.
//   "unknown key (did you mean 'baud'? expected one of: port, baud, host_stall_s, limits)"
//   "unknown key (did you mean 'speed_m_s'?)"         (a table of more than kMaxListedKeys)
//   "unknown key (expected one of: enabled, priority)" (nothing close)
inline constexpr std::size_t kMaxSuggestionEdits = 2;
inline constexpr std::size_t kMaxListedKeys = 12;
[[nodiscard]] std::string unknown_key_message(std::string_view key,
                                              const std::vector<std::string>& known);
// Levenshtein distance: the fewest one-character insertions, deletions and substitutions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace fidseek::toml_input
