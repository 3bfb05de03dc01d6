#pragma once
// The CONFIG packet (type 0x20), the controller's answer to CONFIG (command 18): its identity,
// its FLASH limits ("...Top") and the working values that SETV, SETRV, SETA and SETRA change.
// Field order and types from the Pioneer 3 Operations Manual, ARCOS chapter, table "CONFIGpac
// configuration SIP" (as summarised in reference/pioneer-arcos.md "CONFIG packet"): strings are
// NUL-terminated, integers little-endian. Older firmware ends the packet earlier, so a reader
// takes each field only while bytes remain and says how many it found.
//
// Device units here (mm/s, deg/s, mm/s^2, deg/s^2, ms, 0.1 V); the client converts to SI.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/pioneer/arcos_frame.hpp"

namespace fidseek::drivers::arcos {

inline constexpr std::size_t kMaxConfigString = 31;  // characters, without the NUL
using ConfigString = std::array<char, kMaxConfigString + 1>;

struct ControllerConfig {
  ConfigString type{};                // robot type, e.g. "Pioneer"
  ConfigString subtype{};             // e.g. "p3dx-sh"
  ConfigString serial_number{};       // e.g. "SIM"
  std::uint8_t four_motors = 0;       // 1 on a four-motor (AT) base
  std::uint16_t rot_vel_top = 0;      // deg/s, ceiling of SETRV
  std::uint16_t trans_vel_top = 0;    // mm/s, ceiling of SETV
  std::uint16_t rot_accel_top = 0;    // deg/s^2, ceiling of SETRA
  std::uint16_t trans_accel_top = 0;  // mm/s^2, ceiling of SETA
  std::uint16_t pwm_max = 0;
  ConfigString name{};            // robot name
  std::uint8_t sip_cycle_ms = 0;  // ms between SIPs
  std::uint8_t host_baud = 0;     // 0..4 = 9600..115200
  std::uint8_t aux1_baud = 0;
  std::uint16_t has_gripper = 0;
  std::uint16_t front_sonar = 0;  // 1 if the front sonar array is present
  std::uint8_t rear_sonar = 0;    // 1 if the rear sonar array is present
  std::uint16_t low_battery = 0;  // 0.1 V
  std::uint16_t rev_count = 0;    // encoder counts per 180 deg turn
  std::uint16_t watchdog_ms = 0;
  std::uint8_t normal_mpacs = 0;
  std::uint16_t stall_val = 0;
  std::uint16_t stall_count = 0;
  std::uint16_t joy_vel = 0;        // mm/s
  std::uint16_t joy_rot_vel = 0;    // deg/s
  std::uint16_t rot_vel_max = 0;    // deg/s, working value, set by SETRV
  std::uint16_t trans_vel_max = 0;  // mm/s, working value, set by SETV
  std::uint16_t rot_accel = 0;      // deg/s^2, set by SETRA +
  std::uint16_t rot_decel = 0;      // deg/s^2, set by SETRA -
  std::uint16_t rot_kp = 0;
  std::uint16_t rot_kv = 0;
  std::uint16_t rot_ki = 0;
  std::uint16_t trans_accel = 0;  // mm/s^2, set by SETA +
  std::uint16_t trans_decel = 0;  // mm/s^2, set by SETA -
  std::uint16_t trans_kp = 0;
  std::uint16_t trans_kv = 0;
  std::uint16_t trans_ki = 0;
  std::uint8_t front_bumps = 0;  // bumper segments
  std::uint8_t rear_bumps = 0;
  std::uint8_t has_charger = 0;
  std::uint8_t sonar_cycle_ms = 0;
  std::uint8_t reset_baud = 0;
  std::uint8_t gyro_type = 0;
  std::int16_t drift_factor = 0;
  std::uint8_t aux2_baud = 0;
  std::uint8_t aux3_baud = 0;
  std::uint16_t ticks_mm = 0;          // encoder ticks per mm of tyre travel
  std::uint16_t shutdown_voltage = 0;  // 0.1 V
  ConfigString firmware_version{};

  // Decoding: how many of the fields above, in order, the packet carried, and the bytes after
  // the last one this codec knows (newer firmware appends more): counted, not interpreted.
  std::size_t fields = 0;
  std::size_t unparsed_trailing_bytes = 0;
};

// Number of fields in ControllerConfig's table (type .. firmware_version).
inline constexpr std::size_t kConfigFieldCount = 48;
// A CONFIG packet without type, subtype and serial number is not one.
inline constexpr std::size_t kConfigRequiredFields = 3;

enum class ConfigDecodeStatus {
  kOk,
  kNotAConfigPacket,  // type byte is not 0x20
  kTruncated,         // fewer than the three identity strings
  kStringTooLong,     // a string longer than kMaxConfigString
};

[[nodiscard]] const char* to_string(ConfigDecodeStatus status);

[[nodiscard]] ConfigDecodeStatus decode_config_packet(const Packet& packet, ControllerConfig& out);

// The controller's side: all kConfigFieldCount fields.
[[nodiscard]] EncodeStatus encode_config_packet(const ControllerConfig& config, Frame& out);

// Copies `text` (truncated to kMaxConfigString characters).
void set_config_string(ConfigString& field, const char* text);

}  // namespace fidseek::drivers::arcos
