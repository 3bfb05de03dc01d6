#include "simulation/sil/simulated_robot.hpp"

#include <algorithm>
#include <vector>

namespace fidseek::sim::sil {

namespace {

// What the sonars see of the artifact: the outline of the fixture holding the collimator tubes,
// the fiducials' bounding box grown by 50 mm along the row and 20 mm across it (the tubes'
// 12.7 mm bore plus a wall). An assumption, stated: the fixture stands tall enough for the
// P3-DX's sonars; the scenario describes no walls.
std::vector<ObstacleSegment> artifact_outline(const WorldConfig& world) {
  if (world.fiducials.empty()) {
    return {};
  }
  double x0 = world.fiducials[0].x();
  double x1 = x0;
  double y0 = world.fiducials[0].y();
  double y1 = y0;
  for (const Vec2& p : world.fiducials) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  x0 -= 0.05;
  x1 += 0.05;
  y0 -= 0.02;
  y1 += 0.02;
  return {{x0, y0, x1, y0}, {x1, y0, x1, y1}, {x1, y1, x0, y1}, {x0, y1, x0, y0}};
}

}  // namespace

SimulatedRobot::SimulatedRobot(const Scenario& scenario, std::uint64_t seed,
                               const SimulatedRobotOptions& options)
    : scenario_(scenario),
      kinematics_(arm_config(scenario_)),
      link_(scenario_.world, kinematics_, seed),
      base_(link_, artifact_outline(scenario_.world)),
      pioneer_(base_, options.pioneer),
      arm_(link_, options.calibration, scenario_.world.servo_models, options.dynamixel_protocol),
      sensor_(options.sensor_socket),
      cyton_link_(options.cyton_link) {
  if (!cyton_link_.empty()) {
    arm_.link_to(cyton_link_);
  }
}

SimulatedRobot::~SimulatedRobot() { stop(); }

const std::string& SimulatedRobot::cyton_port() const {
  return cyton_link_.empty() ? arm_.port() : cyton_link_;
}

void SimulatedRobot::start() {
  pioneer_.start();
  arm_.start();
}

void SimulatedRobot::stop() {
  arm_.stop();
  pioneer_.stop();
}

TickReport SimulatedRobot::tick(std::uint64_t now_ns) {
  TickReport report;
  if (!clock_) {
    clock_ = std::make_unique<WorldClock>(now_ns);  // world time 0 is now
  }
  const double dt = clock_->advance_to(now_ns);
  if (dt > 0.0) {
    const StepResult step = link_.advance(dt);
    report.edge_overflow = step.status == StepStatus::kEdgeOverflow;
    for (const SensorEdge& edge : step.edges) {
      world_fired_ = edge.rising;
      if (!sensor_held_) {  // a held line ignores the optics until it is released
        const SensorLineServer::Sent sent =
            sensor_.set_fired(edge.rising, clock_->monotonic_ns(edge.time));
        report.client_lost = report.client_lost || sent == SensorLineServer::Sent::kClientLost;
      }
      static_cast<void>(report.edges.push_back(edge));  // same capacity as step.edges
    }
  }
  report.client_connected = sensor_.service(now_ns, 0);
  report.world_time = link_.status().time;
  return report;
}

void SimulatedRobot::hold_sensor_on(bool held, std::uint64_t now_ns) {
  sensor_held_ = held;
  const bool level = held || world_fired_;
  if (level != sensor_.fired()) {
    static_cast<void>(sensor_.set_fired(level, now_ns));
  }
}

}  // namespace fidseek::sim::sil
