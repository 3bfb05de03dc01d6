#pragma once
// The base's constant-velocity Kalman filter (paper eq. 2-5).
//
// State x = [x_b, xdot_b, y_b, ydot_b] of the base in the world frame W (m, m/s); observations
// are 2-D base positions z = C x + v, v ~ N(0, Sigma_vv), with C = [1 0 0 0; 0 0 1 0] (the
// paper's third row of C repeats the second: a typo, DESIGN.md).
//
//   ConstantVelocityFilter f(x0, P0);               // paper defaults for Sigma_ww, Sigma_vv
//   if (f.predict(dt) != FilterStatus::ok) ...       // eq. 2-3
//   if (f.update(z) != FilterStatus::ok) ...         // eq. 4-5, Joseph form
//   const PositionMarginal m = f.position_marginal(); // for the sampler of eq. 6
//
// A failed step leaves the filter exactly as it was. Nothing here allocates; the filter is a
// plain value, so a caller that wants a prediction without committing to it copies the filter.

#include "algorithms/common/geometry.hpp"

#include <Eigen/Core>

namespace fidseek::estimation {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;
using Mat24 = Eigen::Matrix<double, 2, 4>;
using Mat42 = Eigen::Matrix<double, 4, 2>;

// Named slots of the state vector (eq. 2).
struct StateIndex {
  static constexpr int kX = 0;
  static constexpr int kVx = 1;
  static constexpr int kY = 2;
  static constexpr int kVy = 3;
};

// How Sigma_ww enters the prediction.
enum class ProcessNoiseModel {
  // Q = Sigma_ww once per predict() whatever dt is (eq. 3, the paper's choice: its steps are
  // one per fiducial, so "per step" is "per observation").
  kPerStep,
  // Continuous white-noise acceleration of spectral density q per axis (m^2/s^3):
  // Q(dt) = q [dt^3/3 dt^2/2; dt^2/2 dt] per axis (Bar-Shalom, Li and Kirubarajan 2001, sec.
  // 6.2.2). Uncertainty then grows with the elapsed time, and predicting in several short
  // steps gives the same covariance as one long step.
  kWhiteAcceleration,
  // Noise that grows with the distance driven, d = |v| dt (v the filter's own velocity), and
  // is wider along the track than across it: per metre driven, position variances
  // (q_along, q_across) m^2/m and relative velocity variances (r_along, r_across) 1/m (times
  // |v|^2), in the track frame (u along v, w across), rotated into W. The base's errors are
  // ground-contact
  // effects (slip, tyre radius, floor), so they accumulate per metre of floor, not per second
  // (a base at rest does not drift); along the track a rolling-radius change moves the base
  // ahead or behind, across it the heading wanders by a random walk in distance.
  kDistanceDriven,
};

// Per metre driven, in the track frame (kDistanceDriven).
struct DistanceNoise {
  Vec2 position = Vec2(1.0e-6, 1.0e-6);  // (q_along, q_across), m^2 per m
  // (r_along, r_across), 1/m: a heading random walk of sigma_w rad/sqrt(m) moves the velocity
  // across the track by sigma_w |v| per sqrt(m), so r_across = sigma_w^2.
  Vec2 velocity = Vec2(1.0e-6, 1.9e-5);
};

struct FilterParams {
  // Sigma_ww (eq. 3), used by kPerStep. Paper sec. 3: 1e-4 diag(3, 2, 3, 2).
  Mat4 process_noise = 1e-4 * Vec4(3.0, 2.0, 3.0, 2.0).asDiagonal().toDenseMatrix();
  // Sigma_vv (eq. 5). Paper sec. 3: 1e-4 diag(1.8, 1.8) m^2.
  Mat2 measurement_noise = 1e-4 * Vec2(1.8, 1.8).asDiagonal().toDenseMatrix();
  ProcessNoiseModel noise_model = ProcessNoiseModel::kPerStep;
  // q_x, q_y (m^2/s^3) for kWhiteAcceleration. The default gives the paper's velocity variance
  // 2e-4 (m/s)^2 over one second.
  Vec2 acceleration_density = Vec2(2e-4, 2e-4);
  DistanceNoise per_metre;  // for kDistanceDriven
};

enum class FilterStatus {
  kOk,
  kBadTimeStep,            // dt negative or not finite
  kBadMeasurement,         // z not finite
  kInnovationNotPositive,  // Sigma_ee not symmetric positive definite
  kNotFinite,              // the result would not be finite (overflow)
};

// The position part of the state: mean [x_b, y_b] and its 2x2 covariance.
struct PositionMarginal {
  Vec2 mean = Vec2::Zero();
  Mat2 covariance = Mat2::Identity();
};

// What the last successful update saw (eq. 5).
struct Innovation {
  Vec2 residual = Vec2::Zero();     // e = z - C x(t|t-1)
  Mat2 covariance = Mat2::Zero();   // Sigma_ee = C Sigma(t|t-1) C^T + Sigma_vv
  double normalised_squared = 0.0;  // NIS = e^T Sigma_ee^-1 e, chi-square with 2 dof
};

class ConstantVelocityFilter {
 public:
  ConstantVelocityFilter(const Vec4& initial_state, const Mat4& initial_covariance,
                         const FilterParams& params = FilterParams());

  // Time update over dt >= 0 seconds (eq. 2-3): x = A(dt) x, Sigma = A Sigma A^T + Q.
  [[nodiscard]] FilterStatus predict(double dt);
  // Measurement update with a base position z in W (eq. 4-5), covariance in Joseph form.
  [[nodiscard]] FilterStatus update(const Vec2& z);

  [[nodiscard]] const Vec4& state() const { return state_; }
  [[nodiscard]] const Mat4& covariance() const { return covariance_; }
  [[nodiscard]] double x() const { return state_(StateIndex::kX); }
  [[nodiscard]] double vx() const { return state_(StateIndex::kVx); }
  [[nodiscard]] double y() const { return state_(StateIndex::kY); }
  [[nodiscard]] double vy() const { return state_(StateIndex::kVy); }
  [[nodiscard]] Vec2 position() const { return Vec2(x(), y()); }
  [[nodiscard]] Vec2 velocity() const { return Vec2(vx(), vy()); }
  [[nodiscard]] PositionMarginal position_marginal() const;
  // The innovation of the last successful update; zero before the first one.
  [[nodiscard]] const Innovation& last_innovation() const { return innovation_; }
  [[nodiscard]] const FilterParams& params() const { return params_; }

  // A(dt) of eq. 2 and the process noise Q(dt) this filter adds in predict(dt).
  [[nodiscard]] static Mat4 transition(double dt);
  [[nodiscard]] Mat4 process_noise(double dt) const;
  // C of eq. 2 (two rows: the observed positions).
  [[nodiscard]] static Mat24 observation();

 private:
  FilterParams params_;
  Vec4 state_;
  Mat4 covariance_;
  Innovation innovation_;
};

}  // namespace fidseek::estimation
