#pragma once
// Deterministic randomness for the core: a generator the caller owns and seeds explicitly, a
// standard-normal deviate written here, and a 2-D Gaussian sampler (paper eq. 6).
//
// Why not <random>: the engines are portable but the distributions are not (the sequence of
// std::normal_distribution is implementation-defined), and one seed must give one result on the
// host and on the robot.
//
//   Xoshiro256StarStar rng(seed);           // seeded through SplitMix64
//   double n = standard_normal(rng);        // N(0, 1)
//   std::optional<GaussianSampler2> g = GaussianSampler2::make(mean, cov);
//   if (g) { Vec2 s = g->sample(rng); }     // N(mean, cov)
//
// Portability: the 64-bit integer stream is bit-identical on every platform, and so are the
// deviates: they use only +, *, / and sqrt, which IEEE 754 rounds exactly, and a logarithm
// written here (std::log differs in the last bit between glibc's x86_64 and armhf builds:
// measured). No product may be fused into a following addition either: GCC emits FMAs on
// aarch64 by default (-ffp-contract=fast, even in ISO C++ mode), so every such product goes
// through fp_barrier() below. Checked: one million deviates and 2-D samples hash equal on x86_64
// (with and without FMA), aarch64 and armhf.
// Nothing here allocates.

#include "algorithms/common/geometry.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace fidseek {

// Returns x after forcing it to be rounded to a double, so that the compiler cannot fuse the
// product that produced it into a later addition (an empty asm the optimiser cannot see
// through; no instruction is emitted).
inline double fp_barrier(double x) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __asm__("" : "+x"(x));
#elif defined(__GNUC__) && (defined(__aarch64__) || (defined(__arm__) && defined(__ARM_FP)))
  __asm__("" : "+w"(x));
#elif defined(__GNUC__)
  __asm__("" : "+m"(x));
#endif
  return x;
}

// Natural logarithm of a positive finite x, the same bits on every IEEE 754 platform (std::log
// is accurate but its last bit is implementation-specific). Within ~2 ulp of the exact value.
//   x = m 2^e with m in [sqrt(1/2), sqrt(2)) (frexp and a doubling, both exact),
//   ln x = e ln 2 + 2 atanh(f),  f = (m - 1) / (m + 1),  |f| <= 0.1716,
//   2 atanh(f) = 2 f (1 + f^2/3 + ... + f^18/19), the next term f^20/21 < 2.3e-17 (0.2 ulp)
// with ln 2 split in a part whose products with e are exact and a correction (Cody and Waite).
// Returns NaN for x <= 0 or not finite; the polar method only calls it on (0, 1).
inline double deterministic_log(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  int e = 0;
  double m = std::frexp(x, &e);
  constexpr double kSqrtHalf = 0.70710678118654752440;
  if (m < kSqrtHalf) {
    m *= 2.0;
    e -= 1;
  }
  const double f = (m - 1.0) / (m + 1.0);
  const double f2 = fp_barrier(f * f);
  double p = 1.0 / 19.0;
  for (int k = 17; k >= 1; k -= 2) {
    p = 1.0 / static_cast<double>(k) + fp_barrier(f2 * p);
  }
  // 2 f p, p = 1 + f^2/3 + f^4/5 + ...
  const double series = fp_barrier(fp_barrier(2.0 * f) * p);
  constexpr double kLn2High = 6.93147180369123816490e-01;  // ln 2 to 32 bits: e * it is exact
  constexpr double kLn2Low = 1.90821492927058770002e-10;   // ln 2 - kLn2High
  const double ed = static_cast<double>(e);
  return fp_barrier(ed * kLn2High) + (fp_barrier(ed * kLn2Low) + series);
}

// SplitMix64 (Steele, Lea and Flood 2014, in the form Vigna recommends for seeding xoshiro): a
// 64-bit counter stepped by the golden-ratio increment and passed through a mixing function.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  constexpr std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31U);
  }

 private:
  std::uint64_t state_;
};

// xoshiro256** 1.0 (Blackman and Vigna, "Scrambled linear pseudorandom number generators",
// 2021): 256 bits of state, period 2^256 - 1. Satisfies UniformRandomBitGenerator.
class Xoshiro256StarStar {
 public:
  using result_type = std::uint64_t;
  using State = std::array<std::uint64_t, 4>;

