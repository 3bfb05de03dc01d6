#pragma once
// Pioneer 3-DX client over ARCOS: connects (SYNC0-2, OPEN, ENABLE), keeps the link alive, turns
// SIPs into SI odometry, supervises the link and the host's own control loop, reconnects with
// backoff. Owns its serial port (drivers/serial's SerialPort, which opens real adapters and the
// emulators' pseudo-terminals alike) unless the caller hands it another ByteStream.
//
// The control loop calls step(now) every cycle with steady-clock seconds; nothing here reads a
// clock. step() and the command calls never allocate: errors go to a fixed buffer.
//
// Controller limits (reference/pioneer-arcos.md "Motion commands" and "CONFIG packet"): after
// OPEN the client sends SETV, SETRV, SETA +/- and SETRA +/- from its configuration, so the base
// runs on our limits rather than on whatever its FLASH holds, then CONFIG (18); the CONFIG packet
// that comes back names the controller (serial number, firmware) and reports the working limits
// it applied (a controller caps each at its "Top"). A controller that never answers CONFIG (old
// P2OS) still connects: has_controller_config() stays false.
//
// Safety rules (reference/pioneer-arcos.md, "Known defects in the public drivers"):
//   - Link loss: no SIP for more than link_timeout_s (default 0.5 s = 5 missed SIPs at the
//     controller's 100 ms period) closes the port, reports kLinkLost and reconnects.
//   - Host stall: if two step() calls are more than host_stall_s apart (default 0.3 s), the next
//     step() sends STOP before anything else. The client never re-sends a motion command on its
//     own (the keep-alive is PULSE), so after a stall or a reconnect the base stays stopped until
//     the caller commands again.
//   - If step() is not called at all, nothing is sent and the controller's own watchdog (2 s)
//     stops the base.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "drivers/pioneer/arcos_decoder.hpp"
#include "drivers/pioneer/arcos_frame.hpp"
#include "drivers/pioneer/arcos_protocol.hpp"
#include "drivers/pioneer/arcos_units.hpp"
#include "drivers/pioneer/base_odometry.hpp"
#include "drivers/pioneer/config_packet.hpp"
#include "drivers/pioneer/robot_identity.hpp"
#include "drivers/serial/byte_stream.hpp"
#include "drivers/serial/serial_port.hpp"

namespace fidseek::drivers {

struct PioneerConfig {
  std::array<char, 128> device{};  // e.g. "/dev/ttyS0"; see set_device()
  int baud = 9600;
  double sync_step_timeout_s = 1.0;  // wait per SYNC echo (reference: ~1 s)
  int max_sync_restarts = 4;         // SYNC0 restarts before the attempt is abandoned
  double close_settle_s = 0.3;       // after CLOSE of a stale session, before SYNC0 again
  double open_timeout_s = 2.0;       // OPEN -> first SIP
  double pulse_interval_s = 0.5;     // PULSE when nothing was sent for this long
  double link_timeout_s = 0.5;       // no SIP for longer than this = link lost
  double host_stall_s = 0.3;         // gap between step() calls that triggers STOP
  double backoff_initial_s = 0.25;   // reconnect backoff, doubled per failure up to the max
  double backoff_max_s = 4.0;
  unsigned write_timeout_ms = 100;
  bool enable_motors = true;          // send ENABLE 1 after OPEN
  double max_speed_m_s = 1.0;         // commands above are rejected (p3dx limit)
  double max_turn_rate_rad_s = 1.74;  // p3dx limit
  // Limits sent to the controller after OPEN (SETV from max_speed_m_s, SETRV from
  // max_turn_rate_rad_s, SETA and SETRA from these), then CONFIG to read them back.
  bool set_controller_limits = true;
  double accel_m_s2 = 0.3;  // ARCOS P3-DX default TransAccel 300 mm/s^2
  double decel_m_s2 = 0.3;
  double rot_accel_rad_s2 = 1.745;  // 100 deg/s^2
  double rot_decel_rad_s2 = 1.745;
  bool request_config = true;
  // Factors for a subclass the codec does not know; otherwise chosen from the SYNC2 subclass.
  std::optional<arcos::ConversionFactors> factors_override;
  double track_m = 0.357;  // used with the subclass factors

