// Discretisation and ordering (sec. 2.1.3) against hand-placed samples and, for random draws,
// the properties the order promises.

#include "algorithms/search/grid_discretisation.hpp"
#include "algorithms/common/random.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

using fidseek::FixedVector;
using fidseek::GaussianSampler2;
using fidseek::Mat2;
using fidseek::Vec2;
using fidseek::search::GridCell;
using fidseek::search::SearchStatus;

namespace {

constexpr double kGamma = 0.014;

template <std::size_t N>
FixedVector<Vec2, N> make_samples(std::initializer_list<Vec2> list) {
  FixedVector<Vec2, N> out;
  for (const Vec2& v : list) {
    REQUIRE(out.push_back(v));
  }
  return out;
}

}  // namespace

SCENARIO("hand-placed samples merge into counted cells, most samples first") {
  GIVEN("six samples about the anchor (0.94, 0.34), isotropic covariance") {
    const Vec2 anchor(0.94, 0.34);
    // Offsets / gamma: (0.07, 0.14) -> (0,0); (1.07, 0) -> (1,0); (0.493, 0) -> (0,0);
    // (0.507, 0) -> (1,0); (-1, 2) -> (-1,2); (0.93, -0.07) -> (1,0).
    const auto samples = make_samples<8>(
        {anchor + Vec2(0.001, 0.002), anchor + Vec2(0.015, 0.0), anchor + Vec2(0.0069, 0.0),
         anchor + Vec2(0.0071, 0.0), anchor + Vec2(-0.014, 0.028), anchor + Vec2(0.013, -0.001)});
    FixedVector<GridCell, 8> cells;
    REQUIRE(fidseek::search::discretise(samples, anchor, 1e-4 * Mat2::Identity(), kGamma, cells) ==
            SearchStatus::kOk);
    THEN("three cells: (1,0) x3, (0,0) x2, (-1,2) x1, centred on the grid") {
      REQUIRE(cells.size() == 3);
      CHECK(cells[0].ix == 1);
      CHECK(cells[0].iy == 0);
      CHECK(cells[0].count == 3);
      CHECK(cells[0].centre.x() == Approx(0.954));
      CHECK(cells[0].centre.y() == Approx(0.34));
      CHECK(cells[1].ix == 0);
      CHECK(cells[1].iy == 0);
      CHECK(cells[1].count == 2);
      CHECK(cells[1].centre.x() == Approx(0.94));
      CHECK(cells[2].ix == -1);
      CHECK(cells[2].iy == 2);
      CHECK(cells[2].count == 1);
      CHECK(cells[2].centre.x() == Approx(0.926));
      CHECK(cells[2].centre.y() == Approx(0.368));
    }
  }
}

SCENARIO("equal counts are ordered by the density at the cell centre") {
  GIVEN("cov = diag(1e-4, 1e-6): narrow in y; one sample in cell (0,2), one in cell (3,0)") {
    Mat2 cov;
    cov << 1e-4, 0.0, 0.0, 1e-6;
    const auto samples = make_samples<4>({Vec2(0.0, 0.028), Vec2(0.042, 0.0)});
    FixedVector<GridCell, 4> cells;
    REQUIRE(fidseek::search::discretise(samples, Vec2::Zero(), cov, kGamma, cells) ==
            SearchStatus::kOk);
    // d^T cov^-1 d: (0, 0.028) -> 0.028^2 / 1e-6 = 784; (0.042, 0) -> 0.042^2 / 1e-4 = 17.64.
    THEN("the farther cell along the wide axis comes first") {
      REQUIRE(cells.size() == 2);
      CHECK(cells[0].ix == 3);
      CHECK(cells[0].mahalanobis_squared == Approx(17.64));
      CHECK(cells[1].iy == 2);
      CHECK(cells[1].mahalanobis_squared == Approx(784.0));
    }
  }
  GIVEN("two cells mirrored through the anchor, same count and density") {
    const auto samples = make_samples<4>({Vec2(0.014, 0.0), Vec2(-0.014, 0.0)});
    FixedVector<GridCell, 4> cells;
    REQUIRE(fidseek::search::discretise(samples, Vec2::Zero(), 1e-4 * Mat2::Identity(), kGamma,
                                        cells) == SearchStatus::kOk);
    THEN("the final key, index ascending, puts (-1,0) first") {
      REQUIRE(cells.size() == 2);
      CHECK(cells[0].ix == -1);
      CHECK(cells[1].ix == 1);
    }
  }
}

