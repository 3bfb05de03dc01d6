// The simulator's only translation unit that includes toml++ (it is slow to compile).
#include "simulation/world/scenario.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/search/iterative_retiming.hpp"
#include "drivers/toml_input/table_reader.hpp"
#include "drivers/toml_input/toml_input_check.hpp"

namespace fidseek::sim {

namespace {

using toml_input::kAny;
using toml_input::kNonNegative;
using toml_input::kPositive;
using toml_input::TableReader;

// A survey more wrong than the tubes' own lean (~4 deg) tells the robot nothing: 0.1 rad.
constexpr double kMaxSurveyError = 0.1;

// [arm] servo_models: the Model Number register value of ids 0..7 (MX-28 29, MX-64 310, MX-106
// 320: the MX control tables of the ROBOTIS e-manual, reference/cyton-dynamixel.md "Bus").
void read_servo_models(TableReader& r, ServoModels& out) {
  const std::optional<std::vector<double>> models =
      r.numbers("servo_models", out.size(), kPositive);
  if (!models) {
    return;
  }
  for (std::size_t i = 0; i < models->size(); ++i) {
    const double m = (*models)[i];
    if (m != 29.0 && m != 310.0 && m != 320.0) {
      r.fail(r.location("servo_models"), "servo_models",
             "expected MX Model Numbers (29 MX-28, 310 MX-64, 320 MX-106), entry " +
                 std::to_string(i) + " is " + std::to_string(static_cast<long long>(m)));
    }
    out[i] = static_cast<std::uint16_t>(m);
  }
}

// Runs `read` on the sub-table `name` of `parent` if present, then rejects its unknown keys.
template <typename Read>
void section(TableReader& parent, std::string_view name, Read&& read) {
  if (std::optional<TableReader> reader = parent.section(name)) {
    read(*reader);
    reader->reject_unknown_keys();
  }
}

std::vector<double> speed_range(double minimum, double maximum, double step) {
  // speeds = minimum + k step, k = 0 .. round((maximum - minimum) / step)
  const auto count = static_cast<int>(std::lround((maximum - minimum) / step)) + 1;
  std::vector<double> speeds;
  speeds.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    speeds.push_back(minimum + k * step);
  }
  return speeds;
}

void read_scenario(std::string_view source, const toml::table& root, Scenario& s) {
  TableReader top(source, "", root);

  section(top, "fiducials", [&](TableReader& r) {
    const std::optional<std::vector<double>> x = r.numbers("x_m", 0);
    const std::optional<std::vector<double>> y = r.numbers("y_m", 0);
    if (x.has_value() != y.has_value()) {
      const char* given = x ? "x_m" : "y_m";
      r.fail(r.location(given), given, "x_m and y_m must be given together");
    }
    if (!x) {
      return;
    }
    if (y->size() != x->size()) {
      r.fail(r.location("y_m"), "y_m",
             "expected " + std::to_string(x->size()) + " numbers (as many as x_m), found " +
                 std::to_string(y->size()));
    }
    if (x->size() > kMaxFiducials) {
      r.fail(r.location("x_m"), "x_m",
             "expected at most " + std::to_string(kMaxFiducials) + " fiducials, found " +
                 std::to_string(x->size()));
    }
    s.world.fiducials.clear();
    for (std::size_t i = 0; i < x->size(); ++i) {
      (void)s.world.fiducials.push_back(Vec2((*x)[i], (*y)[i]));
    }
  });

  section(top, "collimator", [&](TableReader& r) {
    r.number("inner_diameter_m", s.world.collimator.inner_diameter, kPositive);
    r.number("height_m", s.world.collimator.height, kPositive);
  });

  // Tilted tubes (world.hpp): hidden from the robot, whose [robot] says what it may assume.
  section(top, "artifact", [&](TableReader& r) {
    r.number("roll_rad", s.world.artifact_roll, kAny);
    r.number("pitch_rad", s.world.artifact_pitch, kAny);
    r.number("tube_tilt_sigma_rad", s.world.tube_tilt_sigma, kNonNegative);
    const std::pair<const char*, double> angles[] = {
        {"roll_rad", s.world.artifact_roll},
        {"pitch_rad", s.world.artifact_pitch},
        {"tube_tilt_sigma_rad", s.world.tube_tilt_sigma}};
    for (const auto& [key, value] : angles) {
      if (!(std::abs(value) < 0.5)) {
        r.fail(r.location(key), key,
               "expected under 0.5 rad (29 deg) in magnitude: beyond any collimator's "
               "acceptance, and no artifact stands that crooked");
      }
    }
  });

  section(top, "sensor", [&](TableReader& r) {
    r.number("beam_radius_m", s.world.beam.radius, kNonNegative);
    r.number("max_range_m", s.world.beam.max_range, kPositive);
    r.number("response_time_s", s.world.response_time, kNonNegative);
  });

  section(top, "base", [&](TableReader& r) {
    BaseErrorModel& e = s.world.base_errors;
    r.number("acceleration_m_s2", s.world.base.acceleration, kPositive);
    r.number("max_turn_rate_rad_s", s.world.base.max_turn_rate, kPositive);
    r.number("start_position_sigma_m", e.start_position_sigma, kNonNegative);
    r.number("heading_error_sigma_rad", e.heading_error_sigma, kNonNegative);
    r.number("speed_scale_sigma", e.speed_scale_sigma, kNonNegative);
    r.number("speed_jitter_sigma_m_s", e.speed_jitter_sigma, kNonNegative);
    r.number("speed_jitter_tau_s", e.speed_jitter_tau, kPositive);
    r.number("heading_jitter_sigma_rad", e.heading_jitter_sigma, kNonNegative);
    r.number("heading_jitter_tau_s", e.heading_jitter_tau, kPositive);
    r.number("heading_walk_sigma_rad_per_sqrt_m", e.heading_walk_sigma, kNonNegative);
  });

  section(top, "arm", [&](TableReader& r) {
    r.number("joint_speed_rad_s", s.arm.joint_speed, kPositive);
    r.number("joint_acceleration_rad_s2", s.arm.joint_acceleration, kPositive);
    s.world.arm.acceleration = s.arm.joint_acceleration;  // unless [servos] says otherwise
    r.number("settle_time_s", s.arm.settle_time, kPositive);
    r.number("joint_offset_sigma_rad", s.world.joint_offset_sigma, kNonNegative);
    r.number("search_height_m", s.arm.search_height, kPositive);
    if (const std::optional<std::vector<double>> mount = r.numbers("mount_m", 3)) {
      s.arm.mount = Vec3((*mount)[0], (*mount)[1], (*mount)[2]);
    }
    r.number("mount_yaw_rad", s.arm.mount_yaw, kAny);
    read_servo_models(r, s.world.servo_models);
  });

  // The world's servos and bus (hidden from the robot): the planner's values unless given.
  section(top, "servos", [&](TableReader& r) {
    r.number("acceleration_rad_s2", s.world.arm.acceleration, kPositive);
    r.number("max_speed_rad_s", s.world.arm.max_speed, kPositive);
    r.number("position_lag_s", s.world.arm.position_lag, kNonNegative);
    r.number("command_latency_s", s.world.arm_command_latency, kNonNegative);
    if (s.world.arm_command_latency > kMaxArmCommandLatency) {
      r.fail(r.location("command_latency_s"), "command_latency_s",
             "expected at most 0.5 s (a bus that slow is a broken bus)");
    }
  });

  // The tubes' leans as measured (ArtifactSurvey): the measurement's error is hidden from the
  // robot, which is told the leans measured.
  section(top, "survey", [&](TableReader& r) {
    s.survey.surveyed = true;
    if (!r.has("lean_error_sigma_rad")) {  // an empty [survey] is not a perfect one
      r.fail(r.location("lean_error_sigma_rad"), "lean_error_sigma_rad",
             "expected the survey's error per axis (rad; 0 for an exact survey), found none");
    }
    r.number("lean_error_sigma_rad", s.survey.lean_error_sigma, kNonNegative);
    if (!(s.survey.lean_error_sigma <= kMaxSurveyError)) {
      r.fail(r.location("lean_error_sigma_rad"), "lean_error_sigma_rad",
             "expected 0 to 0.1 rad (5.7 deg): a survey more wrong than a tube's own lean "
             "is no survey");
    }
  });

  section(top, "robot", [&](TableReader& r) {
    RobotKnowledge& k = s.robot;
    r.number("start_position_sigma_m", k.start_position_sigma, kPositive);
    r.number("start_velocity_fraction", k.start_velocity_fraction, kPositive);
    r.number("speed_scale_sigma", k.speed_scale_sigma, kPositive);
    r.number("heading_sigma_rad", k.heading_sigma, kPositive);
    r.number("aim_sigma_m", k.aim_sigma, kNonNegative);
    r.number("tool_tilt_sigma_rad", k.tool_tilt_sigma, kNonNegative);
    r.number("tube_tilt_sigma_rad", k.tube_tilt_sigma, kPositive);
    if (!(k.tube_tilt_sigma < 0.5)) {
      r.fail(r.location("tube_tilt_sigma_rad"), "tube_tilt_sigma_rad",
             "expected under 0.5 rad: a tube leaning more is past any collimator's acceptance");
    }
    if (const std::optional<std::vector<double>> q =
            r.numbers("position_noise_per_m", 2, kNonNegative)) {
      k.position_noise_per_m = Vec2((*q)[0], (*q)[1]);
    }
    if (const std::optional<std::vector<double>> v =
            r.numbers("velocity_noise_per_m", 2, kNonNegative)) {
      k.velocity_noise_per_m = Vec2((*v)[0], (*v)[1]);
    }
    r.number("detection_probability", k.detection_probability, kPositive);
    if (k.detection_probability > 1.0) {
      r.fail(r.location("detection_probability"), "detection_probability",
             "expected a probability in (0, 1]");
    }
  });

  section(top, "search", [&](TableReader& r) {
    r.integer("planning_iterations", s.search.planning_iterations, 1,
              static_cast<std::int64_t>(search::kMaxRetimingIterations),
              "the retiming passes of alg. 2 a plan holds");
    r.number("grid_pitch_m", s.search.grid_pitch, kPositive);
    if (const std::optional<std::vector<double>> ww =
            r.numbers("process_noise_diag", 4, kPositive)) {
      s.search.process_noise = Eigen::Vector4d((*ww)[0], (*ww)[1], (*ww)[2], (*ww)[3]);
    }
    if (const std::optional<std::vector<double>> vv =
            r.numbers("observation_noise_diag", 2, kPositive)) {
      s.search.observation_noise = Vec2((*vv)[0], (*vv)[1]);
    }
    r.number("spiral_radius_m", s.search.spiral_radius, kPositive);
    r.number("spiral_angle_step_rad", s.search.spiral_angle_step, kPositive);
    r.number("spiral_pitch_m", s.search.spiral_pitch, kPositive);
  });

  section(top, "experiment", [&](TableReader& r) {
    const std::vector<double>& current = s.experiment.speeds;
    double minimum = current.front();
    double maximum = current.back();
    double step = current.size() > 1 ? current[1] - current[0] : 0.0025;
    r.number("speed_min_m_s", minimum, kPositive);
    r.number("speed_max_m_s", maximum, kPositive);
    r.number("speed_step_m_s", step, kPositive);
    if (maximum < minimum) {
      r.fail(r.location("speed_max_m_s"), "speed_max_m_s", "must not be below speed_min_m_s");
    }
    // The count in floating point first: a huge range must not overflow an int or allocate.
    const double intervals = std::round((maximum - minimum) / step);
    if (!(intervals < static_cast<double>(kMaxSweepSpeeds))) {
      std::ostringstream message;
      message << "speed_min_m_s " << minimum << " to speed_max_m_s " << maximum << " in steps of "
              << step << " gives " << intervals + 1 << " speeds; at most " << kMaxSweepSpeeds;
      r.fail(r.location("speed_step_m_s"), "speed_step_m_s", message.str());
    }
    s.experiment.speeds = speed_range(minimum, maximum, step);
    r.number("heading_rad", s.experiment.heading, kAny);
    r.integer("repetitions", s.experiment.repetitions, 1, 1000000000);
    r.integer("seed", s.experiment.seed, 0, std::numeric_limits<std::int64_t>::max());
  });

  section(top, "simulation",
          [&](TableReader& r) { r.number("physics_step_s", s.world.physics_step, kPositive); });

  top.reject_unknown_keys();
  s.world.nominal_start.heading = s.experiment.heading;
}

}  // namespace

