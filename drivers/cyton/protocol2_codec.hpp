#pragma once
// Dynamixel protocol 2.0 packets (reference/cyton-dynamixel.md, "Protocol 2.0"):
//
//   FF FF FD 00 ID LEN_L LEN_H INST P.. CRC_L CRC_H     LEN = (stuffed) N + 3
//   status: INST = 0x55, then ERR, then parameters
//
// CRC-16, polynomial 0x8005, init 0, MSB first, no reflection, no final XOR, over every byte from
// the first FF to just before the CRC. Byte stuffing: inside INST..last parameter every FF FF FD
// gets an extra FD; LEN and CRC are computed over the stuffed bytes. No I/O, no heap.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/dynamixel_instruction.hpp"
#include "drivers/cyton/protocol2_stuffing.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

inline constexpr std::size_t kHeaderSize = 7;  // FF FF FD 00 ID LEN_L LEN_H
// Capacities chosen for an arm bus (the protocol allows up to 64 KiB): unstuffed parameters, and
// the largest frame, which leaves room for the worst-case stuffing of that many parameters.
inline constexpr std::size_t kMaxParameters = 256;
inline constexpr std::size_t kMaxPacketSize = 512;
inline constexpr std::size_t kMaxLength = kMaxPacketSize - kHeaderSize;

using PacketBytes = FixedVector<std::uint8_t, kMaxPacketSize>;
using Parameters = FixedVector<std::uint8_t, kMaxParameters>;

enum class EncodeResult { kOk, kTooLong, kInvalidId, kInvalidArgument };

// Error byte of a protocol 2.0 status: bit 7 is the hardware alert flag, bits 0..6 a number.
namespace status_error {
inline constexpr std::uint8_t kAlertBit = 0x80;
inline constexpr std::uint8_t kResultFail = 1;
inline constexpr std::uint8_t kInstruction = 2;
inline constexpr std::uint8_t kCrc = 3;
inline constexpr std::uint8_t kDataRange = 4;
inline constexpr std::uint8_t kDataLength = 5;
inline constexpr std::uint8_t kDataLimit = 6;
inline constexpr std::uint8_t kAccess = 7;
}  // namespace status_error
// "none", "result fail", "instruction", "crc", "data range", "data length", "data limit",
// "access" or "unknown" for the number in bits 0..6.
[[nodiscard]] const char* status_error_name(std::uint8_t error);

struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  Parameters params;  // unstuffed; for a status the first byte is ERR
};

// CRC-16 (0x8005) continued from `crc` over n bytes; start with 0.
[[nodiscard]] std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0);

// Any packet; `params` are unstuffed, the encoder stuffs them. `out` is cleared first.
[[nodiscard]] EncodeResult encode_packet(std::uint8_t id, std::uint8_t instruction,
                                         const std::uint8_t* params, std::size_t count,
                                         PacketBytes& out);
[[nodiscard]] EncodeResult encode_ping(std::uint8_t id, PacketBytes& out);
// READ: address (2 bytes LE), length (2 bytes LE).
[[nodiscard]] EncodeResult encode_read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                                       PacketBytes& out);
// WRITE: address (2 bytes LE), data.
[[nodiscard]] EncodeResult encode_write(std::uint8_t id, std::uint16_t address,
                                        const std::uint8_t* data, std::size_t count,
                                        PacketBytes& out);
// SYNC_WRITE (broadcast): address u16, length u16, then [id, `length` bytes] per servo; `data`
// holds the servos' bytes back to back (count x length).
[[nodiscard]] EncodeResult encode_sync_write(std::uint16_t address, std::uint16_t length,
                                             const std::uint8_t* ids, const std::uint8_t* data,
                                             std::size_t count, PacketBytes& out);
// SYNC_READ (broadcast): address u16, length u16, then the ids; the servos answer in list order.
[[nodiscard]] EncodeResult encode_sync_read(std::uint16_t address, std::uint16_t length,
                                            const std::uint8_t* ids, std::size_t count,
                                            PacketBytes& out);
// STATUS: INST 0x55, ERR, parameters.
[[nodiscard]] EncodeResult encode_status(std::uint8_t id, std::uint8_t error,
                                         const std::uint8_t* params, std::size_t count,
                                         PacketBytes& out);

// Status view of a decoded packet: false unless it is a status (INST 0x55 with an ERR byte).
struct StatusView {
  std::uint8_t id = 0;
  std::uint8_t error = 0;
  const std::uint8_t* data = nullptr;  // parameters after ERR, in the packet
  std::size_t count = 0;
};
[[nodiscard]] bool parse_status(const Packet& packet, StatusView& out);

}  // namespace fidseek::drivers::dynamixel::protocol2
