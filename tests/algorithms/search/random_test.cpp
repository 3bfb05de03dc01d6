// The generator against published reference outputs, the deviates and the 2-D sampler against
// their distributions (bounds stated per check).

#include "algorithms/common/random.hpp"
#include "tests/support/allocation_counter.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>

using fidseek::GaussianSampler2;
using fidseek::Mat2;
using fidseek::SplitMix64;
using fidseek::Vec2;
using fidseek::Xoshiro256StarStar;

SCENARIO("SplitMix64 reproduces the published outputs of splitmix64.c") {
  GIVEN("seed 0") {
    SplitMix64 g(0);
    THEN("the first four outputs are the reference ones") {
      CHECK(g.next() == 0xe220a8397b1dcdafULL);
      CHECK(g.next() == 0x6e789e6aa1b965f4ULL);
      CHECK(g.next() == 0x06c45d188009454fULL);
      CHECK(g.next() == 0xf88bb8a8724c81ecULL);
    }
  }
  GIVEN("seed 1234567") {
    SplitMix64 g(1234567);
    THEN("the first five outputs are the reference ones") {
      CHECK(g.next() == 6457827717110365317ULL);
      CHECK(g.next() == 3203168211198807973ULL);
      CHECK(g.next() == 9817491932198370423ULL);
      CHECK(g.next() == 4593380528125082431ULL);
      CHECK(g.next() == 16408922859458223821ULL);
    }
  }
}

SCENARIO("xoshiro256** reproduces the reference implementation from state {1, 2, 3, 4}") {
  // Published with rand_xoshiro's `reference` test, produced by Vigna's xoshiro256starstar.c.
  const std::uint64_t expected[] = {11520ULL,
                                    0ULL,
                                    1509978240ULL,
                                    1215971899390074240ULL,
                                    1216172134540287360ULL,
                                    607988272756665600ULL,
                                    16172922978634559625ULL,
                                    8476171486693032832ULL,
                                    10595114339597558777ULL,
                                    2904607092377533576ULL};
  std::optional<Xoshiro256StarStar> g = Xoshiro256StarStar::from_state({1, 2, 3, 4});
  REQUIRE(g.has_value());
  for (const std::uint64_t e : expected) {
    CHECK(g->next() == e);
  }
}

SCENARIO("a seeded generator starts from the first four SplitMix64 outputs of its seed") {
  const Xoshiro256StarStar g(0);
  CHECK(g.state()[0] == 0xe220a8397b1dcdafULL);
  CHECK(g.state()[1] == 0x6e789e6aa1b965f4ULL);
  CHECK(g.state()[2] == 0x06c45d188009454fULL);
  CHECK(g.state()[3] == 0xf88bb8a8724c81ecULL);
}

SCENARIO("the all-zero state, the generator's fixed point, is refused") {
  CHECK_FALSE(Xoshiro256StarStar::from_state({0, 0, 0, 0}).has_value());
}

SCENARIO("uniform01 is the top 53 bits of the next output as a fraction") {
  // First output from {1, 2, 3, 4} is 11520; 11520 >> 11 = 5, so the value is 5 / 2^53.
  std::optional<Xoshiro256StarStar> g = Xoshiro256StarStar::from_state({1, 2, 3, 4});
  REQUIRE(g.has_value());
  CHECK(g->uniform01() == 5.0 / 9007199254740992.0);
  // Second output is 0.
  CHECK(g->uniform01() == 0.0);
}

SCENARIO("identical seeds give identical streams, different seeds different ones") {
  Xoshiro256StarStar a(42);
  Xoshiro256StarStar b(42);
  Xoshiro256StarStar c(43);
  int equal_ab = 0;
  int equal_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const double na = fidseek::standard_normal(a);
    const double nb = fidseek::standard_normal(b);
    const double nc = fidseek::standard_normal(c);
    equal_ab += na == nb ? 1 : 0;
    equal_ac += na == nc ? 1 : 0;
  }
  CHECK(equal_ab == 1000);
  CHECK(equal_ac == 0);
}

