#include "simulation/experiment/shard_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fidseek::sim {

namespace {

constexpr const char* kMagic = "fidseek-sim shard v1";

void add_hex(std::string& out, double v) {
  char text[40];
  std::snprintf(text, sizeof text, " %a", v);
  out += text;
}

void add_int(std::string& out, long long v) { out += " " + std::to_string(v); }

// Reads the tokens of one run line; every failure names the line.
class Tokens {
 public:
  Tokens(const std::string& line, std::string where) : in_(line), where_(std::move(where)) {}

  std::string word() {
    std::string w;
    if (!(in_ >> w)) {
      fail("the line ends early");
    }
    return w;
  }
  double real() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0') {
      fail("'" + w + "' is not a number");
    }
    return v;
  }
  unsigned long long whole(unsigned long long max) {
    const std::string w = word();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(w.c_str(), &end, 10);
    if (end == w.c_str() || *end != '\0' || w[0] == '-' || v > max) {
      fail("'" + w + "' is not a whole number up to " + std::to_string(max));
    }
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(where_ + ": " + why);
  }

 private:
  std::istringstream in_;
  std::string where_;
};

RunResult parse_run(Tokens& t, std::size_t& job) {
  constexpr unsigned long long kMaxCount = 1000000000ULL;
  job = static_cast<std::size_t>(t.whole(kMaxCount));
  RunResult run;
  const std::string method = t.word();
  if (!mission::parse_search_method(method.c_str(), run.spec.method)) {
    t.fail("unknown method '" + method + "'");
  }
  run.spec.speed = t.real();
  run.spec.repetition = static_cast<int>(t.whole(kMaxCount));
  run.spec.seed = t.whole(~0ULL);
  run.intercepted = static_cast<int>(t.whole(mission::kMaxFiducials));
  run.simulated_time = t.real();
  run.plans = static_cast<int>(t.whole(kMaxCount));
  run.phase = static_cast<mission::MissionPhase>(
      t.whole(static_cast<unsigned long long>(mission::MissionPhase::kFaulted)));
  run.fiducials.resize(t.whole(mission::kMaxFiducials));
  for (FiducialOutcome& f : run.fiducials) {
    f.record.state = static_cast<mission::FiducialState>(
        t.whole(static_cast<unsigned long long>(mission::FiducialState::kMissed)));
    f.record.search_time = t.real();
    f.record.position_error = t.real();
    f.true_miss_distance = t.real();
    f.record.points_tried = static_cast<int>(t.whole(kMaxCount));
    f.record.plans = static_cast<int>(t.whole(kMaxCount));
  }
  run.convergence.resize(t.whole(kMaxCount));
  for (std::vector<double>& plan : run.convergence) {
    plan.resize(t.whole(search::kMaxRetimingIterations));
    for (double& r : plan) {
      r = t.real();
    }
  }
  if (t.word() != "end") {
    t.fail("expected 'end' after the run's numbers");
  }
  return run;
}

}  // namespace

std::string sweep_identity(const SweepSpec& spec, const std::string& scenario) {
  std::string id = "methods=";
  for (std::size_t i = 0; i < spec.methods.size(); ++i) {
    id += (i == 0 ? "" : ",") + std::string(mission::to_string(spec.methods[i]));
  }
  id += " speeds=";
  for (std::size_t i = 0; i < spec.speeds.size(); ++i) {
    std::string v;
    add_hex(v, spec.speeds[i]);
    id += (i == 0 ? "" : ",") + v.substr(1);
  }
  id += " repetitions=" + std::to_string(spec.repetitions);
  id += " seed=" + std::to_string(spec.base_seed);
  id += std::string(" sampling=") +
        (spec.run.sampling == mission::SamplingCovariance::kPredicted ? "predicted" : "posterior");
  id += std::string(" compensation=") + (spec.run.compensate_base_motion ? "on" : "off");
  id += " scenario=" + scenario;
  return id;
}

void write_shard_header(std::ostream& out, const std::string& identity, const SweepShard& shard,
                        std::size_t jobs) {
  out << kMagic << "\nsweep " << identity << "\nshard " << shard.index << ' ' << shard.count << ' '
      << jobs << '\n';
}

std::string shard_run_line(std::size_t job, const RunResult& run) {
  std::string line = "run";
  add_int(line, static_cast<long long>(job));
  line += std::string(" ") + mission::to_string(run.spec.method);
  add_hex(line, run.spec.speed);
  add_int(line, run.spec.repetition);
  line += " " + std::to_string(run.spec.seed);
  add_int(line, run.intercepted);
  add_hex(line, run.simulated_time);
  add_int(line, run.plans);
  add_int(line, static_cast<int>(run.phase));
  add_int(line, static_cast<long long>(run.fiducials.size()));
  for (const FiducialOutcome& f : run.fiducials) {
    add_int(line, static_cast<int>(f.record.state));
    add_hex(line, f.record.search_time);
    add_hex(line, f.record.position_error);
    add_hex(line, f.true_miss_distance);
    add_int(line, f.record.points_tried);
    add_int(line, f.record.plans);
  }
  add_int(line, static_cast<long long>(run.convergence.size()));
  for (const std::vector<double>& plan : run.convergence) {
    add_int(line, static_cast<long long>(plan.size()));
    for (const double r : plan) {
      add_hex(line, r);
    }
  }
  return line + " end\n";
}

