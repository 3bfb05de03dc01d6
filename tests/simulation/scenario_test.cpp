// Scenario files: the paper's set-up read from simulation/scenarios/paper.toml, and errors that
// name the file, the line and the key.
#include "simulation/world/scenario.hpp"

#include <catch2/catch.hpp>
#include <string>

using fidseek::Vec2;
using fidseek::sim::load_scenario;
using fidseek::sim::parse_scenario;
using fidseek::sim::Scenario;
using fidseek::sim::ScenarioError;

namespace {

const std::string kSourceDir = FIDSEEK_SOURCE_DIR;

// The message of the ScenarioError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    (void)parse_scenario(text, "bad.toml");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

SCENARIO("the paper's scenario file holds the paper's set-up") {
  const Scenario s = load_scenario(kSourceDir + "/simulation/scenarios/paper.toml");
  THEN("table 1 fiducials") {
    const double x[] = {0.94, 1.14, 1.37, 1.57, 1.82, 2.00};
    const double y[] = {0.34, 0.32, 0.37, 0.32, 0.34, 0.32};
    REQUIRE(s.world.fiducials.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
      REQUIRE(s.world.fiducials[i] == Vec2(x[i], y[i]));
    }
  }
  THEN("12.7 x 66.7 mm collimators") {
    REQUIRE(s.world.collimator.inner_diameter == 0.0127);
    REQUIRE(s.world.collimator.height == 0.0667);
  }
  THEN("speeds 1 to 3 cm/s in 0.25 cm/s steps, heading 0, 10 repetitions") {
    REQUIRE(s.experiment.speeds.size() == 9);
    for (std::size_t k = 0; k < 9; ++k) {
      REQUIRE(s.experiment.speeds[k] == Approx(0.01 + 0.0025 * static_cast<double>(k)));
    }
    REQUIRE(s.experiment.heading == 0.0);
    REQUIRE(s.experiment.repetitions == 10);
  }
  THEN("n_i = 5, gamma = 14 mm, Sigma_ww = 1e-4 diag(3, 2, 3, 2), Sigma_vv = 1e-4 diag(1.8, 1.8)") {
    REQUIRE(s.search.planning_iterations == 5);
    REQUIRE(s.search.grid_pitch == 0.014);
    REQUIRE(s.search.process_noise == Eigen::Vector4d(3e-4, 2e-4, 3e-4, 2e-4));
    REQUIRE(s.search.observation_noise == Vec2(1.8e-4, 1.8e-4));
  }
  THEN("spiral R = 4 cm, dphi = pi / 5, pitch 12 mm") {
    REQUIRE(s.search.spiral_radius == 0.04);
    REQUIRE(s.search.spiral_angle_step == Approx(3.14159265358979 / 5.0).epsilon(1e-12));
    REQUIRE(s.search.spiral_pitch == 0.012);
  }
  THEN("the start error is 99 % inside 1 cm: sigma = 1 cm / sqrt(2 ln 100) = 3.3 mm") {
    REQUIRE(s.world.base_errors.start_position_sigma == 0.0033);
    REQUIRE(s.world.physics_step == 0.001);
    REQUIRE(s.world.response_time == 0.001);
  }
  THEN("the file and the built-in paper defaults agree") {
    const Scenario d = fidseek::sim::paper_scenario();
    REQUIRE(d.world.fiducials.size() == s.world.fiducials.size());
    REQUIRE(d.experiment.speeds == s.experiment.speeds);
    REQUIRE(d.world.base_errors.heading_error_sigma == s.world.base_errors.heading_error_sigma);
    REQUIRE(d.world.base_errors.speed_scale_sigma == s.world.base_errors.speed_scale_sigma);
    REQUIRE(d.world.base_errors.speed_jitter_sigma == s.world.base_errors.speed_jitter_sigma);
    REQUIRE(d.world.base_errors.heading_jitter_sigma == s.world.base_errors.heading_jitter_sigma);
    REQUIRE(d.world.joint_offset_sigma == s.world.joint_offset_sigma);
    REQUIRE(d.world.arm.acceleration == s.world.arm.acceleration);
    REQUIRE(d.world.beam.radius == s.world.beam.radius);
    REQUIRE(d.arm.mount == s.arm.mount);
    REQUIRE(d.arm.settle_time == s.arm.settle_time);
  }
}

SCENARIO("the short test scenario overrides only what it names") {
  const Scenario s = load_scenario(kSourceDir + "/tests/simulation/two_close_fiducials.toml");
  REQUIRE(s.world.fiducials.size() == 2);
  REQUIRE(s.world.fiducials[1] == Vec2(0.40, 0.31));
  REQUIRE(s.experiment.speeds.size() == 1);
  REQUIRE(s.experiment.speeds[0] == 0.02);
  REQUIRE(s.experiment.repetitions == 1);
  REQUIRE(s.experiment.seed == 7);
  REQUIRE(s.world.collimator.height == 0.0667);
}

SCENARIO("a bad scenario is refused with the file, the line and the key") {
  WHEN("a survey's error is more than 0.1 rad") {
    const std::string message = error_of("[survey]\nlean_error_sigma_rad = 0.2\n");
    THEN("the key and the bound are named") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:2:"));
      REQUIRE_THAT(message, Catch::Contains("'survey.lean_error_sigma_rad'"));
      REQUIRE_THAT(message, Catch::Contains("expected 0 to 0.1 rad"));
    }
  }
  WHEN("a survey does not say how wrong it is") {
    const std::string message = error_of("[survey]\n");
    THEN("the missing key is named, not taken as an exact survey") {
      REQUIRE_THAT(message, Catch::Contains("'survey.lean_error_sigma_rad'"));
      REQUIRE_THAT(message, Catch::Contains("found none"));
    }
  }
  WHEN("a number is given as a string") {
    const std::string message = error_of("[base]\nspeed_scale_sigma = \"small\"\n");
    THEN("the message names bad.toml line 2, base.speed_scale_sigma and what was expected") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:2:"));
      REQUIRE_THAT(message, Catch::Contains("'base.speed_scale_sigma'"));
      REQUIRE_THAT(message, Catch::Contains("expected a number >= 0, found \"small\""));
    }
  }
  WHEN("a key is misspelt") {
    const std::string message =
        error_of("[sensor]\nbeam_radius_m = 0.001\nresponse_time = 0.001\n");
    THEN("it is reported as unknown on its line, with the keys that exist") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:3:"));
      REQUIRE_THAT(message, Catch::Contains("'sensor.response_time'"));
      REQUIRE_THAT(message, Catch::Contains("unknown key"));
      REQUIRE_THAT(message, Catch::Contains("response_time_s"));
      REQUIRE_THAT(message, Catch::Contains("did you mean 'response_time_s'?"));
    }
  }
  WHEN("a sigma is negative") {
    const std::string message = error_of("\n\n[arm]\njoint_offset_sigma_rad = -0.1\n");
    THEN("the range is named") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:4:"));
      REQUIRE_THAT(message, Catch::Contains("'arm.joint_offset_sigma_rad'"));
      REQUIRE_THAT(message, Catch::Contains("expected a number >= 0"));
    }
  }
  WHEN("a search point has no settle") {
    const std::string message = error_of("[arm]\nsettle_time_s = 0.0\n");
    THEN("it is refused: the bayesian plans would score the tool's present aim as free") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:2:"));
      REQUIRE_THAT(message, Catch::Contains("'arm.settle_time_s'"));
      REQUIRE_THAT(message, Catch::Contains("expected a number > 0, found 0"));
    }
  }
  WHEN("the fiducial arrays differ in length") {
    const std::string message = error_of("[fiducials]\nx_m = [0.1, 0.2]\ny_m = [0.3]\n");
    THEN("the second array is named with the count expected") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:3:"));
      REQUIRE_THAT(message, Catch::Contains("'fiducials.y_m'"));
      REQUIRE_THAT(message, Catch::Contains("expected 2 numbers"));
    }
  }
  WHEN("the search noise has the wrong number of entries") {
    const std::string message = error_of("[search]\nprocess_noise_diag = [1.0, 2.0]\n");
    THEN("the size is named") {
      REQUIRE_THAT(message, Catch::Contains("'search.process_noise_diag'"));
      REQUIRE_THAT(message, Catch::Contains("expected an array of 4 numbers, found 2"));
    }
  }
  WHEN("the TOML itself is broken") {
    const std::string message = error_of("[base]\nacceleration_m_s2 = 0.3\nspeed_scale_sigma = \n");
    THEN("toml++'s position is passed on") {
      REQUIRE_THAT(message, Catch::StartsWith("bad.toml:3:"));
    }
  }
  WHEN("an unknown section appears") {
    const std::string message = error_of("[sensors]\nbeam_radius_m = 0.001\n");
    THEN("it is named") {
      REQUIRE_THAT(message, Catch::Contains("bad.toml:1:"));
      REQUIRE_THAT(message, Catch::Contains("'sensors'"));
    }
  }
  WHEN("the file does not exist") {
    THEN("the path is named") {
      REQUIRE_THROWS_WITH(load_scenario("/nonexistent/paper.toml"),
                          Catch::Contains("/nonexistent/paper.toml"));
    }
  }
}

