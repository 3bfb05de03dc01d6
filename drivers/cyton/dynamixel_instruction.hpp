#pragma once
// Instruction codes and ids shared by Dynamixel protocol 1.0 and 2.0
// (reference/cyton-dynamixel.md, "Protocol 1.0": instruction table; ROBOTIS e-manual).

#include <cstdint>

namespace fidseek::drivers::dynamixel {

inline constexpr std::uint8_t kBroadcastId = 0xFE;
// Ids 0..253 address one servo; 0xFE is broadcast and 0xFF can never be an id (it is the header).
inline constexpr std::uint8_t kMaxServoId = 0xFD;

namespace instruction {
inline constexpr std::uint8_t kPing = 0x01;
inline constexpr std::uint8_t kRead = 0x02;
inline constexpr std::uint8_t kWrite = 0x03;
inline constexpr std::uint8_t kRegWrite = 0x04;
inline constexpr std::uint8_t kAction = 0x05;
inline constexpr std::uint8_t kFactoryReset = 0x06;
inline constexpr std::uint8_t kReboot = 0x08;
// Protocol 2.0 only: the instruction byte of every status packet.
inline constexpr std::uint8_t kStatus = 0x55;
inline constexpr std::uint8_t kSyncRead = 0x82;  // protocol 2.0 only
inline constexpr std::uint8_t kSyncWrite = 0x83;
inline constexpr std::uint8_t kBulkRead = 0x92;
}  // namespace instruction

}  // namespace fidseek::drivers::dynamixel
