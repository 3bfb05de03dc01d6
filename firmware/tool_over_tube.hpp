#pragma once
// Between runs: is a sensor that reads on the tool still over a tube, or a stuck sensor?
//
// A finished run leaves the arm holding where the last fiducial fired, so the tool may still be
// over its tube with the beam on the reflector. The sensor then reads on, rightly, for as long
// as the arm holds, and past [sensor] stuck_after_s its driver calls that stuck. That is not a
// fault: the console says where the tool is and that p parks it, and a run (which would start
// with the sensor on) is refused while the line reads on.
//
// While the arm holds the run's last pose nothing has moved the tool, so a line that comes on
// at any time is still that tube: the beam can settle onto the reflector after the run's last
// poll, and a beam held at the reflector's edge flickers on and off with the servos' hold
// dither (an MX-28 holds within a count, 0.088 deg; that is 0.5 mm at a 0.3 m reach). A line
// that reads off while the arm holds does not end the exemption. Parking does, bounded by the
// park move's duration (the farthest joint's travel at the park speed, plus 1 s of settling): a
// line on once the arm is up is a stuck sensor, and a fault. A run that ended anywhere else
// (its last fiducial missed, or a stop that could not hold the arm) grants nothing, whatever
// the line reads.

#include <limits>

namespace fidseek::firmware {

class ToolOverTube {
 public:
  static constexpr double kSettleS = 1.0;

  // A run finished. `sensor_active`: the line's level at the first idle poll after it;
  // `at_tube`: the run's last fiducial was intercepted and the stop held the arm there. A line
  // on after a run that did not end so is unexplained: no exemption.
  void run_finished(bool sensor_active, bool at_tube) {
    holds_at_tube_ = at_tube;
    over_tube_ = at_tube && sensor_active;
    said_off_ = false;
    said_on_ = over_tube_;  // the caller says that one itself
    until_s_ = holds_at_tube_ ? std::numeric_limits<double>::infinity()
                              : -std::numeric_limits<double>::infinity();
  }

  // The park goal went out at now_s; the farthest joint has `travel_rad` to go at `speed_rad_s`.
  void parking(double now_s, double travel_rad, double speed_rad_s) {
    if (holds_at_tube_) {
      until_s_ = now_s + travel_rad / speed_rad_s + kSettleS;
      said_off_ = false;  // the tool leaves the tube now: say so when the line goes off
    }
    holds_at_tube_ = false;
  }

  // Each idle cycle. True while an active line is the tool over the tube (not a fault): from a
  // finished run at the tube until the park move's time is over. `left_tube()` then says the
  // first time the line reads off after the run and after the park goal.
  bool update(double now_s, bool sensor_active) {
    left_tube_ = false;
    came_on_ = false;
    const bool exempt = now_s <= until_s_;
    if (exempt && sensor_active) {
      over_tube_ = true;
      came_on_ = holds_at_tube_ && !said_on_;  // while parking, the log says it parks already
      said_on_ = true;
    }
    if (over_tube_ && !sensor_active) {
      over_tube_ = false;
      left_tube_ = !said_off_;
      said_off_ = true;
    }
    if (!exempt) {
      over_tube_ = false;
      until_s_ = -std::numeric_limits<double>::infinity();
    }
    return over_tube_;
  }

  // The last update() saw the line go off while the tool was over the tube, the first time
  // since the run finished or since the park goal.
  [[nodiscard]] bool left_tube() const { return left_tube_; }
  // The last update() saw the line come on at the tube for the first time since the run
  // finished with it off.
  [[nodiscard]] bool came_on() const { return came_on_; }
  // The arm still holds the pose the run ended at, over a tube (no park goal since).
  [[nodiscard]] bool holding() const { return holds_at_tube_; }

 private:
  bool over_tube_ = false;
  bool left_tube_ = false;
  bool said_off_ = false;
  bool came_on_ = false;
  bool said_on_ = false;
  bool holds_at_tube_ = false;  // the arm still holds the pose a run ended at, over a tube
  double until_s_ = -std::numeric_limits<double>::infinity();  // the line is the tube till then
};

}  // namespace fidseek::firmware
