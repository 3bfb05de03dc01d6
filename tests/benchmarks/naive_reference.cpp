#include "tests/benchmarks/naive_reference.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "algorithms/common/angle.hpp"

namespace fidseek::bench {

NaiveFilter::NaiveFilter(const Eigen::VectorXd& x0, const Eigen::MatrixXd& p0)
    : x_(x0),
      p_(p0),
      q_(Eigen::MatrixXd::Zero(4, 4)),
      r_(Eigen::MatrixXd::Zero(2, 2)),
      c_(Eigen::MatrixXd::Zero(2, 4)) {
  q_(0, 0) = 3e-4;
  q_(1, 1) = 2e-4;
  q_(2, 2) = 3e-4;
  q_(3, 3) = 2e-4;
  r_(0, 0) = 1.8e-4;
  r_(1, 1) = 1.8e-4;
  c_(0, 0) = 1.0;
  c_(1, 2) = 1.0;
}

void NaiveFilter::predict(double dt) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(4, 4);
  a(0, 1) = dt;
  a(2, 3) = dt;
  x_ = a * x_;
  p_ = a * p_ * a.transpose() + q_;
}

void NaiveFilter::update(const Eigen::VectorXd& z) {
  const Eigen::VectorXd e = z - c_ * x_;
  const Eigen::MatrixXd s = c_ * p_ * c_.transpose() + r_;
  const Eigen::MatrixXd s_inv = s.inverse();
  const Eigen::MatrixXd k = p_ * c_.transpose() * s_inv;
  x_ = x_ + k * e;
  const Eigen::MatrixXd i_kc = Eigen::MatrixXd::Identity(4, 4) - k * c_;
  p_ = i_kc * p_ * i_kc.transpose() + k * r_ * k.transpose();
  nis_ = (e.transpose() * s_inv * e)(0, 0);
}

void naive_retime(const std::vector<Vec2>& points, const Vec2& base_velocity,
                  search::ConstantSpeedMotion& model, std::size_t iterations, NaivePlan& out) {
  std::vector<Vec2> current = points;
  std::vector<std::size_t> source;
  for (std::size_t k = 0; k < points.size(); ++k) {
    source.push_back(k);
  }
  auto time_all = [&](std::vector<double>& deltas) {
    std::vector<Vec2> kept_points;
    std::vector<std::size_t> kept_source;
    deltas.clear();
    model.begin();
    for (std::size_t k = 0; k < current.size(); ++k) {
      const MoveTime m = model.next(current[k]);
      if (m.reachable) {
        kept_points.push_back(current[k]);
        kept_source.push_back(source[k]);
        deltas.push_back(m.seconds);
      }
    }
    current = kept_points;
    source = kept_source;
  };
  std::vector<double> deltas;
  time_all(deltas);
  out.rmse.clear();
  for (std::size_t j = 1; j <= iterations; ++j) {
    std::vector<Vec2> next;
    double t = 0.0;
    double sq = 0.0;
    for (std::size_t k = 0; k < current.size(); ++k) {
      t += deltas[k];
      next.push_back(points[source[k]] - base_velocity * t);
      sq += (next.back() - current[k]).squaredNorm();
    }
    out.rmse.push_back(current.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(current.size())));
    current = next;
    time_all(deltas);
  }
  out.points = current;
  out.source = source;
  out.arrival.clear();
  double t = 0.0;
  for (const double d : deltas) {
    t += d;
    out.arrival.push_back(t);
  }
}

NaivePlan naive_stochastic_plan(const Vec2& mean, const Mat2& cov, double heading,
                                const Vec2& fiducial, const Vec2& base_velocity,
                                std::size_t samples, double pitch, Xoshiro256StarStar& rng,
                                search::ConstantSpeedMotion& model, std::size_t iterations) {
  NaivePlan plan;
  // eq. 6 through a dynamic Cholesky factor.
  const Eigen::MatrixXd dyn_cov = cov;
  const Eigen::MatrixXd l = dyn_cov.llt().matrixL();
  for (std::size_t k = 0; k < samples; ++k) {
    const NormalPair n = standard_normal_pair(rng);
    Eigen::VectorXd z(2);
    z << n.first, n.second;
    const Eigen::VectorXd s = l * z;
    plan.samples.push_back(mean + Vec2(s(0), s(1)));
  }
  std::map<std::pair<int, int>, int> counts;
  for (const Vec2& s : plan.samples) {
    const Vec2 scaled = (s - mean) / pitch;
    ++counts[{static_cast<int>(std::round(scaled.x())), static_cast<int>(std::round(scaled.y()))}];
  }
  const Eigen::MatrixXd cov_inv = dyn_cov.inverse();
  const double norm = 1.0 / (2.0 * kPi * std::sqrt(dyn_cov.determinant()));
  for (const auto& [index, count] : counts) {
    NaiveCell c;
    c.ix = index.first;
    c.iy = index.second;
    c.count = count;
    const Vec2 d = pitch * Vec2(static_cast<double>(c.ix), static_cast<double>(c.iy));
    c.centre = mean + d;
    Eigen::VectorXd dv(2);
    dv << d.x(), d.y();
    const double m = (dv.transpose() * cov_inv * dv)(0, 0);
    c.density = norm * std::exp(-0.5 * m);
    c.mahalanobis_key = std::round(m * 1e9);
    plan.cells.push_back(c);
  }
  std::sort(plan.cells.begin(), plan.cells.end(), [](const NaiveCell& a, const NaiveCell& b) {
    if (a.count != b.count) {
      return a.count > b.count;
    }
    if (a.mahalanobis_key != b.mahalanobis_key) {
      return a.density > b.density;  // equal densities have equal keys (exp is monotone)
    }
    return a.ix < b.ix || (a.ix == b.ix && a.iy < b.iy);
  });
  std::vector<Vec2> points;
  for (const NaiveCell& c : plan.cells) {
    points.push_back(rotate(-heading, fiducial - c.centre));
  }
  naive_retime(points, base_velocity, model, iterations, plan);
  return plan;
}

NaivePlan naive_spiral_plan(const Vec2& centre, const Vec2& base_velocity,
                            const search::SpiralParams& spiral, search::ConstantSpeedMotion& model,
                            std::size_t iterations) {
  std::vector<Vec2> points;
  const double a = spiral.pitch / (2.0 * kPi);
  for (double phi = 0.0; a * phi <= spiral.outer_radius * (1.0 + 1e-12); phi += spiral.angle_step) {
    points.push_back(centre + a * phi * Vec2(std::cos(phi), std::sin(phi)));
  }
  NaivePlan plan;
  naive_retime(points, base_velocity, model, iterations, plan);
  return plan;
}

}  // namespace fidseek::bench
