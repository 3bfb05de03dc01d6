// The world with the Cyton's forward kinematics plugged in.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/world.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using fidseek::Vec3;
using fidseek::kinematics::ArmConfig;
using fidseek::kinematics::IkResult;
using fidseek::kinematics::ToolDownIk;
using fidseek::sim::CytonToolKinematics;
using fidseek::sim::JointVector;
using fidseek::sim::SensorEdge;
using fidseek::sim::StepResult;
using fidseek::sim::StepStatus;
using fidseek::sim::ToolRay;
using fidseek::sim::World;
using fidseek::sim::WorldConfig;

namespace {

WorldConfig noiseless_world() {
  WorldConfig config;
  config.base_errors.start_position_sigma = 0.0;
  config.base_errors.heading_error_sigma = 0.0;
  config.base_errors.speed_scale_sigma = 0.0;
  config.base_errors.speed_jitter_sigma = 0.0;
  config.base_errors.heading_jitter_sigma = 0.0;
  config.joint_offset_sigma = 0.0;
  return config;
}

}  // namespace

SCENARIO("the Cyton adapter reports the tool in the base frame") {
  const ArmConfig arm;  // mount (0, 0.10, 0.24), yaw 0
  const CytonToolKinematics cyton(arm);
  GIVEN("the arm straight up (q = 0)") {
    const ToolRay ray = cyton.tool_in_base(JointVector::Zero());
    THEN("the tool is the sum of the URDF offsets above the mount, axis up") {
      // x: 0.0205 - 0.0215 + 0.018 - 0.0171 + 0.02626 - 0.026255 - 0.002316 = -0.002411
      // y: -0.0205 + 0.0206 - 0.018 + 0.018 + 0.0079 = 0.008, plus the mount's 0.10
      // z: 0.05315 + 0.12435 + 0.1255 + 0.1158 + 0.09746 + 0.0718 + 0.051425 + 0.079425
      //    = 0.71891, plus the plate's 0.24
      REQUIRE(ray.position.x() == Approx(-0.002411).margin(1e-9));
      REQUIRE(ray.position.y() == Approx(0.108).margin(1e-9));
      REQUIRE(ray.position.z() == Approx(0.95891).margin(1e-9));
      REQUIRE(ray.axis.z() == Approx(1.0).margin(1e-12));
    }
  }
}

SCENARIO("a Cyton pointing down at a fiducial's track fires as the base carries it past") {
  // Tool-down IK puts the tool 0.1 m ahead of the base centre at y = 0.32 m, 0.1 m up; the
  // fiducial is at (0.3, 0.32). As in the gantry case, with x_b(t) = v t - v^2 / (2 a):
  // t_on = (0.19465 + 0.0004 / 0.6) / 0.02 = 9.765833 s, t_off = 10.300833 s, plus 1 ms. IK
  // tolerances (0.05 mm, 1e-4 rad over 0.1 m) move them by at most (0.05 + 0.01) mm / 2 cm/s.
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  const Vec3 target(0.1, 0.32, 0.1);
  const IkResult solution =
      ik.solve_in_base(target, ik.ready_seed(fidseek::kinematics::base_to_arm(arm.mount, target)));
  REQUIRE(solution.ok());
  const CytonToolKinematics cyton(arm);
  WorldConfig config = noiseless_world();
  (void)config.fiducials.push_back(Vec2(0.3, 0.32));
  config.initial_joints = solution.joints;
  World world(config, cyton, 4);
  world.command_base(0.02, 0.0);
  std::vector<SensorEdge> edges;
  for (int k = 0; k < 15000; ++k) {
    const StepResult r = world.step(0.001);
    edges.insert(edges.end(), r.edges.begin(), r.edges.end());
  }
  THEN("the edges come at the closed-form times") {
    REQUIRE(edges.size() == 2);
    REQUIRE(edges[0].rising);
    REQUIRE(edges[0].time == Approx(9.766833).margin(0.0031));
    REQUIRE(edges[1].time == Approx(10.301833).margin(0.0031));
  }
}

SCENARIO("stepping with the Cyton's forward kinematics allocates nothing") {
  const ArmConfig arm;
  const CytonToolKinematics cyton(arm);
  WorldConfig config;  // paper noise
  (void)config.fiducials.push_back(Vec2(0.3, 0.32));
  World world(config, cyton, 9);
  world.command_base(0.02, 0.0);
  JointVector goal;
  goal << 0.5, -0.8, 0.1, -0.9, 0.0, -1.0, 0.0;
  world.command_arm(goal, JointVector::Constant(1.0));
  bool all_ok = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int k = 0; k < 3000; ++k) {
      all_ok = all_ok && world.step(0.001).status == StepStatus::kOk;
    }
  });
  REQUIRE(all_ok);
  REQUIRE(allocations == 0);
  REQUIRE(world.joints() == goal);
}

SCENARIO("proximity gating skips work but not edges") {
  // The paper's six fiducials, paper noise, the base at 3 cm/s and the arm swinging its shoulder
  // back and forth with the tool low over the row for 20 s: the tool passes over and between
  // the first three tubes.
  const ArmConfig arm;
  const CytonToolKinematics cyton(arm);
  const ToolDownIk ik(arm);
  const Vec3 near_target(0.0, 0.33, 0.1);
  const IkResult low = ik.solve_in_base(
      near_target, ik.ready_seed(fidseek::kinematics::base_to_arm(arm.mount, near_target)));
  REQUIRE(low.ok());
  JointVector swing = low.joints;
  swing(0) += 0.4;
  auto run = [&](bool gating) {
    WorldConfig config;
    config.proximity_gating = gating;
    const double x[] = {0.94, 1.14, 1.37, 1.57, 1.82, 2.00};
    const double y[] = {0.34, 0.32, 0.37, 0.32, 0.34, 0.32};
    for (int i = 0; i < 6; ++i) {
      (void)config.fiducials.push_back(Vec2(x[i] - 0.9, y[i]));
    }
    config.initial_joints = low.joints;
    World world(config, cyton, 21);
    world.command_base(0.03, 0.0);
    std::vector<SensorEdge> edges;
    bool out = true;
    for (int k = 0; k < 20000; ++k) {
      if (!world.arm_moving()) {
        world.command_arm(out ? swing : low.joints, JointVector::Constant(0.3));
        out = !out;
      }
      const StepResult r = world.step(0.001);
      edges.insert(edges.end(), r.edges.begin(), r.edges.end());
    }
    return edges;
  };
  const std::vector<SensorEdge> gated = run(true);
  const std::vector<SensorEdge> ungated = run(false);
  THEN("the same edges at the same instants") {
    REQUIRE_FALSE(ungated.empty());
    REQUIRE(gated.size() == ungated.size());
    for (std::size_t i = 0; i < gated.size(); ++i) {
      REQUIRE(gated[i].time == ungated[i].time);
      REQUIRE(gated[i].rising == ungated[i].rising);
      REQUIRE(gated[i].fiducial == ungated[i].fiducial);
    }
  }
}
