#include "drivers/pioneer/pioneer_client.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "drivers/pioneer/arcos_command.hpp"
#include "drivers/pioneer/standard_sip.hpp"

namespace fidseek::drivers {

using arcos::Command;

void PioneerConfig::set_device(const char* path) {
  std::snprintf(device.data(), device.size(), "%s", path);
}

const char* to_string(PioneerState state) {
  switch (state) {
    case PioneerState::kDisconnected:
      return "disconnected";
    case PioneerState::kWaitingToReconnect:
      return "waiting to reconnect";
    case PioneerState::kSyncing:
      return "syncing";
    case PioneerState::kClosingOldSession:
      return "closing old session";
    case PioneerState::kOpening:
      return "opening";
    case PioneerState::kConnected:
      return "connected";
  }
  return "unknown state";
}

const char* to_string(PioneerFault fault) {
  switch (fault) {
    case PioneerFault::kNone:
      return "no fault";
    case PioneerFault::kPortOpenFailed:
      return "port open failed";
    case PioneerFault::kPortIoError:
      return "port I/O error";
    case PioneerFault::kSyncFailed:
      return "sync failed";
    case PioneerFault::kBadIdentity:
      return "bad identity";
    case PioneerFault::kUnknownSubclass:
      return "unknown subclass";
    case PioneerFault::kOpenTimedOut:
      return "open timed out";
    case PioneerFault::kLinkLost:
      return "link lost";
  }
  return "unknown fault";
}

const char* to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::kSent:
      return "sent";
    case CommandStatus::kNotConnected:
      return "not connected";
    case CommandStatus::kOutOfRange:
      return "out of range";
    case CommandStatus::kWriteFailed:
      return "write failed";
  }
  return "unknown command status";
}

PioneerClient::PioneerClient(const PioneerConfig& config, ByteStream* stream)
    : config_(config), port_(stream != nullptr ? stream : &own_port_) {
  config_.device.back() = '\0';
}

PioneerClient::~PioneerClient() { shutdown(); }

void PioneerClient::start() {
  if (state_ == PioneerState::kDisconnected) {
    state_ = PioneerState::kWaitingToReconnect;
    next_attempt_s_ = -std::numeric_limits<double>::infinity();
    backoff_s_ = 0.0;
  }
}

void PioneerClient::shutdown() {
  if (port_->is_open() &&
      (state_ == PioneerState::kConnected || state_ == PioneerState::kOpening)) {
    // Stop first, then end the session (reference "Connecting", step 5). Best effort: the
    // port may already be gone.
    static_cast<void>(send_command(Command::kStop));
    static_cast<void>(send_command(arcos::kClose));
  }
  port_->close();
  state_ = PioneerState::kDisconnected;
}

PioneerStepResult PioneerClient::step(double now) {
  step_result_ = PioneerStepResult{};
  const bool stalled = has_stepped_ && now - last_step_s_ > config_.host_stall_s;
  last_step_s_ = now;
  has_stepped_ = true;
  if (stalled && (state_ == PioneerState::kConnected || state_ == PioneerState::kOpening)) {
    // The host's own loop stalled: stop the base before reading or deciding anything else.
    if (send_command(Command::kStop)) {
      ++counters_.host_stall_stops;
      step_result_.host_stall_stop = true;
    } else {
      fail(PioneerFault::kPortIoError, now, "STOP after a host stall: %s", port_->last_error());
    }
  }
  if (port_->is_open()) {
    read_input(now);
  }
  check_timeouts(now);
  step_result_.state = state_;
  return step_result_;
}

