// Base motion: exact kinematics without noise, the stated error statistics with it.
#include "simulation/world/base_motion.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

using fidseek::Vec2;
using fidseek::sim::BaseDynamics;
using fidseek::sim::BaseErrorModel;
using fidseek::sim::BaseMotion;
using fidseek::sim::BasePose;

namespace {

BaseErrorModel no_errors() {
  BaseErrorModel e;
  e.start_position_sigma = 0.0;
  e.heading_error_sigma = 0.0;
  e.speed_scale_sigma = 0.0;
  e.speed_jitter_sigma = 0.0;
  e.heading_jitter_sigma = 0.0;
  return e;
}

void run(BaseMotion& base, double seconds, double h) {
  const auto steps = static_cast<long>(std::lround(seconds / h));
  for (long k = 0; k < steps; ++k) {
    base.step(h);
  }
}

}  // namespace

SCENARIO("without noise the base follows the commanded line exactly") {
  BaseDynamics dynamics;
  dynamics.acceleration = 0.3;
  GIVEN("a base at rest at the origin, commanded to 2 cm/s at heading 0") {
    BaseMotion base(dynamics, no_errors(), BasePose{}, 7);
    base.command(0.02, 0.0);
    WHEN("it has accelerated for 40 ms (the ramp takes v / a = 66.7 ms)") {
      run(base, 0.04, 0.001);
      THEN("x = a t^2 / 2 = 0.24 mm and v = a t = 12 mm/s") {
        REQUIRE(base.true_pose().position.x() == Approx(0.3 * 0.04 * 0.04 / 2.0).epsilon(1e-9));
        REQUIRE(base.wheel_speed() == Approx(0.012).epsilon(1e-9));
      }
    }
    WHEN("it has driven for 10 s and for 100 s") {
      run(base, 10.0, 0.001);
      const BasePose at_10 = base.true_pose();
      run(base, 90.0, 0.001);
      const BasePose at_100 = base.true_pose();
      THEN("x = v t - v^2 / (2 a), y = 0, and odometry agrees with the truth") {
        // v^2 / (2 a) = 0.0004 / 0.6 = 0.66667 mm.
        REQUIRE(at_10.position.x() == Approx(0.2 - 0.0004 / 0.6).epsilon(1e-9));
        REQUIRE(at_100.position.x() == Approx(2.0 - 0.0004 / 0.6).epsilon(1e-9));
        REQUIRE(at_100.position.y() == 0.0);
        REQUIRE(at_100.heading == 0.0);
        REQUIRE(base.odometry().position.x() == Approx(at_100.position.x()).epsilon(1e-12));
        REQUIRE(base.true_velocity().x() == Approx(0.02).epsilon(1e-9));
      }
    }
  }
  GIVEN("a base started at (0.5, -0.2) heading 30 deg and commanded along it at 3 cm/s") {
    const double heading = 3.14159265358979323846 / 6.0;
    BaseMotion base(dynamics, no_errors(), BasePose{Vec2(0.5, -0.2), heading}, 7);
    base.command(0.03, heading);
    WHEN("it has driven for 20 s in 2 ms steps") {
      run(base, 20.0, 0.002);
      THEN("it is d = 0.6 - 0.0009 / 0.6 m along (cos 30, sin 30) from the start") {
        const double d = 0.6 - 0.0009 / 0.6;
        REQUIRE(base.true_pose().position.x() == Approx(0.5 + d * std::sqrt(3.0) / 2.0));
        REQUIRE(base.true_pose().position.y() == Approx(-0.2 + d * 0.5));
      }
    }
  }
  GIVEN("a base commanded to stop after 5 s at 1 cm/s") {
    BaseMotion base(dynamics, no_errors(), BasePose{}, 7);
    base.command(0.01, 0.0);
    run(base, 5.0, 0.001);
    base.command(0.0, 0.0);
    run(base, 5.0, 0.001);
    THEN("it stands at v t_stop - v^2 / (2 a) + v^2 / (2 a) = 5 cm") {
      REQUIRE(base.true_pose().position.x() == Approx(0.05).epsilon(1e-9));
      REQUIRE(base.wheel_speed() == 0.0);
    }
  }
}

