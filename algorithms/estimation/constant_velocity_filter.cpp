#include "algorithms/estimation/constant_velocity_filter.hpp"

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
  if (params_.noise_model == ProcessNoiseModel::kDistanceDriven) {
    // Q = diag(d R D_p R^T, d |v|^2 R D_v R^T) on the (x, y) and (xdot, ydot) slots, d = |v| dt,
    // R the rotation from the track frame (u along v) into W.
    const Vec2 v = velocity();
    const double speed = v.norm();
    const double d = speed * dt;
    const Vec2 u = speed > 0.0 ? Vec2(v / speed) : Vec2(1.0, 0.0);
    Mat2 r;
    r << u.x(), -u.y(), u.y(), u.x();
    const Mat2 position = d * r * params_.per_metre.position.asDiagonal() * r.transpose();
    const Mat2 rate =
        d * speed * speed * r * params_.per_metre.velocity.asDiagonal() * r.transpose();
    Mat4 q = Mat4::Zero();
    const int p[2] = {StateIndex::kX, StateIndex::kY};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        q(p[i], p[j]) = position(i, j);
        q(p[i] + 1, p[j] + 1) = rate(i, j);
      }
    }
    return q;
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

namespace {

// Averages P and P^T in place: the products below are symmetric in exact arithmetic only.
void symmetrise(Mat4& p) {
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double mean = 0.5 * (p(i, j) + p(j, i));
      p(i, j) = mean;
      p(j, i) = mean;
    }
  }
}

}  // namespace

FilterStatus ConstantVelocityFilter::predict(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) {
    return FilterStatus::kBadTimeStep;
  }
  // eq. 3: x(t|t-1) = A x(t-1|t-1), Sigma(t|t-1) = A Sigma(t-1|t-1) A^T + Sigma_ww,
  // with A of eq. 2 applied by its structure: A M adds dt * (velocity row) to each position
  // row of M; M A^T does the same to the columns.
  Vec4 predicted_state = state_;
  predicted_state(StateIndex::kX) += dt * state_(StateIndex::kVx);
  predicted_state(StateIndex::kY) += dt * state_(StateIndex::kVy);
  Mat4 predicted_cov = covariance_;
  predicted_cov.row(StateIndex::kX) += dt * predicted_cov.row(StateIndex::kVx);
  predicted_cov.row(StateIndex::kY) += dt * predicted_cov.row(StateIndex::kVy);
  predicted_cov.col(StateIndex::kX) += dt * predicted_cov.col(StateIndex::kVx);
  predicted_cov.col(StateIndex::kY) += dt * predicted_cov.col(StateIndex::kVy);
  predicted_cov += process_noise(dt);
  symmetrise(predicted_cov);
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
  // C of eq. 2 selects the position rows: C x = (x, y), C Sigma = rows x and y of Sigma.
  Mat24 c_sigma;
  c_sigma.row(0) = covariance_.row(StateIndex::kX);
  c_sigma.row(1) = covariance_.row(StateIndex::kY);
  // eq. 5: e = z - C x(t|t-1), Sigma_ee = C Sigma(t|t-1) C^T + Sigma_vv
  const Vec2 residual = z - position();
  Mat2 innovation_cov;
  innovation_cov << c_sigma(0, StateIndex::kX), c_sigma(0, StateIndex::kY),
      c_sigma(1, StateIndex::kX), c_sigma(1, StateIndex::kY);
  innovation_cov += params_.measurement_noise;
  // Symmetric positive definite by Sylvester's criterion: s00 > 0 and det > 0. C Sigma C^T is
  // the symmetric position block of Sigma, so only an asymmetric Sigma_vv fails the first test.
  const double det =
      innovation_cov(0, 0) * innovation_cov(1, 1) - innovation_cov(0, 1) * innovation_cov(1, 0);
  if (!innovation_cov.allFinite() || innovation_cov(0, 1) != innovation_cov(1, 0) ||
      !(innovation_cov(0, 0) > 0.0) || !(det > 0.0)) {
    return FilterStatus::kInnovationNotPositive;
  }
  Mat2 innovation_inv;
  innovation_inv << innovation_cov(1, 1), -innovation_cov(0, 1), -innovation_cov(1, 0),
      innovation_cov(0, 0);
  innovation_inv /= det;
  // eq. 5: K = Sigma C^T Sigma_ee^-1 = (Sigma_ee^-1 C Sigma)^T (Sigma, Sigma_ee symmetric)
  const Mat42 gain = (innovation_inv * c_sigma).transpose();
  // eq. 4: x(t|t) = x(t|t-1) + K e
  const Vec4 updated_state = state_ + gain * residual;
  // eq. 4 in Joseph form, Sigma = (I - K C) Sigma (I - K C)^T + K Sigma_vv K^T, which stays
  // symmetric positive definite under rounding where (I - K C) Sigma does not. With C a
  // selection: (I - K C) Sigma = Sigma - K (C Sigma), and M (I - K C)^T = M - (M C^T) K^T.
  const Mat4 m = covariance_ - gain * c_sigma;
  Mat42 m_ct;
  m_ct.col(0) = m.col(StateIndex::kX);
  m_ct.col(1) = m.col(StateIndex::kY);
  Mat4 updated_cov = m - m_ct * gain.transpose();
  updated_cov.noalias() += gain * params_.measurement_noise * gain.transpose();
  symmetrise(updated_cov);
  if (!updated_state.allFinite() || !updated_cov.allFinite()) {
    return FilterStatus::kNotFinite;
  }
  state_ = updated_state;
  covariance_ = updated_cov;
  innovation_.residual = residual;
  innovation_.covariance = innovation_cov;
  // NIS = e^T Sigma_ee^-1 e
  innovation_.normalised_squared = residual.dot(innovation_inv * residual);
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
