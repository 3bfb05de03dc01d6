#include "simulation/emulators/pioneer/p3dx_controller_config.hpp"

#include <stdexcept>

namespace fidseek::sim {

namespace arcos = fidseek::drivers::arcos;

arcos::ControllerConfig p3dx_controller_config(const std::string& robot_class,
                                               const std::string& subclass, const std::string& name,
                                               const std::string& serial_number) {
  arcos::ControllerConfig c;
  if (subclass == "p3dx-sh") {
    c.ticks_mm = 128;  // ARCOS (DistConvFactor 1.0 mm per unit)
  } else if (subclass == "p3dx") {
    c.ticks_mm = 0;  // P2OS (DistConvFactor 0.485 mm per unit) reports no TicksMM
  } else {
    throw std::invalid_argument("ARCOS emulator: no P3-DX configuration for subclass '" + subclass +
                                "'");
  }
  arcos::set_config_string(c.type, robot_class.c_str());
  arcos::set_config_string(c.subtype, subclass.c_str());
  arcos::set_config_string(c.serial_number, serial_number.c_str());
  arcos::set_config_string(c.name, name.c_str());
  arcos::set_config_string(c.firmware_version, "fidseek-sim");
  c.four_motors = 0;         // DX: two drive motors
  c.rot_vel_top = 100;       // deg/s (1.74 rad/s)
  c.trans_vel_top = 1000;    // mm/s
  c.rot_accel_top = 300;     // deg/s^2
  c.trans_accel_top = 1000;  // mm/s^2
  c.pwm_max = 1000;
  c.sip_cycle_ms = 100;
  c.host_baud = 0;  // 9600
  c.front_sonar = 1;
  c.rear_sonar = 1;
  c.low_battery = 110;  // 11.0 V
  c.rev_count = 16570;
  c.watchdog_ms = 2000;
  c.stall_val = 400;
  c.stall_count = 100;
  c.joy_vel = 300;
  c.joy_rot_vel = 50;
  // Working values at power-up (deliberately below the tops: a host that wants more says so).
  c.rot_vel_max = 100;
  c.trans_vel_max = 750;
  c.rot_accel = 100;
  c.rot_decel = 100;
  c.rot_kp = 40;
  c.rot_kv = 20;
  c.trans_accel = 300;
  c.trans_decel = 300;
  c.trans_kp = 40;
  c.trans_kv = 30;
  c.front_bumps = 5;
  c.rear_bumps = 5;
  c.sonar_cycle_ms = 40;
  c.reset_baud = 2;
  c.shutdown_voltage = 105;  // 10.5 V
  return c;
}

}  // namespace fidseek::sim
