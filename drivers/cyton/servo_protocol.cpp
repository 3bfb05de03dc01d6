#include "drivers/cyton/servo_protocol.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "drivers/cyton/mx2_control_table.hpp"
#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/status_error.hpp"

namespace fidseek::drivers::cyton {

namespace dxl = dynamixel;
namespace mx = dynamixel::mx;
namespace mx2 = dynamixel::mx2;
namespace p1 = dynamixel::protocol1;
namespace p2 = dynamixel::protocol2;

namespace {

constexpr std::size_t kJoints = 8;  // at most the bus's servos in one group request

// 1.0 BULK_READ / 2.0 SYNC_READ span (tables in servo_protocol.hpp).
constexpr std::uint8_t kState1Length = 6;  // present position, speed, load (36..41)
constexpr std::uint16_t kState2Address = mx2::address::kPresentLoad;
constexpr std::uint16_t kState2Length = 10;  // present load, velocity, position (126..135)
constexpr std::uint16_t kIdentity2Length = mx2::address::kFirmwareVersion + 1;  // 0..6

bool copy(const p1::PacketBytes& from, ServoProtocol::Request& out) {
  out.clear();
  for (const std::uint8_t byte : from) {
    if (!out.push_back(byte)) {
      return false;
    }
  }
  return true;
}

bool copy(p2::EncodeResult result, const p2::PacketBytes& from, ServoProtocol::Request& out) {
  out.clear();
  if (result != p2::EncodeResult::kOk) {
    return false;
  }
  for (const std::uint8_t byte : from) {
    if (!out.push_back(byte)) {
      return false;
    }
  }
  return true;
}

std::int32_t signed32(const std::uint8_t* bytes) {
  return static_cast<std::int32_t>(mx2::read_u32(bytes));
}

}  // namespace

ServoProtocol::ServoProtocol(int version) : version_(version) {
  if (version != 1 && version != 2) {
    throw std::invalid_argument("cyton config: protocol must be 1 or 2, not " +
                                std::to_string(version));
  }
}

bool ServoProtocol::encode_ping(std::uint8_t id, Request& out) const {
  if (version_ == 1) {
    p1::PacketBytes packet;
    return p1::encode_ping(id, packet) == p1::EncodeResult::kOk && copy(packet, out);
  }
  p2::PacketBytes packet;
  return copy(p2::encode_ping(id, packet), packet, out);
}

bool ServoProtocol::encode_read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                                Request& out) const {
  if (version_ == 1) {
    p1::PacketBytes packet;
    return address <= 0xFF && length <= 0xFF &&
           p1::encode_read(id, static_cast<std::uint8_t>(address),
                           static_cast<std::uint8_t>(length), packet) == p1::EncodeResult::kOk &&
           copy(packet, out);
  }
  p2::PacketBytes packet;
  return copy(p2::encode_read(id, address, length, packet), packet, out);
}

bool ServoProtocol::encode_write(std::uint8_t id, std::uint16_t address, const std::uint8_t* data,
                                 std::size_t count, Request& out) const {
  if (version_ == 1) {
    p1::PacketBytes packet;
    return address <= 0xFF &&
           p1::encode_write(id, static_cast<std::uint8_t>(address), data, count, packet) ==
               p1::EncodeResult::kOk &&
           copy(packet, out);
  }
  p2::PacketBytes packet;
  return copy(p2::encode_write(id, address, data, count, packet), packet, out);
}

void ServoProtocol::goal_bytes(std::uint16_t tick, std::uint32_t speed, std::uint8_t* out) const {
  if (version_ == 1) {
    mx::write_u16(tick, &out[0]);                               // Goal Position (30)
    mx::write_u16(static_cast<std::uint16_t>(speed), &out[2]);  // Moving Speed (32)
    return;
  }
  mx2::write_u32(speed, &out[0]);  // Profile Velocity (112)
  mx2::write_u32(tick, &out[4]);   // Goal Position (116)
}

