#include "drivers/cyton/cyton_client.hpp"

#include <cstdarg>
#include <cstdio>
#include <utility>

#include "drivers/cyton/mx2_control_table.hpp"
#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/status_error.hpp"

namespace fidseek::drivers::cyton {

namespace mx = dynamixel::mx;
namespace mx2 = dynamixel::mx2;

const char* status_name(CytonStatus status) {
  switch (status) {
    case CytonStatus::kOk:
      return "ok";
    case CytonStatus::kNotOpen:
      return "not open";
    case CytonStatus::kPortError:
      return "port error";
    case CytonStatus::kTimeout:
      return "timeout";
    case CytonStatus::kServoFault:
      return "servo fault";
    case CytonStatus::kMissingServo:
      return "missing servo";
    case CytonStatus::kModelMismatch:
      return "model mismatch";
    case CytonStatus::kInvalidArgument:
      return "invalid argument";
  }
  return "unknown";
}

const ServoInfo* ScanResult::find(std::uint8_t id) const {
  for (const ServoInfo& info : found) {
    if (info.id == id) {
      return &info;
    }
  }
  return nullptr;
}

bool GoalReport::any_position_clamped() const {
  for (const bool clamped : position_clamped) {
    if (clamped) {
      return true;
    }
  }
  return false;
}

bool GoalReport::any_speed_clamped() const {
  for (const bool clamped : speed_clamped) {
    if (clamped) {
      return true;
    }
  }
  return false;
}

bool ArmState::any_fault() const {
  for (const std::uint8_t bits : error) {
    if (bits != 0) {
      return true;
    }
  }
  return false;
}

std::size_t format_faults(const std::array<std::uint8_t, kJointCount>& error, char* buffer,
                          std::size_t size, int protocol) {
  const ServoProtocol reader(protocol == 2 ? 2 : 1);
  std::size_t length = 0;
  auto room = [&]() -> std::size_t { return length < size ? size - length : 0; };
  auto at = [&]() -> char* { return length < size ? buffer + length : nullptr; };
  if (size > 0) {
    buffer[0] = '\0';
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (error[j] == 0) {
      continue;
    }
    char names[96];
    (void)reader.format_error(error[j], names, sizeof names);
    const int n = std::snprintf(at(), room(), "%s%s (id %u): %s", length > 0 ? "; " : "",
                                servo_name(j), static_cast<unsigned>(joint_servo_id(j)), names);
    if (n > 0) {
      length += static_cast<std::size_t>(n);
    }
  }
  if (length == 0) {
    const int n = std::snprintf(buffer, size, "none");
    length = n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (size > 0 && length >= size) {
    buffer[size - 1] = '\0';
  }
  return length;
}

CytonClient::CytonClient(CytonConfig config)
    : config_(std::move(config)), protocol_((validate(config_), config_.protocol)) {
  speed_limit_.fill(protocol_.default_speed_limit());
}

CytonClient::CytonClient(CytonConfig config, ByteStream& link)
    : config_(std::move(config)), link_(&link), protocol_((validate(config_), config_.protocol)) {
  speed_limit_.fill(protocol_.default_speed_limit());
}

void CytonClient::set_error(const char* format, ...) {
  const int prefix = std::snprintf(error_, sizeof error_, "cyton on %s: ", config_.device.c_str());
  const std::size_t used = prefix > 0 && static_cast<std::size_t>(prefix) < sizeof error_
                               ? static_cast<std::size_t>(prefix)
                               : 0;
  std::va_list args;
  va_start(args, format);
  std::vsnprintf(error_ + used, sizeof error_ - used, format, args);
  va_end(args);
}

CytonStatus CytonClient::open() {
  if (!link_->open(config_.device.c_str(), config_.baud)) {
    set_error("cannot open the bus: %s", link_->last_error());
    return CytonStatus::kPortError;
  }
  protocol_.reset();
  error_[0] = '\0';
  return CytonStatus::kOk;
}

CytonStatus CytonClient::send(const ServoProtocol::Request& request) {
  if (!link_->is_open()) {
    set_error("bus not open");
    return CytonStatus::kNotOpen;
  }
  // Stale bytes (a late reply to an earlier request) must not be taken for this one's answer.
  link_->discard_input();
  protocol_.reset();
  if (!link_->write_all(request.data(), request.size(), config_.write_timeout_ms)) {
    set_error("cannot send: %s", link_->last_error());
    return CytonStatus::kPortError;
  }
  ++statistics_.transactions;
  return CytonStatus::kOk;
}

CytonClient::Wait CytonClient::read_more(Clock::time_point deadline) {
  const Clock::time_point now = Clock::now();
  if (now >= deadline) {
    return Wait::kTimeout;
  }
  const auto remaining = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
  const unsigned wait_ms = static_cast<unsigned>(remaining.count()) + 1U;
  const long got = link_->read_some(read_buffer_.data(), read_buffer_.size(), wait_ms);
  if (got < 0) {
    return Wait::kPortError;
  }
  for (long i = 0; i < got; ++i) {
    // The decoder is drained after every push below, so it always has room.
    protocol_.push(read_buffer_[static_cast<std::size_t>(i)]);
    for (;;) {
      const ServoProtocol::Event event = protocol_.poll(parsed_);
      if (event == ServoProtocol::Event::kNeedMore) {
        break;
      }
      if (event == ServoProtocol::Event::kStatus) {
        // Park complete packets: await_status() consumes them one by one.
        if (!pending_.push_back(parsed_)) {
          ++statistics_.stray_packets;
        }
      } else {
        ++statistics_.bad_checksums;
      }
    }
  }
  return Wait::kGot;
}

CytonClient::Wait CytonClient::await_status(std::uint8_t id, Clock::time_point deadline,
                                            Status& reply) {
  for (;;) {
    while (pending_head_ < pending_.size()) {
      const Status& packet = pending_[pending_head_++];
      if (pending_head_ == pending_.size()) {
        pending_.clear();
        pending_head_ = 0;
      }
      if (packet.id == id) {
        reply = packet;
        return Wait::kGot;
      }
      ++statistics_.stray_packets;
    }
    const Wait got = read_more(deadline);
    if (got != Wait::kGot) {
      return got;
    }
  }
}

CytonStatus CytonClient::servo_fault(std::uint8_t id, std::uint8_t error, const char* what) {
  char names[96];
  (void)protocol_.format_error(error, names, sizeof names);
  set_error("%s (id %u) reports %s during %s", servo_name(id), static_cast<unsigned>(id), names,
            what);
  return CytonStatus::kServoFault;
}

CytonStatus CytonClient::transact(const ServoProtocol::Request& request, std::uint8_t id,
                                  const char* what, Status& reply) {
  for (unsigned attempt = 0; attempt <= config_.retries; ++attempt) {
    if (attempt > 0) {
      ++statistics_.retries;
    }
    pending_.clear();
    pending_head_ = 0;
    const CytonStatus sent = send(request);
    if (sent != CytonStatus::kOk) {
      return sent;
    }
    const Clock::time_point deadline =
        Clock::now() + std::chrono::milliseconds(config_.reply_timeout_ms);
    const Wait got = await_status(id, deadline, reply);
    if (got == Wait::kGot) {
      return CytonStatus::kOk;
    }
    if (got == Wait::kPortError) {
      set_error("%s of %s (id %u) failed: %s", what, servo_name(id), static_cast<unsigned>(id),
                link_->last_error());
      return CytonStatus::kPortError;
    }
    ++statistics_.timeouts;
  }
  set_error("no reply from %s (id %u) to %s within %u ms, %u attempts", servo_name(id),
            static_cast<unsigned>(id), what, config_.reply_timeout_ms, config_.retries + 1U);
  return CytonStatus::kTimeout;
}

CytonStatus CytonClient::ping(std::uint8_t id, std::uint8_t& error) {
  if (!protocol_.encode_ping(id, request_)) {
    set_error("cannot ping id %u", static_cast<unsigned>(id));
    return CytonStatus::kInvalidArgument;
  }
  const CytonStatus status = transact(request_, id, "ping", reply_);
  if (status != CytonStatus::kOk) {
    return status;
  }
  error = reply_.error();
  return CytonStatus::kOk;
}

CytonStatus CytonClient::read_register(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                                       const char* what) {
  if (!protocol_.encode_read(id, address, length, request_)) {
    set_error("cannot encode the %s of id %u", what, static_cast<unsigned>(id));
    return CytonStatus::kInvalidArgument;
  }
  const CytonStatus status = transact(request_, id, what, reply_);
  if (status != CytonStatus::kOk) {
    return status;
  }
  if (reply_.params.size() != length) {
    set_error("%s (id %u) answered the %s with %zu bytes, not %u", servo_name(id),
              static_cast<unsigned>(id), what, reply_.params.size(), static_cast<unsigned>(length));
    return CytonStatus::kTimeout;
  }
  if (reply_.error() != 0) {
    return servo_fault(id, reply_.error(), what);
  }
  return CytonStatus::kOk;
}

CytonStatus CytonClient::read_identity(std::uint8_t id, std::uint16_t& model,
                                       std::uint8_t& firmware) {
  const CytonStatus status =
      read_register(id, protocol_.identity_address(), protocol_.identity_length(), "model read");
  if (status == CytonStatus::kOk || status == CytonStatus::kServoFault) {
    if (reply_.params.size() == protocol_.identity_length()) {
      protocol_.parse_identity(reply_.params.data(), model, firmware);
    }
  }
  return status;
}

CytonStatus CytonClient::read_model(std::uint8_t id, std::uint16_t& model) {
  std::uint8_t firmware = 0;
  return read_identity(id, model, firmware);
}

CytonStatus CytonClient::scan(ScanResult& result) {
  result.found.clear();
  for (std::uint8_t id = 0; id < kServoCount; ++id) {
    std::uint8_t error = 0;
    const CytonStatus pinged = ping(id, error);
    if (pinged == CytonStatus::kTimeout) {
      continue;  // absent
    }
    if (pinged != CytonStatus::kOk) {
      return pinged;
    }
    ServoInfo info;
    info.id = id;
    info.error = error;
    const CytonStatus read = read_identity(id, info.model, info.firmware);
    if (read != CytonStatus::kOk && read != CytonStatus::kServoFault) {
      return read;
    }
    (void)result.found.push_back(info);  // at most kServoCount ids are scanned
  }
  error_[0] = '\0';
  return CytonStatus::kOk;
}

CytonStatus CytonClient::initialise(ScanResult& result) {
  const CytonStatus scanned = scan(result);
  if (scanned != CytonStatus::kOk) {
    return scanned;
  }
  const std::size_t required = config_.require_gripper ? kServoCount : kJointCount;
  for (std::uint8_t id = 0; id < required; ++id) {
    const ServoInfo* info = result.find(id);
    if (info == nullptr) {
      set_error("%s (id %u) does not answer its ping", servo_name(id), static_cast<unsigned>(id));
      return CytonStatus::kMissingServo;
    }
    const std::uint16_t expected = config_.expected_models[id];
    if (!protocol_.model_matches(expected, info->model)) {
      set_error("%s (id %u) is model %u (%s), expected %s%u", servo_name(id),
                static_cast<unsigned>(id), static_cast<unsigned>(info->model),
                mx::model_name(info->model), expected == kAnyMxModel ? "any MX, not " : "",
                static_cast<unsigned>(expected == kAnyMxModel ? info->model : expected));
      return CytonStatus::kModelMismatch;
    }
  }
  for (const ServoInfo& info : result.found) {
    bool write_delay = true;
    if (protocol_.version() == 2) {
      // MX(2.0) EEPROM (Return Delay, 9) takes writes only with the torque off, and shutdown
      // leaves the arm holding: write it only when it differs, so a restart finds it set.
      const CytonStatus read =
          read_register(info.id, protocol_.return_delay_address(), 1, "return delay read");
      if (read != CytonStatus::kOk) {
        return read;
      }
      write_delay = reply_.params[0] != config_.return_delay;
    }
    const CytonStatus written =
        write_delay
            ? write_register(info.id, protocol_.return_delay_address(), &config_.return_delay, 1)
            : CytonStatus::kOk;
    if (written != CytonStatus::kOk) {
      return written;
    }
    if (protocol_.version() == 2) {
      // Profile Velocity above Velocity Limit (44) is refused (data limit): stay under it.
      const CytonStatus read =
          read_register(info.id, mx2::address::kVelocityLimit, 4, "velocity limit read");
      if (read != CytonStatus::kOk) {
        return read;
      }
      speed_limit_[info.id] = mx2::read_u32(reply_.params.data());
    }
  }
  error_[0] = '\0';
  return CytonStatus::kOk;
}

CytonStatus CytonClient::write_register(std::uint8_t id, std::uint16_t address,
                                        const std::uint8_t* data, std::size_t count) {
  if (!protocol_.encode_write(id, address, data, count, request_) ||
      id == dynamixel::kBroadcastId) {
    set_error("cannot write %zu bytes at address %u of id %u", count,
              static_cast<unsigned>(address), static_cast<unsigned>(id));
    return CytonStatus::kInvalidArgument;
  }
  const CytonStatus status = transact(request_, id, "write", reply_);
  if (status != CytonStatus::kOk) {
    return status;
  }
  if (reply_.error() != 0) {
    return servo_fault(id, reply_.error(), "write");
  }
  return CytonStatus::kOk;
}

CytonStatus CytonClient::set_torque(bool enabled) {
  const std::uint8_t value = enabled ? 1 : 0;
  const std::size_t count = config_.require_gripper ? kServoCount : kJointCount;
  for (std::uint8_t id = 0; id < count; ++id) {
    const CytonStatus status = write_register(id, protocol_.torque_enable_address(), &value, 1);
    if (status != CytonStatus::kOk) {
      return status;
    }
  }
  return CytonStatus::kOk;
}

CytonStatus CytonClient::write_goals(const JointVector& position_rad,
                                     const JointVector& speed_rad_s, GoalReport& report) {
  std::array<std::uint8_t, kJointCount> ids{};
  std::array<std::uint8_t, kJointCount * ServoProtocol::kMaxGoalLength> data{};
  const std::size_t length = protocol_.goal_length();
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const GoalTick goal = ticks_from_radians(config_.joints[j], position_rad[j]);
    if (!goal.valid) {
      set_error("goal of %s is not a finite angle; nothing sent", servo_name(j));
      return CytonStatus::kInvalidArgument;
    }
    ids[j] = joint_servo_id(j);
    const mx::MovingSpeed speed = protocol_.speed(speed_rad_s[j], speed_limit_[ids[j]]);
    report.goal_ticks[j] = goal.tick;
    report.position_clamped[j] = goal.clamped;
    report.speed_counts[j] = speed.count;
    report.speed_clamped[j] = speed.clamped;
    protocol_.goal_bytes(goal.tick, speed.count, &data[j * length]);
  }
  if (!protocol_.encode_goals(ids.data(), data.data(), kJointCount, request_)) {
    set_error("cannot encode the goal SYNC_WRITE");
    return CytonStatus::kInvalidArgument;
  }
  pending_.clear();
  pending_head_ = 0;
  return send(request_);  // broadcast: no status reply
}

CytonStatus CytonClient::write_gripper(double position_rad, double speed_rad_s, bool& clamped) {
  const GoalTick goal = ticks_from_radians(config_.gripper, position_rad);
  if (!goal.valid) {
    set_error("gripper goal is not a finite angle; nothing sent");
    return CytonStatus::kInvalidArgument;
  }
  const mx::MovingSpeed speed = protocol_.speed(speed_rad_s, speed_limit_[kGripperId]);
  clamped = goal.clamped;
  std::uint8_t data[ServoProtocol::kMaxGoalLength];
  protocol_.goal_bytes(goal.tick, speed.count, data);
  return write_register(kGripperId, protocol_.goal_address(), data, protocol_.goal_length());
}

CytonStatus CytonClient::read_state(ArmState& state) {
  std::array<std::uint8_t, kJointCount> ids{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    ids[j] = joint_servo_id(j);
  }
  if (!protocol_.encode_state_read(ids.data(), ids.size(), request_)) {
    set_error("cannot encode the state read");
    return CytonStatus::kInvalidArgument;
  }
  std::size_t joint = 0;
  for (unsigned attempt = 0; attempt <= config_.retries; ++attempt) {
    if (attempt > 0) {
      ++statistics_.retries;
    }
    pending_.clear();
    pending_head_ = 0;
    const CytonStatus sent = send(request_);
    if (sent != CytonStatus::kOk) {
      return sent;
    }
    // Servos answer in list order, each after the one before it (reference, BULK_READ; 2.0
    // SYNC_READ likewise).
    const Clock::time_point deadline =
        Clock::now() + std::chrono::milliseconds(config_.reply_timeout_ms);
    for (joint = 0; joint < kJointCount; ++joint) {
      const std::uint8_t id = joint_servo_id(joint);
      const Wait got = await_status(id, deadline, reply_);
      if (got == Wait::kPortError) {
        set_error("state read of %s (id %u) failed: %s", servo_name(joint),
                  static_cast<unsigned>(id), link_->last_error());
        return CytonStatus::kPortError;
      }
      if (got == Wait::kTimeout) {
        break;
      }
      if (reply_.params.size() != protocol_.state_length()) {
        break;  // a short answer is treated like no answer: retry the whole read
      }
      const JointCalibration& calibration = config_.joints[joint];
      std::uint16_t tick = 0;
      double velocity = 0.0;
      double load = 0.0;
      protocol_.parse_state(reply_.params.data(), tick, velocity, load);
      state.position_ticks[joint] = tick;
      state.position_rad[joint] = calibration.radians_from_ticks(tick);
      state.velocity_rad_s[joint] = calibration.direction() * velocity;
      state.load[joint] = calibration.direction() * load;
      state.error[joint] = reply_.error();
    }
    if (joint == kJointCount) {
      break;
    }
    ++statistics_.timeouts;
  }
  if (joint < kJointCount) {
    set_error("no state from %s (id %u) within %u ms, %u attempts", servo_name(joint),
              static_cast<unsigned>(joint_servo_id(joint)), config_.reply_timeout_ms,
              config_.retries + 1U);
    return CytonStatus::kTimeout;
  }
  if (state.any_fault()) {
    char faults[kMaxErrorLength];
    (void)format_faults(state.error, faults, sizeof faults, protocol_.version());
    set_error("servo fault: %s", faults);
    return CytonStatus::kServoFault;
  }
  return CytonStatus::kOk;
}

}  // namespace fidseek::drivers::cyton
