#pragma once
// What a sweep's runs add up to, per method and speed and per method overall, and the plain
// text forms it is written in: a CSV row per fiducial per run, JSON for summaries and single
// runs.

#include <ostream>
#include <string>
#include <vector>

#include "simulation/experiment/json_writer.hpp"
#include "simulation/experiment/mission_run.hpp"
#include "simulation/experiment/statistics.hpp"

namespace fidseek::sim {

struct GroupSummary {
  mission::SearchMethod method = mission::SearchMethod::kStochastic;
  double speed = 0.0;  // m/s; for a method's overall summary, the mean of its speeds
  int runs = 0;
  Distribution intercepted;     // n_f per run
  Distribution search_time;     // t_i per intercepted fiducial, s
  Distribution position_error;  // e_i per intercepted fiducial, m
  // Mean over this group's search plans of the RMSE between consecutive retiming iterations,
  // per iteration (fig. 3(c)); plans with fewer iterations count where they have them.
  std::vector<double> convergence;
};

struct SweepSummary {
  std::vector<GroupSummary> by_speed;   // per method and speed, in sweep order
  std::vector<GroupSummary> by_method;  // per method over all speeds
};

[[nodiscard]] SweepSummary summarize(const std::vector<RunResult>& results);

// The runs CSV: its header line, one run's rows (a row per fiducial), or all of it.
[[nodiscard]] const char* runs_csv_header();
void append_runs_csv_rows(std::string& out, const RunResult& run);
void write_runs_csv(std::ostream& out, const std::vector<RunResult>& results);
void write_summary_json(JsonWriter& json, const SweepSummary& summary);
// One run; with `events`, the mission's event log too (fidseek-sim run).
void write_run_json(JsonWriter& json, const RunResult& result,
                    const std::vector<mission::MissionEvent>& events = {});

}  // namespace fidseek::sim