void PioneerClient::read_input(double now) {
  std::array<std::uint8_t, 256> buffer{};
  // Bounded: at most 8 reads per step; the first waits at most 1 ms when nothing is pending
  // (libserialport treats a 0 ms timeout as "wait forever").
  for (int i = 0; i < 8 && port_->is_open(); ++i) {
    const long got = port_->read_some(buffer.data(), buffer.size(), 1);
    if (got < 0) {
      fail(PioneerFault::kPortIoError, now, "%s", port_->last_error());
      return;
    }
    if (got == 0) {
      break;
    }
    decoder_.feed(buffer.data(), static_cast<std::size_t>(got), now,
                  [this, now](const arcos::Packet& packet) { handle_packet(packet, now); });
    if (static_cast<std::size_t>(got) < buffer.size()) {
      break;
    }
  }
  if (port_->is_open()) {
    decoder_.expire(now, [this, now](const arcos::Packet& packet) { handle_packet(packet, now); });
  }
}

void PioneerClient::handle_packet(const arcos::Packet& packet, double now) {
  if (!port_->is_open()) {
    return;  // a fault earlier in the same batch closed the session
  }
  switch (state_) {
    case PioneerState::kSyncing:
      handle_sync_reply(packet, now);
      return;
    case PioneerState::kOpening:
    case PioneerState::kConnected:
      if (arcos::is_standard_sip_type(packet.id())) {
        handle_sip(packet, now);
      } else if (packet.id() == arcos::kConfigPacket) {
        handle_config(packet);
      } else {
        ++counters_.other_packets;
      }
      return;
    case PioneerState::kClosingOldSession:
    case PioneerState::kDisconnected:
    case PioneerState::kWaitingToReconnect:
      ++counters_.other_packets;
      return;
  }
}

void PioneerClient::handle_sync_reply(const arcos::Packet& packet, double now) {
  const std::uint8_t id = packet.id();
  if (id == expected_sync_ && id < static_cast<std::uint8_t>(Command::kSync2)) {
    ++expected_sync_;
    if (!send_command(static_cast<Command>(expected_sync_))) {
      fail(PioneerFault::kPortIoError, now, "SYNC%u: %s", static_cast<unsigned>(expected_sync_),
           port_->last_error());
      return;
    }
    deadline_s_ = now + config_.sync_step_timeout_s;
    return;
  }
  if (id == expected_sync_) {
    const arcos::IdentityStatus status = arcos::parse_sync2_reply(packet, identity_);
    if (status != arcos::IdentityStatus::kOk) {
      fail(PioneerFault::kBadIdentity, now, "%s", arcos::to_string(status));
      return;
    }
    std::optional<arcos::ConversionFactors> factors = config_.factors_override;
    if (!factors) {
      factors = arcos::factors_for_subclass(identity_.subclass.data());
      if (factors) {
        factors->track_m = config_.track_m;
      }
    }
    if (!factors) {
      fail(PioneerFault::kUnknownSubclass, now,
           "no conversion factors for subclass '%s' (configure factors_override)",
           identity_.subclass.data());
      return;
    }
    tracker_.set_factors(*factors);
    tracker_.reset();
    has_controller_config_ = false;
    if (!send_command(arcos::kOpen) ||
        (config_.enable_motors && !send_int_command(Command::kEnable, 1)) ||
        !send_limits_and_config_request()) {
      fail(PioneerFault::kPortIoError, now, "OPEN/ENABLE/limits: %s", port_->last_error());
      return;
    }
    state_ = PioneerState::kOpening;
    deadline_s_ = now + config_.open_timeout_s;
    return;
  }
  if (arcos::is_standard_sip_type(id)) {
    // SIPs while syncing: a previous session is still open. End it and start again.
    ++counters_.stale_sessions_closed;
    if (!send_command(arcos::kClose)) {
      fail(PioneerFault::kPortIoError, now, "CLOSE of a stale session: %s", port_->last_error());
      return;
    }
    state_ = PioneerState::kClosingOldSession;
    deadline_s_ = now + config_.close_settle_s;
    return;
  }
  // Wrong echo, or 0xFF (controller reset): restart at SYNC0.
  restart_sync(now);
}

