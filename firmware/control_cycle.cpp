#include "firmware/control_cycle.hpp"

#include <cstdio>

#include "firmware/message_text.hpp"

namespace fidseek::firmware {

const char* to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kRunning:
      return "running";
    case RunOutcome::kFinished:
      return "finished";
    case RunOutcome::kAborted:
      return "aborted";
    case RunOutcome::kEmergencyStop:
      return "emergency-stop";
    case RunOutcome::kSignalled:
      return "signalled";
    case RunOutcome::kDeviceFault:
      return "device-fault";
    case RunOutcome::kMissionFault:
      return "mission-fault";
    case RunOutcome::kLoopStalled:
      return "loop-stalled";
    case RunOutcome::kTimedOut:
      return "timed-out";
  }
  return "unknown";
}

ControlCycle::ControlCycle(const CycleDevices& devices, mission::FiducialSearchMission& mission,
                           RecordSink* log, const OdometryFrame& frame, double epoch_s)
    : devices_(devices), mission_(mission), log_(log), frame_(frame), epoch_s_(epoch_s) {}

void ControlCycle::write_record(std::size_t length, bool durable) {
  if (length == 0 || (log_ != nullptr && !log_->write(line_.data(), length, durable))) {
    ++lost_records_;
  }
}

void ControlCycle::note(double now_s, const char* text) {
  write_record(format_note(cycle_, now_s - epoch_s_, text, line_.data(), line_.size()), true);
}

RunOutcome ControlCycle::fault(double now_s, const char* device, const char* message) {
  safe_stop(now_s, RunOutcome::kDeviceFault, device, message);
  return outcome_;
}

RunOutcome ControlCycle::step(double now_s, OperatorIntent intent) {
  if (outcome_ != RunOutcome::kRunning) {
    return outcome_;
  }
  ++cycle_;
  const double t = now_s - epoch_s_;
  // 0. The e-stop is the first thing the base hears, before any reading or planning.
  bool e_stop_failed = false;
  if (intent == OperatorIntent::kEmergencyStop) {
    e_stop_failed = devices_.base.emergency_stop() != DeviceStatus::kOk;
  }

  // 1. Base: link service and odometry, mapped from the odometric frame into W.
  const BaseReading base = devices_.base.update(now_s);
  in_.time = t;
  in_.base.valid = base.has_odometry && !base.fault;
  if (base.has_odometry) {
    in_.base.position = frame_.origin + rotate(frame_.heading, Vec2(base.x, base.y));
    in_.base.heading = frame_.heading + base.heading;
    in_.base.speed = base.speed;
  }

  // 2. Arm: present joint positions.
  ArmReading reading;
  const bool arm_ok = devices_.arm.read(reading) == DeviceStatus::kOk;
  if (arm_ok) {
    arm_ = reading;
    arm_known_ = true;
  }
  in_.arm.valid = arm_ok;
  in_.arm.joints = arm_.joints;

  // 3. Sensor: edges since the last cycle, on the mission clock.
  const drivers::SensorPoll poll = devices_.sensor.poll(edges_.data(), edges_.size(), now_s);
  in_.edges.clear();
  for (std::size_t k = 0; k < poll.count; ++k) {
    const mission::SensorEdge edge{edges_[k].time_s - epoch_s_,
                                   edges_[k].kind == drivers::EdgeKind::kFired};
    static_cast<void>(in_.edges.push_back(edge));  // poll wrote at most the capacity
  }
  lost_edges_ = devices_.sensor.lost_edges();
  in_.sensor_level = poll.fired();
  in_.request = intent == OperatorIntent::kNone ? mission::OperatorRequest::kNone
                                                : mission::OperatorRequest::kAbort;

  // 4. What the mission is about to see goes into the log first: a replay needs it whatever
  // happens next.
  write_record(format_inputs(cycle_, in_, line_.data(), line_.size()), false);
  if (e_stop_failed) {
    return fault(now_s, "base", devices_.base.message());
  }
  // The controller's e-stop flag in a SIP that came back within this very cycle is the answer
  // to the operator's E_STOP, not a device fault: the mission still hears the abort and the run
  // ends as an emergency stop (a slow host, the e2e console test under ASan, saw it).
  const bool e_stop_answered = intent == OperatorIntent::kEmergencyStop && base.e_stopped;
  if (base.fault && !e_stop_answered) {
    return fault(now_s, "base", devices_.base.message());
  }
  if (!arm_ok) {
    return fault(now_s, "arm", devices_.arm.message());
  }
  if (poll.health != drivers::SensorHealth::kOk) {
    char text[kMaxMessageLength];
    format_message(text, sizeof text, "%s: %s", drivers::describe(poll.health),
                   devices_.sensor.message());
    return fault(now_s, "sensor", text);
  }

  // 5. The mission.
  mission_.step(in_, out_);
  for (const mission::MissionEvent& event : out_.events) {
    write_record(format_event(cycle_, event, line_.data(), line_.size()), true);
  }
  if (out_.events_overflowed) {
    note(now_s, "more mission events in one cycle than the output holds: some were not logged");
  }

  // 6. Commands. A failed command is a device fault like a failed read.
  if (!base_sent_ || out_.base.drive != last_base_.drive || out_.base.speed != last_base_.speed ||
      out_.base.heading != last_base_.heading) {
    const DeviceStatus status =
        out_.base.drive ? devices_.base.drive(out_.base.speed, out_.base.heading - frame_.heading)
                        : devices_.base.stop();
    write_record(format_base_command(cycle_, t, out_.base, line_.data(), line_.size()), false);
    if (status != DeviceStatus::kOk) {
      return fault(now_s, "base", devices_.base.message());
    }
    base_sent_ = true;
    last_base_ = out_.base;
  }
  if (out_.arm.send) {
    write_record(format_arm_command(cycle_, t, out_.arm, line_.data(), line_.size()), false);
    if (devices_.arm.write_goal(out_.arm.goal, out_.arm.speed) != DeviceStatus::kOk) {
      return fault(now_s, "arm", devices_.arm.message());
    }
  }

  // 7. The end of the mission, whichever way it ended.
  switch (mission_.phase()) {
    case mission::MissionPhase::kIdle:
    case mission::MissionPhase::kRunning:
      return RunOutcome::kRunning;
    case mission::MissionPhase::kFinished:
      safe_stop(now_s, RunOutcome::kFinished, "mission", "");
      break;
    case mission::MissionPhase::kAborted:
      safe_stop(now_s,
                intent == OperatorIntent::kEmergencyStop ? RunOutcome::kEmergencyStop
                                                         : RunOutcome::kAborted,
                "operator",
                intent == OperatorIntent::kEmergencyStop ? "emergency stop" : "abort requested");
      break;
    case mission::MissionPhase::kFaulted:
      safe_stop(now_s, RunOutcome::kMissionFault, "mission", "sensor stuck on");
      break;
  }
  return outcome_;
}

