#pragma once
// The one seam of the mission (DESIGN.md "One seam for the mission"): everything algorithm 1
// consumes arrives in one MissionInputs per step, everything it decides leaves in one
// MissionOutputs. The firmware fills the inputs from the drivers, the simulator from its world,
// a test from a script; a logged run replays through the unchanged mission.
//
// Frames and units: world W (origin at the base start, x along the artifact), base B, SI units.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::mission {

using kinematics::JointVector;

inline constexpr std::size_t kMaxEdgesPerStep = 16;
inline constexpr std::size_t kMaxEventsPerStep = 16;

// What the robot knows of its base: odometry (dead reckoning) in W.
struct BaseKnowledge {
  bool valid = false;
  Vec2 position = Vec2::Zero();  // m, W
  double heading = 0.0;          // rad, W
  double speed = 0.0;            // m/s along the heading (measured)
};

// The arm's measured joints.
struct ArmKnowledge {
  bool valid = false;
  JointVector joints = JointVector::Zero();  // rad
};

// One transition of the photoelectric sensor output.
struct SensorEdge {
  double time = 0.0;    // s, on the mission clock
  bool rising = false;  // true: the reflector became visible
};

enum class OperatorRequest : std::uint8_t {
  kNone,
  kAbort,  // stop the base, hold the arm, end the run as aborted
};

struct MissionInputs {
  double time = 0.0;  // s, mission clock (monotonic)
  BaseKnowledge base;
  ArmKnowledge arm;
  FixedVector<SensorEdge, kMaxEdgesPerStep> edges;  // since the previous step, in time order
  bool sensor_level = false;                        // output level now (true: reflector seen)
  OperatorRequest request = OperatorRequest::kNone;
};

struct BaseCommand {
  bool drive = false;    // false: stop (VEL 0)
  double speed = 0.0;    // m/s
  double heading = 0.0;  // rad, W
};

// A new arm goal: joint targets and per-joint speeds (rad/s) chosen so all joints arrive
// together. `send` is false when the arm should keep its current goal (hold).
struct ArmCommand {
  bool send = false;
  JointVector goal = JointVector::Zero();
  JointVector speed = JointVector::Zero();
};

enum class EventKind : std::uint8_t {
  kRunStarted,
  kApproach,          // moving to the expected position of a fiducial
  kSearchStarted,     // a search plan begins (point = number of points)
  kPointReached,      // the arm is at search point `point`
  kReplanned,         // a plan was used up in reach: a new one begins
  kIntercepted,       // the sensor fired: fiducial found
  kForeignReflector,  // the sensor fired far from the fiducial searched for: ignored
  kMissed,            // the fiducial left reach without a hit
  // The fiducial is out of reach ahead of the arm, on a line that crosses the reach as the
  // base drives on (a hit's observation moved the believed base back, or the line passes inside
  // the inner reach): its plan is dropped and it is waited for, not missed; a second kApproach
  // follows when it comes into reach.
  kWaitingForReach,
  kPlanFailed,   // planning failed (status in `code`)
  kSensorStuck,  // the sensor stayed on too long: the run stops
  kRunFinished,
  kRunAborted,
};

const char* to_string(EventKind kind);

struct MissionEvent {
  EventKind kind = EventKind::kRunStarted;
  double time = 0.0;
  int fiducial = -1;             // index into the layout, -1 when not about one fiducial
  int point = -1;                // search point index or count, -1 when not applicable
  int code = 0;                  // extra detail (a SearchStatus for kPlanFailed)
  Vec2 position = Vec2::Zero();  // W: the tool's ground point (kIntercepted, kPointReached)
};

struct MissionOutputs {
  BaseCommand base;
  ArmCommand arm;
  FixedVector<MissionEvent, kMaxEventsPerStep> events;
  bool events_overflowed = false;  // more than kMaxEventsPerStep events in one step
};

}  // namespace fidseek::mission
