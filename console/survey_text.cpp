#include "console/survey_text.hpp"

#include <cmath>
#include <cstdio>

#include "console/display_units.hpp"

namespace fidseek::console {

bool format_surveyed_leans(const FixedVector<Vec2, mission::kMaxFiducials>& leans, char* out,
                           std::size_t out_size) {
  if (out_size == 0) {
    return false;
  }
  out[0] = '\0';
  if (leans.empty()) {
    return false;
  }
  std::size_t used = 0;
  const auto append = [&](int written) {
    if (written < 0 || used + static_cast<std::size_t>(written) >= out_size) {
      return false;
    }
    used += static_cast<std::size_t>(written);
    return true;
  };
  bool fits = append(std::snprintf(out, out_size, "surveyed tube leans, deg:"));
  for (std::size_t i = 0; fits && i < leans.size(); ++i) {
    const double lean = radians_to_degrees(std::atan(std::hypot(leans[i].x(), leans[i].y())));
    fits = append(std::snprintf(out + used, out_size - used, " f%zu %.1f", i + 1, lean));
  }
  fits = fits && append(std::snprintf(out + used, out_size - used, " (6DOF methods)"));
  if (!fits) {
    out[0] = '\0';
  }
  return fits;
}

}  // namespace fidseek::console
