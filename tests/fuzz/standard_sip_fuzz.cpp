// Fuzz target: the standard SIP parser (drivers/pioneer/standard_sip.hpp); the input is one
// packet body (type byte first), up to the 202 bytes a packet holds. Invariants: a body that
// parses re-encodes (encode_standard_sip) to exactly its own parsed prefix, body minus the
// unparsed trailing bytes, since every field is positional; a refusal leaves no sonar readings
// beyond the capacity.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "drivers/pioneer/standard_sip.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace arcos = fidseek::drivers::arcos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > arcos::kMaxBodySize) {
    return 0;  // the decoder never delivers more
  }
  arcos::Packet packet;
  std::memcpy(packet.body.data(), data, size);
  packet.size = size;
  arcos::StandardSip sip;
  const arcos::SipDecodeStatus status = arcos::decode_standard_sip(packet, sip);
  FUZZ_REQUIRE(sip.sonars.size() <= arcos::kMaxSonarReadings, "sonar capacity");
  if (status != arcos::SipDecodeStatus::kOk) {
    return 0;
  }
  FUZZ_REQUIRE(sip.unparsed_trailing_bytes <= size, "more unparsed bytes than the body has");
  const std::size_t parsed = size - sip.unparsed_trailing_bytes;
  arcos::Frame frame;
  FUZZ_REQUIRE(arcos::encode_standard_sip(sip, frame) == arcos::EncodeStatus::kOk,
               "a parsed SIP does not encode");
  FUZZ_REQUIRE(frame.size == parsed + 5, "re-encoded length");  // FA FB N body CK CK
  FUZZ_REQUIRE(std::memcmp(frame.data() + 3, data, parsed) == 0,
               "re-encoded bytes differ from the parsed prefix");
  arcos::Packet again;
  std::memcpy(again.body.data(), frame.data() + 3, parsed);
  again.size = parsed;
  arcos::StandardSip twice;
  FUZZ_REQUIRE(arcos::decode_standard_sip(again, twice) == arcos::SipDecodeStatus::kOk &&
                   twice.unparsed_trailing_bytes == 0,
               "the re-encoded SIP does not parse whole");
  return 0;
}
