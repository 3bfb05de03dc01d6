#pragma once
// The control loop's body: one cycle reads the devices, fills the mission's inputs, steps the
// mission (the same code the simulator runs), writes its commands and logs both. Safety lives
// here too: a device fault, the end of the mission, an operator abort or e-stop, a signal or a
// stalled loop all end in safe_stop(): base STOP, arm held at its present position, the event
// in the run log.
//
// Per cycle, in this order:
//   0. e-stop intent: ARCOS E_STOP before anything else
//   1. base.update(now)   Pioneer link service, odometry (SIPs arrive at 10 Hz)
//   2. arm.read()         Dynamixel BULK_READ of the joints
//   3. sensor.poll()      edges since the last cycle, level, health
//   4. inputs -> run log (I record), then any device fault -> safe stop
//   5. mission.step()     events -> run log (E records, durable)
//   6. base command when it changes (VEL + HEAD), arm goals when the mission sends them
//      (SYNC_WRITE goal + speed)
//   7. mission done -> safe stop with its outcome
//
// Frames: the base's odometry is in the controller's odometric frame, reset (SETO) at start-up
// where the robot stands at `frame` in W; p_W = origin + R(heading) p_odo, theta_W = heading +
// theta_odo. Times: the mission clock is CLOCK_MONOTONIC minus `epoch_s` (sensor edges are on
// CLOCK_MONOTONIC, drivers/sensor/sensor_edge.hpp).
//
// Nothing here allocates after construction (tests/firmware proves it with fakes).

#include <array>
#include <cstddef>
#include <cstdint>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "drivers/sensor/edge_source.hpp"
#include "firmware/device_interfaces.hpp"
#include "firmware/record_sink.hpp"
#include "firmware/run_outcome.hpp"

namespace fidseek::firmware {

struct CycleDevices {
  BaseDevice& base;
  ArmDevice& arm;
  drivers::EdgeSource& sensor;
};

// Where the odometric frame's origin sits in W.
struct OdometryFrame {
  Vec2 origin = Vec2::Zero();
  double heading = 0.0;  // rad
};

// Joint speed of the hold command: the goal is where the arm already is, so the speed only
// bounds the correction of the last few ticks.
inline constexpr double kHoldSpeed = 0.5;  // rad/s

class ControlCycle {
 public:
  static constexpr std::size_t kMaxMessageLength = 384;

  // `log` may be null (no run log). Nothing is read or sent until the first step().
  ControlCycle(const CycleDevices& devices, mission::FiducialSearchMission& mission,
               RecordSink* log, const OdometryFrame& frame, double epoch_s);

  // One cycle at `now_s` (CLOCK_MONOTONIC seconds). kRunning while the run goes on; anything
  // else means safe_stop() has been done.
  [[nodiscard]] RunOutcome step(double now_s, OperatorIntent intent);

  // Base STOP, arm held, `why` logged with `device: message` (durable). Idempotent: only the
  // first call of a run acts. For the loop's own reasons (signal, stall, time-out).
  void safe_stop(double now_s, RunOutcome why, const char* device, const char* message);

  // A free-form note in the run log (durable).
  void note(double now_s, const char* text);

  [[nodiscard]] RunOutcome outcome() const { return outcome_; }
  // Why the run stopped ("" while running or after a clean finish).
  [[nodiscard]] const char* stop_reason() const { return reason_.data(); }
  // The stop sent the arm a hold at its present position (false: no position was ever read, or
  // the write failed, and the arm keeps its last goal).
  [[nodiscard]] bool arm_held() const { return arm_held_; }
  [[nodiscard]] std::uint64_t cycles() const { return cycle_; }
  [[nodiscard]] double epoch() const { return epoch_s_; }
  [[nodiscard]] const mission::MissionInputs& inputs() const { return in_; }
  [[nodiscard]] const mission::MissionOutputs& outputs() const { return out_; }
  [[nodiscard]] const mission::FiducialSearchMission& mission() const { return mission_; }
  // Records that could not be written (log full, disk error, line too long).
  [[nodiscard]] std::uint64_t lost_records() const { return lost_records_; }
  [[nodiscard]] std::uint64_t lost_sensor_edges() const { return lost_edges_; }

 private:
  void write_record(std::size_t length, bool durable);
  void send_base(double t);
  void send_arm(double t);
  [[nodiscard]] RunOutcome fault(double now_s, const char* device, const char* message);

  CycleDevices devices_;
  mission::FiducialSearchMission& mission_;
  RecordSink* log_;
  OdometryFrame frame_;
  double epoch_s_;

  mission::MissionInputs in_;
  mission::MissionOutputs out_;
  std::array<drivers::SensorEdge, mission::kMaxEdgesPerStep> edges_{};
  ArmReading arm_{};
  bool arm_known_ = false;  // arm_ holds a position read from the servos
  bool arm_held_ = false;   // safe_stop() held the arm where it was
  bool base_sent_ = false;
  mission::BaseCommand last_base_;
  RunOutcome outcome_ = RunOutcome::kRunning;
  std::uint64_t cycle_ = 0;
  std::uint64_t lost_records_ = 0;
  std::uint64_t lost_edges_ = 0;
  std::array<char, kMaxMessageLength> reason_{};
  std::array<char, kMaxRecordLength> line_{};
};

}  // namespace fidseek::firmware
