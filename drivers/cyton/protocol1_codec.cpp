#include "drivers/cyton/protocol1_codec.hpp"

namespace fidseek::drivers::dynamixel::protocol1 {

namespace {

constexpr std::uint8_t kHeaderByte = 0xFF;

[[nodiscard]] bool push(PacketBytes& out, std::uint8_t byte) { return out.push_back(byte); }

}  // namespace

std::uint8_t checksum(std::uint8_t id, std::uint8_t length, std::uint8_t code,
                      const std::uint8_t* params, std::size_t count) {
  // CHK = ~(ID + LEN + INST/ERR + sum(P)) & 0xFF
  unsigned sum = static_cast<unsigned>(id) + length + code;
  for (std::size_t i = 0; i < count; ++i) {
    sum += params[i];
  }
  return static_cast<std::uint8_t>(~sum & 0xFFU);
}

EncodeResult encode_packet(std::uint8_t id, std::uint8_t code, const std::uint8_t* params,
                           std::size_t count, PacketBytes& out) {
  out.clear();
  if (id == kHeaderByte) {
    return EncodeResult::kInvalidId;
  }
  if (count > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  // LEN = N + 2
  const auto length = static_cast<std::uint8_t>(count + kMinLength);
  // The capacity is the largest packet, so these pushes cannot fail; checked all the same.
  bool ok = push(out, kHeaderByte) && push(out, kHeaderByte) && push(out, id) &&
            push(out, length) && push(out, code);
  for (std::size_t i = 0; i < count && ok; ++i) {
    ok = push(out, params[i]);
  }
  ok = ok && push(out, checksum(id, length, code, params, count));
  if (!ok) {
    out.clear();
    return EncodeResult::kTooLong;
  }
  return EncodeResult::kOk;
}

EncodeResult encode_ping(std::uint8_t id, PacketBytes& out) {
  return encode_packet(id, instruction::kPing, nullptr, 0, out);
}

EncodeResult encode_read(std::uint8_t id, std::uint8_t address, std::uint8_t length,
                         PacketBytes& out) {
  if (id == kBroadcastId) {
    out.clear();
    return EncodeResult::kInvalidId;  // a broadcast read would get no answer
  }
  if (length == 0) {
    out.clear();
    return EncodeResult::kInvalidArgument;
  }
  const std::uint8_t params[2] = {address, length};
  return encode_packet(id, instruction::kRead, params, 2, out);
}

EncodeResult encode_write(std::uint8_t id, std::uint8_t address, const std::uint8_t* data,
                          std::size_t count, PacketBytes& out) {
  out.clear();
  if (count == 0) {
    return EncodeResult::kInvalidArgument;
  }
  if (count + 1 > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  std::uint8_t params[kMaxParameters];
  params[0] = address;
  for (std::size_t i = 0; i < count; ++i) {
    params[i + 1] = data[i];
  }
  return encode_packet(id, instruction::kWrite, params, count + 1, out);
}

EncodeResult encode_sync_write(std::uint8_t address, std::uint8_t data_length,
                               const std::uint8_t* ids, const std::uint8_t* data, std::size_t count,
                               PacketBytes& out) {
  out.clear();
  if (data_length == 0 || count == 0) {
    return EncodeResult::kInvalidArgument;
  }
  // Parameters: address, L, then (L + 1) per servo, so LEN = (L + 1) n + 4.
  const std::size_t param_count = 2 + (data_length + 1U) * count;
  if (param_count > kMaxParameters) {
    return EncodeResult::kTooLong;
  }
  std::uint8_t params[kMaxParameters];
  std::size_t n = 0;
  params[n++] = address;
  params[n++] = data_length;
  for (std::size_t s = 0; s < count; ++s) {
    if (ids[s] >= kBroadcastId) {
      return EncodeResult::kInvalidId;
    }
    params[n++] = ids[s];
    for (std::size_t b = 0; b < data_length; ++b) {
      params[n++] = data[s * data_length + b];
    }
  }
  return encode_packet(kBroadcastId, instruction::kSyncWrite, params, n, out);
}

EncodeResult encode_bulk_read(const BulkReadItem* items, std::size_t count, PacketBytes& out) {
  out.clear();
  if (count == 0) {
    return EncodeResult::kInvalidArgument;
  }
  if (count > kMaxBulkReadItems) {
    return EncodeResult::kTooLong;
  }
  std::uint8_t params[kMaxParameters];
  std::size_t n = 0;
  params[n++] = 0x00;
  for (std::size_t s = 0; s < count; ++s) {
    if (items[s].id >= kBroadcastId) {
      return EncodeResult::kInvalidId;
    }
    if (items[s].length == 0) {
      return EncodeResult::kInvalidArgument;
    }
    params[n++] = items[s].length;
    params[n++] = items[s].id;
    params[n++] = items[s].address;
  }
  return encode_packet(kBroadcastId, instruction::kBulkRead, params, n, out);
}

EncodeResult encode_status(std::uint8_t id, std::uint8_t error, const std::uint8_t* params,
                           std::size_t count, PacketBytes& out) {
  if (id >= kBroadcastId) {
    out.clear();
    return EncodeResult::kInvalidId;
  }
  return encode_packet(id, error, params, count, out);
}

bool parse_read(const Packet& packet, ReadRequest& out) {
  if (packet.instruction() != instruction::kRead || packet.params.size() != 2 ||
      packet.params[1] == 0) {
    return false;
  }
  out.address = packet.params[0];
  out.length = packet.params[1];
  return true;
}

namespace {

// WRITE and REG_WRITE share their parameters: address, then the data.
bool parse_write_parameters(const Packet& packet, std::uint8_t instruction, WriteRequest& out) {
  if (packet.instruction() != instruction || packet.params.size() < 2) {
    return false;
  }
  out.address = packet.params[0];
  out.data = packet.params.data() + 1;
  out.count = packet.params.size() - 1;
  return true;
}

}  // namespace

bool parse_write(const Packet& packet, WriteRequest& out) {
  return parse_write_parameters(packet, instruction::kWrite, out);
}

bool parse_reg_write(const Packet& packet, WriteRequest& out) {
  return parse_write_parameters(packet, instruction::kRegWrite, out);
}

bool parse_sync_write(const Packet& packet, SyncWriteRequest& out) {
  if (packet.instruction() != instruction::kSyncWrite || packet.params.size() < 2) {
    return false;
  }
  const std::size_t data_length = packet.params[1];
  const std::size_t body = packet.params.size() - 2;
  if (data_length == 0 || body == 0 || body % (data_length + 1) != 0) {
    return false;
  }
  out.address = packet.params[0];
  out.data_length = static_cast<std::uint8_t>(data_length);
  out.count = body / (data_length + 1);
  out.entries = packet.params.data() + 2;
  return true;
}

bool parse_bulk_read(const Packet& packet, BulkReadRequest& out) {
  out.items.clear();
  if (packet.instruction() != instruction::kBulkRead || packet.params.size() < 4 ||
      packet.params[0] != 0x00 || (packet.params.size() - 1) % 3 != 0) {
    return false;
  }
  for (std::size_t i = 1; i + 2 < packet.params.size(); i += 3) {
    const BulkReadItem item{packet.params[i + 1], packet.params[i + 2], packet.params[i]};
    if (item.length == 0 || !out.items.push_back(item)) {
      out.items.clear();
      return false;
    }
  }
  return true;
}

}  // namespace fidseek::drivers::dynamixel::protocol1
