// fidseek-console-demo: the operator console driven by the real mission against an ideal
// robot (odometry exact, the arm at its goal at once, a sensor that never fires), so the
// screen can be tried in a terminal without hardware or the simulator.
//
//   fidseek-console-demo              interactive (keys as on screen)
//   fidseek-console-demo --headless S runs stochastic at 2 cm/s for S simulated seconds and
//                                     prints the 80x24 text screen
//
// Not part of the firmware: a development aid for the console's layout.

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "console/console_layout.hpp"
#include "console/console_model.hpp"
#include "console/console_screen.hpp"
#include "console/snapshot_from_mission.hpp"

namespace {

using namespace fidseek;

constexpr double kStep = 0.01;  // s

double monotonic_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

mission::MissionConfig table_1(mission::SearchMethod method, double speed) {
  mission::MissionConfig config;
  const double x[6] = {0.94, 1.14, 1.37, 1.57, 1.82, 2.00};
  const double y[6] = {0.34, 0.32, 0.37, 0.32, 0.34, 0.32};
  for (int i = 0; i < 6; ++i) {
    static_cast<void>(config.fiducials.push_back(Vec2(x[i], y[i])));
  }
  config.method = method;
  config.base_speed = speed;
  return config;
}

struct IdealRobot {
  std::unique_ptr<mission::FiducialSearchMission> mission;
  mission::MissionInputs in;
  mission::MissionOutputs out;
  bool estop = false;
  bool abort_requested = false;

  void start(mission::SearchMethod method, double speed) {
    mission = std::make_unique<mission::FiducialSearchMission>(table_1(method, speed));
    in = mission::MissionInputs{};
    in.base.valid = true;
    in.arm.valid = true;
    estop = false;
  }

  void step(console::ConsoleSnapshot& snapshot) {
    snapshot.base_link.state = console::LinkState::kConnected;
    snapshot.arm_link.state = console::LinkState::kConnected;
    snapshot.sensor_link.state = console::LinkState::kConnected;
    static_cast<void>(snapshot.base_link.set_message("ideal"));
    snapshot.emergency_stopped = estop;
    snapshot.events.clear();
    if (!mission) {
      return;
    }
    in.request =
        abort_requested ? mission::OperatorRequest::kAbort : mission::OperatorRequest::kNone;
    abort_requested = false;
    mission->step(in, out);
    console::fill_from_mission(*mission, in, out, snapshot);
    snapshot.emergency_stopped = estop;
    // The ideal robot: drives as commanded, the arm is where it was told to be.
    const double v = out.base.drive && !estop ? out.base.speed : 0.0;
    in.base.speed = v;
    in.base.position += kStep * v * Vec2(std::cos(out.base.heading), std::sin(out.base.heading));
    if (out.arm.send) {
      in.arm.joints = out.arm.goal;
    }
    in.time += kStep;
    snapshot.time = in.time;
  }
};

// Acts on the console's intents; false once the operator quits.
bool act(console::ConsoleModel& console, IdealRobot& robot) {
  for (console::OperatorIntent i = console.poll_intent(); i.kind != console::IntentKind::kNone;
       i = console.poll_intent()) {
    switch (i.kind) {
      case console::IntentKind::kEmergencyStop:
        robot.estop = true;
        robot.abort_requested = true;
        break;
      case console::IntentKind::kAbort:
        robot.abort_requested = true;
        break;
      case console::IntentKind::kQuit:
        return false;
      case console::IntentKind::kStartRun:
        console.note("demo: computing the reach...");
        robot.start(i.method, i.speed);
        break;
      case console::IntentKind::kResetEmergencyStop:
        robot.estop = false;  // the ideal robot has no motors to enable
        console.note("demo: e-stop reset");
        break;
      case console::IntentKind::kParkArm:
        console.note("demo: the ideal arm is always parked");
        break;
      case console::IntentKind::kNone:
        break;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  console::ConsoleModel console{console::ConsoleConfig{}};
  IdealRobot robot;
  console::ConsoleSnapshot snapshot;
  if (argc == 3 && std::strcmp(argv[1], "--headless") == 0) {
    const double duration = std::atof(argv[2]);
    console.handle_key('r');
    static_cast<void>(act(console, robot));
    while (snapshot.time < duration) {
      robot.step(snapshot);
      console.update(snapshot);
    }
    auto grid = std::make_unique<console::TextGrid>(80, 24);
    console::render_console(console, *grid);
    return grid->write(stdout) ? 0 : 1;
  }
  try {
    console::ConsoleScreen screen;
    double next = monotonic_seconds();
    for (;;) {
      robot.step(snapshot);
      snapshot.loop.period = kStep;
      console.update(snapshot);
      screen.poll_keys(console);
      if (!act(console, robot)) {
        break;
      }
      screen.draw(console, monotonic_seconds());
      next += kStep;
      const double wait = next - monotonic_seconds();
      if (wait > 0.0) {
        timespec ts{0, static_cast<long>(wait * 1e9)};
        nanosleep(&ts, nullptr);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek-console-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