bool PioneerClient::send_limits_and_config_request() {
  if (config_.set_controller_limits) {
    // SETA and SETRA: a positive argument sets the acceleration, a negative one the
    // deceleration (reference "Motion commands").
    const bool sent =
        send_int_command(Command::kSetV, arcos::m_s_to_vel_argument(config_.max_speed_m_s)) &&
        send_int_command(Command::kSetRv,
                         arcos::rad_s_to_rvel_argument(config_.max_turn_rate_rad_s)) &&
        send_int_command(Command::kSetA, arcos::m_s2_to_seta_argument(config_.accel_m_s2)) &&
        send_int_command(Command::kSetA, -arcos::m_s2_to_seta_argument(config_.decel_m_s2)) &&
        send_int_command(Command::kSetRa,
                         arcos::rad_s2_to_setra_argument(config_.rot_accel_rad_s2)) &&
        send_int_command(Command::kSetRa,
                         -arcos::rad_s2_to_setra_argument(config_.rot_decel_rad_s2));
    if (!sent) {
      return false;
    }
  }
  // Sent after the limits: the controller answers in order, so CONFIG reports them.
  return !config_.request_config || send_command(Command::kConfig);
}

void PioneerClient::handle_config(const arcos::Packet& packet) {
  arcos::ControllerConfig config;
  if (arcos::decode_config_packet(packet, config) != arcos::ConfigDecodeStatus::kOk) {
    ++counters_.bad_config_packets;
    return;
  }
  controller_config_ = config;
  has_controller_config_ = true;
  ++counters_.config_packets;
  step_result_.config_received = true;
}

ControllerLimits PioneerClient::controller_limits() const {
  ControllerLimits l;
  if (!has_controller_config_) {
    return l;
  }
  const arcos::ControllerConfig& c = controller_config_;
  l.max_v_m_s = arcos::vel_argument_to_m_s(c.trans_vel_max);
  l.max_w_rad_s = arcos::rvel_argument_to_rad_s(c.rot_vel_max);
  l.accel_m_s2 = arcos::mm_s2_to_m_s2(c.trans_accel);
  l.decel_m_s2 = arcos::mm_s2_to_m_s2(c.trans_decel);
  l.rot_accel_rad_s2 = arcos::deg_s2_to_rad_s2(c.rot_accel);
  l.rot_decel_rad_s2 = arcos::deg_s2_to_rad_s2(c.rot_decel);
  return l;
}

bool PioneerClient::limits_as_configured() const {
  if (!has_controller_config_ || !config_.set_controller_limits) {
    return false;
  }
  const arcos::ControllerConfig& c = controller_config_;
  // Compared in the units sent: what the controller holds is what it reports.
  return c.trans_vel_max == arcos::m_s_to_vel_argument(config_.max_speed_m_s) &&
         c.rot_vel_max == arcos::rad_s_to_rvel_argument(config_.max_turn_rate_rad_s) &&
         c.trans_accel == arcos::m_s2_to_seta_argument(config_.accel_m_s2) &&
         c.trans_decel == arcos::m_s2_to_seta_argument(config_.decel_m_s2) &&
         c.rot_accel == arcos::rad_s2_to_setra_argument(config_.rot_accel_rad_s2) &&
         c.rot_decel == arcos::rad_s2_to_setra_argument(config_.rot_decel_rad_s2);
}

void PioneerClient::restart_sync(double now) {
  ++counters_.sync_restarts;
  if (++sync_restarts_this_attempt_ > config_.max_sync_restarts) {
    fail(PioneerFault::kSyncFailed, now, "no valid SYNC0-2 echo after %d restarts",
         config_.max_sync_restarts);
    return;
  }
  state_ = PioneerState::kSyncing;
  expected_sync_ = 0;
  if (!send_command(Command::kSync0)) {
    fail(PioneerFault::kPortIoError, now, "SYNC0: %s", port_->last_error());
    return;
  }
  deadline_s_ = now + config_.sync_step_timeout_s;
}