SCENARIO("the per-run errors separate the truth from the odometry as modelled") {
  BaseDynamics dynamics;
  GIVEN("only a speed-scale error") {
    BaseErrorModel errors = no_errors();
    errors.speed_scale_sigma = 0.005;
    BaseMotion base(dynamics, errors, BasePose{}, 99);
    base.command(0.02, 0.0);
    run(base, 30.0, 0.001);
    THEN("true distance = odometry distance x (1 + s)") {
      const double s = base.run_errors().speed_scale_error;
      REQUIRE(s != 0.0);
      REQUIRE(base.true_pose().position.x() ==
              Approx(base.odometry().position.x() * (1.0 + s)).epsilon(1e-12));
    }
  }
  GIVEN("only a heading error") {
    BaseErrorModel errors = no_errors();
    errors.heading_error_sigma = 0.0026;
    BaseMotion base(dynamics, errors, BasePose{}, 99);
    base.command(0.02, 0.0);
    run(base, 30.0, 0.001);
    THEN("the truth runs along the erred heading while odometry stays on the x axis") {
      const double e = base.run_errors().heading_error;
      const double d = base.odometry().position.x();
      REQUIRE(e != 0.0);
      REQUIRE(base.odometry().position.y() == 0.0);
      REQUIRE(base.true_pose().position.x() == Approx(d * std::cos(e)).epsilon(1e-12));
      REQUIRE(base.true_pose().position.y() == Approx(d * std::sin(e)).epsilon(1e-9));
    }
  }
}

SCENARIO("the start-position error has the stated spread over many seeds") {
  GIVEN("the paper's sigma of 3.3 mm per axis, 4000 seeds") {
    const BaseErrorModel errors;  // defaults: the paper's scenario
    constexpr int kRuns = 4000;
    double sum_x = 0.0, sum_y = 0.0, sum_xx = 0.0, sum_yy = 0.0;
    int inside_1cm = 0;
    for (int k = 0; k < kRuns; ++k) {
      const BaseMotion base(BaseDynamics{}, errors, BasePose{},
                            static_cast<std::uint64_t>(1000 + k));
      const Vec2 e = base.true_pose().position - base.odometry().position;
      sum_x += e.x();
      sum_y += e.y();
      sum_xx += e.x() * e.x();
      sum_yy += e.y() * e.y();
      inside_1cm += e.norm() <= 0.01 ? 1 : 0;
    }
    THEN("the means are 0 and the sigmas 3.3 mm, and 99 % lie inside 1 cm") {
      // Standard error of the mean: 3.3 mm / sqrt(4000) = 0.052 mm; accept 4 of them.
      REQUIRE(std::abs(sum_x / kRuns) < 0.00021);
      REQUIRE(std::abs(sum_y / kRuns) < 0.00021);
      // Standard error of a sigma estimate: sigma / sqrt(2 N) = 1.1 %; accept 5 %.
      REQUIRE(std::sqrt(sum_xx / kRuns) == Approx(0.0033).epsilon(0.05));
      REQUIRE(std::sqrt(sum_yy / kRuns) == Approx(0.0033).epsilon(0.05));
      // P(|e| <= 1 cm) = 1 - exp(-0.01^2 / (2 * 0.0033^2)) = 0.9899; binomial sd 0.16 %.
      const double fraction = static_cast<double>(inside_1cm) / kRuns;
      REQUIRE(fraction > 0.984);
      REQUIRE(fraction < 0.996);
    }
  }
}

