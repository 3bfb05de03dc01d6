#pragma once
// What the Cyton client does differently under Dynamixel protocol 1.0 (MX firmware) and 2.0
// (MX(2.0) firmware): packets (protocol1_codec / protocol2_codec), control-table addresses
// (mx_control_table.hpp / mx2_control_table.hpp) and units. The client's transactions, retries
// and calibration are the same for both; only these calls look at the version. No heap.
//
//                      protocol 1.0                         protocol 2.0
//   identity           READ 0..2: model u16, firmware u8    READ 0..6: model u16 .. firmware @6
//   return delay       5                                    9
//   torque enable      24                                   64
//   goals (SYNC_WRITE) 30: goal u16, moving speed u16       112: profile velocity u32, goal u32
//                      (0.114 rpm, 1..1023)                 (0.229 rpm, 1..Velocity Limit @44)
//   state              BULK_READ 36: position u16, speed    SYNC_READ 126: load s16 (0.1 %),
//                      (bit 10 sign), load (bit 10 sign)    velocity s32, position u32
//   status error       bits (status_error.hpp)              alert bit 7 + number (protocol2)

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/protocol1_codec.hpp"
#include "drivers/cyton/protocol1_decoder.hpp"
#include "drivers/cyton/protocol2_codec.hpp"
#include "drivers/cyton/protocol2_decoder.hpp"

namespace fidseek::drivers::cyton {

class ServoProtocol {
 public:
  using Request = FixedVector<std::uint8_t, dynamixel::protocol2::kMaxPacketSize>;
  // A status of either protocol: id, the protocol's error byte (Packet::error()), and the
  // parameters after it.
  using Status = dynamixel::protocol1::Packet;
  enum class Event { kNeedMore, kStatus, kBadChecksum };

  // Span of one goal (SYNC_WRITE and the gripper's WRITE) and of one joint's state.
  static constexpr std::size_t kMaxGoalLength = 8;
  static constexpr std::size_t kMaxStateLength = 10;

  // `version` 1 or 2; throws std::invalid_argument otherwise (start-up).
  explicit ServoProtocol(int version);

  [[nodiscard]] int version() const { return version_; }

  [[nodiscard]] bool encode_ping(std::uint8_t id, Request& out) const;
  [[nodiscard]] bool encode_read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                                 Request& out) const;
  [[nodiscard]] bool encode_write(std::uint8_t id, std::uint16_t address, const std::uint8_t* data,
                                  std::size_t count, Request& out) const;
  // One goal's bytes at goal_address(): position tick and speed count in this protocol's order.
  void goal_bytes(std::uint16_t tick, std::uint32_t speed, std::uint8_t* out) const;
  // SYNC_WRITE of `count` goals (goal_length() bytes each, from goal_bytes()).
  [[nodiscard]] bool encode_goals(const std::uint8_t* ids, const std::uint8_t* goals,
                                  std::size_t count, Request& out) const;
  // BULK_READ (1.0) or SYNC_READ (2.0) of the state span of `count` servos.
  [[nodiscard]] bool encode_state_read(const std::uint8_t* ids, std::size_t count,
                                       Request& out) const;

  [[nodiscard]] std::uint16_t identity_address() const { return 0; }
  [[nodiscard]] std::uint16_t identity_length() const;
  void parse_identity(const std::uint8_t* bytes, std::uint16_t& model,
                      std::uint8_t& firmware) const;
  [[nodiscard]] std::uint16_t return_delay_address() const;
  [[nodiscard]] std::uint16_t torque_enable_address() const;
  [[nodiscard]] std::uint16_t goal_address() const;
  [[nodiscard]] std::size_t goal_length() const;
  [[nodiscard]] std::size_t state_length() const;
  // One joint's state span: present tick, velocity (rad/s, positive with increasing ticks) and
  // load (fraction of maximum torque, same sign convention).
  void parse_state(const std::uint8_t* bytes, std::uint16_t& tick, double& velocity_rad_s,
                   double& load) const;

  // A speed limit (rad/s) in this protocol's units, never 0 ("no limit"), at most `most`
  // (1.0: 1023 counts; 2.0: the servo's Velocity Limit); clamped values are flagged.
  [[nodiscard]] dynamixel::mx::MovingSpeed speed(double rad_per_s, std::uint32_t most) const;
  [[nodiscard]] std::uint32_t default_speed_limit() const;

  // Whether `found` satisfies `expected` (a protocol 1.0 Model Number, as the configuration
  // names them, or 0 = any MX): under 2.0 the MX(2.0) number of the same servo.
  [[nodiscard]] bool model_matches(std::uint16_t expected, std::uint16_t found) const;

  // "overload, overheating" (1.0) or "hardware alert, data limit" (2.0); like snprintf.
  std::size_t format_error(std::uint8_t error, char* buffer, std::size_t size) const;

  // Incoming bytes: push() one (false: the window was full and reset), then poll() until
  // kNeedMore; kStatus leaves the packet in `status`.
  void push(std::uint8_t byte);
  [[nodiscard]] Event poll(Status& status);
  void reset();

 private:
  int version_;
  dynamixel::protocol1::Decoder decoder1_;
  dynamixel::protocol2::Decoder decoder2_;
};

}  // namespace fidseek::drivers::cyton