  // The four state words are the first four outputs of SplitMix64(seed), so nearby seeds give
  // unrelated streams and no seed gives the all-zero state (SplitMix64's output function is a
  // bijection of a counter, so four consecutive zeros cannot occur).
  explicit constexpr Xoshiro256StarStar(std::uint64_t seed) : state_{} {
    SplitMix64 seeder(seed);
    for (std::uint64_t& word : state_) {
      word = seeder.next();
    }
  }

  // A generator started from a raw state (reference vectors, checkpoints). The all-zero state is
  // the generator's one fixed point and is refused.
  [[nodiscard]] static constexpr std::optional<Xoshiro256StarStar> from_state(const State& state) {
    if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
      return std::nullopt;
    }
    Xoshiro256StarStar g(0);
    g.state_ = state;
    return g;
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5U, 7) * 9U;
    const std::uint64_t t = state_[1] << 17U;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  constexpr result_type operator()() { return next(); }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  // Uniform on [0, 1): the top 53 bits as a binary fraction (exact, no rounding).
  double uniform01() {
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(next() >> 11U) * kTwoToMinus53;
  }

  [[nodiscard]] constexpr const State& state() const { return state_; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }

  State state_;
};

// Two independent N(0, 1) deviates by Marsaglia's polar method (Marsaglia and Bray 1964): draw
// (u, v) uniform on the square [-1, 1)^2 until s = u^2 + v^2 is in (0, 1); then
// u * sqrt(-2 ln s / s) and v * sqrt(-2 ln s / s) are independent standard normals.
// Takes 4/pi pairs of uniforms on average.
struct NormalPair {
  double first = 0.0;
  double second = 0.0;
};

inline NormalPair standard_normal_pair(Xoshiro256StarStar& rng) {
  for (;;) {
    const double u = 2.0 * rng.uniform01() - 1.0;
    const double v = 2.0 * rng.uniform01() - 1.0;
    const double s = fp_barrier(u * u) + fp_barrier(v * v);
    if (s > 0.0 && s < 1.0) {
      const double factor = std::sqrt(-2.0 * deterministic_log(s) / s);
      return NormalPair{u * factor, v * factor};
    }
  }
}

// One N(0, 1) deviate (the first of a polar pair; the second is discarded so that the generator
// stays the only state).
inline double standard_normal(Xoshiro256StarStar& rng) { return standard_normal_pair(rng).first; }

// Samples of N(mean, cov) on the plane (paper eq. 6: s_k ~ N(x_hat, Sigma)), by s = mean + L n
// with cov = L L^T (Cholesky) and n a pair of standard normals.
class GaussianSampler2 {
 public:
  // Refuses (nullopt) a covariance that is not finite, not symmetric (to 1e-12 relative) or not
  // positive definite.
  [[nodiscard]] static std::optional<GaussianSampler2> make(const Vec2& mean, const Mat2& cov) {
    if (!mean.allFinite() || !cov.allFinite()) {
      return std::nullopt;
    }
    const double scale = cov.cwiseAbs().maxCoeff();
    if (std::abs(cov(0, 1) - cov(1, 0)) > 1e-12 * scale) {
      return std::nullopt;
    }
    const Eigen::LLT<Mat2> llt(cov);
    if (llt.info() != Eigen::Success) {
      return std::nullopt;
    }
    const Mat2 lower = llt.matrixL();
    if (!(lower(0, 0) > 0.0) || !(lower(1, 1) > 0.0)) {
      return std::nullopt;
    }
    return GaussianSampler2(mean, lower);
  }

  // mean + L n, written out so that each product is rounded before it is added (fp_barrier).
  Vec2 sample(Xoshiro256StarStar& rng) const {
    const NormalPair n = standard_normal_pair(rng);
    const double x = mean_.x() + fp_barrier(lower_(0, 0) * n.first);
    const double y =
        mean_.y() + (fp_barrier(lower_(1, 0) * n.first) + fp_barrier(lower_(1, 1) * n.second));
    return Vec2(x, y);
  }

  [[nodiscard]] const Vec2& mean() const { return mean_; }
  // L with cov = L L^T, lower triangular.
  [[nodiscard]] const Mat2& cholesky_factor() const { return lower_; }

 private:
  GaussianSampler2(const Vec2& mean, const Mat2& lower) : mean_(mean), lower_(lower) {}

  Vec2 mean_;
  Mat2 lower_;
};

}  // namespace fidseek
