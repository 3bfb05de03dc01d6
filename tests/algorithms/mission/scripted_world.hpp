#pragma once
// A deliberately simple world for scripting the mission in tests, independent of the simulator:
// the true base drives a straight line at a fixed speed, each joint moves toward its goal at its
// commanded speed (no acceleration), and the sensor is on while the tool's beam meets the ground
// within `aperture` of a true fiducial position.

#include <cmath>
#include <vector>

#include "algorithms/kinematics/forward_kinematics.hpp"
#include "algorithms/mission/fiducial_search_mission.hpp"

namespace fidseek::test {

struct ScriptedWorld {
  kinematics::ArmConfig arm;
  Vec2 base_start = Vec2::Zero();
  double base_speed = 0.02;          // m/s along +x (true)
  std::vector<Vec2> true_fiducials;  // W
  double aperture = 0.005;           // m
  bool sensor_works = true;
  bool sensor_stuck_on = false;

  double time = 0.0;
  kinematics::JointVector joints = kinematics::JointVector::Zero();
  kinematics::JointVector goal = kinematics::JointVector::Zero();
  kinematics::JointVector speed = kinematics::JointVector::Zero();
  bool base_driving = true;
  double base_x_travelled = 0.0;
  bool level = false;

  [[nodiscard]] Vec2 base_position() const { return base_start + Vec2(base_x_travelled, 0.0); }

  [[nodiscard]] Vec2 tool_ground_point_world() const {
    const kinematics::ToolPose tool = kinematics::tool_pose_in_base(arm, joints);
    const Vec3 axis = tool.rotation.col(2);
    const Vec3 ground = tool.position + (-tool.position.z() / axis.z()) * axis;
    return base_position() + Vec2(ground.x(), ground.y());
  }

  [[nodiscard]] bool optical_hit() const {
    const Vec2 beam = tool_ground_point_world();
    for (const Vec2& p : true_fiducials) {
      if ((beam - p).norm() <= aperture) {
        return true;
      }
    }
    return false;
  }

  // Advances by dt and fills the mission's inputs (odometry exact, joints exact).
  void advance(double dt, mission::MissionInputs& in) {
    time += dt;
    if (base_driving) {
      base_x_travelled += base_speed * dt;
    }
    for (int j = 0; j < kinematics::kJointCount; ++j) {
      const double step = speed(j) * dt;
      const double error = goal(j) - joints(j);
      joints(j) += std::abs(error) <= step ? error : std::copysign(step, error);
    }
    in.time = time;
    in.base.valid = true;
    in.base.position = base_position();
    in.base.heading = 0.0;
    in.base.speed = base_driving ? base_speed : 0.0;
    in.arm.valid = true;
    in.arm.joints = joints;
    in.edges.clear();
    const bool now = sensor_stuck_on || (sensor_works && optical_hit());
    if (now != level) {
      static_cast<void>(in.edges.push_back(mission::SensorEdge{time, now}));
      level = now;
    }
    in.sensor_level = level;
  }

  void apply(const mission::MissionOutputs& out) {
    base_driving = out.base.drive;
    if (out.arm.send) {
      goal = out.arm.goal;
      speed = out.arm.speed;
    }
  }
};

}  // namespace fidseek::test