SCENARIO("256 Gaussian draws give unique grid cells in non-increasing probability") {
  const Vec2 mean(0.94, 0.34);
  Mat2 cov;
  cov << 1.1e-5, 3e-6, 3e-6, 1.1e-5;  // 3.3 mm per axis, correlated
  const std::optional<GaussianSampler2> sampler = GaussianSampler2::make(mean, cov);
  REQUIRE(sampler.has_value());
  fidseek::Xoshiro256StarStar rng(5);
  FixedVector<Vec2, 256> samples;
  for (int k = 0; k < 256; ++k) {
    REQUIRE(samples.push_back(sampler->sample(rng)));
  }
  FixedVector<GridCell, 256> cells;
  REQUIRE(fidseek::search::discretise(samples, mean, cov, kGamma, cells) == SearchStatus::kOk);
  REQUIRE(cells.size() > 1);
  std::size_t total = 0;
  int off_grid = 0;
  int duplicates = 0;
  int out_of_order = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const GridCell& c = cells[i];
    total += c.count;
    const Vec2 expected_centre =
        mean + kGamma * Vec2(static_cast<double>(c.ix), static_cast<double>(c.iy));
    off_grid += (c.centre - expected_centre).norm() < 1e-12 ? 0 : 1;
    for (std::size_t j = i + 1; j < cells.size(); ++j) {
      duplicates += (cells[j].ix == c.ix && cells[j].iy == c.iy) ? 1 : 0;
    }
    if (i > 0) {
      const GridCell& p = cells[i - 1];
      const bool ordered = p.count > c.count ||
                           (p.count == c.count && p.mahalanobis_squared <= c.mahalanobis_squared);
      out_of_order += ordered ? 0 : 1;
    }
  }
  // Every sample is within half a pitch (per axis) of the centre of the cell that counts it:
  // count, for every cell, the samples whose nearest grid node it is.
  std::size_t recounted = 0;
  for (const GridCell& c : cells) {
    for (const Vec2& s : samples) {
      const Vec2 d = (s - c.centre) / kGamma;
      recounted += (std::abs(d.x()) <= 0.5 && std::abs(d.y()) <= 0.5) ? 1 : 0;
    }
  }
  CHECK(total == 256);
  CHECK(recounted == 256);
  CHECK(off_grid == 0);
  CHECK(duplicates == 0);
  CHECK(out_of_order == 0);
  THEN("the mean's cell (0,0) is the most likely for this spread (sigma < gamma / 2)") {
    CHECK(cells[0].ix == 0);
    CHECK(cells[0].iy == 0);
  }
}

SCENARIO("bad discretisation inputs are reported") {
  const auto samples = make_samples<4>({Vec2(0.0, 0.0)});
  FixedVector<GridCell, 4> cells;
  Mat2 indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  CHECK(fidseek::search::discretise(samples, Vec2::Zero(), Mat2::Identity(), 0.0, cells) ==
        SearchStatus::kInvalidParameters);
  CHECK(fidseek::search::discretise(samples, Vec2::Zero(), indefinite, kGamma, cells) ==
        SearchStatus::kCovarianceNotPositive);
  const auto nan_sample = make_samples<4>({Vec2(std::nan(""), 0.0)});
  CHECK(fidseek::search::discretise(nan_sample, Vec2::Zero(), Mat2::Identity(), kGamma, cells) ==
        SearchStatus::kNotFinite);
  const auto far_sample = make_samples<4>({Vec2(1e8, 0.0)});  // 7e9 pitches away
  CHECK(fidseek::search::discretise(far_sample, Vec2::Zero(), Mat2::Identity(), kGamma, cells) ==
        SearchStatus::kCellIndexOutOfRange);
  CHECK(cells.empty());
}

SCENARIO("cells at the same exact distance tie on density and fall to the index key") {
  // Isotropic covariance: (1, 7) and (5, 5) are both sqrt(50) pitches from the anchor, and
  // (7, -1) too; 1 + 49 = 25 + 25. With cov = 1e-4 I the computed distance of (5, 5) is one ulp
  // above the other two (98.000000000000028 against 98), which must not decide the order.
  const auto samples = make_samples<4>(
      {Vec2(5 * kGamma, 5 * kGamma), Vec2(7 * kGamma, -kGamma), Vec2(kGamma, 7 * kGamma)});
  FixedVector<GridCell, 4> cells;
  REQUIRE(fidseek::search::discretise(samples, Vec2::Zero(), 1e-4 * Mat2::Identity(), kGamma,
                                      cells) == SearchStatus::kOk);
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].ix == 1);
  CHECK(cells[1].ix == 5);
  CHECK(cells[2].ix == 7);
}

SCENARIO("samples spread wider than the counting table are merged by sorting") {
  // (0, 0), (100, 100) and (100, 100) again: a 101 x 101 box of cells, over the 4096 table.
  const auto samples = make_samples<4>({Vec2(0.0, 0.0), Vec2(100 * kGamma, 100 * kGamma),
                                        Vec2(100 * kGamma + 0.001, 100 * kGamma - 0.001)});
  FixedVector<GridCell, 4> cells;
  REQUIRE(fidseek::search::discretise(samples, Vec2::Zero(), Mat2::Identity(), kGamma, cells) ==
          SearchStatus::kOk);
  REQUIRE(cells.size() == 2);
  CHECK(cells[0].ix == 100);
  CHECK(cells[0].iy == 100);
  CHECK(cells[0].count == 2);
  CHECK(cells[1].ix == 0);
  CHECK(cells[1].count == 1);
}
