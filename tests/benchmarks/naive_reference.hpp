#pragma once
// The same math as the core written the naive way, for the benchmarks' comparison only: dynamic
// Eigen matrices, std::vector grown by push_back, std::map for the grid. Not for the robot.

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/random.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "algorithms/search/spiral.hpp"

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace fidseek::bench {

// eq. 2-5 with Eigen::MatrixXd / VectorXd and an explicit inverse.
class NaiveFilter {
 public:
  NaiveFilter(const Eigen::VectorXd& x0, const Eigen::MatrixXd& p0);
  void predict(double dt);
  void update(const Eigen::VectorXd& z);
  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return p_; }
  double nis() const { return nis_; }

 private:
  Eigen::VectorXd x_;
  Eigen::MatrixXd p_;
  Eigen::MatrixXd q_;
  Eigen::MatrixXd r_;
  Eigen::MatrixXd c_;
  double nis_ = 0.0;
};

struct NaiveCell {
  int ix = 0;
  int iy = 0;
  int count = 0;
  double density = 0.0;          // N(mean, cov) at the centre
  double mahalanobis_key = 0.0;  // d^T cov^-1 d at 1e-9 resolution, for exact-distance ties
  Vec2 centre = Vec2::Zero();
};

struct NaivePlan {
  std::vector<Vec2> samples;
  std::vector<NaiveCell> cells;
  std::vector<Vec2> points;         // final compensated points
  std::vector<double> arrival;      // T_k - t0
  std::vector<std::size_t> source;  // input index of each final point
  std::vector<double> rmse;         // per iteration
};

// Alg. 2 over std::vector, copying the point set each iteration.
void naive_retime(const std::vector<Vec2>& points, const Vec2& base_velocity,
                  search::ConstantSpeedMotion& model, std::size_t iterations, NaivePlan& out);

// Sample (eq. 6), discretise with std::map and sort a vector of cells by count then density
// (sec. 2.1.3), express relative to the base, compensate and retime.
NaivePlan naive_stochastic_plan(const Vec2& mean, const Mat2& cov, double heading,
                                const Vec2& fiducial, const Vec2& base_velocity,
                                std::size_t samples, double pitch, Xoshiro256StarStar& rng,
                                search::ConstantSpeedMotion& model, std::size_t iterations);

NaivePlan naive_spiral_plan(const Vec2& centre, const Vec2& base_velocity,
                            const search::SpiralParams& spiral, search::ConstantSpeedMotion& model,
                            std::size_t iterations);

}  // namespace fidseek::bench
