#pragma once
// The lines of a run's event log (firmware/README.md, "Run log", documents the format): one line
// per record, fields separated by single spaces, numbers in C locale, doubles with 17
// significant digits so that they read back bit for bit (replay must see exactly the inputs the
// mission saw). Formatting goes into caller-owned fixed buffers: no heap on the loop's path.
//
//   I cycle time base_valid x y heading speed arm_valid q0..q6 level request n {edge_t rising}*n
//   B cycle time drive speed heading                     base command, when it changes
//   A cycle time goal0..goal6 speed0..speed6             arm command, when the mission sends one
//   E cycle time kind fiducial point code x y            mission event (kind as to_string names it)
//   F cycle time device message...                      fault (message runs to the end of line)
//   N cycle time text...                                 note: start-up, stop sequence, e-stop
//
// Each function returns the line's length including its '\n', or 0 when the buffer is too small
// (nothing is cut silently).

#include <cstddef>
#include <cstdint>

#include "algorithms/mission/mission_io.hpp"

namespace fidseek::firmware {

// Longest input line: 14 doubles and 16 edges of 17-digit numbers, with room to spare.
inline constexpr std::size_t kMaxRecordLength = 2048;

[[nodiscard]] std::size_t format_inputs(std::uint64_t cycle, const mission::MissionInputs& in,
                                        char* buffer, std::size_t size);
[[nodiscard]] std::size_t format_base_command(std::uint64_t cycle, double time,
                                              const mission::BaseCommand& base, char* buffer,
                                              std::size_t size);
[[nodiscard]] std::size_t format_arm_command(std::uint64_t cycle, double time,
                                             const mission::ArmCommand& arm, char* buffer,
                                             std::size_t size);
[[nodiscard]] std::size_t format_event(std::uint64_t cycle, const mission::MissionEvent& event,
                                       char* buffer, std::size_t size);
[[nodiscard]] std::size_t format_fault(std::uint64_t cycle, double time, const char* device,
                                       const char* message, char* buffer, std::size_t size);
[[nodiscard]] std::size_t format_note(std::uint64_t cycle, double time, const char* text,
                                      char* buffer, std::size_t size);

// Reads an I line back (replay). False for anything that is not a complete, well-formed I line.
[[nodiscard]] bool parse_inputs(const char* line, std::uint64_t& cycle, mission::MissionInputs& in);

}  // namespace fidseek::firmware
