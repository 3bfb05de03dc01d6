#include "simulation/experiment/mission_run.hpp"

#include <cmath>
#include <stdexcept>

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/random.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"
#include "simulation/experiment/mission_from_scenario.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/world.hpp"

namespace fidseek::sim {

std::uint64_t run_seed(std::uint64_t base_seed, std::size_t speed_index, int rep) {
  // A hash chain, one SplitMix64 round per key: (base, speed, repetition) triples give
  // unrelated streams. XOR-ing the keys into one word before a single round (as before) gave
  // base seeds 101 and 102 the same worlds: 101 ^ 3 == 102 ^ 0.
  std::uint64_t h = SplitMix64(base_seed).next();
  h = SplitMix64(h ^ static_cast<std::uint64_t>(speed_index)).next();
  return SplitMix64(h ^ static_cast<std::uint64_t>(rep)).next();
}

FixedVector<Vec2, mission::kMaxFiducials> surveyed_leans(const World& world,
                                                         const ArtifactSurvey& survey,
                                                         std::uint64_t seed) {
  // Its own stream: a survey does not change the world's draws.
  Xoshiro256StarStar rng(SplitMix64(seed ^ 0x5075e7ULL).next());
  FixedVector<Vec2, mission::kMaxFiducials> leans;
  // The gauge reads each axis's lean angle, atan(a_x / a_z) and atan(a_y / a_z), to its range:
  // the mission refuses a lean past it as a typing error.
  const auto reading = [&](double tangent) {
    const double angle = std::atan(tangent) + survey.lean_error_sigma * standard_normal(rng);
    return std::tan(std::clamp(angle, -mission::kMaxSurveyedLeanRad, mission::kMaxSurveyedLeanRad));
  };
  for (const TubePose& tube : world.tubes()) {
    const Vec2 lean = tube.lean();
    const double x = reading(lean.x());  // drawn in this order: x, then y
    const double y = reading(lean.y());
    if (!leans.push_back(Vec2(x, y))) {
      break;  // the mission holds at most kMaxFiducials; so does the world's layout
    }
  }
  return leans;
}

kinematics::ReachLimits scenario_reach(const Scenario& scenario) {
  const mission::MissionConfig config =
      mission_config_from_scenario(scenario, mission::SearchMethod::kStochastic, 0.01, 1);
  const kinematics::ToolDownIk ik(config.arm, config.planner.ik);
  kinematics::ReachOptions options = config.reach;
  options.tool_height = config.planner.search_height;
  const kinematics::ReachLimits reach = kinematics::compute_reach(ik, options);
  if (!reach.valid) {
    throw std::invalid_argument(scenario.source +
                                ": the arm cannot reach the search height with the tool down");
  }
  return reach;
}

namespace {

// Where the beam's centre line crosses the horizontal plane at height z (W); its origin when it
// does not point down.
Vec2 beam_crossing(const Beam& beam, double z) {
  const double along = beam.direction.z() < 0.0 ? (z - beam.origin.z()) / beam.direction.z() : 0.0;
  const Vec3 crossing = beam.origin + along * beam.direction;
  return Vec2(crossing.x(), crossing.y());
}

void fill_inputs(const World& world, const StepResult* step, mission::MissionInputs& in) {
  in.time = world.time();
  in.base.valid = true;
  in.base.position = world.odometry().position;
  in.base.heading = world.odometry().heading;
  in.base.speed = world.wheel_speed();
  in.arm.valid = true;
  in.arm.joints = world.joints();
  in.edges.clear();
  if (step != nullptr) {
    for (const SensorEdge& edge : step->edges) {
      if (!in.edges.push_back(mission::SensorEdge{edge.time, edge.rising})) {
        break;  // 16 edges in one 10 ms period: the first ones carry the interception
      }
    }
  }
  in.sensor_level = world.sensor_output();
}

}  // namespace

RunResult run_mission(const Scenario& scenario, const RunSpec& spec,
                      const kinematics::ReachLimits& reach, const RunOptions& options,
                      const RunObserver& observer) {
  const std::uint64_t sampler_seed = SplitMix64(spec.seed ^ 0x5eedULL).next();
  mission::MissionConfig config =
      mission_config_from_scenario(scenario, spec.method, spec.speed, sampler_seed);
  config.sampling = options.sampling;
  config.compensate_base_motion = options.compensate_base_motion;

  WorldConfig world_config = scenario.world;
  const CytonToolKinematics kinematics(config.arm);
  World world(world_config, kinematics, spec.seed);
  if (scenario.survey.surveyed) {
    config.tilt.tube_leans = surveyed_leans(world, scenario.survey, spec.seed);
  }
  mission::FiducialSearchMission mission(config, reach);

  RunResult result;
  result.spec = spec;
  result.fiducials.resize(config.fiducials.size());
  for (std::size_t i = 0; i < result.fiducials.size() && i < world.tubes().size(); ++i) {
    const Vec3 axis = world.tubes()[i].world_to_tube.row(2).transpose();  // W, unit, up
    result.fiducials[i].tube_tilt = std::acos(std::clamp(axis.z(), -1.0, 1.0));
    result.fiducials[i].tube_lean = world.tubes()[i].lean();
  }

  mission::MissionInputs in;
  mission::MissionOutputs out;
  fill_inputs(world, nullptr, in);
  while (!mission.done() && world.time() < options.max_time) {
    mission.step(in, out);
    world.command_base(out.base.drive ? out.base.speed : 0.0, out.base.heading);
    if (out.arm.send) {
      world.command_arm(out.arm.goal, out.arm.speed);
    }
    for (const mission::MissionEvent& event : out.events) {
      // The true beam is computed on demand (the world gates its optics): only where it is read.
      if (event.kind == mission::EventKind::kSearchStarted && event.fiducial >= 0) {
        const Beam beam = world.beam();
        if (beam.direction.z() < 0.0) {
          // Where the reflector truly is from the beam's true crossing of its plane, minus where
          // the robot believes p_i is from where it believes the beam crosses the ground.
          const auto i = static_cast<std::size_t>(event.fiducial);
          const double heading = mission.believed_heading(in);
          const Vec2 believed_beam =
              mission.believed_base_position(event.time, in) +
              rotate(heading, kinematics::beam_ground_point(
                                  kinematics::tool_pose_in_base(config.arm, in.arm.joints)));
          const Vec3 reflector = world.tubes()[i].reflector;
          FiducialOutcome& f = result.fiducials[i];
          f.search_started = true;
          f.search_start_error = rotate(-heading, Vec2(reflector.x(), reflector.y()) -
                                                      beam_crossing(beam, reflector.z()) -
                                                      (config.fiducials[i] - believed_beam));
        }
      }
      if (event.kind == mission::EventKind::kSearchStarted ||
          event.kind == mission::EventKind::kReplanned) {
        ++result.plans;
        const auto& rmse = mission.last_plan_convergence();
        result.convergence.emplace_back(rmse.begin(), rmse.end());
      }
      if (event.kind == mission::EventKind::kIntercepted && event.fiducial >= 0) {
        const Beam beam = world.beam();
        const Vec2 truth = config.fiducials[static_cast<std::size_t>(event.fiducial)];
        result.fiducials[static_cast<std::size_t>(event.fiducial)].true_miss_distance =
            (beam_crossing(beam, 0.0) - truth).norm();
      }
    }
    if (observer) {
      observer(world.time(), out, mission);
    }
    const StepResult step = world.step(options.control_period);
    if (step.status == StepStatus::kBadDuration) {
      throw std::logic_error("run_mission: the world refused the control period");
    }
    fill_inputs(world, &step, in);
  }
  for (std::size_t i = 0; i < config.fiducials.size(); ++i) {
    result.fiducials[i].record = mission.records()[i];
  }
  result.intercepted = static_cast<int>(mission.intercepted_count());
  result.simulated_time = world.time();
  result.phase = mission.phase();
  return result;
}

}  // namespace fidseek::sim
