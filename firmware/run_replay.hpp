#pragma once
// Replays a run folder through the unchanged mission (firmware/README.md, "Replay"): the
// mission configuration from the folder's config.toml with the header's method, speed, heading
// and seed, then every logged input (I line) stepped in order, and the events that come out
// compared with the logged E lines. Used by `fidseek-sim replay RUN_DIR` and by the replay
// test that runs on every architecture (tests/replay/).
//
//   const ReplayReport r = replay_run_folder("logs/20261215T170000Z-stochastic");
//   if (!r.events_match) { print r.first_difference }
//
// Where the log ends in a fault (an F line of cycle c): the I line of c was stepped only if the
// mission's output for c (an E, B or A line of cycle c) was logged before the F; otherwise the
// fault came before the step, and replay stops before c. A trailing line without its newline
// (a killed run) is not read.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace fidseek::firmware {

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayReport {
  std::string method;               // from the header
  std::size_t inputs_stepped = 0;   // I lines given to the mission
  std::size_t recorded_events = 0;  // E lines in the log (up to where replay stopped)
  std::size_t replayed_events = 0;  // events the replayed mission produced
  bool events_match = false;        // the same E lines, in order, byte for byte
  std::string stopped_at;           // "the end of the log" or "events.log:N (F ...)"
  std::string first_difference;     // empty when they match: line numbers and both lines
};

// Throws ReplayError naming the file (and line) when the folder cannot be replayed: no
// events.log or config.toml, a header that is not run log v2, a configuration the firmware
// would refuse, or an I line its grammar refuses.
[[nodiscard]] ReplayReport replay_run_folder(const std::string& folder);

}  // namespace fidseek::firmware
