// The world: edges with the right timestamps along continuous motion, determinism from the seed,
// no allocation while stepping.
#include "simulation/world/world.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "tests/simulation/gantry_kinematics.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using fidseek::sim::JointVector;
using fidseek::sim::SensorEdge;
using fidseek::sim::StepResult;
using fidseek::sim::StepStatus;
using fidseek::sim::World;
using fidseek::sim::WorldConfig;
using fidseek::sim::test::GantryKinematics;

namespace {

constexpr double kPi = 3.14159265358979323846;

WorldConfig noiseless_world() {
  WorldConfig config;
  config.base_errors.start_position_sigma = 0.0;
  config.base_errors.heading_error_sigma = 0.0;
  config.base_errors.speed_scale_sigma = 0.0;
  config.base_errors.speed_jitter_sigma = 0.0;
  config.base_errors.heading_jitter_sigma = 0.0;
  config.joint_offset_sigma = 0.0;
  config.base.acceleration = 0.3;
  config.beam.radius = 0.001;
  config.response_time = 0.001;
  return config;
}

// Gantry joints: tool at (x, y, z) in B, tilted by `tilt` toward +x.
JointVector tool_at(double x, double y, double z, double tilt = 0.0) {
  JointVector q = JointVector::Zero();
  q << x, y, z, tilt, 0.0, 0.0, 0.0;
  return q;
}

std::vector<SensorEdge> drive(World& world, double seconds) {
  std::vector<SensorEdge> edges;
  const auto steps = static_cast<long>(std::lround(seconds / 0.001));
  for (long k = 0; k < steps; ++k) {
    const StepResult r = world.step(0.001);
    REQUIRE(r.status == StepStatus::kOk);
    edges.insert(edges.end(), r.edges.begin(), r.edges.end());
  }
  return edges;
}

}  // namespace

SCENARIO("the base carries a vertical beam across a collimator") {
  // Tool 0.1 m ahead of the base centre at y = 0.2 m, 0.1 m up; fiducial at (0.3, 0.2). The base
  // starts from rest at 2 cm/s with a = 0.3 m/s^2, so x_b(t) = v t - v^2 / (2 a) after the ramp.
  // The beam is inside R - r_b = 5.35 mm while x_b is in [0.19465, 0.20535] m:
  //   t_on = (0.19465 + 0.0004 / 0.6) / 0.02 = 9.765833 s, t_off = 10.300833 s,
  // and the output follows each by the 1 ms response time.
  GantryKinematics gantry;
  WorldConfig config = noiseless_world();
  (void)config.fiducials.push_back(Vec2(0.3, 0.2));
  GIVEN("a beam pointing straight down") {
    config.initial_joints = tool_at(0.1, 0.2, 0.1);
    World world(config, gantry, 5);
    world.command_base(0.02, 0.0);
    const std::vector<SensorEdge> edges = drive(world, 15.0);
    THEN("one rising and one falling edge, at t_on + 1 ms and t_off + 1 ms") {
      REQUIRE(edges.size() == 2);
      REQUIRE(edges[0].rising);
      REQUIRE(edges[0].time == Approx(9.766833333).margin(1e-6));
      REQUIRE(edges[0].fiducial == 0);
      REQUIRE_FALSE(edges[1].rising);
      REQUIRE(edges[1].time == Approx(10.301833333).margin(1e-6));
      REQUIRE_FALSE(world.sensor_output());
    }
  }
  GIVEN("the beam 6 mm beside the tube axis (beyond 5.35 mm)") {
    config.initial_joints = tool_at(0.1, 0.206, 0.1);
    World world(config, gantry, 5);
    world.command_base(0.02, 0.0);
    THEN("the sensor never fires") { REQUIRE(drive(world, 15.0).empty()); }
  }
  GIVEN("the beam tilted by 10 deg, more than the 9.11 deg acceptance of a 1 mm beam") {
    config.initial_joints = tool_at(0.1, 0.2, 0.1, 10.0 * kPi / 180.0);
    World world(config, gantry, 5);
    world.command_base(0.02, 0.0);
    THEN("the sensor never fires") { REQUIRE(drive(world, 20.0).empty()); }
  }
  GIVEN("the beam tilted by 8 deg toward +x") {
    // The line crosses mid-height (z = H / 2) at x_tool + (0.1 - H / 2) tan(8 deg)
    // = x_tool + 9.3670 mm and the planes z = H and z = 0 at -+ (H / 2) tan(8 deg) = 4.6870 mm
    // from there. Seen while both lie within 5.35 mm of the axis: the mid-height crossing within
    // 5.35 - 4.6870 = 0.6630 mm of 0.3, i.e. x_b in 0.2 - 0.0093670 +- 0.0006630 m.
    config.initial_joints = tool_at(0.1, 0.2, 0.1, 8.0 * kPi / 180.0);
    World world(config, gantry, 5);
    world.command_base(0.02, 0.0);
    const std::vector<SensorEdge> edges = drive(world, 15.0);
    THEN("the window shrinks to 2 x 0.6630 mm of travel: 66.3 ms at 2 cm/s") {
      const double x_on = 0.2 - 0.0093670 - 0.0006630;
      const double t_on = (x_on + 0.0004 / 0.6) / 0.02;
      REQUIRE(edges.size() == 2);
      REQUIRE(edges[0].time == Approx(t_on + 0.001).margin(2e-5));
      REQUIRE(edges[1].time - edges[0].time == Approx(0.066296).margin(2e-5));
    }
  }
}