SCENARIO("[arm] servo_models takes MX Model Numbers only") {
  CHECK(fidseek::sim::paper_scenario().world.servo_models[0] == 29);
  CHECK(parse_scenario("[arm]\nservo_models = [320, 320, 310, 310, 310, 29, 29, 29]\n", "m.toml")
            .world.servo_models[2] == 310);
  CHECK(error_of("[arm]\nservo_models = [29, 29, 29, 29, 29, 29, 29, 12]\n") ==
        "bad.toml:2:16: key 'arm.servo_models': expected MX Model Numbers (29 MX-28, 310 MX-64, "
        "320 MX-106), entry 7 is 12");
}

SCENARIO("the scenario reader refuses the inputs that reach toml++'s defects") {
  CHECK(error_of("x\xc3\xa9 = 1\n") ==
        "bad.toml:1:2: character U+00E9 outside a string or comment (TOML allows only ASCII "
        "there)");
  CHECK(error_of("[=") == "bad.toml:1:2: table header: expected a table name after '['");
}

SCENARIO("a speed range that gives too many speeds is refused, not allocated or wrapped") {
  // (1e7 - 0.01) / 0.01 + 1 = 1e9 speeds (8 GB of doubles); 3e7 / 0.01 = 3e9 overflows an int.
  THEN("max 1e7 m/s in steps of 0.01 names the step key and the count") {
    CHECK(error_of("[experiment]\nspeed_min_m_s = 0.01\nspeed_max_m_s = 1e7\n"
                   "speed_step_m_s = 0.01\n") ==
          "bad.toml:4:18: key 'experiment.speed_step_m_s': speed_min_m_s 0.01 to speed_max_m_s "
          "1e+07 in steps of 0.01 gives 1e+09 speeds; at most 1000");
  }
  THEN("max 3e7 m/s is refused too, never an empty list") {
    CHECK(error_of("[experiment]\nspeed_min_m_s = 0.01\nspeed_max_m_s = 3e7\n"
                   "speed_step_m_s = 0.01\n")
              .find("gives 3e+09 speeds; at most 1000") != std::string::npos);
  }
  THEN("max inf is refused as a number before any count is made") {
    CHECK(error_of("[experiment]\nspeed_max_m_s = inf\n") ==
          "bad.toml:2:17: key 'experiment.speed_max_m_s': expected a finite number, found inf");
  }
  THEN("1000 speeds exactly are accepted") {
    const Scenario s = parse_scenario(
        "[experiment]\nspeed_min_m_s = 0.001\nspeed_max_m_s = 1.0\nspeed_step_m_s = 0.001\n",
        "ok.toml");
    CHECK(s.experiment.speeds.size() == 1000);
  }
}
