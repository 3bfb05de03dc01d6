#include "drivers/toml_input/table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace fidseek::toml_input {

namespace {

const char* describe_type(toml::node_type type) {
  switch (type) {
    case toml::node_type::none:
      return "nothing";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
  }
  return "an unknown value";
}

// "3", "\"fast\"", "a table": what the file holds, for "found ..." in a message.
std::string held(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) {
    out << '"' << s->get() << '"';
  } else if (const auto* i = node.as_integer()) {
    out << i->get();
  } else if (const auto* f = node.as_floating_point()) {
    out << f->get();
  } else if (const auto* b = node.as_boolean()) {
    out << (b->get() ? "true" : "false");
  } else {
    out << describe_type(node.type());
  }
  return out.str();
}

// "a number from 0 to 1", "a number > 0", "a number".
std::string bounds_text(const Bounds& b) {
  std::ostringstream out;
  if (std::isinf(b.low) && std::isinf(b.high)) {
    out << "a number";
  } else if (std::isinf(b.high)) {
    out << "a number " << (b.low_open ? "> " : ">= ") << b.low;
  } else {
    out << "a number from " << b.low << " to " << b.high;
  }
  return out.str();
}

}  // namespace

TableReader::TableReader(std::string_view source, std::string prefix, const toml::table& table)
    : source_(source), prefix_(std::move(prefix)), table_(table) {}

void TableReader::fail(const toml::source_region& where, std::string_view key,
                       const std::string& message) const {
  std::ostringstream out;
  out << source_ << ':' << where.begin.line << ':' << where.begin.column << ": key '" << prefix_
      << key << "': " << message;
  throw TableReadError(out.str());
}

void TableReader::fail_expected(const toml::node& node, std::string_view key,
                                const std::string& expectation) const {
  fail(node.source(), key, "expected " + expectation + ", found " + held(node));
}

const toml::node* TableReader::find(std::string_view key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) {
    asked_.emplace_back(key);
  }
  return table_.get(key);
}

const toml::source_region& TableReader::location(std::string_view key) const {
  const toml::node* node = table_.get(key);
  return node != nullptr ? node->source() : table_.source();
}

std::optional<TableReader> TableReader::section(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  const toml::table* sub = node->as_table();
  if (sub == nullptr) {
    fail_expected(*node, key, "a table");
  }
  return TableReader(source_, prefix_ + std::string(key) + ".", *sub);
}

double TableReader::checked_number(const toml::node& node, std::string_view key,
                                   const Bounds& bounds) const {
  double value = 0.0;
  if (const auto* i = node.as_integer()) {
    value = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    value = f->get();
  } else {
    fail_expected(node, key, bounds_text(bounds));
  }
  if (!std::isfinite(value)) {
    fail_expected(node, key, "a finite number");
  }
  if (!(bounds.low_open ? value > bounds.low : value >= bounds.low) || value > bounds.high) {
    fail_expected(node, key, bounds_text(bounds));
  }
  return value;
}

void TableReader::number(std::string_view key, double& out, const Bounds& bounds) {
  if (const toml::node* node = find(key)) {
    out = checked_number(*node, key, bounds);
  }
}

std::int64_t TableReader::checked_integer(const toml::node& node, std::string_view key,
                                          std::int64_t low, std::int64_t high,
                                          const char* why) const {
  const auto* i = node.as_integer();
  if (i == nullptr || i->get() < low || i->get() > high) {
    // No upper bound worth writing out (9223372036854775807): ">= low".
    const std::string range = high == std::numeric_limits<std::int64_t>::max()
                                  ? ">= " + std::to_string(low)
                                  : "from " + std::to_string(low) + " to " + std::to_string(high);
    fail(node.source(), key,
         "expected an integer " + range + ", found " + held(node) +
             (why != nullptr ? std::string(" (") + why + ")" : std::string()));
  }
  return i->get();
}

void TableReader::boolean(std::string_view key, bool& out) {
  if (const toml::node* node = find(key)) {
    const auto* b = node->as_boolean();
    if (b == nullptr) {
      fail_expected(*node, key, "true or false");
    }
    out = b->get();
  }
}

