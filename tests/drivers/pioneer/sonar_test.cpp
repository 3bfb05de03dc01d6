// Sonar: the P3-DX's 16 transducers against straight obstacles (geometry computed by hand), and
// the ARCOS emulator's SIPs carrying them, with FLAGS bits 1-4 set, changing as the base drives
// past an obstacle (reference/pioneer-arcos.md "Sonar in the SIP").
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "drivers/pioneer/standard_sip.hpp"
#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/emulators/pioneer/sonar_ring.hpp"
#include "simulation/emulators/pioneer/unicycle_base.hpp"
#include "tests/drivers/pioneer/emulator_raw_host.hpp"

namespace arcos = fidseek::drivers::arcos;
using fidseek::sim::ObstacleSegment;
using fidseek::test::open_emulator_session;
using fidseek::test::pump;
using fidseek::test::RawHost;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

SCENARIO("sonar ranges against a wall 1 m ahead") {
  const std::vector<ObstacleSegment> wall{{1.0, -2.0, 1.0, 2.0}};
  std::array<std::uint16_t, fidseek::sim::kSonarCount> r{};
  fidseek::sim::sonar_ranges_mm(0.0, 0.0, 0.0, wall.data(), wall.size(), r);
  // Sonars 3 and 4 at x = 166 mm, +-10 deg: the beam's edge ray straight ahead hits at 834 mm.
  CHECK(r[3] == 834);
  CHECK(r[4] == 834);
  // Sonar 2 at (148, 78) mm, 30 deg: its 20 deg ray, (1000 - 148) / cos 20 = 906.7 mm.
  CHECK(r[2] == std::lround(852.0 / std::cos(20.0 * kDeg)));
  // The side sonars look along the wall, the rear ones away from it: no echo.
  CHECK(r[0] == 5000);
  CHECK(r[7] == 5000);
  for (std::size_t k = 8; k < 16; ++k) {
    CHECK(r[k] == 5000);
  }
  GIVEN("the base on the other side, at x = 2 m, facing the wall (heading 180 deg)") {
    // The wall is again 1 m ahead of the centre: the same front ranges.
    fidseek::sim::sonar_ranges_mm(2.0, 0.0, 180.0 * kDeg, wall.data(), wall.size(), r);
    CHECK(r[3] == 834);
    // The rear sonars 11 and 12 now face +x, away from the wall.
    CHECK(r[11] == 5000);
  }
}

SCENARIO("the SIPs carry 16 sonar ranges that change as the base drives past an obstacle") {
  fidseek::sim::UnicycleBase base;
  // An artifact-like obstacle beside the path: y = 0.5 m, from x = 1 to 2 m.
  base.set_obstacles({ObstacleSegment{1.0, 0.5, 2.0, 0.5}});
  fidseek::sim::ArcosEmulatorConfig config;
  config.watchdog_s = 10.0;  // this host sends nothing while the base drives
  fidseek::sim::ArcosEmulator emulator(base, config);
  RawHost host(emulator.port_path());
  std::uint64_t n = open_emulator_session(emulator, host, 0.0);
  host.send(arcos::Command::kEnable, 1);
  host.send(arcos::Command::kSetV, 1000);
  host.send(arcos::Command::kSetA, 1000);
  host.send(arcos::Command::kVel, 1000);
  n += 4;
  pump(emulator, 0.0, n);
  static_cast<void>(host.receive());

  // The last SIP after polling up to `t`: its x (mm) and sonar 0 (left, at (69, 136) mm, 90 deg).
  double t = 0.0;
  const auto drive_to = [&](double until, double& x_mm, int& sonar0_mm, std::uint16_t& flags) {
    for (; t < until; t += 0.01) {
      emulator.poll(t, 0);
    }
    arcos::StandardSip last;
    bool found = false;
    for (const arcos::Packet& p : host.receive()) {
      arcos::StandardSip sip;
      if (arcos::decode_standard_sip(p, sip) == arcos::SipDecodeStatus::kOk) {
        last = sip;
        found = true;
      }
    }
    REQUIRE(found);
    REQUIRE(last.sonars.size() == 16);
    for (std::size_t k = 0; k < 16; ++k) {
      REQUIRE(last.sonars[k].number == k);
    }
    x_mm = last.xpos;
    sonar0_mm = last.sonars[0].range_mm;
    flags = last.flags;
  };
  double x = 0.0;
  int sonar0 = 0;
  std::uint16_t flags = 0;
  drive_to(0.2, x, sonar0, flags);
  CHECK(x < 100.0);
  CHECK(sonar0 == 5000);            // nothing beside the base yet
  CHECK((flags & 0x1F) == 0x1F);    // motors on, sonar arrays 1-4 on
  drive_to(2.0, x, sonar0, flags);  // 0.5 m accelerating, then 1 m/s: x ~ 1.5 m
  REQUIRE(x + 69.0 > 1000.0);
  REQUIRE(x + 69.0 < 2000.0);
  CHECK(sonar0 == 500 - 136);       // straight across to y = 0.5 m
  drive_to(3.3, x, sonar0, flags);  // x ~ 2.8 m: past the obstacle
  REQUIRE(x - 69.0 > 2000.0);
  CHECK(sonar0 == 5000);
  WHEN("the host turns the sonars off (SONAR 0)") {
    host.send(arcos::Command::kSonar, 0);
    pump(emulator, t, n + 1);
    for (int i = 0; i < 20; ++i, t += 0.01) {
      emulator.poll(t, 0);
    }
    static_cast<void>(host.receive());
    for (int i = 0; i < 20; ++i, t += 0.01) {
      emulator.poll(t, 0);
    }
    bool any = false;
    for (const arcos::Packet& p : host.receive()) {
      arcos::StandardSip sip;
      if (arcos::decode_standard_sip(p, sip) == arcos::SipDecodeStatus::kOk) {
        any = true;
        CHECK(sip.sonars.empty());
        CHECK((sip.flags & 0x1E) == 0);
      }
    }
    CHECK(any);
  }
}