Scenario paper_scenario() {
  Scenario s;
  s.source = "paper defaults";
  // Paper table 1.
  const double x[] = {0.94, 1.14, 1.37, 1.57, 1.82, 2.00};
  const double y[] = {0.34, 0.32, 0.37, 0.32, 0.34, 0.32};
  for (std::size_t i = 0; i < 6; ++i) {
    (void)s.world.fiducials.push_back(Vec2(x[i], y[i]));
  }
  s.experiment.speeds = speed_range(0.01, 0.03, 0.0025);
  return s;
}

Scenario parse_scenario(std::string_view text, std::string_view source_name) {
  Scenario s = paper_scenario();
  s.source = std::string(source_name);
  if (const std::optional<toml_input::TomlInputDefect> d = toml_input::check_toml_input(text)) {
    std::ostringstream out;
    out << source_name << ':' << d->line << ':' << d->column << ": " << d->message;
    throw ScenarioError(out.str());
  }
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    std::ostringstream out;
    out << source_name << ':' << error.source().begin.line << ':' << error.source().begin.column
        << ": " << error.description();
    throw ScenarioError(out.str());
  }
  try {
    read_scenario(source_name, root, s);
  } catch (const toml_input::TableReadError& e) {
    throw ScenarioError(e.what());
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw ScenarioError(path + ": cannot open the scenario file");
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    throw ScenarioError(path + ": cannot read the scenario file");
  }
  return parse_scenario(text.str(), path);
}

}  // namespace fidseek::sim