void TableReader::text(std::string_view key, std::string& out, std::size_t max_length) {
  if (const toml::node* node = find(key)) {
    const auto* s = node->as_string();
    if (s == nullptr || s->get().empty() || s->get().size() > max_length) {
      fail_expected(*node, key,
                    "a non-empty string of at most " + std::to_string(max_length) + " characters");
    }
    out = s->get();
  }
}

std::optional<std::size_t> TableReader::choice(std::string_view key,
                                               std::initializer_list<const char*> choices) {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return std::nullopt;
  }
  std::string expectation;
  std::size_t index = 0;
  for (const char* c : choices) {
    if (const auto* s = node->as_string(); s != nullptr && s->get() == c) {
      return index;
    }
    expectation += (index == 0 ? "\"" : " or \"") + std::string(c) + "\"";
    ++index;
  }
  fail_expected(*node, key, expectation);
}

const toml::array* TableReader::array(std::string_view key, std::size_t size, const char* what) {
  const toml::node* node = find(key);
  if (node == nullptr) {
    return nullptr;
  }
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty() || (size != 0 && array->size() != size)) {
    const std::string count = size == 0 ? "one or more" : std::to_string(size);
    fail(node->source(), key,
         "expected an array of " + count + " " + what + ", found " +
             (array == nullptr ? held(*node) : std::to_string(array->size()) + " entries"));
  }
  return array;
}

std::optional<std::vector<double>> TableReader::numbers(std::string_view key, std::size_t size,
                                                        const Bounds& bounds) {
  const toml::array* entries = array(key, size, "numbers");
  if (entries == nullptr) {
    return std::nullopt;
  }
  std::vector<double> values;
  for (const toml::node& entry : *entries) {
    values.push_back(checked_number(entry, key, bounds));
  }
  return values;
}

std::optional<std::vector<std::int64_t>> TableReader::integers(std::string_view key,
                                                               std::size_t size, std::int64_t low,
                                                               std::int64_t high) {
  const toml::array* entries = array(key, size, "integers");
  if (entries == nullptr) {
    return std::nullopt;
  }
  std::vector<std::int64_t> values;
  for (const toml::node& entry : *entries) {
    values.push_back(checked_integer(entry, key, low, high, nullptr));
  }
  return values;
}

void TableReader::reject_unknown_keys() const {
  for (const auto& [name, node] : table_) {
    static_cast<void>(node);
    if (std::find(asked_.begin(), asked_.end(), name.str()) != asked_.end()) {
      continue;
    }
    fail(name.source(), name.str(), unknown_key_message(name.str(), asked_));
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Levenshtein, one row at a time: row[j] = distance(a[0, i), b[0, j)).
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];  // distance(a[0, i-1), b[0, j-1))
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(std::string_view key, const std::vector<std::string>& known) {
  if (known.empty()) {
    return "unknown key (this table takes none)";
  }
  // The nearest known key, if it is close enough to be the one meant: at most two edits (a
  // swapped pair of letters, a dropped underscore), or a shortening of it ("prio": "priority"),
  // which counts between one edit and two. Scores are in half edits; ties go to the first read.
  const std::string* nearest = nullptr;
  std::size_t best = 2 * kMaxSuggestionEdits + 1;
  for (const std::string& candidate : known) {
    const bool shortened = key.size() >= 3 && candidate.size() > key.size() &&
                           std::string_view(candidate).substr(0, key.size()) == key;
    const std::size_t score = shortened ? 3 : 2 * edit_distance(key, candidate);
    if (score < best) {
      best = score;
      nearest = &candidate;
    }
  }
  std::string list;
  for (const std::string& k : known) {
    list += (list.empty() ? "" : ", ") + k;
  }
  if (nearest == nullptr) {
    return "unknown key (expected one of: " + list + ")";
  }
  const std::string guess = "did you mean '" + *nearest + "'?";
  // A long list says little the suggestion does not: it is left out past kMaxListedKeys.
  return known.size() > kMaxListedKeys
             ? "unknown key (" + guess + ")"
             : "unknown key (" + guess + " expected one of: " + list + ")";
}

}  // namespace fidseek::toml_input
