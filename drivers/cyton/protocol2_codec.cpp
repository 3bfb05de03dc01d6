#include "drivers/cyton/protocol2_codec.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

namespace {

constexpr std::uint16_t kPolynomial = 0x8005;

}  // namespace

const char* status_error_name(std::uint8_t error) {
  switch (error & 0x7FU) {
    case 0:
      return "none";
    case status_error::kResultFail:
      return "result fail";
    case status_error::kInstruction:
      return "instruction";
    case status_error::kCrc:
      return "crc";
    case status_error::kDataRange:
      return "data range";
    case status_error::kDataLength:
      return "data length";
    case status_error::kDataLimit:
      return "data limit";
    case status_error::kAccess:
      return "access";
    default:
      return "unknown";
  }
}

std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  // MSB first, no reflection: each byte enters the top of the register.
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<unsigned>(data[i]) << 8U));
    for (int bit = 0; bit < 8; ++bit) {
      const bool top = (crc & 0x8000U) != 0;
      crc = static_cast<std::uint16_t>(crc << 1U);
      if (top) {
        crc = static_cast<std::uint16_t>(crc ^ kPolynomial);
      }
    }
  }
  return crc;
}

EncodeResult encode_packet(std::uint8_t id, std::uint8_t instruction, const std::uint8_t* params,
                           std::size_t count, PacketBytes& out) {
  out.clear();
  if (id > kBroadcastId) {
    return EncodeResult::kInvalidId;
  }
  if (instruction == 0xFF) {
    return EncodeResult::kInvalidArgument;  // would make the stuffing region ambiguous
  }
  if (count > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  bool ok = out.push_back(0xFF) && out.push_back(0xFF) && out.push_back(0xFD) &&
            out.push_back(0x00) && out.push_back(id) && out.push_back(0) && out.push_back(0);
  // Stuffing covers INST..last parameter; INST is never FF, so no pattern can include it and
  // stuffing the parameters alone gives the same bytes.
  ok = ok && out.push_back(instruction);
  ok = ok && stuff(params, count, out);
  if (!ok || out.size() + 2 > kMaxPacketSize) {
    out.clear();
    return EncodeResult::kTooLong;
  }
  // LEN = stuffed INST + parameters + 2 CRC bytes.
  const std::size_t length = out.size() - kHeaderSize + 2;
  out[5] = static_cast<std::uint8_t>(length & 0xFFU);
  out[6] = static_cast<std::uint8_t>(length >> 8U);
  const std::uint16_t crc = crc16(out.data(), out.size());
  ok = out.push_back(static_cast<std::uint8_t>(crc & 0xFFU)) &&
       out.push_back(static_cast<std::uint8_t>(crc >> 8U));
  if (!ok) {
    out.clear();
    return EncodeResult::kTooLong;
  }
  return EncodeResult::kOk;
}

EncodeResult encode_ping(std::uint8_t id, PacketBytes& out) {
  return encode_packet(id, instruction::kPing, nullptr, 0, out);
}

EncodeResult encode_read(std::uint8_t id, std::uint16_t address, std::uint16_t length,
                         PacketBytes& out) {
  if (id == kBroadcastId) {
    out.clear();
    return EncodeResult::kInvalidId;
  }
  if (length == 0) {
    out.clear();
    return EncodeResult::kInvalidArgument;
  }
  const std::uint8_t params[4] = {
      static_cast<std::uint8_t>(address & 0xFFU), static_cast<std::uint8_t>(address >> 8U),
      static_cast<std::uint8_t>(length & 0xFFU), static_cast<std::uint8_t>(length >> 8U)};
  return encode_packet(id, instruction::kRead, params, 4, out);
}

EncodeResult encode_write(std::uint8_t id, std::uint16_t address, const std::uint8_t* data,
                          std::size_t count, PacketBytes& out) {
  out.clear();
  if (count == 0) {
    return EncodeResult::kInvalidArgument;
  }
  if (count + 2 > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  std::uint8_t params[kMaxParameters];
  params[0] = static_cast<std::uint8_t>(address & 0xFFU);
  params[1] = static_cast<std::uint8_t>(address >> 8U);
  for (std::size_t i = 0; i < count; ++i) {
    params[i + 2] = data[i];
  }
  return encode_packet(id, instruction::kWrite, params, count + 2, out);
}

namespace {

// SYNC_WRITE (data: count x length bytes) and SYNC_READ (data null): address u16, length u16,
// then per servo its id and, for a write, its bytes.
EncodeResult encode_sync(std::uint8_t instruction, std::uint16_t address, std::uint16_t length,
                         const std::uint8_t* ids, const std::uint8_t* data, std::size_t count,
                         PacketBytes& out) {
  out.clear();
  if (length == 0 || count == 0) {
    return EncodeResult::kInvalidArgument;
  }
  Parameters params;
  bool ok = params.push_back(static_cast<std::uint8_t>(address & 0xFFU)) &&
            params.push_back(static_cast<std::uint8_t>(address >> 8U)) &&
            params.push_back(static_cast<std::uint8_t>(length & 0xFFU)) &&
            params.push_back(static_cast<std::uint8_t>(length >> 8U));
  for (std::size_t i = 0; ok && i < count; ++i) {
    ok = ids[i] <= kMaxServoId && params.push_back(ids[i]);
    for (std::size_t k = 0; ok && data != nullptr && k < length; ++k) {
      ok = params.push_back(data[i * length + k]);
    }
  }
  if (!ok) {
    return EncodeResult::kTooLong;
  }
  return encode_packet(kBroadcastId, instruction, params.data(), params.size(), out);
}

}  // namespace

EncodeResult encode_sync_write(std::uint16_t address, std::uint16_t length, const std::uint8_t* ids,
                               const std::uint8_t* data, std::size_t count, PacketBytes& out) {
  if (data == nullptr) {
    out.clear();
    return EncodeResult::kInvalidArgument;
  }
  return encode_sync(instruction::kSyncWrite, address, length, ids, data, count, out);
}

EncodeResult encode_sync_read(std::uint16_t address, std::uint16_t length, const std::uint8_t* ids,
                              std::size_t count, PacketBytes& out) {
  return encode_sync(instruction::kSyncRead, address, length, ids, nullptr, count, out);
}

EncodeResult encode_status(std::uint8_t id, std::uint8_t error, const std::uint8_t* params,
                           std::size_t count, PacketBytes& out) {
  out.clear();
  if (id >= kBroadcastId) {
    return EncodeResult::kInvalidId;
  }
  if (count + 1 > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  std::uint8_t body[kMaxParameters];
  body[0] = error;
  for (std::size_t i = 0; i < count; ++i) {
    body[i + 1] = params[i];
  }
  return encode_packet(id, instruction::kStatus, body, count + 1, out);
}

bool parse_status(const Packet& packet, StatusView& out) {
  if (packet.instruction != instruction::kStatus || packet.params.empty()) {
    return false;
  }
  out.id = packet.id;
  out.error = packet.params[0];
  out.data = packet.params.data() + 1;
  out.count = packet.params.size() - 1;
  return true;
}

}  // namespace fidseek::drivers::dynamixel::protocol2