  // Copies `path` (truncated to the buffer).
  void set_device(const char* path);
};

enum class PioneerState {
  kDisconnected,        // idle: start() not called, or shutdown()
  kWaitingToReconnect,  // backoff after a failure
  kSyncing,             // SYNC0..SYNC2
  kClosingOldSession,   // a stale session answered with SIPs: CLOSE sent, waiting
  kOpening,             // OPEN (and ENABLE) sent, waiting for the first SIP
  kConnected,           // SIPs flowing
};

enum class PioneerFault {
  kNone,
  kPortOpenFailed,   // the device cannot be opened
  kPortIoError,      // read or write failed on an open port
  kSyncFailed,       // no correct SYNC echo after the restarts
  kBadIdentity,      // SYNC2 echo without name/class/subclass
  kUnknownSubclass,  // no conversion factors for the subclass and no override
  kOpenTimedOut,     // no SIP after OPEN
  kLinkLost,         // SIPs stopped
};

[[nodiscard]] const char* to_string(PioneerState state);
[[nodiscard]] const char* to_string(PioneerFault fault);

enum class CommandStatus { kSent, kNotConnected, kOutOfRange, kWriteFailed };
[[nodiscard]] const char* to_string(CommandStatus status);

struct PioneerOdometry {
  double stamp_s = 0.0;  // host time of the step() that received the SIP
  arcos::BaseOdometry base;
  std::uint64_t sequence = 0;  // SIPs received since construction
};

// The controller's working limits as its CONFIG packet reports them, SI.
struct ControllerLimits {
  double max_v_m_s = 0.0;
  double max_w_rad_s = 0.0;
  double accel_m_s2 = 0.0;
  double decel_m_s2 = 0.0;
  double rot_accel_rad_s2 = 0.0;
  double rot_decel_rad_s2 = 0.0;
};

struct PioneerStepResult {
  PioneerState state = PioneerState::kDisconnected;
  bool odometry_updated = false;
  bool connected = false;        // became connected in this step
  bool fault = false;            // a fault was raised in this step (see fault(), last_error())
  bool host_stall_stop = false;  // STOP was sent because of a host stall
  bool config_received = false;  // a CONFIG packet arrived in this step
};

struct PioneerCounters {
  std::uint64_t connect_attempts = 0;
  std::uint64_t connections = 0;
  std::uint64_t sync_restarts = 0;
  std::uint64_t stale_sessions_closed = 0;
  std::uint64_t sips = 0;
  std::uint64_t bad_sips = 0;  // packets with a SIP type that did not decode
  std::uint64_t other_packets = 0;
  std::uint64_t pulses = 0;
  std::uint64_t host_stall_stops = 0;
  std::uint64_t link_losses = 0;
  std::uint64_t config_packets = 0;
  std::uint64_t bad_config_packets = 0;
};

class PioneerClient {
 public:
  static constexpr std::size_t kMaxErrorLength = 320;

  // `stream` (optional, not owned, must outlive the client) replaces the own serial port.
  explicit PioneerClient(const PioneerConfig& config, ByteStream* stream = nullptr);
  // Sends STOP and CLOSE if a session is open.
  ~PioneerClient();
  PioneerClient(const PioneerClient&) = delete;
  PioneerClient& operator=(const PioneerClient&) = delete;

  // Starts connecting at the next step().
  void start();
  // One control-loop cycle at steady-clock time `now` (s).
  [[nodiscard]] PioneerStepResult step(double now);
  // STOP, CLOSE, close the port; back to kDisconnected.
  void shutdown();

  // VEL v then HEAD heading (absolute, odometric frame): the controller holds both. VEL has
  // 1 mm/s and HEAD 1 degree resolution on the wire.
  [[nodiscard]] CommandStatus drive(double v_m_s, double heading_rad);
  // VEL v then RVEL w (counter-clockwise positive).
  [[nodiscard]] CommandStatus drive_turning(double v_m_s, double w_rad_s);
  [[nodiscard]] CommandStatus stop();
  [[nodiscard]] CommandStatus emergency_stop();
  [[nodiscard]] CommandStatus enable_motors(bool on);
  // Whether a (re)connect sends ENABLE 1 after OPEN (PioneerConfig::enable_motors). An e-stop
  // latch turns it off, so a reconnect after a lost link cannot power the motors by itself;
  // only the operator's reset turns it back on.
  void set_enable_on_connect(bool on) { config_.enable_motors = on; }
  // SETO: the controller's odometry restarts at 0, 0, 0.
  [[nodiscard]] CommandStatus reset_odometry();

