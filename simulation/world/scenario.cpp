// The only translation unit that includes toml++ (it is slow to compile).
#include "simulation/world/scenario.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "algorithms/search/iterative_retiming.hpp"
#include "drivers/toml_input/toml_input_check.hpp"

namespace fidseek::sim {

namespace {

const char* type_name(toml::node_type type) {
  switch (type) {
    case toml::node_type::none:
      return "nothing";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
  }
  return "an unknown value";
}

enum class Range { kAny, kNonNegative, kPositive };

// A survey more wrong than the tubes' own lean (~4 deg) tells the robot nothing: 0.1 rad.
constexpr double kMaxSurveyError = 0.1;

// Reads the keys of one table, remembering which were read so that the rest (typos, keys that do
// not exist) can be reported.
class TableReader {
 public:
  TableReader(std::string_view source, std::string prefix, const toml::table& table)
      : source_(source), prefix_(std::move(prefix)), table_(table) {}

  [[noreturn]] void fail(const toml::source_region& where, std::string_view key,
                         const std::string& message) const {
    std::ostringstream out;
    out << source_ << ':' << where.begin.line << ':' << where.begin.column << ": key '" << prefix_
        << key << "': " << message;
    throw ScenarioError(out.str());
  }

  void number(std::string_view key, double& out, Range range) {
    const toml::node* node = find(key);
    if (node == nullptr) {
      return;
    }
    out = checked_number(*node, key, range);
  }

  void integer(std::string_view key, int& out, std::int64_t minimum,
               std::int64_t maximum = 1000000000, const char* why = nullptr) {
    const toml::node* node = find(key);
    if (node == nullptr) {
      return;
    }
    const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
    if (!value) {
      fail(node->source(), key,
           std::string("expected an integer, found ") + type_name(node->type()));
    }
    if (*value < minimum || *value > maximum) {
      fail(node->source(), key,
           "expected an integer from " + std::to_string(minimum) + " to " +
               std::to_string(maximum) + ", found " + std::to_string(*value) +
               (why != nullptr ? std::string(" (") + why + ")" : std::string()));
    }
    out = static_cast<int>(*value);
  }

  void seed(std::string_view key, std::uint64_t& out) {
    const toml::node* node = find(key);
    if (node == nullptr) {
      return;
    }
    const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
    if (!value || *value < 0) {
      fail(node->source(), key, "expected a non-negative integer");
    }
    out = static_cast<std::uint64_t>(*value);
  }

  // An array of numbers with `expected_size` entries (0: any non-empty length).
  std::vector<double> numbers(std::string_view key, std::size_t expected_size, Range range,
                              const toml::source_region** where = nullptr) {
    std::vector<double> values;
    const toml::node* node = find(key);
    if (node == nullptr) {
      return values;
    }
    if (where != nullptr) {
      *where = &node->source();
    }
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      fail(node->source(), key,
           std::string("expected an array of numbers, found ") + type_name(node->type()));
    }
    if (array->empty() || (expected_size != 0 && array->size() != expected_size)) {
      fail(node->source(), key,
           "expected an array of " +
               (expected_size != 0 ? std::to_string(expected_size) : std::string("one or more")) +
               " numbers, found " + std::to_string(array->size()));
    }
    for (const toml::node& element : *array) {
      values.push_back(checked_number(element, key, range));
    }
    return values;
  }

  // A sub-table, or nullptr when absent.
  const toml::table* table(std::string_view key) {
    const toml::node* node = find(key);
    if (node == nullptr) {
      return nullptr;
    }
    const toml::table* sub = node->as_table();
    if (sub == nullptr) {
      fail(node->source(), key, std::string("expected a table, found ") + type_name(node->type()));
    }
    return sub;
  }

  // Every key not read is an error (a typo would otherwise silently keep a default).
  void reject_unknown_keys() const {
    for (const auto& [name, node] : table_) {
      bool known = false;
      for (const std::string& read : read_) {
        known = known || read == name.str();
      }
      if (!known) {
        std::string expected;
        for (const std::string& read : offered_) {
          expected += (expected.empty() ? "" : ", ") + read;
        }
        fail(name.source(), name.str(), "unknown key (expected one of: " + expected + ")");
      }
    }
  }

