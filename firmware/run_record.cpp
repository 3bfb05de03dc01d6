#include "firmware/run_record.hpp"

#include <cstdarg>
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

bool next_double(const char*& p, double& out) {
  char* end = nullptr;
  out = std::strtod(p, &end);
  if (end == p) {
    return false;
  }
  p = end;
  return true;
}

bool next_integer(const char*& p, long long& out) {
  char* end = nullptr;
  out = std::strtoll(p, &end, 10);
  if (end == p) {
    return false;
  }
  p = end;
  return true;
}

bool next_flag(const char*& p, bool& out) {
  long long v = 0;
  if (!next_integer(p, v) || (v != 0 && v != 1)) {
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
  if (line[0] != 'I' || line[1] != ' ') {
    return false;
  }
  const char* p = line + 1;
  long long number = 0;
  double x = 0.0;
  double y = 0.0;
  if (!next_integer(p, number) || number < 0) {
    return false;
  }
  cycle = static_cast<std::uint64_t>(number);
  bool ok = next_double(p, in.time) && next_flag(p, in.base.valid) && next_double(p, x) &&
            next_double(p, y) && next_double(p, in.base.heading) && next_double(p, in.base.speed) &&
            next_flag(p, in.arm.valid);
  in.base.position = Vec2(x, y);
  for (int j = 0; ok && j < kinematics::kJointCount; ++j) {
    ok = next_double(p, in.arm.joints(j));
  }
  long long request = 0;
  long long count = 0;
  ok = ok && next_flag(p, in.sensor_level) && next_integer(p, request) && next_integer(p, count) &&
       request >= 0 && request <= static_cast<long long>(mission::OperatorRequest::kAbort) &&
       count >= 0 && count <= static_cast<long long>(mission::kMaxEdgesPerStep);
  if (!ok) {
    return false;
  }
  in.request = static_cast<mission::OperatorRequest>(request);
  in.edges.clear();
  for (long long k = 0; k < count; ++k) {
    mission::SensorEdge edge;
    if (!next_double(p, edge.time) || !next_flag(p, edge.rising) || !in.edges.push_back(edge)) {
      return false;
    }
  }
  while (*p == ' ') {
    ++p;
  }
  return *p == '\n' || *p == '\0';
}

}  // namespace fidseek::firmware