ShardFile read_shard_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open");
  }
  ShardFile file;
  file.path = path;
  std::string line;
  std::size_t number = 0;
  const auto where = [&] { return path + ":" + std::to_string(number); };
  const auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) {
      return false;
    }
    ++number;
    return true;
  };
  if (!next_line() || line != kMagic) {
    throw std::runtime_error(where() + ": not a shard file (expected '" + kMagic +
                             "' first; give the .runs files that sweep --shard writes)");
  }
  if (!next_line() || line.rfind("sweep ", 0) != 0) {
    throw std::runtime_error(where() + ": expected the 'sweep ...' line");
  }
  file.identity = line.substr(6);
  if (!next_line()) {
    throw std::runtime_error(where() + ": expected the 'shard K N jobs' line");
  }
  {
    Tokens t(line, where());
    if (t.word() != "shard") {
      t.fail("expected the 'shard K N jobs' line");
    }
    file.shard.index = static_cast<std::size_t>(t.whole(1000000000ULL));
    file.shard.count = static_cast<std::size_t>(t.whole(1000000000ULL));
    file.jobs = static_cast<std::size_t>(t.whole(1000000000ULL));
    if (file.shard.index < 1 || file.shard.index > file.shard.count) {
      t.fail("K must be 1..N");
    }
  }
  while (next_line()) {
    if (in.eof()) {  // the last line has no newline: the shard was stopped while writing it
      throw std::runtime_error(where() +
                               ": the last run is cut off (was the shard stopped?); run the "
                               "shard again");
    }
    Tokens t(line, where());
    if (t.word() != "run") {
      t.fail("expected a 'run ...' line");
    }
    ShardRun run;
    run.result = parse_run(t, run.job);
    file.runs.push_back(std::move(run));
  }
  return file;
}

std::vector<RunResult> merge_shards(const std::vector<ShardFile>& shards) {
  if (shards.empty()) {
    throw std::runtime_error("no shard files to merge");
  }
  const ShardFile& first = shards.front();
  const std::size_t n = first.shard.count;
  std::vector<const ShardFile*> by_index(n + 1, nullptr);
  for (const ShardFile& s : shards) {
    if (s.identity != first.identity || s.jobs != first.jobs) {
      throw std::runtime_error(s.path + " is from another sweep than " + first.path + ":\n  " +
                               s.identity + "\n  " + first.identity);
    }
    if (s.shard.count != n) {
      throw std::runtime_error(s.path + " is shard " + std::to_string(s.shard.index) + "/" +
                               std::to_string(s.shard.count) + ", " + first.path + " is one of " +
                               std::to_string(n));
    }
    if (by_index[s.shard.index] != nullptr) {
      throw std::runtime_error("shard " + std::to_string(s.shard.index) + "/" + std::to_string(n) +
                               " given twice: " + by_index[s.shard.index]->path + " and " + s.path);
    }
    by_index[s.shard.index] = &s;
  }
  std::string missing;
  for (std::size_t k = 1; k <= n; ++k) {
    if (by_index[k] == nullptr) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
    }
  }
  if (!missing.empty()) {
    throw std::runtime_error("shard(s) " + missing + " missing");
  }
  std::vector<RunResult> results(first.jobs);
  std::vector<char> present(first.jobs, 0);
  for (const ShardFile& s : shards) {
    for (const ShardRun& run : s.runs) {
      if (run.job >= first.jobs || !s.shard.holds(run.job)) {
        throw std::runtime_error(s.path + ": job " + std::to_string(run.job) +
                                 " does not belong to shard " + std::to_string(s.shard.index) +
                                 "/" + std::to_string(n));
      }
      if (present[run.job] != 0) {
        throw std::runtime_error(s.path + ": job " + std::to_string(run.job) + " appears twice");
      }
      present[run.job] = 1;
      results[run.job] = run.result;
    }
  }
  for (std::size_t j = 0; j < first.jobs; ++j) {
    if (present[j] == 0) {
      const SweepShard owner{j % n + 1, n};
      throw std::runtime_error(
          "job " + std::to_string(j) + " is missing from " + by_index[owner.index]->path +
          " (shard " + std::to_string(owner.index) + "/" + std::to_string(n) + " has " +
          std::to_string(by_index[owner.index]->runs.size()) + " of its " +
          std::to_string(owner.size(first.jobs)) + " runs: was it stopped? run it again)");
    }
  }
  return results;
}

}  // namespace fidseek::sim
