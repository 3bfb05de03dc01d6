#pragma once
// A quantity slewing toward a target at a bounded rate, integrated exactly over one step: the
// shared primitive of the base's speed and heading loops and the servos' velocity ramps.

namespace fidseek::sim {

struct Ramp {
  double end_value = 0.0;
  double integral = 0.0;  // integral of the value over the step
};

// The value moves linearly toward `target` at `rate` (> 0) until it gets there, then holds:
// the reach time is t_r = |target - value| / rate, and over a step h
//   t_r >= h:  end = value +- rate h,  integral = (value + end) h / 2
//   t_r <  h:  end = target,           integral = (value + target) t_r / 2 + target (h - t_r).
[[nodiscard]] Ramp ramp_toward(double value, double target, double rate, double h);

}  // namespace fidseek::sim
