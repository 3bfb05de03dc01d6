#pragma once
// The outcome of every search-point computation. Anything but kOk means the output must not be
// used as a plan.

namespace fidseek::search {

enum class SearchStatus {
  kOk,
  kInvalidParameters,      // a pitch, step, radius or count that is not positive and finite
  kCapacityExceeded,       // more points than the output can hold; the output holds the first
  kCovarianceNotPositive,  // a sampling or ordering covariance that is not SPD
  kNotFinite,              // a sample or point with a NaN or infinite coordinate
  kCellIndexOutOfRange,    // a sample more than 2^30 grid pitches from the anchor
  kModelFailure,           // the motion-time model returned a negative or non-finite time
  kNoReachablePoint,       // the motion-time model could reach none of the points
};

// A short English name of the status, for logs and the console.
const char* to_string(SearchStatus status);

}  // namespace fidseek::search
