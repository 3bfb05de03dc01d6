// Fuzz target: the Dynamixel protocol 1.0 decoder (drivers/cyton/protocol1_decoder.hpp), bytes
// pushed one at a time and polled until kNeedMore, as the client does. Invariants:
//   bytes pushed == discarded + bad lengths + bad checksums (one byte dropped each)
//                   + sum over packets of (4 + LEN) + buffered()
//   a packet's LEN = params + 2 <= 255, and encode_packet(id, code, params) followed by a fresh
//   decode gives back the same id, code and parameters.
#include <cstddef>
#include <cstdint>

#include "drivers/cyton/protocol1_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace p1 = fidseek::drivers::dynamixel::protocol1;

namespace {

bool same(const p1::Packet& a, const p1::Packet& b) {
  if (a.id != b.id || a.code != b.code || a.params.size() != b.params.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    if (a.params[i] != b.params[i]) {
      return false;
    }
  }
  return true;
}

void check_round_trip(const p1::Packet& packet) {
  p1::PacketBytes bytes;
  FUZZ_REQUIRE(p1::encode_packet(packet.id, packet.code, packet.params.data(), packet.params.size(),
                                 bytes) == p1::EncodeResult::kOk,
               "a decoded packet does not encode");
  p1::Decoder again;
  int packets = 0;
  for (const std::uint8_t b : bytes) {
    FUZZ_REQUIRE(again.push(b), "push refused");
    for (p1::Decoder::Event e = again.poll(); e != p1::Decoder::Event::kNeedMore;
         e = again.poll()) {
      FUZZ_REQUIRE(e == p1::Decoder::Event::kPacket, "the re-encoded packet is refused");
      FUZZ_REQUIRE(same(again.packet(), packet), "the re-encoded packet decodes differently");
      ++packets;
    }
  }
  FUZZ_REQUIRE(packets == 1 && again.buffered() == 0, "not exactly one packet back");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  p1::Decoder decoder;
  std::size_t in_packets = 0;
  for (std::size_t i = 0; i < size; ++i) {
    FUZZ_REQUIRE(decoder.push(data[i]), "push refused although every byte was polled");
    for (p1::Decoder::Event e = decoder.poll(); e != p1::Decoder::Event::kNeedMore;
         e = decoder.poll()) {
      if (e == p1::Decoder::Event::kPacket) {
        const p1::Packet& packet = decoder.packet();
        FUZZ_REQUIRE(packet.id != 0xFF, "an id of FF is a header byte");
        FUZZ_REQUIRE(packet.params.size() + p1::kMinLength <= p1::kMaxLength, "LEN");
        in_packets += p1::kHeaderSize + packet.params.size() + p1::kMinLength;
        check_round_trip(packet);
      }
    }
    const p1::Decoder::Statistics& s = decoder.statistics();
    FUZZ_REQUIRE(i + 1 == s.discarded_bytes + s.bad_lengths + s.bad_checksums + in_packets +
                              decoder.buffered(),
                 "byte accounting");
  }
  return 0;
}