  [[nodiscard]] PioneerState state() const { return state_; }
  [[nodiscard]] bool connected() const { return state_ == PioneerState::kConnected; }
  [[nodiscard]] bool has_odometry() const { return odometry_.sequence > 0; }
  [[nodiscard]] const PioneerOdometry& odometry() const { return odometry_; }
  [[nodiscard]] const arcos::RobotIdentity& identity() const { return identity_; }
  // The last CONFIG packet of this connection (see the header comment).
  [[nodiscard]] bool has_controller_config() const { return has_controller_config_; }
  [[nodiscard]] const arcos::ControllerConfig& controller_config() const {
    return controller_config_;
  }
  // CONFIG's working limits in SI (zeros before a CONFIG packet).
  [[nodiscard]] ControllerLimits controller_limits() const;
  // True when CONFIG reports the limits this client sent (false before CONFIG, or when the
  // controller capped one at its top, or when set_controller_limits is off).
  [[nodiscard]] bool limits_as_configured() const;
  // The conversion factors of this connection (from the subclass or the override).
  [[nodiscard]] const arcos::ConversionFactors& factors() const { return tracker_.factors(); }
  [[nodiscard]] PioneerFault fault() const { return fault_; }
  // True when the last fault's STOP and CLOSE were written to the port before it was closed (the
  // controller stops anyway when its watchdog sees no commands; this says it was told).
  [[nodiscard]] bool stop_sent_at_fault() const { return stop_sent_at_fault_; }
  // Last fault in words, naming the port; empty when none has happened.
  [[nodiscard]] const char* last_error() const { return error_.data(); }
  [[nodiscard]] const PioneerCounters& counters() const { return counters_; }
  [[nodiscard]] const arcos::DecoderCounters& decoder_counters() const {
    return decoder_.counters();
  }
  [[nodiscard]] const PioneerConfig& config() const { return config_; }

 private:
  // SIPs within this time after SETO are taken as absolute positions (see handle_sip).
  static constexpr double kSetoSettle = 0.5;

  void attempt_connect(double now);
  void read_input(double now);
  void handle_packet(const arcos::Packet& packet, double now);
  void handle_sync_reply(const arcos::Packet& packet, double now);
  void handle_sip(const arcos::Packet& packet, double now);
  void handle_config(const arcos::Packet& packet);
  // SETV .. SETRA and CONFIG after OPEN; false on a write failure.
  [[nodiscard]] bool send_limits_and_config_request();
  void restart_sync(double now);
  void check_timeouts(double now);
  // Records the fault (message names the port), stops and closes what can be, schedules a
  // reconnect with backoff.
  void fail(PioneerFault fault, double now, const char* format, ...)
      __attribute__((format(printf, 4, 5)));
  [[nodiscard]] bool send(const arcos::Frame& frame);
  [[nodiscard]] bool send_command(arcos::Command command);
  [[nodiscard]] bool send_int_command(arcos::Command command, std::int32_t value);
  [[nodiscard]] bool session_open() const;
  [[nodiscard]] CommandStatus send_motion(arcos::Command first, std::int32_t first_value,
                                          arcos::Command second, std::int32_t second_value);
  [[nodiscard]] CommandStatus send_plain(arcos::Command command);

  PioneerConfig config_;
  SerialPort own_port_;
  ByteStream* port_;
  arcos::PacketDecoder decoder_;
  arcos::OdometryTracker tracker_;
  arcos::RobotIdentity identity_{};
  arcos::ControllerConfig controller_config_{};
  bool has_controller_config_ = false;
  PioneerOdometry odometry_{};
  PioneerCounters counters_{};
  PioneerState state_ = PioneerState::kDisconnected;
  PioneerFault fault_ = PioneerFault::kNone;
  bool stop_sent_at_fault_ = false;
  std::array<char, kMaxErrorLength> error_{};

  bool has_stepped_ = false;
  double last_step_s_ = 0.0;
  double last_tx_s_ = 0.0;
  double last_sip_s_ = 0.0;
  double deadline_s_ = 0.0;  // of the current handshake step
  double next_attempt_s_ = 0.0;
  double backoff_s_ = 0.0;
  double seto_until_s_ = -1.0;  // SIPs before this time restart the odometry track
  PioneerStepResult step_result_{};
  std::uint8_t expected_sync_ = 0;
  int sync_restarts_this_attempt_ = 0;
  // Scratch for writing commands (no heap).
  arcos::Frame frame_{};
  arcos::Frame second_frame_{};
};

}  // namespace fidseek::drivers
