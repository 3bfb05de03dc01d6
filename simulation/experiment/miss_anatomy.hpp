#pragma once
// Where a method loses fiducials in a tilted world: each tube's outcome by what came before it
// (the run's first tube, one after a hit, one after a miss before the run's first hit, one after
// a miss that followed a hit) and by how far it leans (within a tool-down beam's acceptance
// angle, or past it), summed over a method's runs.
//
// Why these splits. After a hit the filter has measured the base's error, so the next tube's
// position is known to a few millimetres; after a miss it has not, and the error has grown with
// the distance driven: from the last hit, or, before the run's first, from the start, where the
// robot knows only its prior (and, seeing nothing of the world's errors, makes the same plans in
// every run at a speed). A tube leaning past the acceptance half-angle
// atan(2 (R - r_b) / H) (collimator.hpp) is invisible to a tool-down beam wherever it points,
// so only a tilted tool finds it. Found / searched per cell, and the fiducials per run each
// cell costs (its misses over the number of runs), which sum to the layout's count less n_f.
// A run that ended before a tube was decided (a fault, its time limit) is tallied up to the
// last tube it decided.

#include <array>
#include <cstddef>
#include <ostream>
#include <vector>

#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim {

enum class TubeContext : std::size_t {
  kFirst = 0,
  kAfterHit = 1,
  kAfterMissBeforeAnyHit = 2,  // the run has had no hit yet
  kAfterMissSinceHit = 3,      // a miss, with a hit earlier in the run
};
inline constexpr std::size_t kTubeContexts = 4;

struct MissCell {
  std::size_t tubes = 0;
  std::size_t found = 0;
};

struct MissAnatomy {
  double acceptance_rad = 0.0;  // the tilt that splits the tubes
  std::size_t runs = 0;
  // [context][0: tilt within the acceptance angle, 1: past it]
  std::array<std::array<MissCell, 2>, kTubeContexts> cells{};
};

// The tally of `method`'s runs in `results`; `acceptance_rad` splits the tubes' tilt.
[[nodiscard]] MissAnatomy tally_misses(const std::vector<RunResult>& results,
                                       mission::SearchMethod method, double acceptance_rad);

// A markdown table of the tally: context, tilt, found / tubes, the share found, and the
// fiducials per run the cell's misses cost; then one line each for the tubes before the run's
// first hit (its first tube and those after misses with no hit yet) and after it.
void write_miss_anatomy(std::ostream& md, const MissAnatomy& anatomy);

}  // namespace fidseek::sim
