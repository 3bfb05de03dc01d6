#include "simulation/emulators/dynamixel/mx_servo.hpp"

#include <cmath>

#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/status_error.hpp"

namespace fidseek::sim::dynamixel {

namespace dxl = drivers::dynamixel;
namespace mx = drivers::dynamixel::mx;
namespace addr = drivers::dynamixel::mx::address;

namespace {

// Writable registers with their ranges (e-manual MX-28/MX-64, protocol 1.0). Width 1 or 2.
struct Register {
  std::uint8_t address;
  std::uint8_t width;
  std::uint16_t min;
  std::uint16_t max;
};

constexpr std::array<Register, 26> kWritable{{
    {addr::kId, 1, 0, 253},
    {addr::kBaudRate, 1, 0, 254},
    {addr::kReturnDelayTime, 1, 0, 254},
    {addr::kCwAngleLimit, 2, 0, 4095},
    {addr::kCcwAngleLimit, 2, 0, 4095},
    {addr::kTemperatureLimit, 1, 0, 99},
    {addr::kMinVoltageLimit, 1, 50, 250},
    {addr::kMaxVoltageLimit, 1, 50, 250},
    {addr::kMaxTorque, 2, 0, 1023},
    {addr::kStatusReturnLevel, 1, 0, 2},
    {addr::kAlarmLed, 1, 0, 127},
    {addr::kAlarmShutdown, 1, 0, 127},
    {addr::kMultiTurnOffset, 2, 0, 0xFFFF},
    {addr::kResolutionDivider, 1, 1, 4},
    {addr::kTorqueEnable, 1, 0, 1},
    {addr::kLed, 1, 0, 1},
    {addr::kDGain, 1, 0, 254},
    {addr::kIGain, 1, 0, 254},
    {addr::kPGain, 1, 0, 254},
    {addr::kGoalPosition, 2, 0, 4095},
    {addr::kMovingSpeed, 2, 0, 2047},
    {addr::kTorqueLimit, 2, 0, 1023},
    {addr::kLock, 1, 0, 1},
    {addr::kPunch, 2, 0, 1023},
    {68, 2, 0, 4095},  // MX-64/106: current (kept as written), then torque control mode
    {addr::kGoalAcceleration, 1, 0, 254},
}};

const Register* writable_register_at(std::uint8_t address) {
  for (const Register& r : kWritable) {
    if (address >= r.address && address < r.address + r.width) {
      return &r;
    }
  }
  return nullptr;
}

double model_no_load_speed(std::uint16_t model) {
  switch (model) {
    case mx::model::kMx64:
      return 6.6;
    case mx::model::kMx106:
      return 4.7;
    default:
      return 5.8;  // MX-28
  }
}

std::uint16_t u16(const std::array<std::uint8_t, addr::kTableSize>& table, std::uint8_t a) {
  return mx::read_u16(&table[a]);
}

void put16(std::array<std::uint8_t, addr::kTableSize>& table, std::uint8_t a, std::uint16_t v) {
  mx::write_u16(v, &table[a]);
}

}  // namespace

MxServo::MxServo(const MxServoConfig& config) : model_(config.model) {
  const std::uint16_t start = config.initial_position > mx::kMaxPositionTick
                                  ? mx::kMaxPositionTick
                                  : config.initial_position;
  position_ticks_ = start;
  // The Cyton's servos run at 1 Mbps (baud register 1), set up before they were mounted.
  load_defaults(config.id, 1);
  no_load_speed_rad_s_ = config.no_load_speed_rad_s > 0.0 ? config.no_load_speed_rad_s
                                                          : model_no_load_speed(config.model);
  refresh_present(0.0);
}

void MxServo::load_defaults(std::uint8_t id, std::uint8_t baud) {
  // e-manual defaults (MX-28/MX-64/MX-106 protocol 1.0 control table, "Initial Value").
  table_ = Table{};
  put16(table_, addr::kModelNumber, model_);
  table_[addr::kFirmwareVersion] = 36;
  table_[addr::kId] = id;
  table_[addr::kBaudRate] = baud;
  table_[addr::kReturnDelayTime] = 250;
  put16(table_, addr::kCwAngleLimit, 0);
  put16(table_, addr::kCcwAngleLimit, 4095);
  table_[addr::kTemperatureLimit] = 80;
  table_[addr::kMinVoltageLimit] = 60;
  table_[addr::kMaxVoltageLimit] = 160;
  put16(table_, addr::kMaxTorque, 1023);
  table_[addr::kStatusReturnLevel] = 2;
  table_[addr::kAlarmLed] = 36;
  table_[addr::kAlarmShutdown] = 36;  // overheating + overload
  table_[addr::kResolutionDivider] = 1;
  table_[addr::kPresentVoltage] = 120;
  table_[addr::kPresentTemperature] = 35;
  load_ram_defaults();
}

void MxServo::load_ram_defaults() {
  for (std::size_t a = addr::kEepromEnd; a < table_.size(); ++a) {
    if (a != addr::kPresentVoltage && a != addr::kPresentTemperature) {
      table_[a] = 0;
    }
  }
  table_[addr::kPGain] = 32;
  // Goal Position starts at the present position, so power-up and reset never move the shaft.
  const double rounded = std::round(position_ticks_);
  put16(table_, addr::kGoalPosition,
        static_cast<std::uint16_t>(rounded < 0.0 ? 0.0 : (rounded > 4095.0 ? 4095.0 : rounded)));
  put16(table_, addr::kTorqueLimit, u16(table_, addr::kMaxTorque));
  put16(table_, addr::kPunch, 32);
  refresh_present(0.0);
}

void MxServo::factory_reset(bool keep_id, bool keep_baud) {
  const std::uint8_t id = keep_id ? table_[addr::kId] : 1;
  // e-manual protocol 1.0 "Reset": ID 1, Baud Rate 34 (57600 bps).
  const std::uint8_t baud = keep_baud ? table_[addr::kBaudRate] : 34;
  alarms_ = 0;
  load_defaults(id, baud);
}

void MxServo::reboot() {
  clear_faults();
  load_ram_defaults();
}

std::uint8_t MxServo::id() const { return table_[addr::kId]; }

std::uint8_t MxServo::status_return_level() const { return table_[addr::kStatusReturnLevel]; }

bool MxServo::torque_enabled() const { return table_[addr::kTorqueEnable] != 0; }

std::uint16_t MxServo::register16(std::uint8_t address) const {
  return address + 1U < table_.size() ? u16(table_, address) : 0;
}

std::uint8_t MxServo::read(std::uint8_t address, std::size_t length, std::uint8_t* out) const {
  if (length == 0 || address + length > table_.size()) {
    return dxl::status_error::kRange;
  }
  for (std::size_t i = 0; i < length; ++i) {
    out[i] = table_[address + i];
  }
  return 0;
}

std::uint8_t MxServo::write(std::uint8_t address, const std::uint8_t* data, std::size_t count) {
  if (count == 0 || address + count > table_.size()) {
    return dxl::status_error::kRange;
  }
  const bool eeprom_locked = table_[addr::kLock] != 0;
  Table next = table_;
  for (std::size_t i = 0; i < count; ++i) {
    const auto a = static_cast<std::uint8_t>(address + i);
    if (writable_register_at(a) == nullptr || (eeprom_locked && a < addr::kEepromEnd)) {
      return dxl::status_error::kRange;  // read-only, reserved or locked: nothing written
    }
    next[a] = data[i];
  }
  // Every register touched must hold an in-range value once the write is complete.
  for (std::size_t i = 0; i < count; ++i) {
    const Register* r = writable_register_at(static_cast<std::uint8_t>(address + i));
    if (r == nullptr) {
      return dxl::status_error::kRange;  // cannot happen: checked in the loop above
    }
    const std::uint16_t value = r->width == 2 ? u16(next, r->address) : next[r->address];
    if (value < r->min || value > r->max) {
      return dxl::status_error::kRange;
    }
  }
  // Joint mode (CW and CCW limits not both 0): a goal outside the limits is refused.
  const bool goal_touched =
      address <= addr::kGoalPosition + 1 && address + count > addr::kGoalPosition;
  const std::uint16_t cw = u16(next, addr::kCwAngleLimit);
  const std::uint16_t ccw = u16(next, addr::kCcwAngleLimit);
  const std::uint16_t goal = u16(next, addr::kGoalPosition);
  if (goal_touched && !(cw == 0 && ccw == 0) && (goal < cw || goal > ccw)) {
    return dxl::status_error::kAngleLimit;
  }
  table_ = next;
  apply_shutdown();
  return 0;
}

void MxServo::apply_shutdown() {
  // Alarm Shutdown (address 18): torque off while any listed alarm is active.
  if ((alarms_ & table_[addr::kAlarmShutdown]) != 0) {
    table_[addr::kTorqueEnable] = 0;
  }
}

void MxServo::advance(double dt_s) {
  double velocity = 0.0;  // ticks/s
  if (dt_s > 0.0 && torque_enabled()) {
    const double goal = u16(table_, addr::kGoalPosition);
    // Moving Speed: 0.114 rpm per count, 0 = as fast as the motor goes (reference "Units").
    const std::uint16_t count =
        static_cast<std::uint16_t>(u16(table_, addr::kMovingSpeed) & 0x3FFU);
    double speed = count == 0 ? no_load_speed_rad_s_ : mx::rad_per_s_from_moving_speed(count);
    speed = speed > no_load_speed_rad_s_ ? no_load_speed_rad_s_ : speed;
    const double step = speed / mx::kRadiansPerTick * dt_s;
    const double remaining = goal - position_ticks_;
    if (std::fabs(remaining) <= step) {
      position_ticks_ = goal;
      velocity = remaining / dt_s;
    } else {
      const double moved = remaining > 0.0 ? step : -step;
      position_ticks_ += moved;
      velocity = moved / dt_s;
    }
  }
  refresh_present(velocity);
}

void MxServo::refresh_present(double velocity_ticks_s) {
  const double rounded = std::round(position_ticks_);
  const double bounded = rounded < 0.0 ? 0.0 : (rounded > 4095.0 ? 4095.0 : rounded);
  put16(table_, addr::kPresentPosition, static_cast<std::uint16_t>(bounded));
  put16(table_, addr::kPresentSpeed,
        mx::present_speed_from_rad_per_s(velocity_ticks_s * mx::kRadiansPerTick));
  put16(table_, addr::kPresentLoad,
        mx::present_load_from_load_fraction(torque_enabled() ? external_load_ : 0.0));
  const bool moving =
      torque_enabled() &&
      std::fabs(static_cast<double>(u16(table_, addr::kGoalPosition)) - position_ticks_) > 0.5;
  table_[addr::kMoving] = moving ? 1 : 0;
}

void MxServo::inject_fault(MxFault fault) {
  switch (fault) {
    case MxFault::kOverload:
      alarms_ |= dxl::status_error::kOverload;
      break;
    case MxFault::kOverheating:
      alarms_ |= dxl::status_error::kOverheating;
      table_[addr::kPresentTemperature] =
          static_cast<std::uint8_t>(table_[addr::kTemperatureLimit] + 5U);
      break;
    case MxFault::kInputVoltage:
      alarms_ |= dxl::status_error::kInputVoltage;
      table_[addr::kPresentVoltage] =
          static_cast<std::uint8_t>(table_[addr::kMaxVoltageLimit] + 10U);
      break;
  }
  // Alarm LED (address 17) blinks for the listed alarms; kept as a register value only.
  table_[addr::kLed] = (alarms_ & table_[addr::kAlarmLed]) != 0 ? 1 : table_[addr::kLed];
  apply_shutdown();
  refresh_present(0.0);
}

void MxServo::clear_faults() {
  alarms_ = 0;
  table_[addr::kPresentTemperature] = 35;
  table_[addr::kPresentVoltage] = 120;
}

void MxServo::set_external_load(double fraction) { external_load_ = fraction; }

}  // namespace fidseek::sim::dynamixel
