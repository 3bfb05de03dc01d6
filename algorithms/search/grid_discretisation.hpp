#pragma once
// Sample discretisation and probability ordering (paper sec. 2.1.3, made precise in DESIGN.md).
//
// Samples s drawn from N(mean, cov) are snapped to a square grid of pitch gamma anchored at the
// mean, cell index i = round((s - mean) / gamma) per axis (halves away from zero), so the mean's
// own cell is (0, 0) and neighbouring cell centres are exactly gamma apart. Samples in the same
// cell merge into one cell with a count. Cells are ordered most likely first:
//   1. sample count, descending;
//   2. ties: Gaussian density at the cell centre, higher first, i.e. smaller Mahalanobis
//      distance d^T cov^-1 d with d = centre - mean, compared at a resolution of 1e-9 (see
//      mahalanobis_order_key) so that cells equidistant in exact arithmetic tie instead of being
//      ordered by rounding noise: mirror images, and Pythagorean offsets such as (1, 7) and
//      (5, 5) under an isotropic covariance;
//   3. ties again: index (ix, iy) ascending, so the order is total and the same everywhere.
// Merging counts samples in a fixed table over the samples' bounding box of cells (sorting when
// the box is too large); ordering is std::sort on the cells. No heap.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/search/search_status.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace fidseek::search {

struct GridCell {
  Vec2 centre = Vec2::Zero();        // mean + gamma (ix, iy), same frame as the samples
  std::int32_t ix = 0;               // cell index along x
  std::int32_t iy = 0;               // cell index along y
  std::size_t count = 0;             // samples that fell in the cell
  double mahalanobis_squared = 0.0;  // d^T cov^-1 d at the centre (ordering key 2)
};

// Cell index of one coordinate offset; kCellIndexLimit bounds |index| so it fits int32 with room.
inline constexpr double kCellIndexLimit = 1073741824.0;  // 2^30

// The density key of ordering rule 2: d^T cov^-1 d rounded to a multiple of 1e-9.
inline double mahalanobis_order_key(double mahalanobis_squared) {
  constexpr double kResolution = 1e9;
  return std::round(mahalanobis_squared * kResolution);
}

namespace detail {

struct CellKey {
  std::int32_t ix;
  std::int32_t iy;
};

inline bool index_less(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by) {
  return ax < bx || (ax == bx && ay < by);
}

}  // namespace detail

