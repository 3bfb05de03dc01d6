#pragma once
// One log-pane line per mission event, e.g. "f2 hit t_i 1.23 s e_i 4.6 mm": short, so that
// with its time stamp it fits the log pane of an 80-column screen (37 columns).
// Fiducials are numbered from 1, as in the paper's table 1 and the fiducial table.

#include <cstddef>

#include "console/console_snapshot.hpp"

namespace fidseek::console {

// The event's text without its time stamp. `snapshot` supplies the fiducial's record (t_i,
// e_i) for an interception. Returns false when the text was truncated.
bool format_event(const mission::MissionEvent& event, const ConsoleSnapshot& snapshot, char* out,
                  std::size_t out_size);

}  // namespace fidseek::console
