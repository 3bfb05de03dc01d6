#include "drivers/pioneer/robot_identity.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "drivers/pioneer/arcos_decoder.hpp"
#include "tests/drivers/pioneer/codec_test_support.hpp"

using fidseek::test::Bytes;
using fidseek::test::packet_of;
namespace arcos = fidseek::drivers::arcos;

namespace {

Bytes sync2_body(const std::string& name, const std::string& cls, const std::string& sub) {
  Bytes b = {0x02};
  for (const std::string* s : {&name, &cls, &sub}) {
    b.insert(b.end(), s->begin(), s->end());
    b.push_back(0x00);
  }
  return b;
}

}  // namespace

SCENARIO("the SYNC2 echo gives name, class and subclass") {
  arcos::RobotIdentity id;
  GIVEN("Pioneer / Pioneer / p3dx-sh") {
    REQUIRE(arcos::parse_sync2_reply(packet_of(sync2_body("Pioneer", "Pioneer", "p3dx-sh")), id) ==
            arcos::IdentityStatus::kOk);
    CHECK(std::string(id.name.data()) == "Pioneer");
    CHECK(std::string(id.robot_class.data()) == "Pioneer");
    CHECK(std::string(id.subclass.data()) == "p3dx-sh");
  }
  GIVEN("a last string without its NUL") {
    Bytes b = sync2_body("R", "C", "p3dx");
    b.pop_back();
    REQUIRE(arcos::parse_sync2_reply(packet_of(b), id) == arcos::IdentityStatus::kOk);
    CHECK(std::string(id.subclass.data()) == "p3dx");
  }
  GIVEN("only two strings") {
    const Bytes b = {0x02, 'A', 0x00, 'B', 0x00};
    CHECK(arcos::parse_sync2_reply(packet_of(b), id) == arcos::IdentityStatus::kMissingStrings);
  }
  GIVEN("a plain SYNC2 echo without strings") {
    CHECK(arcos::parse_sync2_reply(packet_of({0x02}), id) ==
          arcos::IdentityStatus::kMissingStrings);
  }
  GIVEN("another packet") {
    CHECK(arcos::parse_sync2_reply(packet_of({0x01}), id) == arcos::IdentityStatus::kNotSync2);
  }
  GIVEN("a name longer than the buffer") {
    CHECK(arcos::parse_sync2_reply(packet_of(sync2_body(std::string(64, 'n'), "C", "S")), id) ==
          arcos::IdentityStatus::kStringTooLong);
  }
}

SCENARIO("the controller's SYNC2 echo round-trips") {
  arcos::Frame f;
  REQUIRE(arcos::encode_sync2_reply("Pioneer", "Pioneer", "p3dx-sh", f) ==
          arcos::EncodeStatus::kOk);
  CHECK(fidseek::test::to_bytes(f) ==
        fidseek::test::reference_frame(sync2_body("Pioneer", "Pioneer", "p3dx-sh")));
  arcos::PacketDecoder d;
  const std::vector<Bytes> got = fidseek::test::decode_all(d, fidseek::test::to_bytes(f));
  REQUIRE(got.size() == 1);
  arcos::RobotIdentity id;
  REQUIRE(arcos::parse_sync2_reply(packet_of(got[0]), id) == arcos::IdentityStatus::kOk);
  CHECK(std::string(id.subclass.data()) == "p3dx-sh");
}
