#pragma once
// MX-series control table for protocol 1.0 firmware (reference/cyton-dynamixel.md, "MX control
// table"; ROBOTIS e-manual MX-28/MX-64 protocol 1.0). Addresses 0..23 are EEPROM, 24.. RAM.
// Two-byte registers are little endian (low byte at the lower address).

#include <cstdint>

namespace fidseek::drivers::dynamixel::mx {

namespace address {
inline constexpr std::uint8_t kModelNumber = 0;  // 2 bytes, read only
inline constexpr std::uint8_t kFirmwareVersion = 2;
inline constexpr std::uint8_t kId = 3;
inline constexpr std::uint8_t kBaudRate = 4;            // 1 = 1 Mbps, 34 = 57600
inline constexpr std::uint8_t kReturnDelayTime = 5;     // x 2 us
inline constexpr std::uint8_t kCwAngleLimit = 6;        // 2 bytes
inline constexpr std::uint8_t kCcwAngleLimit = 8;       // 2 bytes
inline constexpr std::uint8_t kTemperatureLimit = 11;   // deg C
inline constexpr std::uint8_t kMinVoltageLimit = 12;    // x 0.1 V
inline constexpr std::uint8_t kMaxVoltageLimit = 13;    // x 0.1 V
inline constexpr std::uint8_t kMaxTorque = 14;          // 2 bytes
inline constexpr std::uint8_t kStatusReturnLevel = 16;  // 0 ping only, 1 + reads, 2 all
inline constexpr std::uint8_t kAlarmLed = 17;
inline constexpr std::uint8_t kAlarmShutdown = 18;
inline constexpr std::uint8_t kMultiTurnOffset = 20;  // 2 bytes
inline constexpr std::uint8_t kResolutionDivider = 22;
inline constexpr std::uint8_t kEepromEnd = 24;  // first RAM address
inline constexpr std::uint8_t kTorqueEnable = 24;
inline constexpr std::uint8_t kLed = 25;
inline constexpr std::uint8_t kDGain = 26;
inline constexpr std::uint8_t kIGain = 27;
inline constexpr std::uint8_t kPGain = 28;
inline constexpr std::uint8_t kGoalPosition = 30;        // 2 bytes
inline constexpr std::uint8_t kMovingSpeed = 32;         // 2 bytes
inline constexpr std::uint8_t kTorqueLimit = 34;         // 2 bytes
inline constexpr std::uint8_t kPresentPosition = 36;     // 2 bytes, read only
inline constexpr std::uint8_t kPresentSpeed = 38;        // 2 bytes, read only
inline constexpr std::uint8_t kPresentLoad = 40;         // 2 bytes, read only
inline constexpr std::uint8_t kPresentVoltage = 42;      // x 0.1 V, read only
inline constexpr std::uint8_t kPresentTemperature = 43;  // read only
inline constexpr std::uint8_t kRegistered = 44;          // read only
inline constexpr std::uint8_t kMoving = 46;              // read only
inline constexpr std::uint8_t kLock = 47;
inline constexpr std::uint8_t kPunch = 48;  // 2 bytes
inline constexpr std::uint8_t kGoalAcceleration = 73;
// One past the last address of the MX-28/MX-64 protocol 1.0 table.
inline constexpr std::uint8_t kTableSize = 74;
}  // namespace address

// Model Number register values (reference: AX-12 = 12, MX-28 = 29, MX-64 = 310, MX-106 = 320).
namespace model {
inline constexpr std::uint16_t kAx12 = 12;
inline constexpr std::uint16_t kMx28 = 29;
inline constexpr std::uint16_t kMx64 = 310;
inline constexpr std::uint16_t kMx106 = 320;
}  // namespace model

[[nodiscard]] constexpr bool is_mx_model(std::uint16_t model_number) {
  return model_number == model::kMx28 || model_number == model::kMx64 ||
         model_number == model::kMx106;
}

// Printable model name ("MX-28", ...) or "unknown".
[[nodiscard]] const char* model_name(std::uint16_t model_number);

}  // namespace fidseek::drivers::dynamixel::mx
