#include "console/snapshot_from_mission.hpp"

#include <cmath>

#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"

namespace fidseek::console {

static_assert(kMaxConsolePlanPoints >= mission::kMaxPlanPoints,
              "the snapshot must hold every point of a mission plan");

double estimated_time_left(const mission::FiducialSearchMission& mission,
                           const ConsoleSnapshot& snapshot) {
  const mission::MissionConfig& config = mission.config();
  if (mission.phase() != mission::MissionPhase::kRunning || config.fiducials.empty() ||
      !snapshot.base_valid || !(std::fabs(config.base_speed) > 0.0)) {
    return -1.0;
  }
  // The run ends when the last fiducial has left reach behind the mount axis: at the latest
  // when the axis is r past it along the track.
  const Vec2 direction(std::cos(config.base_heading), std::sin(config.base_heading));
  const Vec2 mount =
      snapshot.base_position +
      rotate(snapshot.base_heading, kinematics::mount_axis_in_base(config.arm.mount));
  const double to_go = (config.fiducials[config.fiducials.size() - 1] - mount).dot(direction) +
                       mission.reach().outer_radius;
  return to_go > 0.0 ? to_go / std::fabs(config.base_speed) : 0.0;
}

void fill_from_mission(const mission::FiducialSearchMission& mission,
                       const mission::MissionInputs& inputs, const mission::MissionOutputs& outputs,
                       ConsoleSnapshot& snapshot) {
  const mission::MissionConfig& config = mission.config();
  // snapshot.time is the session's clock, the caller's; the mission's clock is the run's.
  snapshot.run_started = true;
  snapshot.run_time = inputs.time;
  snapshot.phase = mission.phase();
  snapshot.method = config.method;
  snapshot.commanded_speed = config.base_speed;

  // Before the first step the stochastic filter holds nothing yet: show odometry.
  if (mission.phase() == mission::MissionPhase::kIdle) {
    snapshot.base_valid = inputs.base.valid;
    snapshot.base_position = inputs.base.position;
    snapshot.base_heading = inputs.base.heading;
  } else {
    snapshot.base_valid = true;
    snapshot.base_position = mission.believed_base_position(inputs.time, inputs);
    snapshot.base_heading = mission.believed_heading(inputs);
  }
  snapshot.base_speed = inputs.base.valid ? inputs.base.speed : 0.0;

  snapshot.fiducials = config.fiducials;
  snapshot.records = mission.records();
  snapshot.current_fiducial = -1;
  if (mission.phase() == mission::MissionPhase::kRunning &&
      mission.current_fiducial() < mission.records().size()) {
    snapshot.current_fiducial = static_cast<int>(mission.current_fiducial());
  }

  snapshot.plan_points.clear();
  for (const mission::Waypoint& waypoint : mission.plan()) {
    // The static_assert above: the snapshot holds the whole plan, nothing is refused.
    static_cast<void>(snapshot.plan_points.push_back(waypoint.planned_world));
  }
  snapshot.plan_visited = mission.plan_progress();

  snapshot.tool_valid = inputs.arm.valid && snapshot.base_valid;
  if (snapshot.tool_valid) {
    const kinematics::ToolPose tool = kinematics::tool_pose_in_base(config.arm, inputs.arm.joints);
    const Vec2 ground_in_base(tool.position.x(), tool.position.y());
    snapshot.tool_point = snapshot.base_position + rotate(snapshot.base_heading, ground_in_base);
  }

  snapshot.run_time_left = estimated_time_left(mission, snapshot);

  snapshot.events = outputs.events;
  snapshot.events_overflowed = outputs.events_overflowed;
}

}  // namespace fidseek::console