SCENARIO("deterministic_log agrees with std::log to 2 ulp") {
  GIVEN("exact cases") {
    CHECK(fidseek::deterministic_log(1.0) == 0.0);
    CHECK(fidseek::deterministic_log(std::exp(1.0)) == Approx(1.0).epsilon(1e-15));
    CHECK(fidseek::deterministic_log(0.25) == Approx(-2.0 * 0.69314718055994530942).epsilon(1e-15));
    CHECK(std::isnan(fidseek::deterministic_log(0.0)));
    CHECK(std::isnan(fidseek::deterministic_log(-1.0)));
    CHECK(std::isnan(fidseek::deterministic_log(std::nan(""))));
    CHECK(std::isnan(fidseek::deterministic_log(HUGE_VAL)));
  }
  GIVEN("1e5 uniform draws on (0, 1), as the polar method uses, and 1e4 over 1e-300 .. 1e300") {
    Xoshiro256StarStar rng(3);
    int worse = 0;
    double worst_ulps = 0.0;
    auto check = [&](double x) {
      const double expected = std::log(x);
      const double ulp = std::nextafter(std::abs(expected), HUGE_VAL) - std::abs(expected);
      const double ulps =
          expected == 0.0 ? 0.0 : std::abs(fidseek::deterministic_log(x) - expected) / ulp;
      worst_ulps = std::max(worst_ulps, ulps);
      worse += ulps <= 2.0 ? 0 : 1;
    };
    for (int i = 0; i < 100000; ++i) {
      const double x = rng.uniform01();
      if (x > 0.0) {
        check(x);
      }
    }
    for (int i = 0; i < 10000; ++i) {
      check(std::pow(10.0, 600.0 * rng.uniform01() - 300.0));
    }
    CAPTURE(worst_ulps);
    CHECK(worse == 0);
  }
}

SCENARIO("standard_normal is the polar method with every operation rounded on its own") {
  // The same uniforms through the polar method with each intermediate stored to a volatile, so
  // no multiply-add can be fused: equal bits here on every platform means standard_normal is
  // not fused either (GCC fuses by default on aarch64).
  Xoshiro256StarStar a(2718);
  Xoshiro256StarStar b(2718);
  int differing = 0;
  for (int i = 0; i < 10000; ++i) {
    const fidseek::NormalPair pair = fidseek::standard_normal_pair(a);
    for (;;) {
      volatile double u = 2.0 * b.uniform01();
      u = u - 1.0;
      volatile double v = 2.0 * b.uniform01();
      v = v - 1.0;
      volatile double uu = u * u;
      volatile double vv = v * v;
      volatile double s = uu + vv;
      if (s > 0.0 && s < 1.0) {
        volatile double l = fidseek::deterministic_log(s);
        volatile double q = -2.0 * l;
        q = q / s;
        volatile double factor = std::sqrt(q);
        volatile double first = u * factor;
        volatile double second = v * factor;
        differing += (first == pair.first && second == pair.second) ? 0 : 1;
        break;
      }
    }
  }
  CHECK(differing == 0);
}

SCENARIO("standard_normal has the moments and tail mass of N(0, 1)") {
  // n = 1e5 draws. Bounds are 5 standard errors: mean SE = 1/sqrt(n); variance SE = sqrt(2/n);
  // P(|X| < 1) = erf(1/sqrt 2) = 0.682689..., SE = sqrt(p (1 - p) / n).
  constexpr int kN = 100000;
  Xoshiro256StarStar rng(20180611);
  double sum = 0.0;
  double sum_sq = 0.0;
  int inside_one = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = fidseek::standard_normal(rng);
    sum += x;
    sum_sq += x * x;
    inside_one += std::abs(x) < 1.0 ? 1 : 0;
  }
  const double n = static_cast<double>(kN);
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  const double p_expected = std::erf(1.0 / std::sqrt(2.0));
  const double p = static_cast<double>(inside_one) / n;
  CHECK(std::abs(mean) < 5.0 / std::sqrt(n));
  CHECK(std::abs(variance - 1.0) < 5.0 * std::sqrt(2.0 / n));
  CHECK(std::abs(p - p_expected) < 5.0 * std::sqrt(p_expected * (1.0 - p_expected) / n));
}

