#include "simulation/report/world_truth.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "simulation/experiment/report_files.hpp"

namespace fidseek::sim {

WorldTruthWriter::WorldTruthWriter(const std::string& dir, const std::string& scenario,
                                   std::uint64_t seed, const std::vector<Vec2>& fiducials,
                                   double pose_interval_s)
    : path_(dir + "/" + kWorldTruthFile), interval_(pose_interval_s) {
  make_folder(dir);
  file_ = std::fopen(path_.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  std::fprintf(file_, "# fidseek-sim world truth v1: scenario %s seed %llu\n", scenario.c_str(),
               static_cast<unsigned long long>(seed));
  for (std::size_t i = 0; i < fiducials.size(); ++i) {
    std::fprintf(file_, "fiducial %zu %.17g %.17g\n", i, fiducials[i].x(), fiducials[i].y());
  }
  std::fflush(file_);
}

WorldTruthWriter::~WorldTruthWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void WorldTruthWriter::pose(double mono_s, const Vec2& position, double heading) {
  if (mono_s - last_pose_ < interval_) {
    return;
  }
  last_pose_ = mono_s;
  std::fprintf(file_, "pose %.9f %.17g %.17g %.17g\n", mono_s, position.x(), position.y(), heading);
  if (mono_s - last_flush_ >= 1.0) {
    std::fflush(file_);
    last_flush_ = mono_s;
  }
}

void WorldTruthWriter::edge(double mono_s, bool rising, int fiducial) {
  std::fprintf(file_, "edge %.9f %d %d\n", mono_s, rising ? 1 : 0, fiducial);
  std::fflush(file_);
}

bool read_world_truth(const std::string& path, WorldTruth& truth, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot be read";
    return false;
  }
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  truth = WorldTruth{};
  std::size_t begin = 0;
  int number = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      break;  // a line the simulator did not finish: left out
    }
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++number;
    if (number == 1) {
      if (line.rfind("# fidseek-sim world truth v1:", 0) != 0) {
        error = path;
        error += ":1: not a fidseek-sim world truth v1 file: '" + line;
        error += "'";
        return false;
      }
      truth.header = line;
      continue;
    }
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    bool ok = false;
    if (kind == "fiducial") {
      std::size_t index = 0;
      double x = 0.0;
      double y = 0.0;
      ok = static_cast<bool>(fields >> index >> x >> y) && index == truth.fiducials.size();
      truth.fiducials.emplace_back(x, y);
    } else if (kind == "pose") {
      TruthPose p;
      double x = 0.0;
      double y = 0.0;
      ok = static_cast<bool>(fields >> p.mono_s >> x >> y >> p.heading) &&
           (truth.poses.empty() || p.mono_s >= truth.poses.back().mono_s);
      p.position = Vec2(x, y);
      truth.poses.push_back(p);
    } else if (kind == "edge") {
      TruthEdge e;
      int rising = 0;
      ok = static_cast<bool>(fields >> e.mono_s >> rising >> e.fiducial);
      e.rising = rising == 1;
      truth.edges.push_back(e);
    }
    if (!ok) {
      error = path;
      error += ":" + std::to_string(number);
      error += ": not a truth record: '" + line;
      error += "'";
      return false;
    }
  }
  if (number == 0) {
    error = path + ": empty";
    return false;
  }
  return true;
}

bool true_position_at(const WorldTruth& truth, double mono_s, Vec2& position) {
  const std::vector<TruthPose>& p = truth.poses;
  if (p.empty() || mono_s < p.front().mono_s || mono_s > p.back().mono_s) {
    return false;
  }
  const auto after = std::lower_bound(p.begin(), p.end(), mono_s,
                                      [](const TruthPose& a, double t) { return a.mono_s < t; });
  if (after == p.begin()) {
    position = after->position;
    return true;
  }
  const TruthPose& a = *(after - 1);
  const TruthPose& b = *after;
  const double span = b.mono_s - a.mono_s;
  const double u = span > 0.0 ? (mono_s - a.mono_s) / span : 0.0;
  position = a.position + u * (b.position - a.position);
  return true;
}

}  // namespace fidseek::sim
