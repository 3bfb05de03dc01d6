#pragma once
// A scenario: the simulated world and the experiment run in it, read from a plain-text TOML file
// (simulation/scenarios/paper.toml is the paper's set-up and documents every key). Values in the
// file are SI (m, s, rad, m/s); each key's unit is in its name. A key left out keeps the paper
// default below; an unknown key, a wrong type or a value out of range is an error that names the
// file, the line and the key. Loading happens at start-up, so errors are exceptions.

#include "simulation/world/world.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fidseek::sim {

// Paper sec. 3: speeds 1..3 cm/s in 0.25 cm/s steps, heading 0, 10 repetitions.
// A sweep's speeds are listed one by one (and each runs `repetitions` missions): a range that
// gives more than this is a typo in the file, refused by name rather than allocated.
inline constexpr int kMaxSweepSpeeds = 1000;

struct ExperimentPlan {
  std::vector<double> speeds;  // m/s, in order
  double heading = 0.0;        // rad
  int repetitions = 10;
  std::uint64_t seed = 20180611;  // the base seed (paper.toml's); runs derive theirs from it
};

// Paper sec. 3 and DESIGN.md "The paper, made precise".
struct SearchParameters {
  int planning_iterations = 5;     // n_i (alg. 2)
  double grid_pitch = 0.014;       // gamma (m), sec. 2.1.3
  Eigen::Vector4d process_noise =  // diag of Sigma_ww (SI), eq. 3
      Eigen::Vector4d(3e-4, 2e-4, 3e-4, 2e-4);
  Vec2 observation_noise = Vec2(1.8e-4, 1.8e-4);   // diag of Sigma_vv (SI), eq. 5
  double spiral_radius = 0.04;                     // R (m), eq. 1
  double spiral_angle_step = 0.62831853071795865;  // dphi = pi / 5 (rad)
  double spiral_pitch = 0.012;                     // m per turn
};

// What the mission's planner needs of the arm (the world's servo model is WorldConfig::arm).
// Defaults follow algorithms/kinematics/arm_config.hpp.
struct ArmPlanning {
  double joint_speed = 1.0;            // rad/s (MoveIt's Cyton configs)
  double joint_acceleration = 4.0;     // rad/s^2, the planner's (arm_config.hpp)
  double settle_time = 0.05;           // s
  double search_height = 0.10;         // m, tool point above the ground while searching
  Vec3 mount = Vec3(0.0, 0.10, 0.24);  // arm frame A origin in B (m): x, y, plate height
  double mount_yaw = 0.0;              // rad
};

// What the robot's configuration says of its own errors (the firmware's [mission] keys): spec
// sheets and calibration, the same in every world, never the world's hidden error sizes.
struct RobotKnowledge {
  // The start fixture's stated accuracy: 99 % inside 1 cm (paper sec. 3.2) -> 3.3 mm per axis.
  double start_position_sigma = 0.0033;  // m
  // The paper filter's velocity prior, per axis, as a fraction of the commanded speed.
  double start_velocity_fraction = 0.02;
  // The bayesian filter's velocity prior along / across the track (BayesianConfig).
  double speed_scale_sigma = 0.02;
  double heading_sigma = 0.0087;  // rad
  // The tool's aim error per axis: joint zeros set by hand (BayesianConfig::aim_sigma).
  double aim_sigma = 0.004;  // m
  // The tool axis's tilt from vertical, per axis, from the same joint zeros (rad): it narrows
  // the band in which a beam passes both ends of the tube (the detection radius).
  double tool_tilt_sigma = 0.0087;
  // The tubes' lean from vertical, per axis (rad), for the 6DOF methods' prior: tubes pressed
  // into a hand-drilled plate hold ~3 deg of perpendicularity, a shop floor ~1 deg of level:
  // 3.2 deg.
  double tube_tilt_sigma = 0.056;
  // Its process noise per metre driven (constant_velocity_filter.hpp kDistanceDriven).
  Vec2 position_noise_per_m = Vec2(1.0e-6, 1.0e-6);
  Vec2 velocity_noise_per_m = Vec2(1.0e-6, 1.9e-5);
  // The detection model's p_d (belief_grid.hpp); the radius comes from the collimator's and
  // the sensor's data sheets: inner radius minus beam radius.
  double detection_probability = 0.95;
};

// An artifact whose tubes' leans were measured once (an angle gauge on each tube): the robot's
// 6DOF prior for each tube is then about its measured lean (mission_config.hpp
// TiltConfig::tube_leans), with the [robot] tube_tilt_sigma_rad as the survey's stated accuracy.
// The measurement's true error is the world's, drawn per run and per axis.
struct ArtifactSurvey {
  bool surveyed = false;          // a [survey] section was given
  double lean_error_sigma = 0.0;  // rad per axis, the measurement's true error
};

struct Scenario {
  std::string source;  // file name (or the name given to parse_scenario)
  WorldConfig world;
  ArtifactSurvey survey;
  ArmPlanning arm;
  RobotKnowledge robot;
  SearchParameters search;
  ExperimentPlan experiment;
};

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The paper's set-up without reading a file (the same values as simulation/scenarios/paper.toml).
[[nodiscard]] Scenario paper_scenario();

// Parses TOML text; `source_name` is used in error messages. Throws ScenarioError.
[[nodiscard]] Scenario parse_scenario(std::string_view text, std::string_view source_name);
// Reads and parses a file. Throws ScenarioError (also when the file cannot be read).
[[nodiscard]] Scenario load_scenario(const std::string& path);

}  // namespace fidseek::sim