bool ServoProtocol::encode_goals(const std::uint8_t* ids, const std::uint8_t* goals,
                                 std::size_t count, Request& out) const {
  if (version_ == 1) {
    p1::PacketBytes packet;
    return p1::encode_sync_write(mx::address::kGoalPosition,
                                 static_cast<std::uint8_t>(goal_length()), ids, goals, count,
                                 packet) == p1::EncodeResult::kOk &&
           copy(packet, out);
  }
  p2::PacketBytes packet;
  return copy(
      p2::encode_sync_write(mx2::address::kProfileVelocity,
                            static_cast<std::uint16_t>(goal_length()), ids, goals, count, packet),
      packet, out);
}

bool ServoProtocol::encode_state_read(const std::uint8_t* ids, std::size_t count,
                                      Request& out) const {
  if (count > kJoints) {
    return false;
  }
  if (version_ == 1) {
    std::array<p1::BulkReadItem, kJoints> items{};
    for (std::size_t j = 0; j < count; ++j) {
      items[j] = p1::BulkReadItem{ids[j], mx::address::kPresentPosition, kState1Length};
    }
    p1::PacketBytes packet;
    return p1::encode_bulk_read(items.data(), count, packet) == p1::EncodeResult::kOk &&
           copy(packet, out);
  }
  p2::PacketBytes packet;
  return copy(p2::encode_sync_read(kState2Address, kState2Length, ids, count, packet), packet, out);
}

std::uint16_t ServoProtocol::identity_length() const {
  static_assert(mx::address::kFirmwareVersion == mx::address::kModelNumber + 2,
                "1.0: model (2 bytes) and firmware version are adjacent");
  return version_ == 1 ? 3 : kIdentity2Length;
}

void ServoProtocol::parse_identity(const std::uint8_t* bytes, std::uint16_t& model,
                                   std::uint8_t& firmware) const {
  model = mx::read_u16(bytes);
  firmware =
      version_ == 1 ? bytes[mx::address::kFirmwareVersion] : bytes[mx2::address::kFirmwareVersion];
}

std::uint16_t ServoProtocol::return_delay_address() const {
  return version_ == 1 ? mx::address::kReturnDelayTime : mx2::address::kReturnDelayTime;
}

std::uint16_t ServoProtocol::torque_enable_address() const {
  return version_ == 1 ? mx::address::kTorqueEnable : mx2::address::kTorqueEnable;
}

std::uint16_t ServoProtocol::goal_address() const {
  return version_ == 1 ? mx::address::kGoalPosition : mx2::address::kProfileVelocity;
}

std::size_t ServoProtocol::goal_length() const { return version_ == 1 ? 4 : 8; }

std::size_t ServoProtocol::state_length() const {
  return version_ == 1 ? kState1Length : kState2Length;
}

void ServoProtocol::parse_state(const std::uint8_t* bytes, std::uint16_t& tick,
                                double& velocity_rad_s, double& load) const {
  if (version_ == 1) {
    tick = mx::read_u16(&bytes[0]);
    velocity_rad_s = mx::rad_per_s_from_present_speed(mx::read_u16(&bytes[2]));
    load = mx::load_fraction_from_present_load(mx::read_u16(&bytes[4]));
    return;
  }
  // 126 Present Load s16 (0.1 %), 128 Present Velocity s32, 132 Present Position (one turn).
  load = static_cast<double>(static_cast<std::int16_t>(mx::read_u16(&bytes[0]))) * 0.001;
  velocity_rad_s = mx2::rad_per_s_from_velocity(signed32(&bytes[2]));
  tick = static_cast<std::uint16_t>(mx2::read_u32(&bytes[6]) & 0x0FFFU);
}

