#pragma once
// Settings of the operator console. Read once at start-up (the firmware's configuration);
// ConsoleModel's constructor checks them and throws std::invalid_argument on nonsense.

#include "algorithms/mission/mission_config.hpp"

namespace fidseek::console {

struct ConsoleConfig {
  // The speeds 'r' may start a run at, m/s. DESIGN.md "Simulated world": 1 to 3 cm/s in
  // 0.25 cm/s steps (paper sec. 3). min and max must be whole multiples of the step.
  double min_speed = 0.01;
  double max_speed = 0.03;
  double speed_step = 0.0025;
  double initial_speed = 0.02;  // rounded to the nearest step inside the range
  mission::SearchMethod initial_method = mission::SearchMethod::kStochastic;

  // The Pioneer 3-DX body drawn in the top-down view, m (reference/pioneer-arcos.md
  // "Physical": 425 x 511 mm, the 511 mm along x of B).
  double base_length = 0.511;
  double base_width = 0.425;

  // Height over width of one terminal character cell; the top-down view keeps the world's
  // aspect ratio with it (2 for the usual 8x16 or 10x20 fonts).
  double cell_aspect = 2.0;
  // Half the side of the square the "search" view shows around the current fiducial, m: the
  // 4 cm spiral radius (eq. 1, R) plus the arm's approach error, with room to spare.
  double search_view_half_size = 0.08;

  // kPointReached arrives once per search point; left out of the log pane by default so it
  // does not push the interceptions and misses out (the view shows visited points anyway).
  bool log_points_reached = false;
};

}  // namespace fidseek::console
