#include "firmware/run_record.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fidseek::firmware {

namespace {

// Appends printf output at `used`; false when it did not fit.
[[gnu::format(printf, 4, 5)]] bool append(char* buffer, std::size_t size, std::size_t& used,
                                          const char* format, ...) {
  if (used >= size) {
    return false;
  }
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer + used, size - used, format, args);
  va_end(args);
  if (n < 0 || static_cast<std::size_t>(n) >= size - used) {
    return false;
  }
  used += static_cast<std::size_t>(n);
  return true;
}

std::size_t finish(bool ok, char* buffer, std::size_t size, std::size_t used) {
  if (!ok || used + 1 >= size) {
    return 0;
  }
  buffer[used++] = '\n';
  buffer[used] = '\0';
  return used;
}

// Message text on one line: newlines would break the record structure.
bool append_text(char* buffer, std::size_t size, std::size_t& used, const char* text) {
  for (const char* p = text; *p != '\0'; ++p) {
    if (used + 1 >= size) {
      return false;
    }
    buffer[used++] = (*p == '\n' || *p == '\r') ? ' ' : *p;
  }
  buffer[used] = '\0';
  return true;
}

// The reader follows the grammar of firmware/README.md, "Record grammar", to the letter (the
// run-log checker tests/e2e/check_run_log.py follows the same one): a field is preceded by
// exactly one space and runs to the next space or the line's end.
bool next_field(const char*& p, const char*& begin, const char*& end) {
  if (*p != ' ') {
    return false;
  }
  begin = p + 1;
  end = begin;
  while (*end != ' ' && *end != '\n' && *end != '\0') {
    ++end;
  }
  p = end;
  return end != begin;
}

bool skip_digits(const char*& q, const char* end) {
  const char* first = q;
  while (q < end && *q >= '0' && *q <= '9') {
    ++q;
  }
  return q != first;
}

// count = "0" | [1-9][0-9]*
bool is_count(const char* begin, const char* end) {
  if (*begin == '0') {
    return end == begin + 1;
  }
  const char* q = begin;
  return skip_digits(q, end) && q == end;
}

// real = "-"? ("0" | [1-9][0-9]*) ("." [0-9]+)? ([eE] [+-]? [0-9]+)?   (what %.17g prints for a
// finite double; no nan, inf, hex, leading '+' or '.')
bool is_real(const char* begin, const char* end) {
  const char* q = begin;
  if (*q == '-') {
    ++q;
  }
  if (q < end && *q == '0') {
    ++q;
  } else if (q < end && *q >= '1' && *q <= '9') {
    skip_digits(q, end);
  } else {
    return false;
  }
  if (q < end && *q == '.') {
    ++q;
    if (!skip_digits(q, end)) {
      return false;
    }
  }
  if (q < end && (*q == 'e' || *q == 'E')) {
    ++q;
    if (q < end && (*q == '+' || *q == '-')) {
      ++q;
    }
    if (!skip_digits(q, end)) {
      return false;
    }
  }
  return q == end;
}

bool next_double(const char*& p, double& out) {
  const char* begin = nullptr;
  const char* end = nullptr;
  if (!next_field(p, begin, end) || !is_real(begin, end)) {
    return false;
  }
  char* parsed = nullptr;
  out = std::strtod(begin, &parsed);
  return parsed == end && std::isfinite(out);  // 1e999 is real-shaped but not a double
}

bool next_count(const char*& p, std::uint64_t& out) {
  const char* begin = nullptr;
  const char* end = nullptr;
  if (!next_field(p, begin, end) || !is_count(begin, end)) {
    return false;
  }
  out = 0;
  for (const char* q = begin; q < end; ++q) {
    const auto digit = static_cast<std::uint64_t>(*q - '0');
    if (out > (UINT64_MAX - digit) / 10) {
      return false;
    }
    out = out * 10 + digit;
  }
  return true;
}

// flag = "0" | "1"
bool next_flag(const char*& p, bool& out) {
  std::uint64_t v = 0;
  if (!next_count(p, v) || v > 1) {
    return false;
  }
  out = v == 1;
  return true;
}

}  // namespace

std::size_t format_inputs(std::uint64_t cycle, const mission::MissionInputs& in, char* buffer,
                          std::size_t size) {
  std::size_t used = 0;
  bool ok = append(buffer, size, used, "I %llu %.17g %d %.17g %.17g %.17g %.17g %d",
                   static_cast<unsigned long long>(cycle), in.time, in.base.valid ? 1 : 0,
                   in.base.position.x(), in.base.position.y(), in.base.heading, in.base.speed,
                   in.arm.valid ? 1 : 0);
  for (int j = 0; ok && j < kinematics::kJointCount; ++j) {
    ok = append(buffer, size, used, " %.17g", in.arm.joints(j));
  }
  ok = ok && append(buffer, size, used, " %d %d %zu", in.sensor_level ? 1 : 0,
                    static_cast<int>(in.request), in.edges.size());
  for (const mission::SensorEdge& edge : in.edges) {
    ok = ok && append(buffer, size, used, " %.17g %d", edge.time, edge.rising ? 1 : 0);
  }
  return finish(ok, buffer, size, used);
}

