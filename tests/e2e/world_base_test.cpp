// The ARCOS emulator's base model over the simulated world: what the controller is told moves
// the world's base, and the SIPs report the world's odometry in the controller's frame.
// Expected values are the closed forms of a speed ramp at the world's 0.3 m/s^2.
#include "simulation/sil/world_base.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "simulation/sil/world_link.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/scenario.hpp"
#include "tests/support/allocation_counter.hpp"

using namespace fidseek::sim;
using namespace fidseek::sim::sil;

namespace {

constexpr double kAccel = 0.3;  // m/s^2, paper.toml [base] acceleration_m_s2
constexpr double kSpeed = 0.03;

void run_for(WorldLink& link, double seconds) {
  const int steps = static_cast<int>(seconds / 0.001 + 0.5);
  for (int i = 0; i < steps; ++i) {
    static_cast<void>(link.advance(0.001));
  }
}

BaseSetpoint forward(double v) {
  BaseSetpoint sp;
  sp.v_m_s = v;
  sp.rotation = BaseSetpoint::Rotation::kHeading;
  sp.heading_rad = 0.0;
  return sp;
}

}  // namespace

SCENARIO("The world's base follows the controller's setpoint and reports its odometry") {
  const Scenario scenario = paper_scenario();
  const CytonToolKinematics kinematics(arm_config(scenario));
  WorldLink link(scenario.world, kinematics, 7);
  WorldBase base(link);

  GIVEN("motors off") {
    base.set_setpoint(forward(kSpeed));
    run_for(link, 1.0);
    THEN("the base stays where it is") {
      CHECK(base.state().x_m == 0.0);
      CHECK(base.state().v_m_s == 0.0);
      CHECK_FALSE(base.state().motors_enabled);
    }
  }

  GIVEN("motors on and 3 cm/s forward") {
    base.set_motors_enabled(true);
    base.set_setpoint(forward(kSpeed));
    WHEN("2 s pass") {
      run_for(link, 2.0);
      // Ramp to v in v/a = 0.1 s, then cruise: x = v (t - v / (2 a)) = 0.03 (2 - 0.05) m.
      THEN("odometry is 5.85 cm ahead, straight, at 3 cm/s") {
        const BaseModelState s = base.state();
        CHECK(s.x_m == Approx(0.03 * (2.0 - 0.05)).margin(1e-6));
        CHECK(s.y_m == Approx(0.0).margin(1e-9));
        CHECK(s.theta_rad == Approx(0.0).margin(1e-9));
        CHECK(s.v_m_s == Approx(kSpeed).margin(1e-12));
        CHECK(s.motors_enabled);
      }
      AND_WHEN("the controller resets its odometry (SETO) and 1 s passes") {
        base.reset_odometry();
        CHECK(base.state().x_m == 0.0);
        run_for(link, 1.0);
        THEN("the odometry counts from the reset: 3 cm") {
          CHECK(base.state().x_m == Approx(0.03).margin(1e-6));
        }
      }
      AND_WHEN("an e-stop arrives") {
        base.emergency_stop();
        run_for(link, 0.2);
        // Braking from v at a takes v/a = 0.1 s and v^2 / (2 a) = 1.5 mm.
        THEN("the base is at rest 1.5 mm further on, within 0.1 s of braking") {
          CHECK(base.state().v_m_s == 0.0);
          CHECK(base.state().x_m ==
                Approx(0.03 * (2.0 - 0.05) + kSpeed * kSpeed / (2.0 * kAccel)).margin(1e-6));
        }
      }
    }
    WHEN("the world is stepped after construction") {
      run_for(link, 0.1);
      const std::size_t allocations = fidseek::test::count_allocations([&] { run_for(link, 0.5); });
      THEN("nothing is allocated") { CHECK(allocations == 0); }
    }
  }

  GIVEN("a rotation-rate setpoint of 0.5 rad/s at rest") {
    base.set_motors_enabled(true);
    BaseSetpoint sp;
    sp.rotation = BaseSetpoint::Rotation::kRate;
    sp.w_rad_s = 0.5;
    base.set_setpoint(sp);
    run_for(link, 1.0);
    THEN("the heading has turned 0.5 rad (within a step), reported as the rate") {
      CHECK(base.state().theta_rad == Approx(0.5).margin(0.002));
      CHECK(base.state().w_rad_s == Approx(0.5).margin(1e-6));
    }
  }
}

SCENARIO("The world's base sonars see obstacles from the base's true pose") {
  const Scenario scenario = paper_scenario();
  const CytonToolKinematics kinematics(arm_config(scenario));
  WorldLink link(scenario.world, kinematics, 7);
  const BasePose truth = link.status().true_pose;
  // A wall 0.5 m to the left of the true start, along x.
  const double wall_y = truth.position.y() + 0.5;
  WorldBase base(
      link, {ObstacleSegment{truth.position.x() - 1.0, wall_y, truth.position.x() + 1.0, wall_y}});
  std::array<std::uint16_t, kSonarCount> r{};
  base.sonar_ranges_mm(r);
  // Sonar 0 at (69, 136) mm, axis 90 deg from the true heading h: the perpendicular distance from
  // the transducer to the wall over cos h (the axis ray is the nearest of the three).
  const double h = truth.heading;
  const double sonar_y = truth.position.y() + 0.069 * std::sin(h) + 0.136 * std::cos(h);
  CHECK(std::abs(r[0] - 1e3 * (wall_y - sonar_y) / std::cos(h)) <= 1.0);
  CHECK(r[7] == kSonarNoEcho_mm);  // the right side sees nothing
}
