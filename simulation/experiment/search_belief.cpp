#include "simulation/experiment/search_belief.hpp"

namespace fidseek::sim {

PredictedBelief predicted_belief(const mission::FiducialSearchMission& mission, double t0) {
  PredictedBelief belief;
  if (!mission::uses_filter(mission.config().method)) {
    return belief;
  }
  const estimation::ConstantVelocityFilter& filter = mission.filter();
  const Vec2 v = filter.velocity();
  const double speed2 = v.squaredNorm();
  if (!(speed2 > 0.0)) {
    return belief;  // a standing filter: its age cannot be told from its mean
  }
  const mission::MissionInputs unused;  // the filter methods' belief does not read the inputs
  const Vec2 ahead = mission.believed_base_position(t0, unused) - filter.position();
  belief.filter_age = ahead.dot(v) / speed2;
  estimation::ConstantVelocityFilter predicted = filter;
  if (predicted.predict(belief.filter_age) != estimation::FilterStatus::kOk) {
    return belief;
  }
  const estimation::PositionMarginal marginal = predicted.position_marginal();
  belief.valid = true;
  belief.mean = marginal.mean;
  belief.covariance = marginal.covariance;
  return belief;
}

}  // namespace fidseek::sim
