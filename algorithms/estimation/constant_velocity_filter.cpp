#include "algorithms/estimation/constant_velocity_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace fidseek::estimation {

ConstantVelocityFilter::ConstantVelocityFilter(const Vec4& initial_state,
                                               const Mat4& initial_covariance,
                                               const FilterParams& params)
    : params_(params), state_(initial_state), covariance_(initial_covariance) {}

Mat4 ConstantVelocityFilter::transition(double dt) {
  // eq. 2: A = [1 dt 0 0; 0 1 0 0; 0 0 1 dt; 0 0 0 1]
  Mat4 a = Mat4::Identity();
  a(StateIndex::kX, StateIndex::kVx) = dt;
  a(StateIndex::kY, StateIndex::kVy) = dt;
  return a;
}

Mat24 ConstantVelocityFilter::observation() {
  // eq. 2 (without the duplicated third row): C = [1 0 0 0; 0 0 1 0]
  Mat24 c = Mat24::Zero();
  c(0, StateIndex::kX) = 1.0;
  c(1, StateIndex::kY) = 1.0;
  return c;
}

Mat4 ConstantVelocityFilter::process_noise(double dt) const {
  if (params_.noise_model == ProcessNoiseModel::kPerStep) {
    return params_.process_noise;  // eq. 3: Sigma_ww, once per step
  }
  // Continuous white-noise acceleration: per axis q [dt^3/3 dt^2/2; dt^2/2 dt].
  Mat4 q = Mat4::Zero();
  const double dt2 = dt * dt;
  const double dt3 = dt2 * dt;
  const int positions[2] = {StateIndex::kX, StateIndex::kY};
  for (int axis = 0; axis < 2; ++axis) {
    const int p = positions[axis];
    const int v = p + 1;
    const double density = params_.acceleration_density(axis);
    q(p, p) = density * dt3 / 3.0;
    q(p, v) = density * dt2 / 2.0;
    q(v, p) = density * dt2 / 2.0;
    q(v, v) = density * dt;
  }
  return q;
}

FilterStatus ConstantVelocityFilter::predict(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) {
    return FilterStatus::kBadTimeStep;
  }
  const Mat4 a = transition(dt);
  // eq. 3: x(t|t-1) = A x(t-1|t-1), Sigma(t|t-1) = A Sigma(t-1|t-1) A^T + Sigma_ww
  const Vec4 predicted_state = a * state_;
  Mat4 predicted_cov = a * covariance_ * a.transpose() + process_noise(dt);
  // A P A^T + Q is symmetric in exact arithmetic; rounding is symmetrised away.
  predicted_cov = 0.5 * (predicted_cov + predicted_cov.transpose()).eval();
  if (!predicted_state.allFinite() || !predicted_cov.allFinite()) {
    return FilterStatus::kNotFinite;
  }
  state_ = predicted_state;
  covariance_ = predicted_cov;
  return FilterStatus::kOk;
}

FilterStatus ConstantVelocityFilter::update(const Vec2& z) {
  if (!z.allFinite()) {
    return FilterStatus::kBadMeasurement;
  }
  const Mat24 c = observation();
  // eq. 5: e = z - C x(t|t-1), Sigma_ee = C Sigma(t|t-1) C^T + Sigma_vv
  const Vec2 residual = z - c * state_;
  Mat2 innovation_cov = c * covariance_ * c.transpose() + params_.measurement_noise;
  if (!innovation_cov.allFinite() || innovation_cov(0, 1) != innovation_cov(1, 0)) {
    // The second test can only fail through an asymmetric Sigma_vv: C P C^T picks the
    // symmetric position block of P.
    return FilterStatus::kInnovationNotPositive;
  }
  const Eigen::LLT<Mat2> llt(innovation_cov);
  if (llt.info() != Eigen::Success || !(llt.matrixL()(0, 0) > 0.0) ||
      !(llt.matrixL()(1, 1) > 0.0)) {
    return FilterStatus::kInnovationNotPositive;
  }
  // eq. 5: K = Sigma C^T Sigma_ee^-1, computed as (Sigma_ee^-1 C Sigma)^T since Sigma and
  // Sigma_ee are symmetric.
  const Mat24 c_sigma = c * covariance_;
  const Mat42 gain = llt.solve(c_sigma).transpose();
  // eq. 4: x(t|t) = x(t|t-1) + K e
  const Vec4 updated_state = state_ + gain * residual;
  // eq. 4 in Joseph form, Sigma = (I - K C) Sigma (I - K C)^T + K Sigma_vv K^T, which keeps
  // Sigma symmetric positive (semi)definite under rounding where (I - K C) Sigma does not.
  const Mat4 i_minus_kc = Mat4::Identity() - gain * c;
  Mat4 updated_cov = i_minus_kc * covariance_ * i_minus_kc.transpose() +
                     gain * params_.measurement_noise * gain.transpose();
  updated_cov = 0.5 * (updated_cov + updated_cov.transpose()).eval();
  if (!updated_state.allFinite() || !updated_cov.allFinite()) {
    return FilterStatus::kNotFinite;
  }
  state_ = updated_state;
  covariance_ = updated_cov;
  innovation_.residual = residual;
  innovation_.covariance = innovation_cov;
  // NIS = e^T Sigma_ee^-1 e
  innovation_.normalised_squared = residual.dot(llt.solve(residual));
  return FilterStatus::kOk;
}

PositionMarginal ConstantVelocityFilter::position_marginal() const {
  PositionMarginal m;
  m.mean = position();
  m.covariance(0, 0) = covariance_(StateIndex::kX, StateIndex::kX);
  m.covariance(0, 1) = covariance_(StateIndex::kX, StateIndex::kY);
  m.covariance(1, 0) = covariance_(StateIndex::kY, StateIndex::kX);
  m.covariance(1, 1) = covariance_(StateIndex::kY, StateIndex::kY);
  return m;
}

}  // namespace fidseek::estimation
