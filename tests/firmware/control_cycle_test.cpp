#include "firmware/control_cycle.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "firmware/control_loop.hpp"
#include "tests/firmware/fake_devices.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using namespace fidseek::firmware;
using fidseek::test::CallLog;
using fidseek::test::FakeArm;
using fidseek::test::FakeBase;
using fidseek::test::FakeSensor;
using fidseek::test::MemorySink;
namespace mission = fidseek::mission;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEpoch = 1000.0;  // CLOCK_MONOTONIC seconds at mission time 0
constexpr double kPeriod = 0.01;

// A fiducial already in reach at the start (0.23 m from the mount axis at (0, 0.10)), so the
// mission approaches and searches within a few seconds, and a second one farther on.
mission::MissionConfig test_mission_config() {
  mission::MissionConfig c;
  c.fiducials.clear();
  static_cast<void>(c.fiducials.push_back(Vec2(0.05, 0.32)));
  static_cast<void>(c.fiducials.push_back(Vec2(0.60, 0.34)));
  c.base_speed = 0.02;
  c.base_heading = 0.0;
  return c;
}

// The reach is a few thousand IK solves: computed once for every test here.
const fidseek::kinematics::ReachLimits& test_reach() {
  static const mission::FiducialSearchMission probe(test_mission_config());
  return probe.reach();
}

struct Rig {
  CallLog calls;
  FakeBase base{calls};
  FakeArm arm{calls};
  FakeSensor sensor{calls};
  MemorySink log;
  mission::FiducialSearchMission mission{test_mission_config(), test_reach()};
  ControlCycle cycle;

  explicit Rig(const OdometryFrame& frame = OdometryFrame{})
      : cycle(CycleDevices{base, arm, sensor}, mission, &log, frame, kEpoch) {}

  // Cycles k = first .. first + n - 1 at kEpoch + k * kPeriod.
  RunOutcome run(int first, int n, OperatorIntent intent = OperatorIntent::kNone) {
    RunOutcome outcome = RunOutcome::kRunning;
    for (int k = first; k < first + n && outcome == RunOutcome::kRunning; ++k) {
      outcome = cycle.step(kEpoch + k * kPeriod, intent);
    }
    return outcome;
  }
};

}  // namespace

SCENARIO("a cycle reads the devices in order and the mission's commands reach them") {
  Rig rig;
  WHEN("the first cycle runs") {
    REQUIRE(rig.cycle.step(kEpoch, OperatorIntent::kNone) == RunOutcome::kRunning);
    THEN("base, arm and sensor are read, then the base is told to drive and the arm to go") {
      // Fiducial 0 is in reach from the start: the approach goal leaves in the first cycle.
      CHECK(rig.calls.text() == "URPDW");
      // MissionConfig: 2 cm/s along heading 0; the odometric frame is W here.
      CHECK(rig.base.last_speed == 0.02);
      CHECK(rig.base.last_heading == 0.0);
    }
    THEN("the log has the inputs, the run_started event and the base command") {
      CHECK(rig.log.text().rfind("I 1 0 1 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0\n", 0) == 0);
      CHECK(rig.log.text().find("E 1 0 run_started") != std::string::npos);
      CHECK(rig.log.text().find("B 1 0 1 0.02 0\n") != std::string::npos);
    }
  }
  WHEN("the base keeps its command") {
    REQUIRE(rig.run(0, 10) == RunOutcome::kRunning);
    THEN("VEL/HEAD is sent once, not every cycle") { CHECK(rig.base.drives == 1); }
  }
  WHEN("the fiducial in reach is approached") {
    REQUIRE(rig.run(0, 300) == RunOutcome::kRunning);
    THEN("the arm received goals with speeds (SYNC_WRITE) and the approach was logged") {
      CHECK(rig.arm.writes > 0);
      CHECK(rig.arm.last_speed.minCoeff() > 0.0);
      CHECK(rig.log.text().find(" approach 1 ") != std::string::npos);  // fiducial 1 of 1
      CHECK(rig.log.count('A') == rig.arm.writes);
    }
  }
}

