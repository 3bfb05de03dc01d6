#pragma once
// The simulated world's truth beside a run log (fidseek-sim serve --world --truth-dir DIR):
// where the base really was and where each fiducial really is, so a report can overlay them on
// what the robot believed. One text file, DIR/world-truth.txt, one record per line, times on
// CLOCK_MONOTONIC (the firmware's run log names its mission clock's epoch on the same clock:
// "N 0 0 mission clock epoch CLOCK_MONOTONIC <s> s"):
//
//   # fidseek-sim world truth v1: scenario <file> seed <seed>
//   fiducial <index> <x> <y>                 true p_i in W (m), once at the start
//   pose <mono_s> <x> <y> <heading>          true base pose in W every `pose_interval`
//   edge <mono_s> <rising 0/1> <fiducial>    every edge of the world's sensor output
//
// The writer appends with stdio (buffered, flushed once a second and at the end) from the
// world thread; a line costs a few microseconds, well inside the 1 ms world step.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "algorithms/common/geometry.hpp"

namespace fidseek::sim {

inline constexpr const char* kWorldTruthFile = "world-truth.txt";

class WorldTruthWriter {
 public:
  // Creates DIR (mkdir -p) and DIR/world-truth.txt (replacing one there). Throws
  // std::runtime_error naming the path.
  WorldTruthWriter(const std::string& dir, const std::string& scenario, std::uint64_t seed,
                   const std::vector<Vec2>& fiducials, double pose_interval_s = 0.01);
  ~WorldTruthWriter();
  WorldTruthWriter(const WorldTruthWriter&) = delete;
  WorldTruthWriter& operator=(const WorldTruthWriter&) = delete;

  // The true base pose at `mono_s`; written when pose_interval has passed since the last one.
  void pose(double mono_s, const Vec2& position, double heading);
  void edge(double mono_s, bool rising, int fiducial);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  double interval_;
  double last_pose_ = -1e300;
  double last_flush_ = -1e300;
};

struct TruthPose {
  double mono_s = 0.0;
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
};

struct TruthEdge {
  double mono_s = 0.0;
  bool rising = false;
  int fiducial = -1;
};

struct WorldTruth {
  std::string header;
  std::vector<Vec2> fiducials;
  std::vector<TruthPose> poses;  // in time order
  std::vector<TruthEdge> edges;
};

// Reads DIR/world-truth.txt. False (and `error` says why, with the line) when it is missing or
// not that format; a last line cut short (the simulator killed) is left out, not an error.
[[nodiscard]] bool read_world_truth(const std::string& path, WorldTruth& truth, std::string& error);

// The true base position at `mono_s`, linear between the two poses around it. False outside
// the recorded span.
[[nodiscard]] bool true_position_at(const WorldTruth& truth, double mono_s, Vec2& position);

}  // namespace fidseek::sim
