#pragma once
// Client for the Cyton 1500 arm's Dynamixel bus over a SerialPort, in protocol 1.0 (MX firmware)
// or 2.0 (MX(2.0) firmware) as CytonConfig::protocol says; servo_protocol.hpp holds what differs.
//
// Start-up (may take tens of milliseconds, not for the control loop):
//   open(), initialise() = scan ids 0..7, check the models, set Return Delay Time to 0,
//   set_torque(true).
// Per control cycle (no heap, bounded time: at most (retries + 1) x reply timeout per call):
//   write_goals(): one SYNC_WRITE of goal position + speed limit for the seven joints;
//   read_state():  one BULK_READ (1.0) / SYNC_READ (2.0) of present position, speed and load.
// Every call returns a status the caller must look at; last_error() then holds a message that
// names the port, the joint and the fault. Faults the servos report come back by joint and name.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/cyton_config.hpp"
#include "drivers/cyton/servo_protocol.hpp"
#include "drivers/serial/byte_stream.hpp"
#include "drivers/serial/serial_port.hpp"

namespace fidseek::drivers::cyton {

enum class CytonStatus {
  kOk,
  kNotOpen,          // open() not called or failed
  kPortError,        // the serial port failed (unplugged, emulator gone)
  kTimeout,          // no valid reply within the timeout, after every retry
  kServoFault,       // a servo answered with error bits set (see the error fields)
  kMissingServo,     // initialise(): a servo did not answer its ping
  kModelMismatch,    // initialise(): a servo reported another model than configured
  kInvalidArgument,  // e.g. a NaN goal; nothing was sent
};
[[nodiscard]] const char* status_name(CytonStatus status);

struct ServoInfo {
  std::uint8_t id = 0;
  std::uint16_t model = 0;
  std::uint8_t firmware = 0;  // Firmware Version register (1.0: address 2; 2.0: address 6)
  std::uint8_t error = 0;     // error byte of its ping reply
};

struct ScanResult {
  FixedVector<ServoInfo, kServoCount> found;
  [[nodiscard]] const ServoInfo* find(std::uint8_t id) const;
};

using JointVector = std::array<double, kJointCount>;

struct GoalReport {
  std::array<std::uint16_t, kJointCount> goal_ticks{};
  std::array<std::uint16_t, kJointCount> speed_counts{};
  std::array<bool, kJointCount> position_clamped{};  // goal outside the joint limits
  std::array<bool, kJointCount> speed_clamped{};     // speed outside 1..1023 counts
  [[nodiscard]] bool any_position_clamped() const;
  [[nodiscard]] bool any_speed_clamped() const;
};

struct ArmState {
  JointVector position_rad{};
  JointVector velocity_rad_s{};
  JointVector load{};  // fraction of maximum torque, -1..1, positive with increasing angle
  std::array<std::uint16_t, kJointCount> position_ticks{};
  std::array<std::uint8_t, kJointCount> error{};  // status error byte per joint (protocol's)
  [[nodiscard]] bool any_fault() const;
};

// "elbow_pitch (id 3): overload; wrist_roll (id 6): overheating" or "none"; snprintf-like return.
// `protocol` says how to read the error bytes (1.0 bits or 2.0 alert + number).
std::size_t format_faults(const std::array<std::uint8_t, kJointCount>& error, char* buffer,
                          std::size_t size, int protocol = 1);

struct LinkStatistics {
  std::size_t transactions = 0;
  std::size_t retries = 0;
  std::size_t timeouts = 0;
  std::size_t stray_packets = 0;  // valid packets nobody asked for
  std::size_t bad_checksums = 0;
};

class CytonClient {
 public:
  static constexpr std::size_t kMaxErrorLength = 320;

  // Talks through its own SerialPort (drivers/serial: real adapters and the bus emulator's
  // pseudo-terminal alike). Throws std::invalid_argument for a bad configuration (start-up only).
  explicit CytonClient(CytonConfig config);
  // Talks through `link`, which must outlive the client.
  CytonClient(CytonConfig config, ByteStream& link);
  CytonClient(const CytonClient&) = delete;
  CytonClient& operator=(const CytonClient&) = delete;

  [[nodiscard]] CytonStatus open();
  void close() { link_->close(); }
  [[nodiscard]] bool is_open() const { return link_->is_open(); }

