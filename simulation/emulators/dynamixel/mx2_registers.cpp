#include "simulation/emulators/dynamixel/mx2_registers.hpp"

#include <cmath>

#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/protocol2_codec.hpp"
#include "drivers/cyton/status_error.hpp"

namespace fidseek::sim::dynamixel {

namespace mx = drivers::dynamixel::mx;
namespace mx2 = drivers::dynamixel::mx2;
namespace a1 = drivers::dynamixel::mx::address;
namespace a2 = drivers::dynamixel::mx2::address;
namespace err = drivers::dynamixel::protocol2::status_error;

namespace {

// What a write of a 2.0 register does to the device (see the table in mx2_registers.hpp).
enum class Forward { kNone, kByte, kWord, kMovingSpeed };

// Writable registers of the MX(2.0) control table with their e-manual ranges ("Range" column).
struct Register {
  std::uint16_t address;
  std::uint8_t width;
  std::int64_t min;
  std::int64_t max;
  Forward forward;
  std::uint8_t device_address;  // 1.0 address it is forwarded to
};

constexpr std::array<Register, 34> kWritable{{
    {a2::kId, 1, 0, 252, Forward::kByte, a1::kId},
    {a2::kBaudRate, 1, 0, 7, Forward::kNone, 0},
    {a2::kReturnDelayTime, 1, 0, 254, Forward::kByte, a1::kReturnDelayTime},
    {a2::kDriveMode, 1, 0, 5, Forward::kNone, 0},
    {a2::kOperatingMode, 1, mx2::kPositionControlMode, mx2::kPositionControlMode, Forward::kNone,
     0},
    {a2::kSecondaryId, 1, 0, 255, Forward::kNone, 0},
    {a2::kProtocolType, 1, 1, 2, Forward::kNone, 0},
    {a2::kHomingOffset, 4, -1044479, 1044479, Forward::kNone, 0},
    {a2::kMovingThreshold, 4, 0, 1023, Forward::kNone, 0},
    // e-manual 0..100; the device's 1.0 table stops at 99.
    {a2::kTemperatureLimit, 1, 0, 99, Forward::kByte, a1::kTemperatureLimit},
    {a2::kMaxVoltageLimit, 2, 95, 160, Forward::kNone, 0},
    {a2::kMinVoltageLimit, 2, 95, 160, Forward::kNone, 0},
    {a2::kPwmLimit, 2, 0, 885, Forward::kNone, 0},
    {a2::kAccelerationLimit, 4, 0, 32767, Forward::kNone, 0},
    {a2::kVelocityLimit, 4, 0, 1023, Forward::kNone, 0},
    {a2::kMaxPositionLimit, 4, 0, 4095, Forward::kWord, a1::kCcwAngleLimit},
    {a2::kMinPositionLimit, 4, 0, 4095, Forward::kWord, a1::kCwAngleLimit},
    {a2::kShutdown, 1, 0, 255, Forward::kNone, 0},
    {a2::kTorqueEnable, 1, 0, 1, Forward::kByte, a1::kTorqueEnable},
    {a2::kLed, 1, 0, 1, Forward::kByte, a1::kLed},
    {a2::kStatusReturnLevel, 1, 0, 2, Forward::kByte, a1::kStatusReturnLevel},
    {a2::kVelocityIGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kVelocityPGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kPositionDGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kPositionIGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kPositionPGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kFeedforward2ndGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kFeedforward1stGain, 2, 0, 16383, Forward::kNone, 0},
    {a2::kBusWatchdog, 1, 0, 127, Forward::kNone, 0},
    {a2::kGoalPwm, 2, -885, 885, Forward::kNone, 0},
    {a2::kGoalVelocity, 4, -1023, 1023, Forward::kNone, 0},
    {a2::kProfileAcceleration, 4, 0, 32767, Forward::kNone, 0},
    {a2::kProfileVelocity, 4, 0, 32767, Forward::kMovingSpeed, a1::kMovingSpeed},
    // Position control mode: one turn.
    {a2::kGoalPosition, 4, 0, 4095, Forward::kWord, a1::kGoalPosition},
}};

const Register* writable_at(std::uint16_t address) {
  for (const Register& r : kWritable) {
    if (address >= r.address && address < r.address + r.width) {
      return &r;
    }
  }
  return nullptr;
}

// The register's value, sign-extended when its range is signed.
std::int64_t value_of(const std::uint8_t* table, const Register& r) {
  std::uint32_t raw = 0;
  for (std::size_t k = 0; k < r.width; ++k) {
    raw |= static_cast<std::uint32_t>(table[r.address + k]) << (8U * k);
  }
  if (r.min >= 0) {
    return raw;
  }
  const std::uint32_t sign = 1U << (8U * r.width - 1U);
  return (raw & sign) != 0 ? static_cast<std::int64_t>(raw) - (std::int64_t{1} << (8U * r.width))
                           : static_cast<std::int64_t>(raw);
}

void put(std::uint8_t* table, std::uint16_t address, std::uint32_t value, std::size_t width) {
  for (std::size_t k = 0; k < width; ++k) {
    table[address + k] = static_cast<std::uint8_t>((value >> (8U * k)) & 0xFFU);
  }
}

std::uint16_t model2_from_model1(std::uint16_t model1) {
  switch (model1) {
    case mx::model::kMx28:
      return mx2::model::kMx28;
    case mx::model::kMx64:
      return mx2::model::kMx64;
    case mx::model::kMx106:
      return mx2::model::kMx106;
    default:
      return model1;
  }
}

// 0.229 rpm (2.0) to 0.114 rpm (1.0) counts; 0 stays "no limit", anything else at least 1.
std::uint16_t moving_speed_from_profile_velocity(std::uint32_t units) {
  if (units == 0) {
    return 0;
  }
  const double counts = std::round(static_cast<double>(units) * mx2::kVelocityRpmPerUnit /
                                   mx::kMovingSpeedRpmPerCount);
  return static_cast<std::uint16_t>(counts < 1.0 ? 1.0 : (counts > 1023.0 ? 1023.0 : counts));
}

std::uint8_t error_from_device(std::uint8_t bits) {
  if (bits == 0) {
    return 0;
  }
  return (bits & drivers::dynamixel::status_error::kAngleLimit) != 0 ? err::kDataLimit
                                                                     : err::kDataRange;
}

}  // namespace

Mx2Registers::Mx2Registers(BusDevice& device) : device_(&device) {
  load_defaults(false);
  // The Cyton's bus runs at 1 Mbps (Baud Rate 3), set up before the servos were mounted.
  own_[a2::kBaudRate] = 3;
}

void Mx2Registers::load_defaults(bool keep_baud) {
  const std::uint8_t baud = own_[a2::kBaudRate];
  own_ = Table{};
  // e-manual MX-28(2.0) "Initial Value" column (EEPROM); the registers the device holds are
  // overlaid by image().
  own_[a2::kFirmwareVersion] = kFirmwareVersion;
  own_[a2::kBaudRate] = keep_baud ? baud : 1;  // 57600 bps
  own_[a2::kOperatingMode] = mx2::kPositionControlMode;
  own_[a2::kSecondaryId] = 255;
  own_[a2::kProtocolType] = 2;
  put(own_.data(), a2::kMovingThreshold, 10, 4);
  put(own_.data(), a2::kMaxVoltageLimit, 160, 2);
  put(own_.data(), a2::kMinVoltageLimit, 95, 2);
  put(own_.data(), a2::kPwmLimit, 885, 2);
  put(own_.data(), a2::kAccelerationLimit, 32767, 4);
  // MX-28(2.0) 230 x 0.229 rpm; used for MX-64/106(2.0) too (assumed).
  put(own_.data(), a2::kVelocityLimit, 230, 4);
  own_[a2::kShutdown] = 52;
  load_ram_defaults();
}

void Mx2Registers::load_ram_defaults() {
  for (std::size_t a = a2::kEepromEnd; a < own_.size(); ++a) {
    own_[a] = 0;
  }
  put(own_.data(), a2::kVelocityIGain, 1920, 2);
  put(own_.data(), a2::kVelocityPGain, 100, 2);
  put(own_.data(), a2::kPositionPGain, 850, 2);
  put(own_.data(), a2::kGoalPwm, 885, 2);
  registered_ = false;
}

std::uint16_t Mx2Registers::model_number() const {
  std::uint8_t bytes[2] = {0, 0};
  (void)device_->read(a1::kModelNumber, 2, bytes);
  return model2_from_model1(mx::read_u16(bytes));
}

void Mx2Registers::image(Table& out) const {
  out = own_;
  std::array<std::uint8_t, a1::kTableSize> t1{};
  (void)device_->read(0, t1.size(), t1.data());  // the whole 1.0 table: always in range
  put(out.data(), a2::kModelNumber, model2_from_model1(mx::read_u16(&t1[a1::kModelNumber])), 2);
  out[a2::kId] = t1[a1::kId];
  out[a2::kReturnDelayTime] = t1[a1::kReturnDelayTime];
  out[a2::kTemperatureLimit] = t1[a1::kTemperatureLimit];
  put(out.data(), a2::kMaxPositionLimit, mx::read_u16(&t1[a1::kCcwAngleLimit]), 4);
  put(out.data(), a2::kMinPositionLimit, mx::read_u16(&t1[a1::kCwAngleLimit]), 4);
  out[a2::kTorqueEnable] = t1[a1::kTorqueEnable];
  out[a2::kLed] = t1[a1::kLed];
  out[a2::kStatusReturnLevel] = t1[a1::kStatusReturnLevel];
  out[a2::kRegisteredInstruction] = registered_ ? 1 : 0;
  out[a2::kHardwareErrorStatus] = device_->alarm_bits();
  put(out.data(), a2::kGoalPosition, mx::read_u16(&t1[a1::kGoalPosition]), 4);
  out[a2::kMoving] = t1[a1::kMoving];
  const double load = mx::load_fraction_from_present_load(mx::read_u16(&t1[a1::kPresentLoad]));
  put(out.data(), a2::kPresentLoad,
      static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(load * 1000.0))), 2);
  const double velocity = mx::rad_per_s_from_present_speed(mx::read_u16(&t1[a1::kPresentSpeed]));
  put(out.data(), a2::kPresentVelocity,
      static_cast<std::uint32_t>(mx2::velocity_from_rad_per_s(velocity)), 4);
  put(out.data(), a2::kPresentPosition, mx::read_u16(&t1[a1::kPresentPosition]), 4);
  put(out.data(), a2::kPresentInputVoltage, t1[a1::kPresentVoltage], 2);
  out[a2::kPresentTemperature] = t1[a1::kPresentTemperature];
}

