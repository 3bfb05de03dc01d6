#include "console/event_text.hpp"

#include <cstdio>

#include "algorithms/search/search_status.hpp"
#include "console/display_units.hpp"

namespace fidseek::console {
namespace {

using mission::EventKind;

bool fits(int written, std::size_t out_size) {
  return written >= 0 && static_cast<std::size_t>(written) < out_size;
}

}  // namespace

bool format_event(const mission::MissionEvent& event, const ConsoleSnapshot& snapshot, char* out,
                  std::size_t out_size) {
  if (out_size == 0) {
    return false;
  }
  const int f = event.fiducial + 1;
  int written = 0;
  switch (event.kind) {
    case EventKind::kRunStarted:
      written = std::snprintf(out, out_size, "run started");
      break;
    case EventKind::kApproach:
      written = std::snprintf(out, out_size, "f%d approach", f);
      break;
    case EventKind::kSearchStarted:
      written = std::snprintf(out, out_size, "f%d search, %d points", f, event.point);
      break;
    case EventKind::kPointReached:
      written = std::snprintf(out, out_size, "f%d point %d reached", f, event.point + 1);
      break;
    case EventKind::kReplanned:
      written = std::snprintf(out, out_size, "f%d replanned, %d points", f, event.point);
      break;
    case EventKind::kIntercepted: {
      const bool known =
          event.fiducial >= 0 && static_cast<std::size_t>(event.fiducial) < snapshot.records.size();
      if (known) {
        const mission::FiducialRecord& record =
            snapshot.records[static_cast<std::size_t>(event.fiducial)];
        written = std::snprintf(out, out_size, "f%d hit t_i %.2f s e_i %.1f mm", f,
                                record.search_time, metres_to_millimetres(record.position_error));
      } else {
        written = std::snprintf(out, out_size, "f%d hit", f);
      }
      break;
    }
    case EventKind::kForeignReflector:
      written = std::snprintf(out, out_size, "f%d foreign reflector ignored", f);
      break;
    case EventKind::kMissed:
      written = std::snprintf(out, out_size, "f%d MISSED", f);
      break;
    case EventKind::kWaitingForReach:
      written = std::snprintf(out, out_size, "f%d out of reach ahead: waiting", f);
      break;
    case EventKind::kPlanFailed:
      written = std::snprintf(out, out_size, "f%d no plan: %s", f,
                              search::to_string(static_cast<search::SearchStatus>(event.code)));
      break;
    case EventKind::kSensorStuck:
      written = std::snprintf(out, out_size, "SENSOR STUCK ON: run stopped");
      break;
    case EventKind::kRunFinished:
      written = std::snprintf(out, out_size, "run finished");
      break;
    case EventKind::kRunAborted:
      written = std::snprintf(out, out_size, "run aborted");
      break;
    default:
      written = std::snprintf(out, out_size, "event %d", static_cast<int>(event.kind));
      break;
  }
  return fits(written, out_size);
}

}  // namespace fidseek::console