// Writes the ordered cells of `samples` into `cells` (cleared first). `cov` is the covariance
// the samples were drawn with (for the density tie-break); `anchor` is its mean.
template <std::size_t NSamples, std::size_t NCells>
[[nodiscard]] SearchStatus discretise(const FixedVector<Vec2, NSamples>& samples,
                                      const Vec2& anchor, const Mat2& cov, double pitch,
                                      FixedVector<GridCell, NCells>& cells) {
  static_assert(NCells >= NSamples, "every sample may fall in a cell of its own");
  cells.clear();
  if (!std::isfinite(pitch) || !(pitch > 0.0)) {
    return SearchStatus::kInvalidParameters;
  }
  if (!anchor.allFinite() || !cov.allFinite()) {
    return SearchStatus::kNotFinite;
  }
  const Eigen::LLT<Mat2> llt(cov);
  if (llt.info() != Eigen::Success || !(llt.matrixL()(0, 0) > 0.0) ||
      !(llt.matrixL()(1, 1) > 0.0)) {
    return SearchStatus::kCovarianceNotPositive;
  }

  // sec. 2.1.3: index = round((s - mean) / gamma) per axis.
  // Left uninitialised on purpose: the first n entries are written before any is read.
  std::array<detail::CellKey, NSamples> keys;  // NOLINT(cppcoreguidelines-pro-type-member-init)
  const std::size_t n = samples.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!samples[k].allFinite()) {
      return SearchStatus::kNotFinite;
    }
    const Vec2 scaled = (samples[k] - anchor) / pitch;
    if (!(std::abs(scaled.x()) < kCellIndexLimit) || !(std::abs(scaled.y()) < kCellIndexLimit)) {
      return SearchStatus::kCellIndexOutOfRange;
    }
    keys[k] = detail::CellKey{static_cast<std::int32_t>(std::round(scaled.x())),
                              static_cast<std::int32_t>(std::round(scaled.y()))};
  }

  // Merge duplicates into counted cells. Samples of one Gaussian span a small box of cells, so
  // they are counted in a table over that box (O(n), no data-dependent branches); a box larger
  // than the table, from a pathological spread, falls back to sorting the indices.
  SearchStatus status = SearchStatus::kOk;
  auto emit = [&](std::int32_t ix, std::int32_t iy, std::size_t count) {
    GridCell cell;
    cell.ix = ix;
    cell.iy = iy;
    cell.count = count;
    const Vec2 offset = pitch * Vec2(static_cast<double>(ix), static_cast<double>(iy));
    cell.centre = anchor + offset;
    cell.mahalanobis_squared = offset.dot(llt.solve(offset));
    if (!cells.push_back(cell)) {
      status = SearchStatus::kCapacityExceeded;  // unreachable: NCells >= NSamples
    }
  };
  std::int32_t min_x = 0;
  std::int32_t max_x = 0;
  std::int32_t min_y = 0;
  std::int32_t max_y = 0;
  for (std::size_t k = 0; k < n; ++k) {
    min_x = std::min(min_x, keys[k].ix);
    max_x = std::max(max_x, keys[k].ix);
    min_y = std::min(min_y, keys[k].iy);
    max_y = std::max(max_y, keys[k].iy);
  }
  const std::int64_t width = std::int64_t{max_x} - min_x + 1;
  const std::int64_t height = std::int64_t{max_y} - min_y + 1;
  constexpr std::int64_t kTableCells = 4096;
  if (n > 0 && NSamples <= 0xffff && width * height <= kTableCells) {
    // Only the width * height cells used are zeroed (below), not all 4096.
    std::array<std::uint16_t, kTableCells> table;  // NOLINT(cppcoreguidelines-pro-type-member-init)
    std::fill(table.begin(), table.begin() + width * height, std::uint16_t{0});
    for (std::size_t k = 0; k < n; ++k) {
      ++table[static_cast<std::size_t>((keys[k].iy - min_y) * width + (keys[k].ix - min_x))];
    }
    for (std::int64_t row = 0; row < height; ++row) {
      for (std::int64_t col = 0; col < width; ++col) {
        const std::uint16_t count = table[static_cast<std::size_t>(row * width + col)];
        if (count != 0) {
          emit(static_cast<std::int32_t>(min_x + col), static_cast<std::int32_t>(min_y + row),
               count);
        }
      }
    }
  } else {
    // GCC 12 for armhf at -O3 reports array-bounds inside std::sort's insertion step for small
    // capacities (n <= NSamples always holds: keys has NSamples elements and n counts into it);
    // the warning is a false positive, silenced for this call only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
    std::sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n),
              [](const detail::CellKey& a, const detail::CellKey& b) {
                return detail::index_less(a.ix, a.iy, b.ix, b.iy);
              });
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    for (std::size_t k = 0; k < n;) {
      std::size_t end = k + 1;
      while (end < n && keys[end].ix == keys[k].ix && keys[end].iy == keys[k].iy) {
        ++end;
      }
      emit(keys[k].ix, keys[k].iy, end - k);
      k = end;
    }
  }
  if (status != SearchStatus::kOk) {
    return status;
  }

  // Most likely first (count, then density, then index).
  std::sort(cells.begin(), cells.end(), [](const GridCell& a, const GridCell& b) {
    if (a.count != b.count) {
      return a.count > b.count;
    }
    const double key_a = mahalanobis_order_key(a.mahalanobis_squared);
    const double key_b = mahalanobis_order_key(b.mahalanobis_squared);
    if (key_a != key_b) {
      return key_a < key_b;
    }
    return detail::index_less(a.ix, a.iy, b.ix, b.iy);
  });
  return status;
}

}  // namespace fidseek::search
