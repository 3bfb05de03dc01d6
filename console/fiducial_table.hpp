#pragma once
// The fiducial table: one fixed-width text row per fiducial of the layout.
//
//    #   x m   y m state      t s  e mm pts
//    1  0.94  0.34 found     1.23   4.5  17
//
// index (1-based, as the paper's table 1 numbers the fiducials), p_i in W (m), the state,
// t_i (s; while searching, the time since arrival at the expected position), e_i (mm, once
// intercepted) and the search points tried. "-" where a value does not exist yet.

#include <cstddef>

#include "console/console_snapshot.hpp"

namespace fidseek::console {

inline constexpr const char* kFiducialTableHeader = " #   x m   y m state      t s  e mm pts";
inline constexpr std::size_t kFiducialRowWidth = 39;  // characters, without the NUL

// A short label of the state (at most 8 characters): pending, approach, search, found, missed.
const char* fiducial_state_label(mission::FiducialState state);

// Row i of the table into `out` (out_size > kFiducialRowWidth). Returns false when i is not a
// fiducial of the snapshot (out is then empty).
bool format_fiducial_row(const ConsoleSnapshot& snapshot, std::size_t i, char* out,
                         std::size_t out_size);

}  // namespace fidseek::console
