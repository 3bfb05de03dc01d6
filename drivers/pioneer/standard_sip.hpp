#pragma once
// The standard server information packet (SIP, types 0x30..0x34) in device units, decoded and
// encoded field by field per reference/pioneer-arcos.md "Standard SIP" (offsets from the type
// byte). Optional trailing fields of newer ARCOS are read only when their bytes are present.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/pioneer/arcos_frame.hpp"

namespace fidseek::drivers::arcos {

struct SonarReading {
  std::uint8_t number = 0;
  std::uint16_t range_mm = 0;
};

// ARCOS supports up to 32 sonar transducers; a SIP carries at most one reading per transducer.
inline constexpr std::size_t kMaxSonarReadings = 32;

// SIP FLAGS and STALL/BUMP bits.
inline constexpr std::uint16_t kFlagMotorsOn = 1u << 0;
inline constexpr std::uint16_t kFlagEStopMask = (1u << 5) | (1u << 6);
// FLAGS bits 1-4: sonar arrays 1-4 on (AMRISim's P3-DX with motors on reports 0x1F).
inline constexpr std::uint16_t kFlagSonarArraysMask = 0x1Eu;
inline constexpr std::uint16_t kStallLeft = 1u << 0;
inline constexpr std::uint16_t kStallRight = 1u << 8;

struct StandardSip {
  std::uint8_t type = 0;                                // off 0
  std::uint16_t xpos = 0;                               // off 1, low 15 bits significant
  std::uint16_t ypos = 0;                               // off 3
  std::int16_t thpos = 0;                               // off 5, angle units
  std::int16_t left_vel = 0;                            // off 7, mm/s units
  std::int16_t right_vel = 0;                           // off 9
  std::uint8_t battery = 0;                             // off 11, 0.1 V
  std::uint16_t stall_bump = 0;                         // off 12
  std::int16_t control = 0;                             // off 14, heading setpoint
  std::uint16_t flags = 0;                              // off 16
  std::uint8_t compass = 0;                             // off 18, 2 deg units
  FixedVector<SonarReading, kMaxSonarReadings> sonars;  // off 19: count, then {number, range}
  std::uint8_t grip = 0;
  std::uint8_t anport = 0;
  std::uint8_t analog = 0;
  std::uint8_t digin = 0;
  std::uint8_t digout = 0;
  // Optional, in this order.
  bool has_battery_x10 = false;
  std::uint16_t battery_x10 = 0;  // 0.1 V
  bool has_charge_state = false;
  std::uint8_t charge_state = 0;
  bool has_rot_vel = false;
  std::int16_t rot_vel = 0;  // raw, passed through uninterpreted (unit not pinned by the reference)
  bool has_fault_flags = false;
  std::uint16_t fault_flags = 0;
  // Bytes after the fields above (newer firmware adds more): counted, not interpreted.
  std::size_t unparsed_trailing_bytes = 0;
};

enum class SipDecodeStatus {
  kOk,
  kNotAStandardSip,  // type outside 0x30..0x34
  kTruncated,        // the body ends inside the fixed fields or the sonar list
  kTooManySonars,    // sonar count above kMaxSonarReadings
};

[[nodiscard]] const char* to_string(SipDecodeStatus status);

[[nodiscard]] SipDecodeStatus decode_standard_sip(const Packet& packet, StandardSip& out);

// Encodes all fixed fields and the optional fields up to the last one present (an absent field
// before a present one is sent as 0, since the format is positional).
[[nodiscard]] EncodeStatus encode_standard_sip(const StandardSip& sip, Frame& out);

}  // namespace fidseek::drivers::arcos
