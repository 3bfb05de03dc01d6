#pragma once
// Why a fiducial of a simulated mission was missed, in words a person can act on, from the
// mission's own events: no plan could be made (the planner's status and what usually causes
// it), the fiducial never came within the arm's reach, or it was searched without a hit (and
// how often it was waited for again, out of reach ahead of the arm).

#include <string>
#include <vector>

#include "algorithms/mission/fiducial_record.hpp"
#include "algorithms/mission/mission_io.hpp"

namespace fidseek::sim {

// The reason fiducial `index` (0-based) was missed, given every event of the run and its
// record; empty when it was not missed.
[[nodiscard]] std::string miss_reason(std::size_t index, const mission::FiducialRecord& record,
                                      const std::vector<mission::MissionEvent>& events);

}  // namespace fidseek::sim