SCENARIO("odometry and sensor edges are mapped into the mission's frame and clock") {
  GIVEN("the robot started at (1, 2) in W facing +y") {
    Rig rig(OdometryFrame{Vec2(1.0, 2.0), kPi / 2.0});
    rig.base.place(0.5, 0.0);  // 0.5 m straight ahead in its own frame
    rig.sensor.add_edge(fidseek::drivers::EdgeKind::kFired, kEpoch + 0.004);
    REQUIRE(rig.cycle.step(kEpoch + 0.01, OperatorIntent::kNone) == RunOutcome::kRunning);
    const mission::MissionInputs& in = rig.cycle.inputs();
    THEN("p_W = (1, 2) + R(pi/2) (0.5, 0) = (1, 2.5), heading pi/2") {
      CHECK(in.base.position.x() == Approx(1.0).margin(1e-12));
      CHECK(in.base.position.y() == Approx(2.5).margin(1e-12));
      CHECK(in.base.heading == Approx(kPi / 2.0));
      CHECK(in.time == Approx(0.01));
    }
    THEN("the edge is at 4 ms on the mission clock and the level is on") {
      REQUIRE(in.edges.size() == 1);
      CHECK(in.edges[0].time == Approx(0.004).margin(1e-9));
      CHECK(in.edges[0].rising);
      CHECK(in.sensor_level);
    }
    THEN("the base is driven along the mission's heading expressed in the odometric frame") {
      // Mission heading 0 in W is -pi/2 in the odometric frame of a robot that faces +y.
      CHECK(rig.base.last_heading == Approx(-kPi / 2.0));
    }
  }
}

