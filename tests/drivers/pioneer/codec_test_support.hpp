#pragma once
// Helpers for the Pioneer codec tests, written from reference/pioneer-arcos.md independently of
// the code under test.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivers/pioneer/arcos_decoder.hpp"
#include "drivers/pioneer/arcos_frame.hpp"

namespace fidseek::test {

using Bytes = std::vector<std::uint8_t>;

// The documented checksum, computed another way: sum all big-endian pairs, keep 16 bits, XOR an
// odd last byte into the low byte.
std::uint16_t reference_checksum(const Bytes& body);

// FA FB N body CK_hi CK_lo with the reference checksum.
Bytes reference_frame(const Bytes& body);

Bytes to_bytes(const drivers::arcos::Frame& frame);
Bytes body_of(const drivers::arcos::Packet& packet);
drivers::arcos::Packet packet_of(const Bytes& body);

// Feeds `stream` in one call at time `now` and returns the bodies of the packets that came out.
std::vector<Bytes> decode_all(drivers::arcos::PacketDecoder& decoder, const Bytes& stream,
                              double now = 0.0);

}  // namespace fidseek::test