  [[nodiscard]] const std::string& prefix() const { return prefix_; }
  [[nodiscard]] bool has(std::string_view key) const { return table_.get(key) != nullptr; }
  // Where `key` is written, or the table itself when the key is absent.
  [[nodiscard]] const toml::source_region& location(std::string_view key) const {
    const toml::node* node = table_.get(key);
    return node != nullptr ? node->source() : table_.source();
  }

 private:
  const toml::node* find(std::string_view key) {
    offered_.emplace_back(key);
    const toml::node* node = table_.get(key);
    if (node != nullptr) {
      read_.emplace_back(key);
    }
    return node;
  }

  double checked_number(const toml::node& node, std::string_view key, Range range) const {
    double value = 0.0;
    if (const std::optional<double> f = node.value_exact<double>()) {
      value = *f;
    } else if (const std::optional<std::int64_t> i = node.value_exact<std::int64_t>()) {
      value = static_cast<double>(*i);
    } else {
      fail(node.source(), key, std::string("expected a number, found ") + type_name(node.type()));
    }
    if (!std::isfinite(value)) {
      fail(node.source(), key, "expected a finite number");
    }
    if (range == Range::kPositive && !(value > 0.0)) {
      fail(node.source(), key, "expected a positive number, found " + format(value));
    }
    if (range == Range::kNonNegative && value < 0.0) {
      fail(node.source(), key, "expected a number >= 0, found " + format(value));
    }
    return value;
  }

  static std::string format(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }

  std::string_view source_;
  std::string prefix_;
  const toml::table& table_;
  std::vector<std::string> read_;
  std::vector<std::string> offered_;
};

// Runs `read` on the sub-table `name` of `parent` if present, then rejects its unknown keys.
// [arm] servo_models: the Model Number register value of ids 0..7 (MX-28 29, MX-64 310, MX-106
// 320: the MX control tables of the ROBOTIS e-manual, reference/cyton-dynamixel.md "Bus").
void read_servo_models(TableReader& r, ServoModels& out) {
  const toml::source_region* where = nullptr;
  const std::vector<double> models =
      r.numbers("servo_models", out.size(), Range::kPositive, &where);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double m = models[i];
    if (m != 29.0 && m != 310.0 && m != 320.0) {
      r.fail(*where, "servo_models",
             "expected MX Model Numbers (29 MX-28, 310 MX-64, 320 MX-106), entry " +
                 std::to_string(i) + " is " + std::to_string(static_cast<long long>(m)));
    }
    out[i] = static_cast<std::uint16_t>(m);
  }
}

