// Fuzz target: the Dynamixel protocol 2.0 decoder with its byte stuffing
// (drivers/cyton/protocol2_decoder.hpp), bytes pushed one at a time and polled until kNeedMore.
// Invariants:
//   bytes pushed == discarded + bad lengths + bad CRCs (one byte dropped each) + bad-stuffing
//                   frames' bytes + sum over packets of (7 + stuffed INST..params + 2) + buffered()
//   a packet re-framed by hand (header, LEN, stuff(INST + params), CRC) decodes to itself, and
//   for INST != FF that frame is byte for byte what encode_packet() makes.
#include <cstddef>
#include <cstdint>

#include "drivers/cyton/protocol2_codec.hpp"
#include "drivers/cyton/protocol2_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace p2 = fidseek::drivers::dynamixel::protocol2;

namespace {

bool same(const p2::Packet& a, const p2::Packet& b) {
  if (a.id != b.id || a.instruction != b.instruction || a.params.size() != b.params.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    if (a.params[i] != b.params[i]) {
      return false;
    }
  }
  return true;
}

// FF FF FD 00 ID LEN_L LEN_H stuff(INST params) CRC_L CRC_H (reference/cyton-dynamixel.md).
p2::PacketBytes frame_by_hand(const p2::Packet& packet) {
  fidseek::FixedVector<std::uint8_t, p2::kMaxParameters + 1> region;
  FUZZ_REQUIRE(region.push_back(packet.instruction), "region capacity");
  for (const std::uint8_t b : packet.params) {
    FUZZ_REQUIRE(region.push_back(b), "region capacity");
  }
  p2::PacketBytes frame;
  for (const std::uint8_t b : {0xFF, 0xFF, 0xFD, 0x00}) {
    FUZZ_REQUIRE(frame.push_back(b), "frame capacity");
  }
  FUZZ_REQUIRE(frame.push_back(packet.id) && frame.push_back(0) && frame.push_back(0),
               "frame capacity");
  FUZZ_REQUIRE(p2::stuff(region.data(), region.size(), frame), "a decoded packet does not fit");
  const std::size_t length = frame.size() - p2::kHeaderSize + 2;
  frame[5] = static_cast<std::uint8_t>(length & 0xFFU);
  frame[6] = static_cast<std::uint8_t>(length >> 8U);
  const std::uint16_t crc = p2::crc16(frame.data(), frame.size());
  FUZZ_REQUIRE(frame.push_back(static_cast<std::uint8_t>(crc & 0xFFU)) &&
                   frame.push_back(static_cast<std::uint8_t>(crc >> 8U)),
               "frame capacity");
  return frame;
}

std::size_t check_round_trip(const p2::Packet& packet) {
  const p2::PacketBytes frame = frame_by_hand(packet);
  if (packet.instruction != 0xFF) {
    p2::PacketBytes encoded;
    FUZZ_REQUIRE(p2::encode_packet(packet.id, packet.instruction, packet.params.data(),
                                   packet.params.size(), encoded) == p2::EncodeResult::kOk,
                 "a decoded packet does not encode");
    FUZZ_REQUIRE(encoded.size() == frame.size(), "encoder and hand framing differ in length");
    for (std::size_t i = 0; i < frame.size(); ++i) {
      FUZZ_REQUIRE(encoded[i] == frame[i], "encoder and hand framing differ");
    }
  }
  p2::Decoder again;
  int packets = 0;
  for (const std::uint8_t b : frame) {
    FUZZ_REQUIRE(again.push(b), "push refused");
    for (p2::Decoder::Event e = again.poll(); e != p2::Decoder::Event::kNeedMore;
         e = again.poll()) {
      FUZZ_REQUIRE(e == p2::Decoder::Event::kPacket, "the re-framed packet is refused");
      FUZZ_REQUIRE(same(again.packet(), packet), "the re-framed packet decodes differently");
      ++packets;
    }
  }
  FUZZ_REQUIRE(packets == 1 && again.buffered() == 0, "not exactly one packet back");
  return frame.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  p2::Decoder decoder;
  std::size_t in_packets = 0;
  for (std::size_t i = 0; i < size; ++i) {
    FUZZ_REQUIRE(decoder.push(data[i]), "push refused although every byte was polled");
    for (p2::Decoder::Event e = decoder.poll(); e != p2::Decoder::Event::kNeedMore;
         e = decoder.poll()) {
      if (e == p2::Decoder::Event::kPacket) {
        FUZZ_REQUIRE(decoder.packet().id != 0xFF, "an id of FF is refused as a bad length");
        in_packets += check_round_trip(decoder.packet());
      }
    }
    const p2::Decoder::Statistics& s = decoder.statistics();
    FUZZ_REQUIRE(i + 1 == s.discarded_bytes + s.bad_lengths + s.bad_crcs + s.bad_stuffing_bytes +
                              in_packets + decoder.buffered(),
                 "byte accounting");
  }
  return 0;
}
