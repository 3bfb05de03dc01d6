#pragma once
// What the firmware tells the console once per control cycle: one plain value, filled from the
// drivers, the control loop and the mission (snapshot_from_mission.hpp fills the mission's part).
// Fixed capacities only, so copying it into the ConsoleModel never touches the heap.
//
// Units are SI like everywhere inside fidseek (m, s, rad, m/s); the screen converts to the
// units an operator reads (cm/s, mm, ms) through display_units.hpp.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/mission/fiducial_record.hpp"
#include "algorithms/mission/fiducial_search_mission.hpp"
#include "algorithms/mission/mission_config.hpp"
#include "algorithms/mission/mission_io.hpp"

namespace fidseek::console {

enum class LinkState : std::uint8_t {
  kConnecting,  // opening the port or handshaking
  kConnected,   // talking normally
  kLost,        // was connected, nothing heard for too long
  kFault,       // the device or the driver reports an error (see the message)
};

const char* to_string(LinkState state);

inline constexpr std::size_t kLinkMessageCapacity = 40;  // bytes, terminating NUL included

// The state of one device link (base, arm or sensor) with a short free text, e.g.
// "/dev/ttyS0 115200" or "stall" or "no SIP for 0.6 s".
struct LinkStatus {
  LinkState state = LinkState::kConnecting;
  char message[kLinkMessageCapacity] = {};

  // Copies `text` (truncated to fit; nullptr clears). Returns false when it had to truncate.
  bool set_message(const char* text);
};

// The control loop's own cost (STYLE.md "every call can tell its own cost"), s.
struct LoopTiming {
  double period = 0.0;      // measured period of the last cycle (or a short average)
  double jitter = 0.0;      // |period - nominal|, or its spread over a window
  double jitter_p99 = 0.0;  // the 99th percentile of |period - nominal| since the run started
  double worst_case = 0.0;  // the longest period since the run (or the program) started
};

inline constexpr std::size_t kMaxConsolePlanPoints = mission::kMaxPlanPoints;

inline constexpr std::size_t kDetailCapacity = 192;  // bytes: two rows of 80 columns and more
inline constexpr std::size_t kPathCapacity = 128;

// Copies `text` into `out` (capacity `size`), cut to fit; nullptr clears.
void copy_text(char* out, std::size_t size, const char* text);

struct ConsoleSnapshot {
  // One clock for the screen: the session's monotonic clock, s since the session started.
  // Log lines are stamped with it and the screen redraws on it.
  double time = 0.0;
  // The run's own clock (mission time: 0 at the run's first cycle), shown as "run t", and the
  // time left, estimated by fill_from_mission (< 0: unknown). run_started is false before the
  // first run of the session.
  bool run_started = false;
  double run_time = 0.0;        // s
  double run_time_left = -1.0;  // s

  // Why the robot is stopped when it is faulted, in full ("base: pioneer on /dev/ttyS0: link
  // lost: ..."); empty when nothing is wrong. The screen shows it on its detail rows.
  char fault[kDetailCapacity] = {};
  // Where the current (or last) run logs and which configuration file the firmware read.
  char run_folder[kPathCapacity] = {};
  char config_file[kPathCapacity] = {};

  LinkStatus base_link;
  LinkStatus arm_link;
  LinkStatus sensor_link;
  LoopTiming loop;
  // The firmware has stopped everything on an e-stop and holds the motors off until the
  // operator resets it (x, then y): no run starts meanwhile.
  bool emergency_stopped = false;

  mission::MissionPhase phase = mission::MissionPhase::kIdle;
  // The method and speed of the run in progress (or of the last one).
  mission::SearchMethod method = mission::SearchMethod::kStochastic;
  double commanded_speed = 0.0;  // m/s

  // The base as the robot believes it (stochastic: filter, spiral: odometry), W.
  bool base_valid = false;
  Vec2 base_position = Vec2::Zero();  // m
  double base_heading = 0.0;          // rad
  double base_speed = 0.0;            // m/s, measured

  // The layout p_i (W) and what happened to each; records has the same size as fiducials, or
  // is empty before the first run. current_fiducial is -1 when no fiducial is being worked on.
  FixedVector<Vec2, mission::kMaxFiducials> fiducials;
  FixedVector<mission::FiducialRecord, mission::kMaxFiducials> records;
  int current_fiducial = -1;

  // The current plan's search points in W, in order; the first plan_visited have been reached.
  FixedVector<Vec2, kMaxConsolePlanPoints> plan_points;
  std::size_t plan_visited = 0;

  // The tool's ground point in W (base belief plus forward kinematics of the measured joints).
  bool tool_valid = false;
  Vec2 tool_point = Vec2::Zero();

  // The mission's events of this cycle (MissionOutputs::events), for the log pane.
  FixedVector<mission::MissionEvent, mission::kMaxEventsPerStep> events;
  bool events_overflowed = false;
};

}  // namespace fidseek::console
