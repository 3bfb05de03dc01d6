// Out of line so the optimiser does not see through std::vector at every call site (GCC 12
// reports false -Wnull-dereference there).
#include "tests/drivers/pioneer/codec_test_support.hpp"

namespace fidseek::test {

// The documented checksum, computed another way: sum all big-endian pairs, keep 16 bits, XOR an
// odd last byte into the low byte.
std::uint16_t reference_checksum(const Bytes& body) {
  std::uint32_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < body.size(); i += 2) {
    sum += body[i] * 256u + body[i + 1];
  }
  sum &= 0xFFFFu;
  if (i < body.size()) {
    sum ^= body[i];
  }
  return static_cast<std::uint16_t>(sum);
}

// FA FB N body CK_hi CK_lo with the reference checksum.
Bytes reference_frame(const Bytes& body) {
  const std::uint16_t c = reference_checksum(body);
  Bytes out(body.size() + 5);
  out[0] = 0xFA;
  out[1] = 0xFB;
  out[2] = static_cast<std::uint8_t>(body.size() + 2);
  for (std::size_t i = 0; i < body.size(); ++i) {
    out[3 + i] = body[i];
  }
  out[3 + body.size()] = static_cast<std::uint8_t>(c >> 8);
  out[4 + body.size()] = static_cast<std::uint8_t>(c & 0xFF);
  return out;
}

Bytes to_bytes(const drivers::arcos::Frame& frame) {
  return Bytes(frame.bytes.begin(), frame.bytes.begin() + static_cast<long>(frame.size));
}

Bytes body_of(const drivers::arcos::Packet& packet) {
  return Bytes(packet.body.begin(), packet.body.begin() + static_cast<long>(packet.size));
}

drivers::arcos::Packet packet_of(const Bytes& body) {
  drivers::arcos::Packet p;
  for (std::size_t i = 0; i < body.size(); ++i) {
    p.body[i] = body[i];
  }
  p.size = body.size();
  return p;
}

// Feeds `stream` in one call at time `now` and returns the bodies of the packets that came out.
std::vector<Bytes> decode_all(drivers::arcos::PacketDecoder& decoder, const Bytes& stream,
                              double now) {
  std::vector<Bytes> out;
  decoder.feed(stream.data(), stream.size(), now,
               [&](const drivers::arcos::Packet& p) { out.push_back(body_of(p)); });
  return out;
}

}  // namespace fidseek::test
