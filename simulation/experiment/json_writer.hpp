#pragma once
// A small streaming JSON writer for the simulator's outputs: keys in the order written, numbers
// printed with a fixed format so identical results give byte-identical files.

#include <ostream>
#include <string_view>
#include <vector>

namespace fidseek::sim {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out, bool pretty = true) : out_(out), pretty_(pretty) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);
  JsonWriter& value(int number);
  JsonWriter& value(long long number);
  JsonWriter& value(unsigned long long number);
  JsonWriter& value(bool flag);
  JsonWriter& null();

 private:
  void before_value();
  void newline();
  void write_string(std::string_view text);

  std::ostream& out_;
  bool pretty_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace fidseek::sim
