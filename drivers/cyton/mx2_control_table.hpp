#pragma once
// MX-series control table for protocol 2.0 firmware, "MX(2.0)" (ROBOTIS e-manual, MX-28(2.0) /
// MX-64(2.0) / MX-106(2.0) "Control Table"; reference/cyton-dynamixel.md "Protocol 2.0
// instructions and the MX (2.0 firmware) control table"). Addresses 0..63 are EEPROM (writable
// only with the torque off), 64.. RAM. Multi-byte registers are little endian. Units: position
// 1 tick = 360/4096 deg; Profile Velocity, Goal/Present Velocity and Velocity Limit 0.229 rpm per
// unit; Present Load 0.1 % (MX-28(2.0); address 126 is Present Current on MX-64/106(2.0)).

#include <cstdint>

namespace fidseek::drivers::dynamixel::mx2 {

namespace address {
inline constexpr std::uint16_t kModelNumber = 0;             // 2, R
inline constexpr std::uint16_t kModelInformation = 2;        // 4, R
inline constexpr std::uint16_t kFirmwareVersion = 6;         // 1, R
inline constexpr std::uint16_t kId = 7;                      // 1, 0..252, default 1
inline constexpr std::uint16_t kBaudRate = 8;                // 1, 0 9600, 1 57600 (default), 3 1M
inline constexpr std::uint16_t kReturnDelayTime = 9;         // 1, x 2 us, default 250
inline constexpr std::uint16_t kDriveMode = 10;              // 1
inline constexpr std::uint16_t kOperatingMode = 11;          // 1, 3 = position (default)
inline constexpr std::uint16_t kSecondaryId = 12;            // 1, default 255
inline constexpr std::uint16_t kProtocolType = 13;           // 1, 1 or 2 (default 2)
inline constexpr std::uint16_t kHomingOffset = 20;           // 4
inline constexpr std::uint16_t kMovingThreshold = 24;        // 4, default 10
inline constexpr std::uint16_t kTemperatureLimit = 31;       // 1, default 80 deg C
inline constexpr std::uint16_t kMaxVoltageLimit = 32;        // 2, x 0.1 V, default 160
inline constexpr std::uint16_t kMinVoltageLimit = 34;        // 2, x 0.1 V, default 95
inline constexpr std::uint16_t kPwmLimit = 36;               // 2, default 885
inline constexpr std::uint16_t kAccelerationLimit = 40;      // 4, default 32767
inline constexpr std::uint16_t kVelocityLimit = 44;          // 4, 0.229 rpm
inline constexpr std::uint16_t kMaxPositionLimit = 48;       // 4, default 4095
inline constexpr std::uint16_t kMinPositionLimit = 52;       // 4, default 0
inline constexpr std::uint16_t kShutdown = 63;               // 1, default 52
inline constexpr std::uint16_t kEepromEnd = 64;              // first RAM address
inline constexpr std::uint16_t kTorqueEnable = 64;           // 1
inline constexpr std::uint16_t kLed = 65;                    // 1
inline constexpr std::uint16_t kStatusReturnLevel = 68;      // 1, default 2
inline constexpr std::uint16_t kRegisteredInstruction = 69;  // 1, R
inline constexpr std::uint16_t kHardwareErrorStatus = 70;    // 1, R
inline constexpr std::uint16_t kVelocityIGain = 76;          // 2
inline constexpr std::uint16_t kVelocityPGain = 78;          // 2
inline constexpr std::uint16_t kPositionDGain = 80;          // 2
inline constexpr std::uint16_t kPositionIGain = 82;          // 2
inline constexpr std::uint16_t kPositionPGain = 84;          // 2, default 850
inline constexpr std::uint16_t kFeedforward2ndGain = 88;     // 2
inline constexpr std::uint16_t kFeedforward1stGain = 90;     // 2
inline constexpr std::uint16_t kBusWatchdog = 98;            // 1
inline constexpr std::uint16_t kGoalPwm = 100;               // 2
inline constexpr std::uint16_t kGoalVelocity = 104;          // 4
inline constexpr std::uint16_t kProfileAcceleration = 108;   // 4
inline constexpr std::uint16_t kProfileVelocity = 112;       // 4, 0 = no limit
inline constexpr std::uint16_t kGoalPosition = 116;          // 4
inline constexpr std::uint16_t kRealtimeTick = 120;          // 2, R
inline constexpr std::uint16_t kMoving = 122;                // 1, R
inline constexpr std::uint16_t kMovingStatus = 123;          // 1, R
inline constexpr std::uint16_t kPresentPwm = 124;            // 2, R
inline constexpr std::uint16_t kPresentLoad = 126;           // 2, R, signed
inline constexpr std::uint16_t kPresentVelocity = 128;       // 4, R, signed
inline constexpr std::uint16_t kPresentPosition = 132;       // 4, R
inline constexpr std::uint16_t kVelocityTrajectory = 136;    // 4, R
inline constexpr std::uint16_t kPositionTrajectory = 140;    // 4, R
inline constexpr std::uint16_t kPresentInputVoltage = 144;   // 2, R
inline constexpr std::uint16_t kPresentTemperature = 146;    // 1, R
// One past the last address of the table (Indirect Address / Data are not modelled).
inline constexpr std::uint16_t kTableSize = 147;
}  // namespace address

// Model Number of the 2.0 firmware (reference: MX-28(2.0) 30, MX-64(2.0) 311, MX-106(2.0) 321).
namespace model {
inline constexpr std::uint16_t kMx28 = 30;
inline constexpr std::uint16_t kMx64 = 311;
inline constexpr std::uint16_t kMx106 = 321;
}  // namespace model

inline constexpr double kVelocityRpmPerUnit = 0.229;
inline constexpr std::uint8_t kPositionControlMode = 3;

// FACTORY_RESET parameter (e-manual protocol 2.0, "Factory Reset").
namespace factory_reset {
inline constexpr std::uint8_t kAll = 0xFF;       // ID to 1, baud to 57600
inline constexpr std::uint8_t kAllButId = 0x01;  // baud to 57600
inline constexpr std::uint8_t kAllButIdAndBaud = 0x02;
}  // namespace factory_reset

[[nodiscard]] constexpr bool is_mx2_model(std::uint16_t model_number) {
  return model_number == model::kMx28 || model_number == model::kMx64 ||
         model_number == model::kMx106;
}

// Printable names: mx::model_name() (mx_control_table.hpp) knows both firmwares' numbers.

// Little-endian 32-bit registers.
[[nodiscard]] constexpr std::uint32_t read_u32(const std::uint8_t* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8U) |
         (static_cast<std::uint32_t>(bytes[2]) << 16U) |
         (static_cast<std::uint32_t>(bytes[3]) << 24U);
}
constexpr void write_u32(std::uint32_t value, std::uint8_t* bytes) {
  bytes[0] = static_cast<std::uint8_t>(value & 0xFFU);
  bytes[1] = static_cast<std::uint8_t>((value >> 8U) & 0xFFU);
  bytes[2] = static_cast<std::uint8_t>((value >> 16U) & 0xFFU);
  bytes[3] = static_cast<std::uint8_t>(value >> 24U);
}

// Velocity registers (0.229 rpm per unit, signed where the table says so) to and from rad/s.
[[nodiscard]] double rad_per_s_from_velocity(std::int32_t units);
[[nodiscard]] std::int32_t velocity_from_rad_per_s(double rad_per_s);

}  // namespace fidseek::drivers::dynamixel::mx2