SCENARIO("a device fault stops the base, holds the arm and is logged") {
  Rig rig;
  REQUIRE(rig.run(0, 300) == RunOutcome::kRunning);
  const fidseek::kinematics::JointVector held = rig.arm.joints;
  rig.calls.clear();
  const int durable_before = rig.log.durable_lines;
  GIVEN("the base link is lost") {
    rig.base.fail_update = true;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("STOP is sent and the arm's goal becomes its present position") {
      CHECK(rig.base.stops == 1);
      CHECK(rig.base.speed() == 0.0);
      CHECK(rig.arm.last_goal == held);
      CHECK(rig.arm.last_speed == fidseek::kinematics::JointVector::Constant(kHoldSpeed));
      CHECK(rig.cycle.arm_held());
      CHECK(std::string(rig.cycle.stop_reason()) == "base: fake base: link lost");
      CHECK(rig.log.text().find("F 301 3 base fake base: link lost\n") != std::string::npos);
      CHECK(rig.log.durable_lines >= durable_before + 2);  // the fault and the stop note
    }
    THEN("later cycles do nothing") {
      rig.calls.clear();
      CHECK(rig.cycle.step(kEpoch + 3.01, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
      CHECK(rig.calls.text().empty());
    }
  }
  GIVEN("the base link is lost after the client sent STOP + CLOSE and closed the port") {
    rig.base.fail_update = true;
    rig.base.fail_stop = true;
    rig.base.stop_sent_at_link_loss = true;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("the stop note says the STOP went out at the link loss, not that it failed") {
      CHECK(rig.log.text().find("base STOP + CLOSE sent when its link was lost, arm held") !=
            std::string::npos);
      CHECK(rig.log.text().find("STOP failed") == std::string::npos);
    }
  }
  GIVEN("the base link is lost and nothing reached the base") {
    rig.base.fail_update = true;
    rig.base.fail_stop = true;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("the stop note says the STOP failed") {
      CHECK(rig.log.text().find("base STOP failed, arm held") != std::string::npos);
    }
  }
  GIVEN("a servo reports a fault") {
    rig.arm.fail_read = true;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("the base stops and the arm is held at the last position it reported") {
      CHECK(rig.base.stops == 1);
      CHECK(rig.arm.last_goal == held);
      CHECK(std::string(rig.cycle.stop_reason()) == "arm: fake arm: elbow_pitch overload");
      CHECK(rig.cycle.arm_held());
    }
  }
  GIVEN("a servo reports a fault and the hold cannot be written either") {
    rig.arm.fail_read = true;
    rig.arm.fail_write = true;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("the stop says the arm was not held (it keeps its last goal)") {
      CHECK(rig.base.stops == 1);
      CHECK_FALSE(rig.cycle.arm_held());
    }
  }
  GIVEN("the sensor is disconnected") {
    rig.sensor.health = fidseek::drivers::SensorHealth::kDisconnected;
    CHECK(rig.cycle.step(kEpoch + 3.0, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
    THEN("the run stops and says why") {
      CHECK(rig.base.stops == 1);
      CHECK(std::string(rig.cycle.stop_reason()) ==
            "sensor: disconnected: fake sensor: the server closed the connection");
    }
  }
}

SCENARIO("the operator's e-stop reaches the base before anything else") {
  Rig rig;
  REQUIRE(rig.run(0, 50) == RunOutcome::kRunning);
  rig.calls.clear();
  CHECK(rig.cycle.step(kEpoch + 0.5, OperatorIntent::kEmergencyStop) == RunOutcome::kEmergencyStop);
  THEN("E_STOP first, then the cycle, then STOP and the arm hold") {
    CHECK(rig.calls.text().rfind("EURP", 0) == 0);
    CHECK(rig.base.emergency_stops == 1);
    CHECK(rig.base.stops >= 1);  // the mission's own stop command, then the safe stop's
    CHECK(rig.base.speed() == 0.0);
    CHECK(rig.mission.phase() == mission::MissionPhase::kAborted);
    CHECK(rig.log.text().find("run_aborted") != std::string::npos);
  }
}

SCENARIO("the controller's e-stop flag in the cycle that sent E_STOP is the e-stop's answer") {
  Rig rig;
  REQUIRE(rig.run(0, 50) == RunOutcome::kRunning);
  rig.base.answer_e_stop_at_once = true;  // a SIP with the flag arrived during update()
  CHECK(rig.cycle.step(kEpoch + 0.5, OperatorIntent::kEmergencyStop) == RunOutcome::kEmergencyStop);
  CHECK(std::string(rig.cycle.stop_reason()) == "operator: emergency stop");
  CHECK(rig.mission.phase() == mission::MissionPhase::kAborted);
  CHECK(rig.log.text().find("run_aborted") != std::string::npos);
  CHECK(rig.base.speed() == 0.0);
}

SCENARIO("the controller's e-stop without the operator's is a device fault") {
  Rig rig;
  REQUIRE(rig.run(0, 50) == RunOutcome::kRunning);
  rig.base.controller_e_stop = true;  // someone pressed the red button on the robot
  const int stops_before = rig.base.stops;
  CHECK(rig.cycle.step(kEpoch + 0.5, OperatorIntent::kNone) == RunOutcome::kDeviceFault);
  CHECK(std::string(rig.cycle.stop_reason()) ==
        "base: fake base: the controller reports its e-stop");
  CHECK(rig.base.stops == stops_before + 1);                      // the safe stop's STOP
  CHECK(rig.mission.phase() == mission::MissionPhase::kRunning);  // the mission never stepped
}

SCENARIO("an operator abort ends the run as aborted") {
  Rig rig;
  REQUIRE(rig.run(0, 10) == RunOutcome::kRunning);
  CHECK(rig.cycle.step(kEpoch + 0.1, OperatorIntent::kAbort) == RunOutcome::kAborted);
  CHECK(rig.base.stops >= 1);
  CHECK(rig.base.speed() == 0.0);
  CHECK(rig.base.emergency_stops == 0);
}

namespace {

// A clock that advances by one period per sleep, with an optional delay injected at a wake-up.
class ScriptedClock final : public LoopClock {
 public:
  double now() override { return now_; }
  void sleep_until(double deadline_s) override {
    ++sleeps;
    now_ = std::max(now_, deadline_s) + (sleeps == late_at ? late_by : 0.0);
  }
  int sleeps = 0;
  int late_at = -1;
  double late_by = 0.0;
  double now_ = kEpoch;
};

int g_cycles_before_signal = 0;
bool fake_signal() { return --g_cycles_before_signal < 0; }

}  // namespace

SCENARIO("the loop ends cleanly on a signal and safely on a stall") {
  ControlConfig control;  // 100 Hz, stall after 0.1 s
  GIVEN("SIGTERM arrives after 5 cycles") {
    Rig rig;
    ScriptedClock clock;
    g_cycles_before_signal = 5;
    ControlLoop loop(rig.cycle, control, clock, nullptr, &rig.log, &fake_signal);
    CHECK(loop.run() == RunOutcome::kSignalled);
    THEN("five cycles ran, the base was stopped and the arm held, the log says why") {
      CHECK(rig.cycle.cycles() == 5);
      CHECK(rig.base.stops == 1);
      CHECK(rig.arm.writes >= 1);
      CHECK(rig.log.text().find("signal SIGINT or SIGTERM received") != std::string::npos);
      CHECK(loop.statistics().cycles() == 5);
      CHECK(loop.statistics().period().mean() == Approx(kPeriod));
      CHECK(rig.log.count('P') >= 1);
    }
  }
  GIVEN("the 4th wake-up comes 0.25 s late") {
    Rig rig;
    ScriptedClock clock;
    clock.late_at = 4;
    clock.late_by = 0.25;
    ControlLoop loop(rig.cycle, control, clock, nullptr, &rig.log, nullptr);
    CHECK(loop.run() == RunOutcome::kLoopStalled);
    THEN("three cycles ran and the stall stopped the base") {
      CHECK(rig.cycle.cycles() == 3);
      CHECK(rig.base.stops == 1);
      CHECK(std::string(rig.cycle.stop_reason()) ==
            "loop: cycle started 250.0 ms late (limit 100.0 ms)");
    }
  }
}

SCENARIO("the loop body allocates nothing over many cycles") {
  Rig rig;
  // Start-up cycles first (the mission's first step), then 2500 cycles = 25 s of mission time:
  // the approach, its arrival and search plans (stochastic sampling, retiming) all happen.
  REQUIRE(rig.run(0, 5) == RunOutcome::kRunning);
  RunOutcome outcome = RunOutcome::kRunning;
  const std::size_t allocations =
      fidseek::test::count_allocations([&] { outcome = rig.run(5, 2500); });
  CHECK(outcome == RunOutcome::kRunning);
  CHECK(rig.log.text().find("search_started") != std::string::npos);
  CHECK(allocations == 0);
}

SCENARIO("a logged run replays through an unchanged mission to the same decisions") {
  GIVEN("a run whose sensor fires over the fiducial during the search") {
    Rig rig;
    REQUIRE(rig.run(0, 250) == RunOutcome::kRunning);
    rig.sensor.add_edge(fidseek::drivers::EdgeKind::kFired, kEpoch + 2.495);
    rig.sensor.add_edge(fidseek::drivers::EdgeKind::kCleared, kEpoch + 2.4995);
    REQUIRE(rig.run(250, 1000) == RunOutcome::kRunning);
    const std::string log = rig.log.text();

    WHEN("its I records are stepped through a fresh mission of the same configuration") {
      mission::FiducialSearchMission replay(test_mission_config(), test_reach());
      mission::MissionOutputs out;
      std::string events;
      std::string recorded;
      std::size_t start = 0;
      int inputs = 0;
      char buffer[kMaxRecordLength];
      while (start < log.size()) {
        const std::size_t end = log.find('\n', start);
        const std::string line = log.substr(start, end - start + 1);
        start = end + 1;
        if (line[0] == 'E') {
          recorded += line;
        }
        std::uint64_t cycle = 0;
        mission::MissionInputs in;
        if (!parse_inputs(line.c_str(), cycle, in)) {
          continue;
        }
        ++inputs;
        replay.step(in, out);
        for (const mission::MissionEvent& e : out.events) {
          events += std::string(buffer, format_event(cycle, e, buffer, sizeof buffer));
        }
      }
      THEN("every event comes out again, in order, with the same numbers") {
        CHECK(inputs == 1250);
        CHECK(recorded.find("intercepted") != std::string::npos);
        CHECK(events == recorded);
        CHECK(replay.intercepted_count() == rig.mission.intercepted_count());
      }
    }
  }
}

SCENARIO("the whole loop, timing and statistics included, allocates nothing") {
  Rig rig;
  REQUIRE(rig.run(0, 5) == RunOutcome::kRunning);  // the mission's first steps
  ScriptedClock clock;
  clock.now_ = kEpoch + 5 * kPeriod;
  g_cycles_before_signal = 2000;
  ControlConfig control;
  ControlLoop loop(rig.cycle, control, clock, nullptr, &rig.log, &fake_signal);
  RunOutcome outcome = RunOutcome::kRunning;
  const std::size_t allocations = fidseek::test::count_allocations([&] { outcome = loop.run(); });
  CHECK(outcome == RunOutcome::kSignalled);
  CHECK(loop.statistics().cycles() == 2000);
  CHECK(allocations == 0);
}

namespace {

struct LoopOnItsThread {
  ControlLoop* loop = nullptr;
  RunOutcome outcome = RunOutcome::kRunning;
  std::size_t allocations = 0;
};

void run_counted(void* p) {
  LoopOnItsThread& t = *static_cast<LoopOnItsThread*>(p);
  t.allocations = fidseek::test::count_allocations([&] { t.outcome = t.loop->run(); });
}

}  // namespace

SCENARIO("the whole loop on its real-time thread, jitter quantiles included, allocates nothing") {
  Rig rig;
  REQUIRE(rig.run(0, 5) == RunOutcome::kRunning);
  ScriptedClock clock;
  clock.now_ = kEpoch + 5 * kPeriod;
  clock.late_at = 1000;  // one wake-up 3 ms late: one period of 13 ms, the next of 7 ms
  clock.late_by = 0.003;
  g_cycles_before_signal = 2000;
  ControlConfig control;
  ControlLoop loop(rig.cycle, control, clock, nullptr, &rig.log, &fake_signal);
  RealtimeConfig realtime;  // enabled: its own thread, SCHED_FIFO where the system allows it
  RealtimeReport report;
  LoopOnItsThread t{&loop};
  run_realtime(realtime, report, &run_counted, &t);
  CHECK(t.outcome == RunOutcome::kSignalled);
  CHECK(loop.statistics().cycles() == 2000);
  // 1999 periods, two of them 3 ms off: p99 (rank 1980) is in the first 10 us bin, the rank
  // 1999 one is the maximum.
  CHECK(loop.statistics().jitter_quantile(0.99) <= CycleStatistics::kJitterBinWidth);
  CHECK_THAT(loop.statistics().jitter_quantile(0.9995), Catch::Matchers::WithinAbs(0.003, 1e-9));
  CHECK_THAT(loop.statistics().jitter_max(), Catch::Matchers::WithinAbs(0.003, 1e-9));
  CHECK(t.allocations == 0);
}
