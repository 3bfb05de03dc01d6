#include "simulation/world/sensor_response.hpp"

namespace fidseek::sim {

SensorResponse::SensorResponse(double response_time_s, double start_time_s)
    : response_time_(response_time_s), condition_since_(start_time_s) {}

std::optional<OutputEdge> SensorResponse::advance_to(double t) {
  if (condition_ == output_) {
    return std::nullopt;
  }
  const double due = condition_since_ + response_time_;
  if (due > t) {
    return std::nullopt;
  }
  output_ = condition_;
  return OutputEdge{due, output_};
}

std::optional<OutputEdge> SensorResponse::set_condition(double t, bool present) {
  // The edge of the previous condition happens only if that condition lasted tau before t.
  const std::optional<OutputEdge> due = advance_to(t);
  if (present != condition_) {
    condition_ = present;
    condition_since_ = t;
  }
  return due;
}

}  // namespace fidseek::sim
