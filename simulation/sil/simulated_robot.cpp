#include "simulation/sil/simulated_robot.hpp"

namespace fidseek::sim::sil {

SimulatedRobot::SimulatedRobot(const Scenario& scenario, std::uint64_t seed,
                               const SimulatedRobotOptions& options)
    : scenario_(scenario),
      kinematics_(arm_config(scenario_)),
      link_(scenario_.world, kinematics_, seed),
      base_(link_),
      pioneer_(base_, options.pioneer),
      arm_(link_, options.calibration),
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
      const SensorLineServer::Sent sent =
          sensor_.set_fired(edge.rising, clock_->monotonic_ns(edge.time));
      report.client_lost = report.client_lost || sent == SensorLineServer::Sent::kClientLost;
      static_cast<void>(report.edges.push_back(edge));  // same capacity as step.edges
    }
  }
  report.client_connected = sensor_.service(now_ns, 0);
  report.world_time = link_.status().time;
  return report;
}

}  // namespace fidseek::sim::sil
