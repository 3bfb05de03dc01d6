#pragma once
// The photoelectric sensor's output stage: a response time between the optical condition and
// the output (what a data sheet calls "response time", on and off alike).
//
// The output turns on only after the optical condition (beam reaches a reflector) has held
// continuously for the response time tau, and turns off only after it has been absent for tau.
// A condition shorter than tau never reaches the output. Times are exact (seconds, any real
// value): an edge is reported at t_change + tau, not at the next sample.
//
// Default tau = 1 ms: compact laser photoelectric sensors list response times of 0.25 to 1 ms
// (Banner Q4X, Keyence LR-Z, SICK W4 data sheets); 1 ms is the slow end, so the simulated sensor
// is not more forgiving than the real one. Keep it a parameter and use the value of the fitted
// sensor.

#include <optional>

namespace fidseek::sim {

struct OutputEdge {
  double time = 0.0;
  bool rising = false;  // true: output turned on
};

class SensorResponse {
 public:
  explicit SensorResponse(double response_time_s, double start_time_s = 0.0);

  // The optical condition became `present` at time t (t never decreases between calls). Returns
  // the output edge that fell due at or before t, if any; at most one can be pending.
  [[nodiscard]] std::optional<OutputEdge> set_condition(double t, bool present);
  // Advances to time t without a change of condition; returns the edge due at or before t.
  [[nodiscard]] std::optional<OutputEdge> advance_to(double t);

  [[nodiscard]] bool output() const { return output_; }
  [[nodiscard]] bool condition() const { return condition_; }
  [[nodiscard]] double response_time() const { return response_time_; }

 private:
  double response_time_;
  bool condition_ = false;
  bool output_ = false;
  double condition_since_;
};

}  // namespace fidseek::sim