SCENARIO("the velocity jitter is a Gauss-Markov process with the stated sigma and tau") {
  GIVEN("speed jitter sigma 0.3 mm/s, tau 0.5 s, sampled at the start and after 0.5 s") {
    BaseErrorModel errors = no_errors();
    errors.speed_jitter_sigma = 0.0003;
    errors.speed_jitter_tau = 0.5;
    constexpr int kRuns = 2000;
    double sum_start = 0.0, sum_end = 0.0, sum_cross = 0.0;
    for (int k = 0; k < kRuns; ++k) {
      BaseMotion base(BaseDynamics{}, errors, BasePose{}, static_cast<std::uint64_t>(k));
      base.command(0.02, 0.0);  // jitter is a rolling effect: the wheels must turn
      const double start = base.speed_jitter();
      run(base, 0.5, 0.01);  // the discretisation is exact for any step, here 10 ms
      const double end = base.speed_jitter();
      sum_start += start * start;
      sum_end += end * end;
      sum_cross += start * end;
    }
    THEN("both spreads are 0.3 mm/s (standard error 1.6 %, accept 6 %)") {
      REQUIRE(std::sqrt(sum_start / kRuns) == Approx(0.0003).epsilon(0.06));
      REQUIRE(std::sqrt(sum_end / kRuns) == Approx(0.0003).epsilon(0.06));
    }
    THEN("the correlation over one tau is exp(-1) = 0.368 (standard error 0.02, accept 0.07)") {
      const double correlation = sum_cross / std::sqrt(sum_start * sum_end);
      REQUIRE(correlation == Approx(0.3679).margin(0.07));
    }
  }
}

SCENARIO("a base at rest does not creep: the jitter acts only while the wheels roll") {
  GIVEN(
      "the paper's jitter (0.3 mm/s, 0.02 deg) and a base that drove 1 s at 2 cm/s, then stopped") {
    BaseErrorModel errors = no_errors();
    errors.speed_jitter_sigma = 0.0003;
    errors.heading_jitter_sigma = 0.00035;
    BaseMotion base(BaseDynamics{}, errors, BasePose{}, 11);
    base.command(0.02, 0.0);
    run(base, 1.0, 0.01);
    base.command(0.0, 0.0);
    run(base, 1.0, 0.01);  // the 2 cm/s ramp down takes 67 ms
    REQUIRE(base.wheel_speed() == 0.0);
    const BasePose stopped = base.true_pose();
    const double jitter = base.speed_jitter();
    WHEN("it stands for 60 s") {
      run(base, 60.0, 0.01);
      THEN("its position and heading are exactly those it stopped at, and nothing moves") {
        // Rolling, the same jitter integrated over 60 s would wander by about
        // sigma sqrt(2 tau t) = 0.3 mm/s * sqrt(60 s^2) = 2.3 mm.
        CHECK(base.true_pose().position == stopped.position);
        CHECK(base.true_pose().heading == stopped.heading);
        CHECK(base.true_velocity() == Vec2::Zero());
        CHECK(base.speed_jitter() == jitter);
      }
      AND_WHEN("it drives on") {
        base.command(0.02, 0.0);
        run(base, 1.0, 0.01);
        THEN("the jitter moves again") { CHECK(base.speed_jitter() != jitter); }
      }
    }
  }
}

SCENARIO("a base that has turned in place, across +-pi and past whole turns, rests when it stops") {
  GIVEN("2000 bases with the paper's jitter, each turned in place to 6 random headings") {
    BaseErrorModel errors = no_errors();
    errors.speed_jitter_sigma = 0.0003;
    errors.heading_jitter_sigma = 0.00035;
    std::mt19937_64 draw(5);
    std::uniform_real_distribution<double> heading(-4.0 * 3.14159265358979323846,
                                                   4.0 * 3.14159265358979323846);
    int crept = 0;
    for (int k = 0; k < 2000; ++k) {
      BaseMotion base(BaseDynamics{}, errors, BasePose{}, static_cast<std::uint64_t>(k));
      for (int turn = 0; turn < 6; ++turn) {
        base.command(0.0, heading(draw));
        run(base, 2.0, 0.01);  // pi at 1.74 rad/s takes 1.8 s
      }
      const BasePose stopped = base.true_pose();
      run(base, 1.0, 0.01);
      if (!(base.true_pose().position == stopped.position) ||
          base.true_pose().heading != stopped.heading) {
        ++crept;
      }
    }
    THEN("none of them creeps or turns once the turn is over") { CHECK(crept == 0); }
  }
}
