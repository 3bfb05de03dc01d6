#pragma once
// One mission in the simulated world: the unchanged mission code (algorithm 1) stepped at the
// firmware's control rate against the world's physics, sensor edges passed with their exact
// timestamps. Everything random follows from the run's seed.

#include <cstdint>
#include <functional>
#include <vector>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "simulation/world/scenario.hpp"
#include "simulation/world/world.hpp"

namespace fidseek::sim {

struct RunSpec {
  mission::SearchMethod method = mission::SearchMethod::kStochastic;
  double speed = 0.02;     // m/s commanded
  int repetition = 0;      // index within the speed, for reports
  std::uint64_t seed = 1;  // world seed; the mission's sampler seed is derived from it
};

struct RunOptions {
  // The firmware's control period (firmware/control_loop: 100 Hz). The world's physics runs at
  // its own step (1 kHz default) inside each control period.
  double control_period = 0.01;  // s
  // The run ends when the mission does, or after this much simulated time.
  double max_time = 600.0;  // s
  // Ablations of the method (the defaults are the method as designed).
  mission::SamplingCovariance sampling = mission::SamplingCovariance::kPredicted;
  bool compensate_base_motion = true;
};

struct FiducialOutcome {
  mission::FiducialRecord record;
  // Ground truth the mission never sees: the beam's true ground point at interception minus
  // p_i (m, W), and the true base position error then (true minus believed).
  double true_miss_distance = 0.0;
  // The tube's true tilt from vertical in this run (rad; tilted worlds), and its lean: the
  // axis's horizontal part over its vertical part, per W axis (tan; tool_aim.hpp's convention).
  double tube_tilt = 0.0;
  Vec2 tube_lean = Vec2::Zero();
  // The error the search had to cover, when it began (m, the believed base frame's axes): the
  // reflector's true offset from the beam's true crossing of its plane, minus p_i's believed
  // offset from the beam's believed ground crossing (base pose and arm aim errors together).
  // Only if a search began (not found on the approach, not out of reach).
  bool search_started = false;
  Vec2 search_start_error = Vec2::Zero();
};

struct RunResult {
  RunSpec spec;
  std::vector<FiducialOutcome> fiducials;
  int intercepted = 0;                           // n_f
  double simulated_time = 0.0;                   // s
  int plans = 0;                                 // search plans made
  std::vector<std::vector<double>> convergence;  // per plan: RMSE between iterations (fig. 3(c))
  mission::MissionPhase phase = mission::MissionPhase::kIdle;
};

// Called per control step with the mission's outputs (for traces); may be empty.
using RunObserver = std::function<void(double time, const mission::MissionOutputs& outputs,
                                       const mission::FiducialSearchMission& mission)>;

// Seeds: the world of repetition `rep` at speed index `speed_index` is the same for both
// methods, so the methods are compared on identical disturbances.
[[nodiscard]] std::uint64_t run_seed(std::uint64_t base_seed, std::size_t speed_index, int rep);

[[nodiscard]] RunResult run_mission(const Scenario& scenario, const RunSpec& spec,
                                    const kinematics::ReachLimits& reach,
                                    const RunOptions& options = RunOptions{},
                                    const RunObserver& observer = RunObserver{});

// The tubes' leans as an angle-gauge survey measured them (ArtifactSurvey): each tube's lean
// angle per W axis plus the survey's error, drawn from the run's seed on a stream of its own,
// as the mission takes them (TiltConfig::tube_leans, tan).
[[nodiscard]] FixedVector<Vec2, mission::kMaxFiducials> surveyed_leans(const World& world,
                                                                       const ArtifactSurvey& survey,
                                                                       std::uint64_t seed);

// The reach the mission uses, for the scenario's arm (compute once per sweep).
[[nodiscard]] kinematics::ReachLimits scenario_reach(const Scenario& scenario);

}  // namespace fidseek::sim