mx::MovingSpeed ServoProtocol::speed(double rad_per_s, std::uint32_t most) const {
  if (version_ == 1) {
    return mx::moving_speed_from_rad_per_s(rad_per_s);
  }
  const double units =
      mx::rpm_from_rad_per_s(rad_per_s) / mx2::kVelocityRpmPerUnit;  // 0.229 rpm per unit
  const std::uint32_t top = most == 0 ? 1 : most;
  if (!(units >= 0.5)) {  // also NaN: never 0, which is "no limit"
    return mx::MovingSpeed{1, true};
  }
  if (units > static_cast<double>(top) + 0.5) {
    return mx::MovingSpeed{static_cast<std::uint16_t>(top > 0xFFFF ? 0xFFFF : top), true};
  }
  return mx::MovingSpeed{static_cast<std::uint16_t>(std::lround(units)), false};
}

std::uint32_t ServoProtocol::default_speed_limit() const {
  // 1.0: the Moving Speed register's top; 2.0: until initialise() reads Velocity Limit, the
  // MX-28(2.0) default (230 x 0.229 rpm).
  return version_ == 1 ? mx::kMaxMovingSpeedCount : 230;
}

bool ServoProtocol::model_matches(std::uint16_t expected, std::uint16_t found) const {
  if (version_ == 1) {
    return expected == 0 ? mx::is_mx_model(found) : found == expected;
  }
  if (expected == 0) {
    return mx2::is_mx2_model(found);
  }
  // The configuration may name the 1.0 number (29, 310, 320) or the 2.0 one (30, 311, 321).
  const bool one_more =
      expected == mx::model::kMx28 || expected == mx::model::kMx64 || expected == mx::model::kMx106;
  return found == expected || (one_more && found == expected + 1U);
}

std::size_t ServoProtocol::format_error(std::uint8_t error, char* buffer, std::size_t size) const {
  if (version_ == 1) {
    return dxl::format_status_error(error, buffer, size);
  }
  const bool alert = (error & p2::status_error::kAlertBit) != 0;
  const std::uint8_t number = error & 0x7FU;
  int n = 0;
  if (alert && number != 0) {
    n = std::snprintf(buffer, size, "hardware alert, %s", p2::status_error_name(number));
  } else if (alert) {
    n = std::snprintf(buffer, size, "hardware alert (Hardware Error Status, address 70)");
  } else {
    n = std::snprintf(buffer, size, "%s", p2::status_error_name(number));
  }
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void ServoProtocol::push(std::uint8_t byte) {
  const bool room = version_ == 1 ? decoder1_.push(byte) : decoder2_.push(byte);
  if (!room) {
    reset();
  }
}

ServoProtocol::Event ServoProtocol::poll(Status& status) {
  if (version_ == 1) {
    for (;;) {
      const p1::Decoder::Event event = decoder1_.poll();
      if (event == p1::Decoder::Event::kNeedMore) {
        return Event::kNeedMore;
      }
      if (event == p1::Decoder::Event::kPacket) {
        status = decoder1_.packet();
        return Event::kStatus;
      }
      if (event == p1::Decoder::Event::kBadChecksum) {
        return Event::kBadChecksum;
      }
    }
  }
  for (;;) {
    const p2::Decoder::Event event = decoder2_.poll();
    if (event == p2::Decoder::Event::kNeedMore) {
      return Event::kNeedMore;
    }
    p2::StatusView view;
    if (event == p2::Decoder::Event::kPacket && p2::parse_status(decoder2_.packet(), view)) {
      status.id = view.id;
      status.code = view.error;
      status.params.clear();
      for (std::size_t i = 0; i < view.count; ++i) {
        if (!status.params.push_back(view.data[i])) {
          break;  // longer than any status the client asks for: the length check rejects it
        }
      }
      return Event::kStatus;
    }
    if (event == p2::Decoder::Event::kBadCrc) {
      return Event::kBadChecksum;
    }
    // An instruction echoed on a half-duplex line, or bad framing: not a status; keep going.
  }
}

void ServoProtocol::reset() {
  decoder1_.reset();
  decoder2_.reset();
}

}  // namespace fidseek::drivers::cyton
