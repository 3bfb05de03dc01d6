#include "simulation/emulators/pioneer/arcos_emulator.hpp"

#include <poll.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <utility>

#include "algorithms/common/angle.hpp"
#include "drivers/pioneer/arcos_protocol.hpp"
#include "drivers/pioneer/battery_info_packet.hpp"
#include "drivers/pioneer/robot_identity.hpp"
#include "drivers/pioneer/standard_sip.hpp"
#include "simulation/emulators/pioneer/lead_acid_charge.hpp"
#include "simulation/emulators/pioneer/p3dx_controller_config.hpp"

namespace fidseek::sim {

namespace arcos = fidseek::drivers::arcos;

const char* to_string(EmulatorSession session) {
  switch (session) {
    case EmulatorSession::kWaitingSync0:
      return "waiting for SYNC0";
    case EmulatorSession::kWaitingSync1:
      return "waiting for SYNC1";
    case EmulatorSession::kWaitingSync2:
      return "waiting for SYNC2";
    case EmulatorSession::kWaitingOpen:
      return "waiting for OPEN";
    case EmulatorSession::kOpen:
      return "open";
  }
  return "unknown session state";
}

namespace {

arcos::ConversionFactors factors_for(const ArcosEmulatorConfig& config) {
  std::optional<arcos::ConversionFactors> f = arcos::factors_for_subclass(config.subclass.c_str());
  if (!f) {
    throw std::invalid_argument("ARCOS emulator: no conversion factors for subclass '" +
                                config.subclass + "'");
  }
  f->track_m = config.track_m;
  return *f;
}

std::int16_t clamp_s16(long v) {
  if (v > 32767) {
    return 32767;
  }
  if (v < -32767) {
    return -32767;
  }
  return static_cast<std::int16_t>(v);
}

}  // namespace

ArcosEmulator::ArcosEmulator(BaseModel& base, ArcosEmulatorConfig config)
    : base_(base), config_(std::move(config)), factors_(factors_for(config_)) {
  if (!config_.link_path.empty()) {
    pty_.link_to(config_.link_path);
  }
  status_.controller = p3dx_controller_config(config_.robot_class, config_.subclass, config_.name,
                                              config_.serial_number);
  status_.controller.sip_cycle_ms = static_cast<std::uint8_t>(
      std::lround(std::min(255.0, std::max(1.0, config_.sip_period_s * 1e3))));
  status_.controller.watchdog_ms =
      static_cast<std::uint16_t>(std::lround(std::min(65535.0, config_.watchdog_s * 1e3)));
  apply_motion_limits();
  base_.set_motors_enabled(false);
  status_.base = base_.state();
}

ArcosEmulator::~ArcosEmulator() { stop(); }

const std::string& ArcosEmulator::port_path() const {
  return config_.link_path.empty() ? pty_.slave_path() : config_.link_path;
}

void ArcosEmulator::start() {
  if (running_.exchange(true)) {
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void ArcosEmulator::stop() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

void ArcosEmulator::run() {
  try {
    while (running_) {
      const double now =
          std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
              .count();
      poll(now, 5);
    }
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    status_.thread_error = e.what();
    running_ = false;
  }
}

ArcosEmulatorStatus ArcosEmulator::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  ArcosEmulatorStatus copy = status_;
  copy.decoder = decoder_.counters();
  return copy;
}

void ArcosEmulator::poll(double now, int wait_ms) {
  std::array<std::uint8_t, 256> buffer{};
  // Wait for input outside the lock, so status() never waits for the line.
  std::size_t got = pty_.read(buffer.data(), buffer.size(), wait_ms);
  const std::lock_guard<std::mutex> lock(mutex_);
  for (int reads = 0; got > 0 && reads < 16; ++reads) {
    decoder_.feed(buffer.data(), got, now,
                  [this, now](const arcos::Packet& packet) { handle(packet, now); });
    got = got == buffer.size() ? pty_.read(buffer.data(), buffer.size(), 0) : 0;
  }
  decoder_.expire(now, [this, now](const arcos::Packet& packet) { handle(packet, now); });

  if (has_time_ && now > last_time_) {
    base_.advance(now - last_time_);
  }
  has_time_ = true;
  last_time_ = now;

  if (status_.session == EmulatorSession::kOpen) {
    if (!status_.watchdog_tripped && now - last_rx_ > config_.watchdog_s) {
      // Watchdog: stop the base, keep the setpoint for when packets resume.
      status_.watchdog_tripped = true;
      ++status_.watchdog_trips;
      base_.set_setpoint(BaseSetpoint{});
    }
    if (now >= next_sip_) {
      send_sip();
      next_sip_ += config_.sip_period_s;
      if (next_sip_ < now) {
        next_sip_ = now + config_.sip_period_s;  // fell behind: no burst of SIPs
      }
    }
  }
  status_.base = base_.state();
}

void ArcosEmulator::handle(const arcos::Packet& packet, double now) {
  ++status_.packets;
  last_rx_ = now;
  if (status_.session != EmulatorSession::kOpen) {
    handle_sync(packet.id(), now);
    return;
  }
  if (status_.watchdog_tripped) {
    status_.watchdog_tripped = false;
    apply_setpoint();  // a real controller accelerates back to its old setpoint
  }
  arcos::DecodedCommand command;
  if (arcos::decode_command(packet, command) != arcos::CommandDecodeStatus::kOk) {
    ++status_.malformed_commands;
    return;
  }
  handle_session_command(command);
}

void ArcosEmulator::handle_sync(std::uint8_t id, double now) {
  arcos::Frame frame;
  const auto echo = [&](arcos::Command c) {
    if (arcos::encode_command(c, frame) == arcos::EncodeStatus::kOk) {
      write(frame);
    }
  };
  const bool sync0 = id == static_cast<std::uint8_t>(arcos::Command::kSync0);
  switch (status_.session) {
    case EmulatorSession::kWaitingSync0:
      if (sync0) {
        echo(arcos::Command::kSync0);
        status_.session = EmulatorSession::kWaitingSync1;
      } else {
        ++status_.ignored_commands;
      }
      return;
    case EmulatorSession::kWaitingSync1:
    case EmulatorSession::kWaitingSync2:
    case EmulatorSession::kWaitingOpen:
      if (sync0) {  // a host restarting its handshake
        echo(arcos::Command::kSync0);
        status_.session = EmulatorSession::kWaitingSync1;
      } else if (status_.session == EmulatorSession::kWaitingSync1 &&
                 id == static_cast<std::uint8_t>(arcos::Command::kSync1)) {
        echo(arcos::Command::kSync1);
        status_.session = EmulatorSession::kWaitingSync2;
      } else if (status_.session == EmulatorSession::kWaitingSync2 &&
                 id == static_cast<std::uint8_t>(arcos::Command::kSync2)) {
        if (arcos::encode_sync2_reply(config_.name.c_str(), config_.robot_class.c_str(),
                                      config_.subclass.c_str(),
                                      frame) == arcos::EncodeStatus::kOk) {
          write(frame);
        }
        status_.session = EmulatorSession::kWaitingOpen;
      } else if (status_.session == EmulatorSession::kWaitingOpen &&
                 id == static_cast<std::uint8_t>(arcos::kOpen)) {
        open_session(now);
      } else {
        ++status_.ignored_commands;
        if (status_.session != EmulatorSession::kWaitingOpen) {
          status_.session = EmulatorSession::kWaitingSync0;  // out of order: start over
        }
      }
      return;
    case EmulatorSession::kOpen:
      return;
  }
}

void ArcosEmulator::open_session(double now) {
  status_.session = EmulatorSession::kOpen;
  ++status_.sessions_opened;
  status_.setpoint = BaseSetpoint{};
  status_.e_stop = false;
  status_.watchdog_tripped = false;
  base_.set_motors_enabled(false);  // motors are off after every connect
  apply_setpoint();
  next_sip_ = now;
}

void ArcosEmulator::close_session() {
  status_.session = EmulatorSession::kWaitingSync0;
  ++status_.sessions_closed;
  status_.setpoint = BaseSetpoint{};
  status_.watchdog_tripped = false;
  status_.battery_info_continuous = false;
  apply_setpoint();
  base_.set_motors_enabled(false);
}

void ArcosEmulator::apply_setpoint() { base_.set_setpoint(status_.setpoint); }

void ArcosEmulator::apply_motion_limits() {
  // CONFIG's working values (mm/s, deg/s, mm/s^2, deg/s^2) -> SI for the model.
  const arcos::ControllerConfig& c = status_.controller;
  BaseMotionLimits limits;
  limits.max_v_m_s = arcos::vel_argument_to_m_s(c.trans_vel_max);
  limits.max_w_rad_s = arcos::rvel_argument_to_rad_s(c.rot_vel_max);
  limits.trans_accel_m_s2 = arcos::vel_argument_to_m_s(c.trans_accel);
  limits.trans_decel_m_s2 = arcos::vel_argument_to_m_s(c.trans_decel);
  limits.rot_accel_rad_s2 = arcos::rvel_argument_to_rad_s(c.rot_accel);
  limits.rot_decel_rad_s2 = arcos::rvel_argument_to_rad_s(c.rot_decel);
  base_.set_motion_limits(limits);
}

bool ArcosEmulator::set_limit(const arcos::DecodedCommand& command) {
  if (command.kind != arcos::ArgumentKind::kInteger) {
    return false;
  }
  arcos::ControllerConfig& c = status_.controller;
  const auto capped = [](std::int32_t value, std::uint16_t top) {
    return static_cast<std::uint16_t>(std::min<std::int32_t>(value, top));
  };
  const std::int32_t v = command.value;
  switch (static_cast<arcos::Command>(command.id)) {
    case arcos::Command::kSetV:  // max translational speed, mm/s, up to TransVelTop
      c.trans_vel_max = capped(std::max(v, 0), c.trans_vel_top);
      break;
    case arcos::Command::kSetRv:  // max rotational speed, deg/s, up to RotVelTop
      c.rot_vel_max = capped(std::max(v, 0), c.rot_vel_top);
      break;
    case arcos::Command::kSetA:  // + acceleration, - deceleration, mm/s^2, up to TransAccTop
      if (v == 0) {
        return true;  // no rate of 0: ignored
      }
      (v > 0 ? c.trans_accel : c.trans_decel) = capped(v > 0 ? v : -v, c.trans_accel_top);
      break;
    case arcos::Command::kSetRa:  // same for rotation, deg/s^2, up to RotAccTop
      if (v == 0) {
        return true;
      }
      (v > 0 ? c.rot_accel : c.rot_decel) = capped(v > 0 ? v : -v, c.rot_accel_top);
      break;
    default:
      return false;
  }
  apply_motion_limits();
  // Setpoints held from before are capped to the new maxima.
  BaseSetpoint& sp = status_.setpoint;
  const double v_max = arcos::vel_argument_to_m_s(c.trans_vel_max);
  const double w_max = arcos::rvel_argument_to_rad_s(c.rot_vel_max);
  sp.v_m_s = std::clamp(sp.v_m_s, -v_max, v_max);
  sp.w_rad_s = std::clamp(sp.w_rad_s, -w_max, w_max);
  apply_setpoint();
  return true;
}

void ArcosEmulator::send_config() {
  arcos::Frame frame;
  if (arcos::encode_config_packet(status_.controller, frame) == arcos::EncodeStatus::kOk) {
    write(frame);
    ++status_.config_requests;
  }
}

void ArcosEmulator::send_battery_info() {
  arcos::BatteryInfo info;
  info.count =
      static_cast<std::uint8_t>(std::min<std::size_t>(config_.battery_count, arcos::kMaxBatteries));
  const std::uint8_t charge = lead_acid_charge_pct(base_.state().battery_v);
  for (std::size_t k = 0; k < info.count; ++k) {
    info.batteries[k].relative_soc_pct = charge;
    info.batteries[k].absolute_soc_pct = charge;
  }
  arcos::Frame frame;
  if (arcos::encode_battery_info(info, frame) == arcos::EncodeStatus::kOk) {
    write(frame);
    ++status_.battery_packets;
  }
}

void ArcosEmulator::handle_session_command(const arcos::DecodedCommand& command) {
  BaseSetpoint& sp = status_.setpoint;
  const bool has_int = command.kind == arcos::ArgumentKind::kInteger;
  switch (static_cast<arcos::Command>(command.id)) {
    case arcos::Command::kSync0:  // PULSE
      ++status_.pulses;
      return;
    case arcos::Command::kSync2:  // CLOSE
      close_session();
      return;
    case arcos::Command::kEnable:
      if (!has_int) {
        break;
      }
      base_.set_motors_enabled(command.value != 0);
      if (command.value != 0) {
        status_.e_stop = false;
      }
      return;
    case arcos::Command::kSetO:
      base_.reset_odometry();
      if (sp.rotation == BaseSetpoint::Rotation::kHeading) {
        sp.heading_rad = 0.0;
      }
      return;
    case arcos::Command::kVel: {
      if (!has_int) {
        break;
      }
      ++status_.motion_commands;
      // Capped at the working maximum (SETV), as ARCOS caps it.
      const std::int32_t max = status_.controller.trans_vel_max;
      if (command.value > max || command.value < -max) {
        ++status_.capped_setpoints;
      }
      sp.v_m_s = arcos::vel_argument_to_m_s(std::clamp(command.value, -max, max));
      apply_setpoint();
      return;
    }
    case arcos::Command::kHead:
      if (!has_int) {
        break;
      }
      ++status_.motion_commands;
      sp.rotation = BaseSetpoint::Rotation::kHeading;
      sp.heading_rad = wrap_angle(arcos::head_argument_to_rad(command.value));
      apply_setpoint();
      return;
    case arcos::Command::kDHead:
      if (!has_int) {
        break;
      }
      ++status_.motion_commands;
      sp.rotation = BaseSetpoint::Rotation::kHeading;
      sp.heading_rad =
          wrap_angle(base_.state().theta_rad + arcos::head_argument_to_rad(command.value));
      apply_setpoint();
      return;
    case arcos::Command::kRVel: {
      if (!has_int) {
        break;
      }
      ++status_.motion_commands;
      const std::int32_t max = status_.controller.rot_vel_max;  // SETRV
      if (command.value > max || command.value < -max) {
        ++status_.capped_setpoints;
      }
      sp.rotation = BaseSetpoint::Rotation::kRate;
      sp.w_rad_s = arcos::rvel_argument_to_rad_s(std::clamp(command.value, -max, max));
      apply_setpoint();
      return;
    }
    case arcos::Command::kConfig:
      send_config();
      return;
    case arcos::Command::kBatteryInfo:
      if (!has_int || command.value < 0 || command.value > 2) {
        break;
      }
      status_.battery_info_continuous =
          command.value == static_cast<int>(arcos::BatteryInfoRequest::kContinuous);
      if (command.value != static_cast<int>(arcos::BatteryInfoRequest::kStop)) {
        send_battery_info();
      }
      return;
    case arcos::Command::kSonar:
      if (!has_int) {
        break;
      }
      status_.sonar_on = command.value != 0;
      return;
    case arcos::Command::kSetV:
    case arcos::Command::kSetRv:
    case arcos::Command::kSetA:
    case arcos::Command::kSetRa:
      if (set_limit(command)) {
        return;
      }
      break;
    case arcos::Command::kStop:
      ++status_.stops;
      sp = BaseSetpoint{};
      apply_setpoint();
      return;
    case arcos::Command::kEStop:
      ++status_.e_stops;
      sp = BaseSetpoint{};
      base_.emergency_stop();
      apply_setpoint();
      base_.set_motors_enabled(false);
      status_.e_stop = true;
      return;
    default:
      break;
  }
  ++status_.ignored_commands;
}

void ArcosEmulator::send_sip() {
  const BaseModelState s = base_.state();
  arcos::StandardSip sip;
  // XPOS/YPOS: controller units, low 15 bits.
  sip.xpos = static_cast<std::uint16_t>(arcos::m_to_position_units(s.x_m, factors_) & 0x7FFF);
  sip.ypos = static_cast<std::uint16_t>(arcos::m_to_position_units(s.y_m, factors_) & 0x7FFF);
  sip.thpos = arcos::rad_to_angle_units(s.theta_rad, factors_);
  // Differential drive: v_l,r = v -/+ w track / 2.
  const double half_track_w = 0.5 * factors_.track_m * s.w_rad_s;
  sip.left_vel = clamp_s16(arcos::m_s_to_wheel_units(s.v_m_s - half_track_w, factors_));
  sip.right_vel = clamp_s16(arcos::m_s_to_wheel_units(s.v_m_s + half_track_w, factors_));
  // Moving as the SIP itself reports it: a wheel speed that rounds to 0 mm/s is at rest.
  sip.type = (sip.left_vel != 0 || sip.right_vel != 0) ? arcos::kSipMoving : arcos::kSipStopped;
  const long decivolts = std::lround(s.battery_v * 10.0);
  sip.battery = static_cast<std::uint8_t>(decivolts > 255 ? 255 : decivolts);
  sip.stall_bump = static_cast<std::uint16_t>((s.left_stalled ? arcos::kStallLeft : 0) |
                                              (s.right_stalled ? arcos::kStallRight : 0));
  sip.control = arcos::rad_to_angle_units(status_.setpoint.heading_rad, factors_);
  sip.flags = static_cast<std::uint16_t>((s.motors_enabled ? arcos::kFlagMotorsOn : 0) |
                                         (status_.e_stop ? (1u << 5) : 0) |
                                         (status_.sonar_on ? arcos::kFlagSonarArraysMask : 0));
  if (status_.sonar_on) {
    // All 16 each SIP (AMRISim does the same; a real ARCOS cycles them, SonarCycle each).
    std::array<std::uint16_t, kSonarCount> ranges{};
    base_.sonar_ranges_mm(ranges);
    for (std::size_t k = 0; k < kSonarCount; ++k) {
      static_cast<void>(
          sip.sonars.push_back(arcos::SonarReading{static_cast<std::uint8_t>(k), ranges[k]}));
    }
  }
  sip.has_battery_x10 = true;
  sip.battery_x10 = static_cast<std::uint16_t>(decivolts);
  sip.has_charge_state = true;
  sip.charge_state = 0;
  arcos::Frame frame;
  if (arcos::encode_standard_sip(sip, frame) == arcos::EncodeStatus::kOk) {
    write(frame);
    ++status_.sips_sent;
  }
  if (status_.battery_info_continuous) {
    send_battery_info();
  }
}

void ArcosEmulator::write(const arcos::Frame& frame) {
  // A client that does not read would eventually block the emulator: like a serial line, drop
  // what it has not read instead.
  pollfd pfd{pty_.master_fd(), POLLOUT, 0};
  if (::poll(&pfd, 1, 0) != 1 || (pfd.revents & POLLOUT) == 0) {
    pty_.flush_to_client();
    ++status_.client_buffer_flushes;
  }
  pty_.write(frame.data(), frame.size);
}

}  // namespace fidseek::sim