void PioneerClient::handle_sip(const arcos::Packet& packet, double now) {
  arcos::StandardSip sip;
  if (arcos::decode_standard_sip(packet, sip) != arcos::SipDecodeStatus::kOk) {
    ++counters_.bad_sips;
    return;
  }
  if (state_ == PioneerState::kOpening) {
    state_ = PioneerState::kConnected;
    fault_ = PioneerFault::kNone;
    backoff_s_ = 0.0;
    ++counters_.connections;
    step_result_.connected = true;
  }
  if (now < seto_until_s_) {
    // SETO in flight: SIPs sent before and after it are each taken as absolute positions, so the
    // jump back to 0 is not mistaken for a 15-bit wrap.
    tracker_.reset();
  }
  odometry_.base = tracker_.update(sip);
  odometry_.stamp_s = now;
  ++odometry_.sequence;
  ++counters_.sips;
  last_sip_s_ = now;
  step_result_.odometry_updated = true;
}

void PioneerClient::attempt_connect(double now) {
  ++counters_.connect_attempts;
  if (!port_->open(config_.device.data(), config_.baud)) {
    fail(PioneerFault::kPortOpenFailed, now, "%s", port_->last_error());
    return;
  }
  port_->discard_input();
  decoder_.reset();
  sync_restarts_this_attempt_ = 0;
  state_ = PioneerState::kSyncing;
  expected_sync_ = 0;
  if (!send_command(Command::kSync0)) {
    fail(PioneerFault::kPortIoError, now, "SYNC0: %s", port_->last_error());
    return;
  }
  deadline_s_ = now + config_.sync_step_timeout_s;
}

void PioneerClient::check_timeouts(double now) {
  switch (state_) {
    case PioneerState::kDisconnected:
      return;
    case PioneerState::kWaitingToReconnect:
      if (now >= next_attempt_s_) {
        attempt_connect(now);
      }
      return;
    case PioneerState::kSyncing:
      if (now > deadline_s_) {
        restart_sync(now);
      }
      return;
    case PioneerState::kClosingOldSession:
      if (now > deadline_s_) {
        port_->discard_input();
        decoder_.reset();
        restart_sync(now);
      }
      return;
    case PioneerState::kOpening:
      if (now > deadline_s_) {
        fail(PioneerFault::kOpenTimedOut, now, "no SIP within %.2f s of OPEN",
             config_.open_timeout_s);
      }
      return;
    case PioneerState::kConnected:
      if (now - last_sip_s_ > config_.link_timeout_s) {
        fail(PioneerFault::kLinkLost, now, "no SIP for %.2f s (bound %.2f s)", now - last_sip_s_,
             config_.link_timeout_s);
        return;
      }
      if (now - last_tx_s_ >= config_.pulse_interval_s) {
        if (!send_command(arcos::kPulse)) {
          fail(PioneerFault::kPortIoError, now, "PULSE: %s", port_->last_error());
          return;
        }
        ++counters_.pulses;
      }
      return;
  }
}

void PioneerClient::fail(PioneerFault fault, double now, const char* format, ...) {
  char detail[kMaxErrorLength];
  va_list args;
  va_start(args, format);
  const int length = std::vsnprintf(detail, sizeof detail, format, args);
  va_end(args);
  if (length < 0) {
    detail[0] = '\0';
  }
  // A message longer than error_ is cut at its end (the port and the fault come first).
  const int written = std::snprintf(error_.data(), error_.size(), "pioneer on %s: %s: %s",
                                    config_.device.data(), to_string(fault), detail);
  if (written < 0) {
    error_[0] = '\0';
  }
  stop_sent_at_fault_ = false;
  if (port_->is_open() && fault != PioneerFault::kPortIoError &&
      (state_ == PioneerState::kConnected || state_ == PioneerState::kOpening)) {
    // Leave the controller stopped and its session closed if it can still hear us.
    const bool stop_sent = send_command(Command::kStop);
    stop_sent_at_fault_ = send_command(arcos::kClose) && stop_sent;
  }
  port_->close();
  fault_ = fault;
  if (fault == PioneerFault::kLinkLost) {
    ++counters_.link_losses;
  }
  backoff_s_ = backoff_s_ <= 0.0 ? config_.backoff_initial_s
                                 : std::min(2.0 * backoff_s_, config_.backoff_max_s);
  next_attempt_s_ = now + backoff_s_;
  state_ = PioneerState::kWaitingToReconnect;
  step_result_.fault = true;
}