void ControlCycle::safe_stop(double now_s, RunOutcome why, const char* device,
                             const char* message) {
  if (outcome_ != RunOutcome::kRunning) {
    return;
  }
  outcome_ = why;
  const double t = now_s - epoch_s_;
  if (why != RunOutcome::kFinished) {
    format_message(reason_.data(), reason_.size(), "%s: %s", device, message);
    write_record(format_fault(cycle_, t, device, message, line_.data(), line_.size()), true);
  }
  // Base: STOP (VEL 0 and hold). After an e-stop the controller has already stopped hard.
  const bool base_stopped = devices_.base.stop() == DeviceStatus::kOk;
  // Arm: goal = present position, so it holds where it is with torque on. Without any position
  // read from the servos the arm keeps its current goal (torque stays on).
  bool arm_held = false;
  if (arm_known_) {
    ArmReading now;
    if (devices_.arm.read(now) == DeviceStatus::kOk) {
      arm_ = now;
    }
    arm_held = devices_.arm.write_goal(arm_.joints, JointVector::Constant(kHoldSpeed)) ==
               DeviceStatus::kOk;
  }
  arm_held_ = arm_held;
  char text[kMaxMessageLength];
  format_message(text, sizeof text, "stop (%s): base %s, arm %s", to_string(why),
                 base_stopped                           ? "STOP sent"
                 : devices_.base.stopped_at_link_loss() ? "STOP + CLOSE sent when its link was lost"
                                                        : "STOP failed",
                 arm_held ? "held at its present position"
                          : "not commanded (it keeps its current goal, torque on)");
  write_record(format_note(cycle_, t, text, line_.data(), line_.size()), true);
}

}  // namespace fidseek::firmware
