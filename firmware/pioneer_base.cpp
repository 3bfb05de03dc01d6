#include "firmware/pioneer_base.hpp"

#include <cstdio>

#include "firmware/message_text.hpp"

#include "firmware/loop_clock.hpp"
#include "firmware/stop_signal.hpp"

namespace fidseek::firmware {

drivers::PioneerConfig pioneer_client_config(const PioneerPortConfig& port) {
  drivers::PioneerConfig config;
  config.set_device(port.port.c_str());
  config.baud = port.baud;
  config.host_stall_s = port.host_stall_s;
  config.max_speed_m_s = port.limits.max_speed_m_s;
  config.max_turn_rate_rad_s = port.limits.max_turn_rate_rad_s;
  config.accel_m_s2 = port.limits.accel_m_s2;
  config.decel_m_s2 = port.limits.decel_m_s2;
  config.rot_accel_rad_s2 = port.limits.rot_accel_rad_s2;
  config.rot_decel_rad_s2 = port.limits.rot_decel_rad_s2;
  return config;
}

PioneerBase::PioneerBase(const PioneerPortConfig& port, drivers::ByteStream* stream)
    : client_(pioneer_client_config(port), stream) {}

bool PioneerBase::connect(double timeout_s) {
  client_.start();
  return wait_for_odometry(timeout_s, false);
}

bool PioneerBase::prepare_run(double timeout_s) {
  if (latched_off_) {
    format_message(message_.data(), message_.size(),
                   "%s: the e-stop is latched: reset it (x, then y) before a run",
                   client_.config().device.data());
    return false;
  }
  return wait_for_odometry(timeout_s, true);
}

void PioneerBase::latch_motors_off() {
  latched_off_ = true;
  client_.set_enable_on_connect(false);
  static_cast<void>(client_.enable_motors(false));  // not connected: OPEN leaves them off
}

bool PioneerBase::reset_emergency_stop() {
  latched_off_ = false;
  client_.set_enable_on_connect(true);
  return client_.enable_motors(true) == drivers::CommandStatus::kSent;
}

bool PioneerBase::wait_for_odometry(double timeout_s, bool enable_first) {
  MonotonicClock clock;
  const double start = clock.now();
  double next = start;
  bool enabled = !enable_first;
  bool reset_sent = false;
  double reset_time = 0.0;
  std::uint64_t sips_at_reset = 0;
  while (clock.now() - start < timeout_s) {
    if (stop_requested()) {
      format_message(message_.data(), message_.size(), "%s: start-up interrupted by a signal",
                     client_.config().device.data());
      return false;
    }
    const double now = clock.now();
    const drivers::PioneerStepResult result = client_.step(now);
    static_cast<void>(result);
    if (client_.connected() && !enabled) {
      enabled = client_.enable_motors(true) == drivers::CommandStatus::kSent;
    }
    if (client_.connected() && client_.has_odometry() && enabled && !reset_sent) {
      if (client_.reset_odometry() == drivers::CommandStatus::kSent) {
        reset_sent = true;
        reset_time = now;
        sips_at_reset = client_.odometry().sequence;
      }
    }
    // SIPs keep their SETO-relative positions once the client's settle time after SETO is over.
    if (reset_sent && client_.connected() && now - reset_time > 0.6 &&
        client_.odometry().sequence > sips_at_reset + 2) {
      message_[0] = '\0';
      return true;
    }
    next += 0.01;
    clock.sleep_until(next);
  }
  format_message(message_.data(), message_.size(), "%s: no %s within %.1f s (state %s)%s%s",
                 client_.config().device.data(),
                 reset_sent ? "odometry after SETO" : "ARCOS connection", timeout_s,
                 drivers::to_string(client_.state()), client_.last_error()[0] != '\0' ? ": " : "",
                 client_.last_error());
  return false;
}

BaseReading PioneerBase::update(double now_s) {
  const drivers::PioneerStepResult result = client_.step(now_s);
  BaseReading reading;
  reading.has_odometry = client_.has_odometry();
  reading.odometry_updated = result.odometry_updated;
  const drivers::arcos::BaseOdometry& odo = client_.odometry().base;
  reading.x = odo.x_m;
  reading.y = odo.y_m;
  reading.heading = odo.theta_rad;
  reading.speed = odo.v_m_s;
  const char* port = client_.config().device.data();
  if (result.fault || !client_.connected()) {
    reading.fault = true;
    format_message(message_.data(), message_.size(), "%s",
                   client_.last_error()[0] != '\0' ? client_.last_error() : "not connected");
  } else if (result.host_stall_stop) {
    reading.fault = true;
    format_message(message_.data(), message_.size(),
                   "%s: the client sent STOP because the control loop stalled", port);
  } else if (odo.e_stop) {
    reading.fault = true;
    reading.e_stopped = true;
    format_message(message_.data(), message_.size(), "%s: the controller reports its e-stop", port);
  } else if (odo.left_stalled || odo.right_stalled) {
    reading.fault = true;
    format_message(message_.data(), message_.size(), "%s: %s wheel stalled", port,
                   odo.left_stalled ? (odo.right_stalled ? "left and right" : "left") : "right");
  }
  return reading;
}

DeviceStatus PioneerBase::check(drivers::CommandStatus status, const char* what) {
  if (status == drivers::CommandStatus::kSent) {
    return DeviceStatus::kOk;
  }
  format_message(message_.data(), message_.size(), "%s: %s failed: %s%s%s",
                 client_.config().device.data(), what, drivers::to_string(status),
                 client_.last_error()[0] != '\0' ? ": " : "", client_.last_error());
  return DeviceStatus::kFault;
}

DeviceStatus PioneerBase::drive(double speed_m_s, double heading_rad) {
  return check(client_.drive(speed_m_s, heading_rad), "VEL/HEAD");
}

DeviceStatus PioneerBase::stop() { return check(client_.stop(), "STOP"); }

DeviceStatus PioneerBase::emergency_stop() { return check(client_.emergency_stop(), "E_STOP"); }

}  // namespace fidseek::firmware
