#pragma once
// The sensor line over a Unix-domain socket (SOCK_SEQPACKET, one record per packet): the record
// the simulator's sensor endpoint sends and the firmware's SocketEdgeSource receives. Header-only
// so the emulator shares the format without linking the driver. Pure: bytes <-> record, no I/O.
//
// Record, 16 bytes, all multi-byte fields little-endian:
//
//   offset size field
//   0      1    magic        0x53 ('S'): a client pointed at the wrong socket fails loudly
//   1      1    version      1
//   2      1    type         1 = edge fired (rising), 2 = edge cleared (falling),
//                            3 = line state (sent once, right after the server accepts)
//   3      1    level        line active (1) or not (0) after this record; for an edge it must
//                            agree with the type (fired -> 1, cleared -> 0)
//   4      4    sequence     u32: edge -> its number (1, 2, ... per server); state -> the number
//                            of the last edge sent before it (0 if none), so a client that
//                            reconnects sees a gap when edges happened while it was away
//   8      8    timestamp    u64 nanoseconds on CLOCK_MONOTONIC of the host: edge -> when the
//                            beam changed; state -> when the level was sampled
//
// A server that restarts begins again at sequence 0 in its state record; the client resets its
// count on every state record.

#include <array>
#include <cstddef>
#include <cstdint>

namespace fidseek::drivers::wire {

inline constexpr std::size_t kRecordSize = 16;
inline constexpr std::uint8_t kMagic = 0x53;
inline constexpr std::uint8_t kVersion = 1;

enum class RecordType : std::uint8_t {
  kFired = 1,
  kCleared = 2,
  kLineState = 3,
};

struct Record {
  RecordType type = RecordType::kLineState;
  bool active = false;
  std::uint32_t sequence = 0;
  std::uint64_t timestamp_ns = 0;
};

enum class DecodeError : std::uint8_t {
  kNone,
  kWrongSize,
  kBadMagic,
  kBadVersion,
  kUnknownType,
  kBadLevel,
  kLevelDisagreesWithType,
};

[[nodiscard]] constexpr const char* describe(DecodeError error) {
  switch (error) {
    case DecodeError::kNone:
      return "ok";
    case DecodeError::kWrongSize:
      return "record is not 16 bytes";
    case DecodeError::kBadMagic:
      return "bad magic byte (not a fidseek sensor socket?)";
    case DecodeError::kBadVersion:
      return "unsupported record version";
    case DecodeError::kUnknownType:
      return "unknown record type";
    case DecodeError::kBadLevel:
      return "level byte is neither 0 nor 1";
    case DecodeError::kLevelDisagreesWithType:
      return "edge level disagrees with its type";
  }
  return "unknown decode error";
}

using RecordBytes = std::array<std::uint8_t, kRecordSize>;

[[nodiscard]] constexpr RecordBytes encode(const Record& record) {
  RecordBytes bytes{};
  bytes[0] = kMagic;
  bytes[1] = kVersion;
  bytes[2] = static_cast<std::uint8_t>(record.type);
  bytes[3] = record.active ? 1U : 0U;
  for (std::size_t i = 0; i < 4; ++i) {
    bytes[4 + i] = static_cast<std::uint8_t>((record.sequence >> (8U * i)) & 0xFFU);
  }
  for (std::size_t i = 0; i < 8; ++i) {
    bytes[8 + i] = static_cast<std::uint8_t>((record.timestamp_ns >> (8U * i)) & 0xFFU);
  }
  return bytes;
}

// Decodes `size` bytes; on kNone fills *out, otherwise leaves it untouched.
[[nodiscard]] constexpr DecodeError decode(const std::uint8_t* bytes, std::size_t size,
                                           Record* out) {
  if (size != kRecordSize) {
    return DecodeError::kWrongSize;
  }
  if (bytes[0] != kMagic) {
    return DecodeError::kBadMagic;
  }
  if (bytes[1] != kVersion) {
    return DecodeError::kBadVersion;
  }
  const std::uint8_t type = bytes[2];
  if (type != static_cast<std::uint8_t>(RecordType::kFired) &&
      type != static_cast<std::uint8_t>(RecordType::kCleared) &&
      type != static_cast<std::uint8_t>(RecordType::kLineState)) {
    return DecodeError::kUnknownType;
  }
  if (bytes[3] > 1) {
    return DecodeError::kBadLevel;
  }
  const bool active = bytes[3] == 1;
  if ((type == static_cast<std::uint8_t>(RecordType::kFired) && !active) ||
      (type == static_cast<std::uint8_t>(RecordType::kCleared) && active)) {
    return DecodeError::kLevelDisagreesWithType;
  }
  std::uint32_t sequence = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    sequence |= static_cast<std::uint32_t>(bytes[4 + i]) << (8U * i);
  }
  std::uint64_t timestamp_ns = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    timestamp_ns |= static_cast<std::uint64_t>(bytes[8 + i]) << (8U * i);
  }
  out->type = static_cast<RecordType>(type);
  out->active = active;
  out->sequence = sequence;
  out->timestamp_ns = timestamp_ns;
  return DecodeError::kNone;
}

}  // namespace fidseek::drivers::wire