SCENARIO("the arm sweeps the beam across a standing base's collimator") {
  // Base at rest; fiducial at (0.2, 0.1). The gantry moves the tool from x = 0.15 to 0.25 at
  // 0.05 m/s with 4 m/s^2 ramps (12.5 ms, 0.3125 mm each). From x = 0.15 the tool cruises after
  // the ramp: x(t) = 0.15 + 0.05 t - 0.05^2 / (2 * 4). The beam is on between
  // x = 0.2 -+ 0.00535: t_on = (0.04465 + 0.0003125) / 0.05 = 0.899250 s,
  // t_off = (0.05535 + 0.0003125) / 0.05 = 1.113250 s.
  GantryKinematics gantry;
  WorldConfig config = noiseless_world();
  (void)config.fiducials.push_back(Vec2(0.2, 0.1));
  config.arm.acceleration = 4.0;
  config.initial_joints = tool_at(0.15, 0.1, 0.1);
  World world(config, gantry, 3);
  world.command_arm(tool_at(0.25, 0.1, 0.1), JointVector::Constant(0.05));
  const std::vector<SensorEdge> edges = drive(world, 3.0);
  THEN("the edges are at t_on + 1 ms and t_off + 1 ms, between the samples") {
    REQUIRE(edges.size() == 2);
    REQUIRE(edges[0].time == Approx(0.900250).margin(1e-6));
    REQUIRE(edges[1].time == Approx(1.114250).margin(1e-6));
    REQUIRE(world.joints()(0) == 0.25);
  }
}

namespace {

// A scripted mission with every noise source on: the base creeps at 2 mm/s and the arm rasters
// the tool over the first of two tubes, rows 4 mm apart from the centre outward to +-12 mm (so
// some row passes within 2 mm of the axis for any start error up to 10 mm). Returns every
// state sample.
struct Trace {
  std::vector<double> samples;
  std::vector<SensorEdge> edges;
};

Trace scripted_run(std::uint64_t seed, bool gating = true) {
  GantryKinematics gantry;
  WorldConfig config;  // paper noise
  config.proximity_gating = gating;
  (void)config.fiducials.push_back(Vec2(0.05, 0.25));
  (void)config.fiducials.push_back(Vec2(0.30, 0.25));
  World world(config, gantry, seed);
  Trace trace;
  std::vector<JointVector> goals;
  for (const int row : {0, 1, -1, 2, -2, 3, -3}) {
    const double y = 0.25 + 0.004 * row;
    goals.push_back(tool_at(0.08, y, 0.1));
    goals.push_back(tool_at(0.0, y, 0.1));
  }
  std::size_t next_goal = 0;
  world.command_base(0.002, 0.0);
  for (int k = 0; k < 25000; ++k) {
    if (!world.arm_moving() && next_goal < goals.size()) {
      world.command_arm(goals[next_goal++], JointVector::Constant(0.05));
    }
    const StepResult r = world.step(0.001);
    trace.edges.insert(trace.edges.end(), r.edges.begin(), r.edges.end());
    trace.samples.push_back(world.time());
    trace.samples.push_back(world.true_base_pose().position.x());
    trace.samples.push_back(world.true_base_pose().position.y());
    trace.samples.push_back(world.true_base_pose().heading);
    trace.samples.push_back(world.odometry().position.x());
    trace.samples.push_back(world.odometry().position.y());
    for (int j = 0; j < 7; ++j) {
      trace.samples.push_back(world.joints()(j));
    }
    trace.samples.push_back(world.beam().origin.x());
    trace.samples.push_back(world.beam().origin.y());
  }
  return trace;
}

bool identical(const Trace& a, const Trace& b) {
  if (a.samples.size() != b.samples.size() || a.edges.size() != b.edges.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    if (std::memcmp(&a.edges[i].time, &b.edges[i].time, sizeof(double)) != 0 ||
        a.edges[i].rising != b.edges[i].rising || a.edges[i].fiducial != b.edges[i].fiducial) {
      return false;
    }
  }
  return std::memcmp(a.samples.data(), b.samples.data(), a.samples.size() * sizeof(double)) == 0;
}

}  // namespace