template <typename Read>
void section(std::string_view source, TableReader& parent, std::string_view name, Read&& read) {
  const toml::table* table = parent.table(name);
  if (table == nullptr) {
    return;
  }
  TableReader reader(source, parent.prefix() + std::string(name) + ".", *table);
  read(reader);
  reader.reject_unknown_keys();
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

  section(source, top, "fiducials", [&](TableReader& r) {
    const toml::source_region* x_where = nullptr;
    const toml::source_region* y_where = nullptr;
    const std::vector<double> x = r.numbers("x_m", 0, Range::kAny, &x_where);
    const std::vector<double> y = r.numbers("y_m", 0, Range::kAny, &y_where);
    if (x.empty() != y.empty()) {
      r.fail(x.empty() ? *y_where : *x_where, x.empty() ? "y_m" : "x_m",
             "x_m and y_m must be given together");
    }
    if (x.empty()) {
      return;
    }
    if (y.size() != x.size()) {
      r.fail(*y_where, "y_m",
             "expected " + std::to_string(x.size()) + " numbers (as many as x_m), found " +
                 std::to_string(y.size()));
    }
    if (x.size() > kMaxFiducials) {
      r.fail(*x_where, "x_m",
             "expected at most " + std::to_string(kMaxFiducials) + " fiducials, found " +
                 std::to_string(x.size()));
    }
    s.world.fiducials.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
      (void)s.world.fiducials.push_back(Vec2(x[i], y[i]));
    }
  });

  section(source, top, "collimator", [&](TableReader& r) {
    r.number("inner_diameter_m", s.world.collimator.inner_diameter, Range::kPositive);
    r.number("height_m", s.world.collimator.height, Range::kPositive);
  });

  // Tilted tubes (world.hpp): hidden from the robot, whose [robot] says what it may assume.
  section(source, top, "artifact", [&](TableReader& r) {
    r.number("roll_rad", s.world.artifact_roll, Range::kAny);
    r.number("pitch_rad", s.world.artifact_pitch, Range::kAny);
    r.number("tube_tilt_sigma_rad", s.world.tube_tilt_sigma, Range::kNonNegative);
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

  section(source, top, "sensor", [&](TableReader& r) {
    r.number("beam_radius_m", s.world.beam.radius, Range::kNonNegative);
    r.number("max_range_m", s.world.beam.max_range, Range::kPositive);
    r.number("response_time_s", s.world.response_time, Range::kNonNegative);
  });

  section(source, top, "base", [&](TableReader& r) {
    BaseErrorModel& e = s.world.base_errors;
    r.number("acceleration_m_s2", s.world.base.acceleration, Range::kPositive);
    r.number("max_turn_rate_rad_s", s.world.base.max_turn_rate, Range::kPositive);
    r.number("start_position_sigma_m", e.start_position_sigma, Range::kNonNegative);
    r.number("heading_error_sigma_rad", e.heading_error_sigma, Range::kNonNegative);
    r.number("speed_scale_sigma", e.speed_scale_sigma, Range::kNonNegative);
    r.number("speed_jitter_sigma_m_s", e.speed_jitter_sigma, Range::kNonNegative);
    r.number("speed_jitter_tau_s", e.speed_jitter_tau, Range::kPositive);
    r.number("heading_jitter_sigma_rad", e.heading_jitter_sigma, Range::kNonNegative);
    r.number("heading_jitter_tau_s", e.heading_jitter_tau, Range::kPositive);
    r.number("heading_walk_sigma_rad_per_sqrt_m", e.heading_walk_sigma, Range::kNonNegative);
  });

  section(source, top, "arm", [&](TableReader& r) {
    r.number("joint_speed_rad_s", s.arm.joint_speed, Range::kPositive);
    r.number("joint_acceleration_rad_s2", s.arm.joint_acceleration, Range::kPositive);
    s.world.arm.acceleration = s.arm.joint_acceleration;  // unless [servos] says otherwise
    r.number("settle_time_s", s.arm.settle_time, Range::kPositive);
    r.number("joint_offset_sigma_rad", s.world.joint_offset_sigma, Range::kNonNegative);
    r.number("search_height_m", s.arm.search_height, Range::kPositive);
    const std::vector<double> mount = r.numbers("mount_m", 3, Range::kAny);
    if (!mount.empty()) {
      s.arm.mount = Vec3(mount[0], mount[1], mount[2]);
    }
    r.number("mount_yaw_rad", s.arm.mount_yaw, Range::kAny);
    read_servo_models(r, s.world.servo_models);
  });

  // The world's servos and bus (hidden from the robot): the planner's values unless given.
  section(source, top, "servos", [&](TableReader& r) {
    r.number("acceleration_rad_s2", s.world.arm.acceleration, Range::kPositive);
    r.number("max_speed_rad_s", s.world.arm.max_speed, Range::kPositive);
    r.number("position_lag_s", s.world.arm.position_lag, Range::kNonNegative);
    r.number("command_latency_s", s.world.arm_command_latency, Range::kNonNegative);
    if (s.world.arm_command_latency > kMaxArmCommandLatency) {
      r.fail(r.location("command_latency_s"), "command_latency_s",
             "expected at most 0.5 s (a bus that slow is a broken bus)");
    }
  });

  // The tubes' leans as measured (ArtifactSurvey): the measurement's error is hidden from the
  // robot, which is told the leans measured.
  section(source, top, "survey", [&](TableReader& r) {
    s.survey.surveyed = true;
    if (!r.has("lean_error_sigma_rad")) {  // an empty [survey] is not a perfect one
      r.fail(r.location("lean_error_sigma_rad"), "lean_error_sigma_rad",
             "expected the survey's error per axis (rad; 0 for an exact survey), found none");
    }
    r.number("lean_error_sigma_rad", s.survey.lean_error_sigma, Range::kNonNegative);
    if (!(s.survey.lean_error_sigma <= kMaxSurveyError)) {
      r.fail(r.location("lean_error_sigma_rad"), "lean_error_sigma_rad",
             "expected 0 to 0.1 rad (5.7 deg): a survey more wrong than a tube's own lean "
             "is no survey");
    }
  });

  section(source, top, "robot", [&](TableReader& r) {
    RobotKnowledge& k = s.robot;
    r.number("start_position_sigma_m", k.start_position_sigma, Range::kPositive);
    r.number("start_velocity_fraction", k.start_velocity_fraction, Range::kPositive);
    r.number("speed_scale_sigma", k.speed_scale_sigma, Range::kPositive);
    r.number("heading_sigma_rad", k.heading_sigma, Range::kPositive);
    r.number("aim_sigma_m", k.aim_sigma, Range::kNonNegative);
    r.number("tool_tilt_sigma_rad", k.tool_tilt_sigma, Range::kNonNegative);
    r.number("tube_tilt_sigma_rad", k.tube_tilt_sigma, Range::kPositive);
    if (!(k.tube_tilt_sigma < 0.5)) {
      r.fail(r.location("tube_tilt_sigma_rad"), "tube_tilt_sigma_rad",
             "expected under 0.5 rad: a tube leaning more is past any collimator's acceptance");
    }
    const std::vector<double> q = r.numbers("position_noise_per_m", 2, Range::kNonNegative);
    if (!q.empty()) {
      k.position_noise_per_m = Vec2(q[0], q[1]);
    }
    const std::vector<double> v = r.numbers("velocity_noise_per_m", 2, Range::kNonNegative);
    if (!v.empty()) {
      k.velocity_noise_per_m = Vec2(v[0], v[1]);
    }
    r.number("detection_probability", k.detection_probability, Range::kPositive);
    if (k.detection_probability > 1.0) {
      r.fail(r.location("detection_probability"), "detection_probability",
             "expected a probability in (0, 1]");
    }
  });

  section(source, top, "search", [&](TableReader& r) {
    r.integer("planning_iterations", s.search.planning_iterations, 1,
              static_cast<std::int64_t>(search::kMaxRetimingIterations),
              "the retiming passes of alg. 2 a plan holds");
    r.number("grid_pitch_m", s.search.grid_pitch, Range::kPositive);
    const std::vector<double> ww = r.numbers("process_noise_diag", 4, Range::kPositive);
    if (!ww.empty()) {
      s.search.process_noise = Eigen::Vector4d(ww[0], ww[1], ww[2], ww[3]);
    }
    const std::vector<double> vv = r.numbers("observation_noise_diag", 2, Range::kPositive);
    if (!vv.empty()) {
      s.search.observation_noise = Vec2(vv[0], vv[1]);
    }
    r.number("spiral_radius_m", s.search.spiral_radius, Range::kPositive);
    r.number("spiral_angle_step_rad", s.search.spiral_angle_step, Range::kPositive);
    r.number("spiral_pitch_m", s.search.spiral_pitch, Range::kPositive);
  });

  section(source, top, "experiment", [&](TableReader& r) {
    const std::vector<double>& current = s.experiment.speeds;
    double minimum = current.front();
    double maximum = current.back();
    double step = current.size() > 1 ? current[1] - current[0] : 0.0025;
    r.number("speed_min_m_s", minimum, Range::kPositive);
    r.number("speed_max_m_s", maximum, Range::kPositive);
    r.number("speed_step_m_s", step, Range::kPositive);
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
    r.number("heading_rad", s.experiment.heading, Range::kAny);
    r.integer("repetitions", s.experiment.repetitions, 1);
    r.seed("seed", s.experiment.seed);
  });

  section(source, top, "simulation", [&](TableReader& r) {
    r.number("physics_step_s", s.world.physics_step, Range::kPositive);
  });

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
  read_scenario(source_name, root, s);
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