std::size_t format_base_command(std::uint64_t cycle, double time, const mission::BaseCommand& base,
                                char* buffer, std::size_t size) {
  std::size_t used = 0;
  const bool ok = append(buffer, size, used, "B %llu %.17g %d %.17g %.17g",
                         static_cast<unsigned long long>(cycle), time, base.drive ? 1 : 0,
                         base.speed, base.heading);
  return finish(ok, buffer, size, used);
}

std::size_t format_arm_command(std::uint64_t cycle, double time, const mission::ArmCommand& arm,
                               char* buffer, std::size_t size) {
  std::size_t used = 0;
  bool ok =
      append(buffer, size, used, "A %llu %.17g", static_cast<unsigned long long>(cycle), time);
  for (int j = 0; ok && j < kinematics::kJointCount; ++j) {
    ok = append(buffer, size, used, " %.17g", arm.goal(j));
  }
  for (int j = 0; ok && j < kinematics::kJointCount; ++j) {
    ok = append(buffer, size, used, " %.17g", arm.speed(j));
  }
  return finish(ok, buffer, size, used);
}

namespace {
// Fiducials are numbered from 1 wherever a person reads them (console/README.md); 0 = none.
int person_number(int fiducial_index) { return fiducial_index >= 0 ? fiducial_index + 1 : 0; }
}  // namespace

std::size_t format_event(std::uint64_t cycle, const mission::MissionEvent& event, char* buffer,
                         std::size_t size) {
  std::size_t used = 0;
  const bool ok = append(buffer, size, used, "E %llu %.17g %s %d %d %d %.17g %.17g",
                         static_cast<unsigned long long>(cycle), event.time,
                         mission::to_string(event.kind), person_number(event.fiducial), event.point,
                         event.code, event.position.x(), event.position.y());
  return finish(ok, buffer, size, used);
}

std::size_t format_fault(std::uint64_t cycle, double time, const char* device, const char* message,
                         char* buffer, std::size_t size) {
  std::size_t used = 0;
  const bool ok = append(buffer, size, used, "F %llu %.17g %s ",
                         static_cast<unsigned long long>(cycle), time, device) &&
                  append_text(buffer, size, used, message);
  return finish(ok, buffer, size, used);
}

std::size_t format_note(std::uint64_t cycle, double time, const char* text, char* buffer,
                        std::size_t size) {
  std::size_t used = 0;
  const bool ok =
      append(buffer, size, used, "N %llu %.17g ", static_cast<unsigned long long>(cycle), time) &&
      append_text(buffer, size, used, text);
  return finish(ok, buffer, size, used);
}

bool parse_inputs(const char* line, std::uint64_t& cycle, mission::MissionInputs& in) {
  if (line[0] != 'I') {
    return false;
  }
  const char* p = line + 1;
  double x = 0.0;
  double y = 0.0;
  if (!next_count(p, cycle)) {
    return false;
  }
  bool ok = next_double(p, in.time) && next_flag(p, in.base.valid) && next_double(p, x) &&
            next_double(p, y) && next_double(p, in.base.heading) && next_double(p, in.base.speed) &&
            next_flag(p, in.arm.valid);
  in.base.position = Vec2(x, y);
  for (int j = 0; ok && j < kinematics::kJointCount; ++j) {
    ok = next_double(p, in.arm.joints(j));
  }
  std::uint64_t request = 0;
  std::uint64_t count = 0;
  ok = ok && next_flag(p, in.sensor_level) && next_count(p, request) && next_count(p, count) &&
       request <= static_cast<std::uint64_t>(mission::OperatorRequest::kAbort) &&
       count <= mission::kMaxEdgesPerStep;
  if (!ok) {
    return false;
  }
  in.request = static_cast<mission::OperatorRequest>(request);
  in.edges.clear();
  for (std::uint64_t k = 0; k < count; ++k) {
    mission::SensorEdge edge;
    if (!next_double(p, edge.time) || !next_flag(p, edge.rising) || !in.edges.push_back(edge)) {
      return false;
    }
  }
  return *p == '\0' || (*p == '\n' && p[1] == '\0');
}

}  // namespace fidseek::firmware