std::uint8_t Mx2Registers::read(std::uint16_t address, std::size_t length,
                                std::uint8_t* out) const {
  if (length == 0 || address + length > own_.size()) {
    return err::kAccess;
  }
  Table table;
  image(table);
  for (std::size_t i = 0; i < length; ++i) {
    out[i] = table[address + i];
  }
  return 0;
}

std::uint8_t Mx2Registers::write(std::uint16_t address, const std::uint8_t* data,
                                 std::size_t count) {
  if (count == 0 || address + count > own_.size()) {
    return err::kAccess;
  }
  Table next;
  image(next);
  const bool torque_on = next[a2::kTorqueEnable] != 0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto a = static_cast<std::uint16_t>(address + i);
    const Register* r = writable_at(a);
    if (r == nullptr || (torque_on && a < a2::kEepromEnd)) {
      return err::kAccess;  // read-only, undefined, or EEPROM with the torque on
    }
    if (r->address < address || r->address + r->width > address + count) {
      return err::kDataLength;  // part of a register
    }
    next[a] = data[i];
  }
  for (std::size_t i = 0; i < count;) {
    const Register* r = writable_at(static_cast<std::uint16_t>(address + i));
    if (r == nullptr) {
      return err::kAccess;  // cannot happen: every byte was checked above
    }
    const std::int64_t value = value_of(next.data(), *r);
    if (value < r->min || value > r->max) {
      return err::kDataRange;
    }
    i += r->width;
  }
  const auto word = [&next](std::uint16_t a) { return mx2::read_u32(&next[a]); };
  const bool goal_touched = address <= a2::kGoalPosition && address + count > a2::kGoalPosition;
  if (goal_touched && (word(a2::kGoalPosition) < word(a2::kMinPositionLimit) ||
                       word(a2::kGoalPosition) > word(a2::kMaxPositionLimit))) {
    return err::kDataLimit;
  }
  const bool profile_touched =
      address <= a2::kProfileVelocity && address + count > a2::kProfileVelocity;
  if (profile_touched && word(a2::kProfileVelocity) > word(a2::kVelocityLimit)) {
    return err::kDataLimit;
  }
  // Checked: hold the values, then pass the device's registers on, limits before the goal
  // (kWritable lists them in address order).
  for (std::size_t i = 0; i < count; ++i) {
    own_[address + i] = next[address + i];
  }
  for (std::size_t i = 0; i < count;) {
    const Register* found = writable_at(static_cast<std::uint16_t>(address + i));
    if (found == nullptr) {
      return err::kAccess;  // cannot happen: every byte was checked above
    }
    const Register& r = *found;
    i += r.width;
    std::uint8_t bytes[2] = {0, 0};
    std::size_t width = 0;
    switch (r.forward) {
      case Forward::kNone:
        continue;
      case Forward::kByte:
        bytes[0] = next[r.address];
        width = 1;
        break;
      case Forward::kWord:
        mx::write_u16(static_cast<std::uint16_t>(word(r.address)), bytes);
        width = 2;
        break;
      case Forward::kMovingSpeed:
        mx::write_u16(moving_speed_from_profile_velocity(word(r.address)), bytes);
        width = 2;
        break;
    }
    const std::uint8_t error = error_from_device(device_->write(r.device_address, bytes, width));
    if (error != 0) {
      return error;  // cannot happen after the checks above; reported all the same
    }
  }
  return 0;
}

bool Mx2Registers::factory_reset(std::uint8_t mode) {
  if (mode != mx2::factory_reset::kAll && mode != mx2::factory_reset::kAllButId &&
      mode != mx2::factory_reset::kAllButIdAndBaud) {
    return false;
  }
  const bool keep_id = mode != mx2::factory_reset::kAll;
  const bool keep_baud = mode == mx2::factory_reset::kAllButIdAndBaud;
  device_->factory_reset(keep_id, keep_baud);
  load_defaults(keep_baud);
  return true;
}

void Mx2Registers::reboot() {
  device_->reboot();
  load_ram_defaults();
}

}  // namespace fidseek::sim::dynamixel