SCENARIO("the 2-D sampler factors the covariance and refuses one that is not positive definite") {
  GIVEN("cov = [4 2; 2 5], whose Cholesky factor is [2 0; 1 2] by hand") {
    Mat2 cov;
    cov << 4.0, 2.0, 2.0, 5.0;
    const std::optional<GaussianSampler2> g = GaussianSampler2::make(Vec2(1.0, -1.0), cov);
    REQUIRE(g.has_value());
    const Mat2 l = g->cholesky_factor();
    CHECK(l(0, 0) == Approx(2.0));
    CHECK(l(0, 1) == 0.0);
    CHECK(l(1, 0) == Approx(1.0));
    CHECK(l(1, 1) == Approx(2.0));
  }
  GIVEN("covariances that are indefinite, singular, zero, asymmetric or not finite") {
    Mat2 indefinite;
    indefinite << 1.0, 2.0, 2.0, 1.0;
    Mat2 singular;
    singular << 1.0, 1.0, 1.0, 1.0;
    Mat2 asymmetric;
    asymmetric << 1.0, 0.5, 0.0, 1.0;
    Mat2 not_finite = Mat2::Identity();
    not_finite(1, 1) = std::nan("");
    THEN("each is refused") {
      CHECK_FALSE(GaussianSampler2::make(Vec2::Zero(), indefinite).has_value());
      CHECK_FALSE(GaussianSampler2::make(Vec2::Zero(), singular).has_value());
      CHECK_FALSE(GaussianSampler2::make(Vec2::Zero(), Mat2::Zero()).has_value());
      CHECK_FALSE(GaussianSampler2::make(Vec2::Zero(), asymmetric).has_value());
      CHECK_FALSE(GaussianSampler2::make(Vec2::Zero(), not_finite).has_value());
      CHECK_FALSE(GaussianSampler2::make(Vec2(std::nan(""), 0.0), Mat2::Identity()).has_value());
    }
  }
}

SCENARIO("2-D samples have the requested mean and covariance") {
  // n = 1e5 draws from N(mu, S). Bounds are 5 standard errors: for the mean, sqrt(S_ii / n); for
  // a covariance entry of a Gaussian, Var(S_hat_ij) = (S_ii S_jj + S_ij^2) / n.
  constexpr int kN = 100000;
  const Vec2 mu(0.94, 0.34);
  Mat2 s;
  s << 9e-6, 4e-6, 4e-6, 16e-6;  // 3 mm and 4 mm standard deviations, correlation 1/3
  const std::optional<GaussianSampler2> g = GaussianSampler2::make(mu, s);
  REQUIRE(g.has_value());
  Xoshiro256StarStar rng(7);
  Vec2 sum = Vec2::Zero();
  Mat2 sum_outer = Mat2::Zero();
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int i = 0; i < kN; ++i) {
      const Vec2 d = g->sample(rng) - mu;
      sum += d;
      sum_outer += d * d.transpose();
    }
  });
  const double n = static_cast<double>(kN);
  const Vec2 mean_offset = sum / n;
  const Mat2 cov = sum_outer / n - mean_offset * mean_offset.transpose();
  CHECK(allocations == 0);
  for (int i = 0; i < 2; ++i) {
    CHECK(std::abs(mean_offset(i)) < 5.0 * std::sqrt(s(i, i) / n));
    for (int j = 0; j < 2; ++j) {
      const double se = std::sqrt((s(i, i) * s(j, j) + s(i, j) * s(i, j)) / n);
      CHECK(std::abs(cov(i, j) - s(i, j)) < 5.0 * se);
    }
  }
}
