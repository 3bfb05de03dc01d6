#pragma once
// The seam between the search's iterative retiming (paper alg. 2) and a motion planner.
//
// A motion-time model answers, point by point along a planned sequence, how long the arm takes
// to move the tool from the previous point to the next one and settle there. Points are ground
// points in the base frame B (metres): after compensation (eq. 7) they are arm targets relative
// to the base at the time the arm arrives there, which is what the arm is commanded to. The
// retiming loop
// calls, once per pass over the sequence:
//
//   model.begin();                        // back to the arm's configuration at t0
//   MoveTime m = model.next(target_k);    // k = 0, 1, ... in order
//
// next() advances the model's notion of "previous point" only when the target is reachable; an
// unreachable target is reported and skipped, so the following segment starts from the last
// reachable point. Models must not allocate in begin()/next().

namespace fidseek {

struct MoveTime {
  bool reachable = false;
  double seconds = 0.0;  // move + settle time from the previous reachable point; 0 if unreachable
};

}  // namespace fidseek
