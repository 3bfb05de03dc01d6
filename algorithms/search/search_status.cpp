#include "algorithms/search/search_status.hpp"

namespace fidseek::search {

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::kOk:
      return "ok";
    case SearchStatus::kInvalidParameters:
      return "invalid parameters";
    case SearchStatus::kCapacityExceeded:
      return "capacity exceeded";
    case SearchStatus::kCovarianceNotPositive:
      return "covariance not positive definite";
    case SearchStatus::kNotFinite:
      return "coordinate not finite";
    case SearchStatus::kCellIndexOutOfRange:
      return "grid cell index out of range";
    case SearchStatus::kModelFailure:
      return "motion-time model failure";
    case SearchStatus::kNoReachablePoint:
      return "no reachable point";
  }
  return "unknown search status";
}

}  // namespace fidseek::search