SCENARIO("one seed gives one run") {
  GIVEN("the same scripted mission run twice with seed 42 and once with seed 43") {
    const Trace first = scripted_run(42);
    const Trace again = scripted_run(42);
    const Trace other = scripted_run(43);
    THEN("the same seed reproduces every sample and edge bit for bit") {
      REQUIRE_FALSE(first.edges.empty());
      REQUIRE(first.edges.size() % 2 == 0);
      REQUIRE(identical(first, again));
    }
    THEN("another seed gives another run") { REQUIRE_FALSE(identical(first, other)); }
    THEN("skipping the optics far from the tubes changes nothing") {
      REQUIRE(identical(first, scripted_run(42, false)));
    }
  }
}

SCENARIO("the per-run errors reach the true beam") {
  GantryKinematics gantry;
  WorldConfig config;  // paper noise
  config.initial_joints = tool_at(0.1, 0.2, 0.1);
  const World world(config, gantry, 11);
  THEN("the beam starts at the start error plus the gantry's offset-shifted tool point") {
    const Vec2 start = world.true_base_pose().position;
    const double heading = world.true_base_pose().heading;
    const double tx = 0.1 + world.joint_offsets()(0);
    const double ty = 0.2 + world.joint_offsets()(1);
    REQUIRE(world.joint_offsets().norm() > 0.0);
    REQUIRE(world.beam().origin.x() ==
            Approx(start.x() + std::cos(heading) * tx - std::sin(heading) * ty));
    REQUIRE(world.beam().origin.y() ==
            Approx(start.y() + std::sin(heading) * tx + std::cos(heading) * ty));
    REQUIRE(world.odometry().position == Vec2::Zero());
  }
}

SCENARIO("stepping is allocation-free and refuses nonsense durations") {
  // Noise that draws random numbers every step (jitter) and per run (speed scale) is on; the
  // start and joint offsets are off so the pass over the tube is certain.
  GantryKinematics gantry;
  WorldConfig config;
  config.base_errors.start_position_sigma = 0.0;
  config.base_errors.heading_error_sigma = 0.0;
  config.joint_offset_sigma = 0.0;
  (void)config.fiducials.push_back(Vec2(0.2, 0.2));
  config.initial_joints = tool_at(0.0, 0.2, 0.1);
  World world(config, gantry, 8);
  world.command_base(0.03, 0.0);
  world.command_arm(tool_at(0.5, 0.2, 0.1), JointVector::Constant(0.1));
  std::size_t edges = 0;
  bool all_ok = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int k = 0; k < 6000; ++k) {
      const StepResult r = world.step(0.001);
      edges += r.edges.size();
      all_ok = all_ok && r.status == StepStatus::kOk;
    }
    const StepResult longer = world.step(0.0105);  // 11 substeps
    edges += longer.edges.size();
    all_ok = all_ok && longer.status == StepStatus::kOk;
  });
  THEN("6 s of base and arm motion with a fiducial pass allocate nothing") {
    REQUIRE(all_ok);
    REQUIRE(edges == 2);
    REQUIRE(allocations == 0);
    REQUIRE(world.time() == Approx(6.0105).margin(1e-9));
  }
  THEN("zero, negative and non-finite durations advance nothing") {
    const double before = world.time();
    REQUIRE(world.step(0.0).status == StepStatus::kBadDuration);
    REQUIRE(world.step(-0.001).status == StepStatus::kBadDuration);
    REQUIRE(world.step(std::nan("")).status == StepStatus::kBadDuration);
    REQUIRE(world.time() == before);
  }
}
