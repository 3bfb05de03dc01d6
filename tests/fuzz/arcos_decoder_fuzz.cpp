// Fuzz target: the ARCOS packet decoder (drivers/pioneer/arcos_decoder.hpp). The first byte sets
// how the rest arrives: chunks of 1 + (b & 15) bytes, 10 ms apart, and every (b >> 4) + 2'th chunk
// after a 150 ms silence (past the 100 ms stall bound). Invariants, after every chunk:
//   bytes_in == bytes_in_packets + dropped_bytes + buffered()         (the header's accounting)
//   bytes_in_packets grows by body + 5 (FA FB N ... CK CK) per packet delivered
//   a packet's body is 1..202 bytes, and framing it again (frame_body) and decoding that in a
//   fresh decoder gives back exactly that body, with nothing dropped.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "drivers/pioneer/arcos_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace arcos = fidseek::drivers::arcos;

namespace {

void check_round_trip(const arcos::Packet& packet) {
  arcos::Frame frame;
  FUZZ_REQUIRE(
      arcos::frame_body(packet.body.data(), packet.size, frame) == arcos::EncodeStatus::kOk,
      "a decoded body does not frame again");
  arcos::PacketDecoder again;
  int seen = 0;
  again.feed(frame.data(), frame.size, 0.0, [&](const arcos::Packet& p) {
    ++seen;
    FUZZ_REQUIRE(
        p.size == packet.size && std::memcmp(p.body.data(), packet.body.data(), p.size) == 0,
        "the re-framed body decodes differently");
  });
  FUZZ_REQUIRE(seen == 1, "the re-framed body is not exactly one packet");
  FUZZ_REQUIRE(again.counters().dropped_bytes == 0 && again.buffered() == 0,
               "re-framing left bytes over");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::size_t chunk = 1 + (data[0] & 15U);
  const std::size_t stall_every = (data[0] >> 4U) + 2;
  arcos::PacketDecoder decoder;
  double now = 0.0;
  std::size_t chunks = 0;
  for (std::size_t at = 1; at < size; at += chunk) {
    const std::size_t n = std::min(chunk, size - at);
    now += (++chunks % stall_every == 0) ? 0.15 : 0.01;
    const std::uint64_t in_packets_before = decoder.counters().bytes_in_packets;
    std::uint64_t delivered = 0;
    decoder.feed(data + at, n, now, [&](const arcos::Packet& packet) {
      FUZZ_REQUIRE(packet.size >= 1 && packet.size <= arcos::kMaxBodySize, "body size");
      delivered += packet.size + 5;
      check_round_trip(packet);
    });
    const arcos::DecoderCounters& c = decoder.counters();
    FUZZ_REQUIRE(c.bytes_in_packets - in_packets_before == delivered,
                 "bytes_in_packets does not match the packets delivered");
    FUZZ_REQUIRE(c.bytes_in == c.bytes_in_packets + c.dropped_bytes + decoder.buffered(),
                 "byte accounting");
  }
  // Silence at the end: whatever is buffered is dropped or delivered, and the sum still holds.
  decoder.expire(now + 1.0, [&](const arcos::Packet& packet) { check_round_trip(packet); });
  const arcos::DecoderCounters& c = decoder.counters();
  FUZZ_REQUIRE(decoder.buffered() == 0, "bytes still buffered after the stall bound");
  FUZZ_REQUIRE(c.bytes_in == c.bytes_in_packets + c.dropped_bytes, "byte accounting at the end");
  FUZZ_REQUIRE(c.bytes_in == size - 1, "bytes_in counts every byte fed");
  return 0;
}
