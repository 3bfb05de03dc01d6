#pragma once
// Dynamixel protocol 1.0 packets (reference/cyton-dynamixel.md, "Protocol 1.0"):
//
//   request:  FF FF ID LEN INST P1..PN CHK     LEN = N + 2
//   status:   FF FF ID LEN ERR  P1..PN CHK
//   CHK = ~(ID + LEN + INST/ERR + sum(P)) & 0xFF
//
// Encoders write into a fixed-capacity PacketBytes and return a result the caller must check;
// parsers turn a decoded Packet into typed requests. No I/O, no heap.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/dynamixel_instruction.hpp"

namespace fidseek::drivers::dynamixel::protocol1 {

inline constexpr std::size_t kHeaderSize = 4;   // FF FF ID LEN
inline constexpr std::size_t kMaxLength = 255;  // the LEN byte
inline constexpr std::size_t kMinLength = 2;    // INST/ERR + CHK
inline constexpr std::size_t kMaxParameters = kMaxLength - kMinLength;
inline constexpr std::size_t kMaxPacketSize = kHeaderSize + kMaxLength;
// BULK_READ: 1 leading 0x00 then 3 bytes per servo.
inline constexpr std::size_t kMaxBulkReadItems = (kMaxParameters - 1) / 3;

using PacketBytes = FixedVector<std::uint8_t, kMaxPacketSize>;
using Parameters = FixedVector<std::uint8_t, kMaxParameters>;

enum class EncodeResult {
  kOk,
  kTooLong,         // the parameters do not fit in LEN (255)
  kInvalidId,       // 0xFF, or broadcast where a reply is expected, or a servo id where 0xFE is due
  kInvalidArgument  // e.g. a zero data length
};

// One decoded packet. `code` is the instruction of a request or the error byte of a status.
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t code = 0;
  Parameters params;

  [[nodiscard]] std::uint8_t instruction() const { return code; }
  [[nodiscard]] std::uint8_t error() const { return code; }
};

[[nodiscard]] std::uint8_t checksum(std::uint8_t id, std::uint8_t length, std::uint8_t code,
                                    const std::uint8_t* params, std::size_t count);

// Any packet: FF FF id LEN code params CHK. `out` is cleared first.
[[nodiscard]] EncodeResult encode_packet(std::uint8_t id, std::uint8_t code,
                                         const std::uint8_t* params, std::size_t count,
                                         PacketBytes& out);

[[nodiscard]] EncodeResult encode_ping(std::uint8_t id, PacketBytes& out);
[[nodiscard]] EncodeResult encode_read(std::uint8_t id, std::uint8_t address, std::uint8_t length,
                                       PacketBytes& out);
[[nodiscard]] EncodeResult encode_write(std::uint8_t id, std::uint8_t address,
                                        const std::uint8_t* data, std::size_t count,
                                        PacketBytes& out);
// SYNC_WRITE to id 0xFE: address, L, then [id, L data bytes] per servo; LEN = (L + 1) n + 4.
// `data` holds count * data_length bytes, servo after servo, in the order of `ids`.
[[nodiscard]] EncodeResult encode_sync_write(std::uint8_t address, std::uint8_t data_length,
                                             const std::uint8_t* ids, const std::uint8_t* data,
                                             std::size_t count, PacketBytes& out);

struct BulkReadItem {
  std::uint8_t id = 0;
  std::uint8_t address = 0;
  std::uint8_t length = 0;
};
// BULK_READ to id 0xFE: 0x00, then [length, id, address] per servo; LEN = 3 n + 3.
[[nodiscard]] EncodeResult encode_bulk_read(const BulkReadItem* items, std::size_t count,
                                            PacketBytes& out);

[[nodiscard]] EncodeResult encode_status(std::uint8_t id, std::uint8_t error,
                                         const std::uint8_t* params, std::size_t count,
                                         PacketBytes& out);

// Typed requests parsed from a decoded packet; each parser returns false when the parameters do
// not have the instruction's shape (the servo answers such packets with an instruction error).
struct ReadRequest {
  std::uint8_t address = 0;
  std::uint8_t length = 0;
};
[[nodiscard]] bool parse_read(const Packet& packet, ReadRequest& out);

struct WriteRequest {
  std::uint8_t address = 0;
  const std::uint8_t* data = nullptr;  // points into the packet's parameters
  std::size_t count = 0;
};
[[nodiscard]] bool parse_write(const Packet& packet, WriteRequest& out);
// REG_WRITE (0x04): WRITE's parameters, applied at ACTION.
[[nodiscard]] bool parse_reg_write(const Packet& packet, WriteRequest& out);

struct SyncWriteRequest {
  std::uint8_t address = 0;
  std::uint8_t data_length = 0;
  std::size_t count = 0;                  // servos addressed
  const std::uint8_t* entries = nullptr;  // count x [id, data_length bytes], in the packet

  [[nodiscard]] std::uint8_t id(std::size_t i) const { return entries[i * (data_length + 1U)]; }
  [[nodiscard]] const std::uint8_t* data(std::size_t i) const {
    return entries + i * (data_length + 1U) + 1U;
  }
};
[[nodiscard]] bool parse_sync_write(const Packet& packet, SyncWriteRequest& out);

struct BulkReadRequest {
  FixedVector<BulkReadItem, kMaxBulkReadItems> items;
};
[[nodiscard]] bool parse_bulk_read(const Packet& packet, BulkReadRequest& out);

}  // namespace fidseek::drivers::dynamixel::protocol1
