// Fuzz target: the run log's input-line reader, parse_inputs() (firmware/run_record.cpp), which
// replay depends on. The input is one line (a NUL ends it early, as it would a C string).
// Invariants: an accepted line follows the grammar of firmware/README.md in the ways a reader
// could get wrong (ASCII, no tab, no CR, no "nan"/"inf"/"0x", single spaces); every value read
// is finite; format_inputs() of what was read reads back to the same values bit for bit, and
// formatting what was read again gives the same line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "firmware/run_record.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace firmware = fidseek::firmware;
namespace mission = fidseek::mission;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const mission::MissionInputs& a, const mission::MissionInputs& b) {
  bool ok = same_bits(a.time, b.time) && a.base.valid == b.base.valid &&
            same_bits(a.base.position.x(), b.base.position.x()) &&
            same_bits(a.base.position.y(), b.base.position.y()) &&
            same_bits(a.base.heading, b.base.heading) && same_bits(a.base.speed, b.base.speed) &&
            a.arm.valid == b.arm.valid && a.sensor_level == b.sensor_level &&
            a.request == b.request && a.edges.size() == b.edges.size();
  for (int j = 0; ok && j < fidseek::kinematics::kJointCount; ++j) {
    ok = same_bits(a.arm.joints(j), b.arm.joints(j));
  }
  for (std::size_t k = 0; ok && k < a.edges.size(); ++k) {
    ok = same_bits(a.edges[k].time, b.edges[k].time) && a.edges[k].rising == b.edges[k].rising;
  }
  return ok;
}

bool all_finite(const mission::MissionInputs& in) {
  bool ok = std::isfinite(in.time) && std::isfinite(in.base.position.x()) &&
            std::isfinite(in.base.position.y()) && std::isfinite(in.base.heading) &&
            std::isfinite(in.base.speed) && in.arm.joints.allFinite();
  for (const mission::SensorEdge& e : in.edges) {
    ok = ok && std::isfinite(e.time);
  }
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);  // NUL-terminated copy
  std::uint64_t cycle = 0;
  mission::MissionInputs in;
  if (!firmware::parse_inputs(line.c_str(), cycle, in)) {
    return 0;
  }
  const std::string text(line.c_str());  // what the reader saw
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    FUZZ_REQUIRE(c == '\n' ? i + 1 == text.size() : (c >= 0x21 && c <= 0x7E) || c == ' ',
                 "an accepted line holds a character outside the grammar");
  }
  FUZZ_REQUIRE(text.find("  ") == std::string::npos && text.find("nan") == std::string::npos &&
                   text.find("inf") == std::string::npos && text.find('x') == std::string::npos,
               "an accepted line breaks the grammar");
  for (std::size_t i = 0; i < text.size(); ++i) {
    FUZZ_REQUIRE(text[i] != '+' || (i > 0 && (text[i - 1] == 'e' || text[i - 1] == 'E')),
                 "a '+' outside an exponent was accepted");
  }
  FUZZ_REQUIRE(all_finite(in), "a value read is not finite");
  char buffer[firmware::kMaxRecordLength];
  const std::size_t n = firmware::format_inputs(cycle, in, buffer, sizeof buffer);
  FUZZ_REQUIRE(n > 0, "what was read does not format");
  std::uint64_t cycle_again = 0;
  mission::MissionInputs again;
  FUZZ_REQUIRE(firmware::parse_inputs(buffer, cycle_again, again), "the formatted line is refused");
  FUZZ_REQUIRE(cycle_again == cycle && same(again, in), "the formatted line reads differently");
  const std::string formatted(buffer, n);
  if (formatted == text || formatted == text + "\n") {
    return 0;
  }
  // Not canonical: formatting it again must at least be stable.
  char twice[firmware::kMaxRecordLength];
  FUZZ_REQUIRE(firmware::format_inputs(cycle_again, again, twice, sizeof twice) == n &&
                   std::memcmp(twice, buffer, n) == 0,
               "formatting is not stable");
  return 0;
}