  [[nodiscard]] CytonStatus ping(std::uint8_t id, std::uint8_t& error);
  // Model Number register (address 0, 2 bytes; read with the firmware version, see below). Under
  // protocol 2.0 the MX(2.0) numbers (MX-28(2.0) 30, ...).
  [[nodiscard]] CytonStatus read_model(std::uint8_t id, std::uint16_t& model);
  // Model Number and Firmware Version in one READ (1.0 addresses 0..2: model u16, firmware u8;
  // 2.0 addresses 0..6, firmware at 6; reference/cyton-dynamixel.md, both control tables).
  [[nodiscard]] CytonStatus read_identity(std::uint8_t id, std::uint16_t& model,
                                          std::uint8_t& firmware);
  // Pings ids 0..7 and reads the model and firmware version of each that answers. kOk even when
  // some are missing.
  [[nodiscard]] CytonStatus scan(ScanResult& result);
  // scan(), then every joint (and the gripper if required) must answer with its expected model;
  // then Return Delay Time is written on each servo found (and, under 2.0, its Velocity Limit
  // read: write_goals() keeps the speed under it).
  [[nodiscard]] CytonStatus initialise(ScanResult& result);
  // Torque Enable on all servos present (each write acknowledged).
  [[nodiscard]] CytonStatus set_torque(bool enabled);
  // WRITE with its status reply checked (start-up settings, gripper commands).
  [[nodiscard]] CytonStatus write_register(std::uint8_t id, std::uint16_t address,
                                           const std::uint8_t* data, std::size_t count);

  // One SYNC_WRITE of goal position (clamped to the joint limits) and speed limit (rad/s, never
  // 0 = "no limit": 1.0 Moving Speed, 2.0 Profile Velocity) to the seven joints. Clamps are
  // reported in `report`, not errors.
  [[nodiscard]] CytonStatus write_goals(const JointVector& position_rad,
                                        const JointVector& speed_rad_s, GoalReport& report);
  // Gripper goal (its own calibration) and speed, acknowledged.
  [[nodiscard]] CytonStatus write_gripper(double position_rad, double speed_rad_s, bool& clamped);
  // One group read of present position, speed and load of the seven joints. kServoFault when any
  // joint reports error bits; the state is filled all the same.
  [[nodiscard]] CytonStatus read_state(ArmState& state);

  [[nodiscard]] const char* last_error() const { return error_; }
  [[nodiscard]] const CytonConfig& config() const { return config_; }
  [[nodiscard]] const LinkStatistics& statistics() const { return statistics_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Wait { kGot, kTimeout, kPortError };

  using Status = ServoProtocol::Status;
  [[nodiscard]] CytonStatus send(const ServoProtocol::Request& request);
  [[nodiscard]] Wait await_status(std::uint8_t id, Clock::time_point deadline, Status& reply);
  [[nodiscard]] Wait read_more(Clock::time_point deadline);
  // Sends, waits for the status of `id`, retries on timeout; reports errors in last_error().
  [[nodiscard]] CytonStatus transact(const ServoProtocol::Request& request, std::uint8_t id,
                                     const char* what, Status& reply);
  // READ of `length` bytes, its reply's length and error checked.
  [[nodiscard]] CytonStatus read_register(std::uint8_t id, std::uint16_t address,
                                          std::uint16_t length, const char* what);
  [[nodiscard]] CytonStatus servo_fault(std::uint8_t id, std::uint8_t error, const char* what);
  void set_error(const char* format, ...) __attribute__((format(printf, 2, 3)));

  CytonConfig config_;
  SerialPort serial_;
  ByteStream* link_ = &serial_;
  ServoProtocol protocol_;
  ServoProtocol::Request request_;
  Status reply_;
  Status parsed_;  // read_more()'s decoding slot
  // Speed limit per servo in the protocol's units (2.0: its Velocity Limit, read at start-up).
  std::array<std::uint32_t, kServoCount> speed_limit_{};
  // Packets decoded but not yet consumed (a group read's replies often arrive in one read).
  FixedVector<Status, 2 * kServoCount> pending_;
  std::size_t pending_head_ = 0;
  std::array<std::uint8_t, 256> read_buffer_{};
  LinkStatistics statistics_;
  char error_[kMaxErrorLength] = {};
};

}  // namespace fidseek::drivers::cyton
