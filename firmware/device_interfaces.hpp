#pragma once
// The devices as the control loop sees them: small interfaces so the loop body can be driven by
// fakes in tests and by the real drivers on the robot (pioneer_base.hpp, cyton_arm.hpp). The
// sensor needs none of its own: drivers::EdgeSource already is one.
//
// Units are SI on this side; the bindings convert (the drivers' codecs hold the device units).
// No call here may allocate; every failure is a return value with a message naming the device.

#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::firmware {

using kinematics::JointVector;

enum class DeviceStatus { kOk, kFault };

// Odometry of the base in its own odometric frame (after the SETO of start-up), SI.
struct BaseReading {
  bool fault = false;             // link lost, port error, controller e-stop, wheel stall
  bool e_stopped = false;         // the fault is the controller's e-stop (its flag in the SIP)
  bool has_odometry = false;      // at least one SIP since start-up
  bool odometry_updated = false;  // a new SIP in this cycle
  double x = 0.0;                 // m
  double y = 0.0;                 // m
  double heading = 0.0;           // rad
  double speed = 0.0;             // m/s
};

class BaseDevice {
 public:
  virtual ~BaseDevice() = default;
  // Services the link for one cycle (keep-alive, incoming SIPs, link supervision) at `now_s`.
  [[nodiscard]] virtual BaseReading update(double now_s) = 0;
  // Constant speed along an absolute heading of the odometric frame (ARCOS VEL then HEAD).
  [[nodiscard]] virtual DeviceStatus drive(double speed_m_s, double heading_rad) = 0;
  [[nodiscard]] virtual DeviceStatus stop() = 0;            // ARCOS STOP
  [[nodiscard]] virtual DeviceStatus emergency_stop() = 0;  // ARCOS E_STOP
  // Why the last call failed, naming the port ("" if none).
  [[nodiscard]] virtual const char* message() const = 0;
  // True when the link was lost and the base was sent STOP + CLOSE before its port closed, so a
  // later stop() cannot reach it but the base was told to stop.
  [[nodiscard]] virtual bool stopped_at_link_loss() const { return false; }

 protected:
  BaseDevice() = default;
  BaseDevice(const BaseDevice&) = default;
  BaseDevice& operator=(const BaseDevice&) = default;
};

struct ArmReading {
  JointVector joints = JointVector::Zero();  // rad, kinematic model's convention
};

class ArmDevice {
 public:
  virtual ~ArmDevice() = default;
  // Present joint positions (Dynamixel BULK_READ). kFault on a servo fault or a lost bus; the
  // reading is filled whenever the bus answered.
  [[nodiscard]] virtual DeviceStatus read(ArmReading& reading) = 0;
  // Goal positions and per-joint speeds (Dynamixel SYNC_WRITE).
  [[nodiscard]] virtual DeviceStatus write_goal(const JointVector& goal,
                                                const JointVector& speed) = 0;
  [[nodiscard]] virtual const char* message() const = 0;

 protected:
  ArmDevice() = default;
  ArmDevice(const ArmDevice&) = default;
  ArmDevice& operator=(const ArmDevice&) = default;
};

}  // namespace fidseek::firmware
