#include "console/fiducial_table.hpp"

#include <cstdio>

#include "console/display_units.hpp"
#include "console/number_text.hpp"

namespace fidseek::console {
namespace {

using mission::FiducialState;

void dash(char* out, std::size_t out_size, int width) {
  std::snprintf(out, out_size, "%*s", width, "-");
}

}  // namespace

const char* fiducial_state_label(FiducialState state) {
  switch (state) {
    case FiducialState::kPending:
      return "pending";
    case FiducialState::kApproaching:
      return "approach";
    case FiducialState::kSearching:
      return "search";
    case FiducialState::kIntercepted:
      return "found";
    case FiducialState::kMissed:
      return "missed";
  }
  return "?";
}

bool format_fiducial_row(const ConsoleSnapshot& snapshot, std::size_t i, char* out,
                         std::size_t out_size) {
  if (out_size == 0) {
    return false;
  }
  out[0] = '\0';
  if (i >= snapshot.fiducials.size() || out_size <= kFiducialRowWidth) {
    return false;
  }
  const Vec2& p = snapshot.fiducials[i];
  mission::FiducialRecord record;  // pending until the mission says otherwise
  if (i < snapshot.records.size()) {
    record = snapshot.records[i];
  }

  char x[16];
  char y[16];
  char t[16];
  char e[16];
  char points[16];
  format_fixed_width(p.x(), 5, 2, x, sizeof x);
  format_fixed_width(p.y(), 5, 2, y, sizeof y);
  dash(t, sizeof t, 5);
  dash(e, sizeof e, 5);
  dash(points, sizeof points, 3);
  switch (record.state) {
    case FiducialState::kPending:
      break;
    case FiducialState::kApproaching:
      std::snprintf(points, sizeof points, "%3d", record.points_tried);
      break;
    case FiducialState::kSearching:
      if (record.arrival_time >= 0.0) {
        format_fixed_width(snapshot.run_time - record.arrival_time, 5, 2, t, sizeof t);
      }
      std::snprintf(points, sizeof points, "%3d", record.points_tried);
      break;
    case FiducialState::kIntercepted:
      format_fixed_width(record.search_time, 5, 2, t, sizeof t);
      format_fixed_width(metres_to_millimetres(record.position_error), 5, 1, e, sizeof e);
      std::snprintf(points, sizeof points, "%3d", record.points_tried);
      break;
    case FiducialState::kMissed:
      std::snprintf(points, sizeof points, "%3d", record.points_tried);
      break;
  }
  if (points[3] != '\0') {  // more than 999 points: keep the column width
    std::snprintf(points, sizeof points, "###");
  }
  std::snprintf(out, out_size, "%2zu %s %s %-8s %s %s %s", i + 1, x, y,
                fiducial_state_label(record.state), t, e, points);
  return true;
}

}  // namespace fidseek::console
