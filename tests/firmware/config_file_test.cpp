#include "firmware/config_file.hpp"

#include <catch2/catch.hpp>
#include <string>

using fidseek::firmware::apply_overrides;
using fidseek::firmware::ConfigError;
using fidseek::firmware::ConfigOverrides;
using fidseek::firmware::FirmwareConfig;
using fidseek::firmware::load_config_file;
using fidseek::firmware::load_config_text;

namespace {

// A layout line every test file needs (the fiducials have no default).
const std::string kLayout = "[fiducials]\nx_m = [0.5]\ny_m = [0.3]\n";

// The message load_config_text throws for `text`, or "" if it parsed.
std::string error_for(const std::string& text) {
  try {
    static_cast<void>(load_config_text(text, "bad.toml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

SCENARIO("the example configuration parses with the documented values") {
  const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.example.toml");
  // Reference values: reference/pioneer-arcos.md and reference/cyton-dynamixel.md ("Bus"),
  // paper table 1.
  CHECK(c.pioneer.port == "/dev/fidseek-pioneer");
  CHECK(c.pioneer.baud == 9600);
  CHECK(c.cyton.device == "/dev/fidseek-cyton");
  CHECK(c.cyton.baud == 1000000);
  CHECK(c.cyton.joints[0].init == 2037);
  CHECK(c.cyton.joints[0].min == 323);
  CHECK(c.cyton.joints[0].max == 3751);
  CHECK(c.cyton.joints[6].init == 2040);
  CHECK(c.cyton.gripper.init == 1902);
  CHECK(c.sensor.kind == fidseek::drivers::SensorInputKind::kGpio);
  CHECK(c.sensor.gpio.chip_path == "/dev/gpiochip0");
  REQUIRE(c.mission.fiducials.size() == 6);
  CHECK(c.mission.fiducials[0].x() == 0.94);
  CHECK(c.mission.fiducials[2].y() == 0.37);
  CHECK(c.mission.fiducials[5].x() == 2.00);
  CHECK(c.mission.method == fidseek::mission::SearchMethod::kStochastic);
  CHECK(c.mission.base_speed == 0.02);
  CHECK(c.mission.filter.process_noise(1, 1) == 2.0e-4);
  CHECK(c.mission.filter.measurement_noise(0, 0) == 1.8e-4);
  CHECK(c.mission.arm.mount.y == 0.10);
  CHECK(c.control.rate_hz == 100.0);
  CHECK(c.log.dir == "/var/lib/fidseek/runs");
}

SCENARIO("the simulator configuration parses and uses the sensor socket") {
  const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.sim.toml");
  CHECK(c.sensor.kind == fidseek::drivers::SensorInputKind::kSocket);
  CHECK(c.sensor.socket.socket_path == "/tmp/fidseek-sim/sensor.sock");
  CHECK(c.pioneer.port == "/tmp/fidseek-sim/pioneer");
}

SCENARIO("each kind of bad input names file:line:column, the key and the expectation") {
  // Columns are counted by hand: 'baud = ' is 7 characters, so a value starts in column 8.
  GIVEN("a string where an integer belongs") {
    CHECK(error_for("[pioneer]\nbaud = \"fast\"\n" + kLayout) ==
          "bad.toml:2:8: key 'pioneer.baud': expected an integer from 9600 to 115200, found "
          "\"fast\"");
  }
  GIVEN("an integer out of range") {
    CHECK(error_for("[cyton]\nbaud = 12\n" + kLayout) ==
          "bad.toml:2:8: key 'cyton.baud': expected an integer from 9600 to 4500000, found 12");
  }
  GIVEN("an arm plate below the deck") {
    // 'mount_m = ' is 10 characters: the array starts in column 11.
    CHECK(error_for("[arm]\nmount_m = [0.0, 0.10, -0.05]\n" + kLayout) ==
          "bad.toml:2:11: key 'arm.mount_m': expected a plate height (third entry) > 0, found "
          "-0.05");
  }
  GIVEN("a misspelt key") {
    CHECK(error_for("[pioneer]\nbuad = 9600\n" + kLayout) ==
          "bad.toml:2:1: key 'pioneer.buad': unknown key (did you mean 'baud'? expected one "
          "of: port, baud, host_stall_s, limits)");
  }
  GIVEN("a method that does not exist") {
    CHECK(error_for(kLayout + "[mission]\nmethod = \"random\"\n") ==
          "bad.toml:5:10: key 'mission.method': expected \"stochastic\" or \"spiral\" or "
          "\"bayesian\" or \"spiral-filter\" or \"bayesian-6dof\" or \"spiral-6dof\", found "
          "\"random\"");
  }
  GIVEN("a negative speed") {
    CHECK(error_for(kLayout + "[mission]\nspeed_m_s = -0.02\n") ==
          "bad.toml:5:13: key 'mission.speed_m_s': expected a number from 0 to 1, found -0.02");
  }
  GIVEN("a calibration array of the wrong length") {
    CHECK(error_for("[cyton.calibration]\ninit_ticks = [1, 2]\n" + kLayout) ==
          "bad.toml:2:14: key 'cyton.calibration.init_ticks': expected an array of 7 integers, "
          "found 2 entries");
  }
  GIVEN("a tick outside 0 .. 4095") {
    CHECK(error_for("[cyton.calibration]\ngripper_ticks = [1902, 360, 5000]\n" + kLayout) ==
          "bad.toml:2:29: key 'cyton.calibration.gripper_ticks': expected an integer from 0 to "
          "4095, found 5000");
  }
  GIVEN("fiducial coordinates of different lengths") {
    CHECK(error_for("[fiducials]\nx_m = [0.5, 0.7]\ny_m = [0.3]\n") ==
          "bad.toml:2:7: key 'fiducials.x_m': expected x_m and y_m of the same length");
  }
  GIVEN("surveyed leans for fewer tubes than the layout has") {
    // 'lean_x_rad = ' is 13 characters: the array starts in column 14.
    CHECK(error_for("[fiducials]\nx_m = [0.5, 0.7]\ny_m = [0.3, 0.3]\nlean_x_rad = [0.1]\n"
                    "lean_y_rad = [0.0]\n") ==
          "bad.toml:4:14: key 'fiducials.lean_x_rad': expected an array of 2 numbers, found 1 "
          "entries");
  }
  GIVEN("surveyed leans across the track only") {
    CHECK(error_for(kLayout + "lean_y_rad = [0.1]\n") ==
          "bad.toml:4:14: key 'fiducials.lean_y_rad': expected lean_x_rad as well: a survey gives "
          "each tube's lean along both axes");
  }
  GIVEN("surveyed leans along one axis only") {
    CHECK(error_for(kLayout + "lean_x_rad = [0.1]\n") ==
          "bad.toml:4:14: key 'fiducials.lean_x_rad': expected lean_y_rad as well: a survey gives "
          "each tube's lean along both axes");
  }
  GIVEN("a surveyed lean past any collimator's acceptance") {
    CHECK(error_for(kLayout + "lean_x_rad = [0.6]\nlean_y_rad = [0.0]\n") ==
          "bad.toml:4:15: key 'fiducials.lean_x_rad': expected a number from -0.5 to 0.5, found "
          "0.6");
  }
  GIVEN("no fiducial layout") {
    CHECK(error_for("[pioneer]\nbaud = 9600\n") ==
          "bad.toml:1:1: key 'fiducials.x_m': expected the fiducial layout ([fiducials] x_m and "
          "y_m), found none");
  }
  GIVEN("a sensor kind that does not exist") {
    CHECK(error_for("[sensor]\nkind = \"usb\"\n" + kLayout) ==
          "bad.toml:2:8: key 'sensor.kind': expected \"gpio\" or \"socket\", found \"usb\"");
  }
  GIVEN("a section that is a value") {
    CHECK(error_for("log = 3\n" + kLayout) == "bad.toml:1:7: key 'log': expected a table, found 3");
  }
  GIVEN("text that is not TOML") {
    const std::string message = error_for("[pioneer\n");
    CHECK(message.rfind("bad.toml:1:", 0) == 0);
    CHECK(message.find("not valid TOML") != std::string::npos);
  }
  GIVEN("a file that does not exist") {
    CHECK_THROWS_WITH(
        load_config_file("/nonexistent/fidseek.toml"),
        "/nonexistent/fidseek.toml: cannot read the configuration file: No such file or "
        "directory");
  }
}

SCENARIO("the command line's device paths and run choices override the file") {
  FirmwareConfig c = load_config_text(kLayout, "ok.toml");
  ConfigOverrides o;
  o.pioneer_port = "/dev/pts/7";
  o.cyton_port = "/dev/pts/8";
  o.sensor_socket = "/tmp/s.sock";
  o.method = "spiral";
  o.speed_m_s = 0.015;
  apply_overrides(o, c);
  CHECK(c.pioneer.port == "/dev/pts/7");
  CHECK(c.cyton.device == "/dev/pts/8");
  CHECK(c.sensor.kind == fidseek::drivers::SensorInputKind::kSocket);
  CHECK(c.sensor.socket.socket_path == "/tmp/s.sock");
  CHECK(c.mission.method == fidseek::mission::SearchMethod::kSpiral);
  CHECK(c.mission.base_speed == 0.015);

  ConfigOverrides bad;
  bad.method = "random";
  CHECK_THROWS_WITH(apply_overrides(bad, c),
                    "--method: expected \"stochastic\", \"spiral\", \"bayesian\", "
                    "\"spiral-filter\", \"bayesian-6dof\" or \"spiral-6dof\", found \"random\"");
}

// [realtime] and pioneer.host_stall_s
SCENARIO("the example file turns real-time operation on with its documented values") {
  const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.example.toml");
  CHECK(c.realtime.enabled);
  CHECK(c.realtime.priority == 80);
  CHECK(c.realtime.lock_memory);
  CHECK(c.realtime.cpu == -1);
  CHECK(c.pioneer.host_stall_s == 0.3);
}

SCENARIO("real-time keys and the host-stall bound are read from the file") {
  GIVEN("a file that sets them all") {
    const FirmwareConfig c = load_config_text(
        kLayout +
            "[pioneer]\nhost_stall_s = 0.75\n"
            "[realtime]\nenabled = false\npriority = 42\nlock_memory = false\ncpu = 1\n",
        "bad.toml");
    THEN("each value arrives") {
      CHECK_FALSE(c.realtime.enabled);
      CHECK(c.realtime.priority == 42);
      CHECK_FALSE(c.realtime.lock_memory);
      CHECK(c.realtime.cpu == 1);
      CHECK(c.pioneer.host_stall_s == 0.75);
    }
  }
  GIVEN("a file without them") {
    const FirmwareConfig c = load_config_text(kLayout, "bad.toml");
    THEN("real time is on (the robot's default) and the client's 0.3 s bound is kept") {
      CHECK(c.realtime.enabled);
      CHECK(c.realtime.priority == 80);
      CHECK(c.pioneer.host_stall_s == 0.3);
    }
  }
}

SCENARIO("bad real-time values name the file, line, key and the range") {
  CHECK(error_for(kLayout + "[realtime]\npriority = 0\n") ==
        "bad.toml:5:12: key 'realtime.priority': expected an integer from 1 to 99, found 0");
  CHECK(error_for(kLayout + "[realtime]\npriority = 100\n") ==
        "bad.toml:5:12: key 'realtime.priority': expected an integer from 1 to 99, found 100");
  CHECK(error_for(kLayout + "[realtime]\ncpu = -2\n") ==
        "bad.toml:5:7: key 'realtime.cpu': expected an integer from -1 to 1023, found -2");
  CHECK(error_for(kLayout + "[realtime]\nenabled = \"yes\"\n") ==
        "bad.toml:5:11: key 'realtime.enabled': expected true or false, found \"yes\"");
  CHECK(error_for(kLayout + "[realtime]\nprio = 80\n") ==
        "bad.toml:5:1: key 'realtime.prio': unknown key (did you mean 'priority'? expected "
        "one of: enabled, priority, lock_memory, cpu)");
  CHECK(error_for(kLayout + "[pioneer]\nhost_stall_s = 2.5\n") ==
        "bad.toml:5:16: key 'pioneer.host_stall_s': expected a number from 0.02 to 1.9, found 2.5");
  // 0.02 s is allowed by the range but is not more than one period at 50 Hz.
  CHECK(error_for(kLayout + "[pioneer]\nhost_stall_s = 0.02\n[control]\nrate_hz = 50\n") ==
        "bad.toml:1:1: key 'pioneer.host_stall_s': expected more than one control period (1 / "
        "control.rate_hz)");
}

SCENARIO("[pioneer.limits] sets the limits the firmware gives the controller") {
  GIVEN("the example file") {
    const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.example.toml");
    CHECK(c.pioneer.limits.max_speed_m_s == 1.0);
    CHECK(c.pioneer.limits.max_turn_rate_rad_s == 1.74);
    CHECK(c.pioneer.limits.decel_m_s2 == 0.3);
  }
  GIVEN("a slower base") {
    const FirmwareConfig c = load_config_text(
        "[pioneer.limits]\nmax_speed_m_s = 0.25\nrot_decel_rad_s2 = 0.5\n" + kLayout, "t.toml");
    CHECK(c.pioneer.limits.max_speed_m_s == 0.25);
    CHECK(c.pioneer.limits.rot_decel_rad_s2 == 0.5);
    CHECK(c.pioneer.limits.accel_m_s2 == 0.3);  // default kept
  }
  GIVEN("a speed above ARIA's P3-DX MaxVelocity") {
    // 'max_speed_m_s = ' is 16 characters: the value starts in column 17.
    CHECK(error_for("[pioneer.limits]\nmax_speed_m_s = 2.5\n" + kLayout) ==
          "bad.toml:2:17: key 'pioneer.limits.max_speed_m_s': expected a number from 0 to 2.2, "
          "found 2.5");
  }
  GIVEN("a misspelt limit") {
    CHECK(error_for("[pioneer.limits]\nmax_sped_m_s = 1.0\n" + kLayout) ==
          "bad.toml:2:1: key 'pioneer.limits.max_sped_m_s': unknown key (did you mean "
          "'max_speed_m_s'? expected one of: max_speed_m_s, max_turn_rate_rad_s, accel_m_s2, "
          "decel_m_s2, rot_accel_rad_s2, rot_decel_rad_s2)");
  }
}

SCENARIO("[cyton] protocol chooses the servos' protocol, 1.0 by default") {
  CHECK(load_config_text(kLayout, "t.toml").cyton.protocol == 1);
  CHECK(load_config_text("[cyton]\nprotocol = 2\n" + kLayout, "t.toml").cyton.protocol == 2);
  // 'protocol = ' is 11 characters: the value starts in column 12.
  CHECK(error_for("[cyton]\nprotocol = \"2.0\"\n" + kLayout) ==
        "bad.toml:2:12: key 'cyton.protocol': expected an integer from 0 to 255, found \"2.0\"");
}

SCENARIO("[cyton] models names the Model Number each servo must report") {
  GIVEN("MX-106 shoulders, MX-64 elbows and wrists, an MX-28 gripper") {
    const FirmwareConfig c = load_config_text(
        "[cyton]\nmodels = [320, 320, 320, 310, 310, 310, 310, 29]\n" + kLayout, "t.toml");
    CHECK(c.cyton.expected_models[0] == 320);
    CHECK(c.cyton.expected_models[3] == 310);
    CHECK(c.cyton.expected_models[7] == 29);
  }
  GIVEN("the example file: any MX on every id") {
    const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.example.toml");
    for (const std::uint16_t m : c.cyton.expected_models) {
      CHECK(m == fidseek::drivers::cyton::kAnyMxModel);
    }
  }
  GIVEN("seven entries for eight servos") {
    CHECK(error_for("[cyton]\nmodels = [29, 29, 29, 29, 29, 29, 29]\n" + kLayout) ==
          "bad.toml:2:10: key 'cyton.models': expected an array of 8 integers, found 7 entries");
  }
}

SCENARIO("[mission] hit_sigma_m sets the bayesian filter's observation noise") {
  GIVEN("the default") {
    const FirmwareConfig c = load_config_text(kLayout, "t.toml");
    // c / sqrt(2) for c = 6.35 mm - 1 mm: (5.35e-3)^2 / 2 = 1.431125e-5 m^2 per axis.
    CHECK(c.mission.bayesian.filter.measurement_noise(0, 0) == Approx(1.431125e-5).epsilon(1e-12));
    CHECK(c.mission.bayesian.filter.measurement_noise(1, 1) == Approx(1.431125e-5).epsilon(1e-12));
    CHECK(c.mission.bayesian.filter.measurement_noise(0, 1) == 0.0);
    // The paper's filter keeps the paper's Sigma_vv.
    CHECK(c.mission.filter.measurement_noise(0, 0) == 1.8e-4);
  }
  GIVEN("the example file") {
    const FirmwareConfig c = load_config_file(FIDSEEK_SOURCE_DIR "/firmware/fidseek.example.toml");
    CHECK(c.mission.bayesian.filter.measurement_noise(0, 0) == Approx(0.0038 * 0.0038));
  }
  GIVEN("a 2 mm figure") {
    const FirmwareConfig c =
        load_config_text("[mission]\nhit_sigma_m = 0.002\n" + kLayout, "t.toml");
    CHECK(c.mission.bayesian.filter.measurement_noise(0, 0) == Approx(4.0e-6));
    CHECK(c.mission.bayesian.filter.measurement_noise(1, 1) == Approx(4.0e-6));
  }
  GIVEN("zero, which would make a hit certain") {
    // 'hit_sigma_m = ' is 14 characters: the value starts in column 15.
    const std::string e = error_for("[mission]\nhit_sigma_m = 0\n" + kLayout);
    CHECK(e.rfind("bad.toml:2:15: key 'mission.hit_sigma_m': expected a number", 0) == 0);
  }
}

SCENARIO("[fiducials] lean_x_rad and lean_y_rad give each tube's surveyed lean, as tangents") {
  GIVEN("no survey") {
    const FirmwareConfig c = load_config_text(kLayout, "plain.toml");
    THEN("every tube's 6DOF prior is about the plate's normal") {
      CHECK(c.mission.tilt.tube_leans.empty());
    }
  }
  GIVEN("two tubes, surveyed leaning 5 deg toward +x and 3 deg toward -y, then upright") {
    const FirmwareConfig c = load_config_text(
        "[fiducials]\nx_m = [0.94, 1.14]\ny_m = [0.34, 0.32]\nlean_x_rad = [0.0872665, 0.0]\n"
        "lean_y_rad = [-0.0523599, 0.0]\n",
        "surveyed.toml");
    REQUIRE(c.mission.tilt.tube_leans.size() == 2);
    // tan 5 deg = 0.0874887, tan 3 deg = 0.0524078 (tables).
    CHECK(c.mission.tilt.tube_leans[0].x() == Approx(0.0874887).margin(1e-7));
    CHECK(c.mission.tilt.tube_leans[0].y() == Approx(-0.0524078).margin(1e-7));
    CHECK(c.mission.tilt.tube_leans[1].norm() == 0.0);
  }
}

SCENARIO("[arm] settle_time_s is the dwell the bayesian plans order their points by") {
  GIVEN("0.07 s") {
    const FirmwareConfig c = load_config_text("[arm]\nsettle_time_s = 0.07\n" + kLayout, "t.toml");
    THEN("the planner waits it and the plans' move-time estimate counts it") {
      CHECK(c.mission.planner.settle_time == 0.07);
      CHECK(c.mission.bayesian.search.settle_time == 0.07);
    }
  }
  GIVEN("no settle_time_s") {
    const FirmwareConfig c = load_config_text(kLayout, "t.toml");
    THEN("both take the planner's default (kinematic_motion_planner.hpp: 0.10 s)") {
      CHECK(c.mission.planner.settle_time == 0.10);
      CHECK(c.mission.bayesian.search.settle_time == 0.10);
    }
  }
}