bool PioneerClient::send(const arcos::Frame& frame) {
  if (!port_->is_open() || frame.size == 0) {
    return false;
  }
  if (!port_->write_all(frame.data(), frame.size, config_.write_timeout_ms)) {
    return false;
  }
  last_tx_s_ = last_step_s_;
  return true;
}

bool PioneerClient::send_command(Command command) {
  return arcos::encode_command(command, frame_) == arcos::EncodeStatus::kOk && send(frame_);
}

bool PioneerClient::send_int_command(Command command, std::int32_t value) {
  return arcos::encode_int_command(command, value, frame_) == arcos::EncodeStatus::kOk &&
         send(frame_);
}

bool PioneerClient::session_open() const {
  return port_->is_open() &&
         (state_ == PioneerState::kConnected || state_ == PioneerState::kOpening);
}

CommandStatus PioneerClient::send_motion(Command first, std::int32_t first_value, Command second,
                                         std::int32_t second_value) {
  if (!session_open()) {
    return CommandStatus::kNotConnected;
  }
  if (arcos::encode_int_command(first, first_value, frame_) != arcos::EncodeStatus::kOk ||
      arcos::encode_int_command(second, second_value, second_frame_) != arcos::EncodeStatus::kOk) {
    return CommandStatus::kOutOfRange;
  }
  if (!send(frame_) || !send(second_frame_)) {
    fail(PioneerFault::kPortIoError, last_step_s_, "%s", port_->last_error());
    return CommandStatus::kWriteFailed;
  }
  return CommandStatus::kSent;
}

CommandStatus PioneerClient::send_plain(Command command) {
  if (!session_open()) {
    return CommandStatus::kNotConnected;
  }
  if (!send_command(command)) {
    fail(PioneerFault::kPortIoError, last_step_s_, "%s", port_->last_error());
    return CommandStatus::kWriteFailed;
  }
  return CommandStatus::kSent;
}

CommandStatus PioneerClient::drive(double v_m_s, double heading_rad) {
  if (!std::isfinite(v_m_s) || !std::isfinite(heading_rad) ||
      std::abs(v_m_s) > config_.max_speed_m_s) {
    return CommandStatus::kOutOfRange;
  }
  return send_motion(Command::kVel, arcos::m_s_to_vel_argument(v_m_s), Command::kHead,
                     arcos::rad_to_head_argument(heading_rad));
}

CommandStatus PioneerClient::drive_turning(double v_m_s, double w_rad_s) {
  if (!std::isfinite(v_m_s) || !std::isfinite(w_rad_s) || std::abs(v_m_s) > config_.max_speed_m_s ||
      std::abs(w_rad_s) > config_.max_turn_rate_rad_s) {
    return CommandStatus::kOutOfRange;
  }
  return send_motion(Command::kVel, arcos::m_s_to_vel_argument(v_m_s), Command::kRVel,
                     arcos::rad_s_to_rvel_argument(w_rad_s));
}

CommandStatus PioneerClient::stop() { return send_plain(Command::kStop); }

CommandStatus PioneerClient::emergency_stop() { return send_plain(Command::kEStop); }

CommandStatus PioneerClient::enable_motors(bool on) {
  if (!session_open()) {
    return CommandStatus::kNotConnected;
  }
  if (!send_int_command(Command::kEnable, on ? 1 : 0)) {
    fail(PioneerFault::kPortIoError, last_step_s_, "%s", port_->last_error());
    return CommandStatus::kWriteFailed;
  }
  return CommandStatus::kSent;
}

CommandStatus PioneerClient::reset_odometry() {
  const CommandStatus status = send_plain(Command::kSetO);
  if (status == CommandStatus::kSent) {
    tracker_.reset();
    seto_until_s_ = last_step_s_ + kSetoSettle;
  }
  return status;
}

}  // namespace fidseek::drivers
