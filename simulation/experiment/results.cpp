#include "simulation/experiment/results.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "simulation/experiment/miss_reason.hpp"

namespace fidseek::sim {

namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;  // 180 / pi, for the JSON's degrees

GroupSummary summarize_group(mission::SearchMethod method, double speed,
                             const std::vector<const RunResult*>& runs) {
  GroupSummary group;
  group.method = method;
  group.speed = speed;
  group.runs = static_cast<int>(runs.size());
  std::vector<double> intercepted;
  std::vector<double> search_times;
  std::vector<double> errors;
  std::vector<double> rmse_sum;
  std::vector<int> rmse_count;
  for (const RunResult* run : runs) {
    intercepted.push_back(run->intercepted);
    for (const FiducialOutcome& f : run->fiducials) {
      if (f.record.state == mission::FiducialState::kIntercepted) {
        search_times.push_back(f.record.search_time);
        errors.push_back(f.record.position_error);
      }
    }
    for (const std::vector<double>& plan : run->convergence) {
      if (rmse_sum.size() < plan.size()) {
        rmse_sum.resize(plan.size(), 0.0);
        rmse_count.resize(plan.size(), 0);
      }
      for (std::size_t j = 0; j < plan.size(); ++j) {
        rmse_sum[j] += plan[j];
        ++rmse_count[j];
      }
    }
  }
  group.intercepted = describe(intercepted);
  group.search_time = describe(search_times);
  group.position_error = describe(errors);
  for (std::size_t j = 0; j < rmse_sum.size(); ++j) {
    group.convergence.push_back(rmse_sum[j] / rmse_count[j]);
  }
  return group;
}

void write_distribution(JsonWriter& json, const Distribution& d) {
  json.begin_object();
  json.key("count").value(static_cast<unsigned long long>(d.count));
  json.key("mean").value(d.mean);
  json.key("median").value(d.median);
  json.key("q1").value(d.q1);
  json.key("q3").value(d.q3);
  json.key("min").value(d.min);
  json.key("max").value(d.max);
  json.end_object();
}

void write_group(JsonWriter& json, const GroupSummary& g, bool with_speed) {
  json.begin_object();
  json.key("method").value(mission::to_string(g.method));
  if (with_speed) {
    json.key("speed_m_s").value(g.speed);
  }
  json.key("runs").value(g.runs);
  json.key("intercepted_fiducials");
  write_distribution(json, g.intercepted);
  json.key("search_time_s");
  write_distribution(json, g.search_time);
  json.key("position_error_m");
  write_distribution(json, g.position_error);
  json.key("retiming_rmse_m").begin_array();
  for (const double r : g.convergence) {
    json.value(r);
  }
  json.end_array();
  json.end_object();
}

}  // namespace

SweepSummary summarize(const std::vector<RunResult>& results) {
  SweepSummary summary;
  std::vector<std::pair<mission::SearchMethod, double>> order;
  std::map<std::pair<int, double>, std::vector<const RunResult*>> groups;
  std::map<int, std::vector<const RunResult*>> methods;
  std::vector<mission::SearchMethod> method_order;
  for (const RunResult& run : results) {
    const auto key = std::make_pair(static_cast<int>(run.spec.method), run.spec.speed);
    if (groups.find(key) == groups.end()) {
      order.emplace_back(run.spec.method, run.spec.speed);
    }
    groups[key].push_back(&run);
    if (methods.find(key.first) == methods.end()) {
      method_order.push_back(run.spec.method);
    }
    methods[key.first].push_back(&run);
  }
  for (const auto& [method, speed] : order) {
    summary.by_speed.push_back(
        summarize_group(method, speed, groups[std::make_pair(static_cast<int>(method), speed)]));
  }
  for (const mission::SearchMethod method : method_order) {
    const auto& runs = methods[static_cast<int>(method)];
    double speed_sum = 0.0;
    for (const RunResult* run : runs) {
      speed_sum += run->spec.speed;
    }
    summary.by_method.push_back(
        summarize_group(method, speed_sum / static_cast<double>(runs.size()), runs));
  }
  return summary;
}

const char* runs_csv_header() {
  return "method,speed_m_s,repetition,seed,fiducial,state,search_time_s,position_error_m,"
         "true_miss_m,points_tried,plans\n";
}

void append_runs_csv_rows(std::string& out, const RunResult& run) {
  char line[256];
  for (std::size_t i = 0; i < run.fiducials.size(); ++i) {
    const FiducialOutcome& f = run.fiducials[i];
    std::snprintf(line, sizeof line, "%s,%.4f,%d,%llu,%zu,%s,%.4f,%.6f,%.6f,%d,%d\n",
                  mission::to_string(run.spec.method), run.spec.speed, run.spec.repetition,
                  static_cast<unsigned long long>(run.spec.seed), i + 1,
                  mission::to_string(f.record.state), f.record.search_time, f.record.position_error,
                  f.true_miss_distance, f.record.points_tried, f.record.plans);
    out += line;
  }
}

void write_runs_csv(std::ostream& out, const std::vector<RunResult>& results) {
  out << runs_csv_header();
  std::string rows;
  for (const RunResult& run : results) {
    rows.clear();
    append_runs_csv_rows(rows, run);
    out << rows;
  }
}

void write_summary_json(JsonWriter& json, const SweepSummary& summary) {
  json.begin_object();
  json.key("by_method").begin_array();
  for (const GroupSummary& g : summary.by_method) {
    write_group(json, g, false);
  }
  json.end_array();
  json.key("by_speed").begin_array();
  for (const GroupSummary& g : summary.by_speed) {
    write_group(json, g, true);
  }
  json.end_array();
  json.end_object();
}

void write_run_json(JsonWriter& json, const RunResult& result,
                    const std::vector<mission::MissionEvent>& events) {
  json.begin_object();
  json.key("method").value(mission::to_string(result.spec.method));
  json.key("speed_m_s").value(result.spec.speed);
  json.key("seed").value(static_cast<unsigned long long>(result.spec.seed));
  json.key("outcome").value(mission::to_string(result.phase));
  json.key("intercepted").value(result.intercepted);
  json.key("simulated_time_s").value(result.simulated_time);
  json.key("plans").value(result.plans);
  json.key("fiducials").begin_array();
  for (std::size_t i = 0; i < result.fiducials.size(); ++i) {
    const FiducialOutcome& f = result.fiducials[i];
    json.begin_object();
    json.key("index").value(static_cast<int>(i + 1));
    json.key("state").value(mission::to_string(f.record.state));
    json.key("search_time_s").value(f.record.search_time);
    json.key("position_error_m").value(f.record.position_error);
    json.key("true_miss_m").value(f.true_miss_distance);
    json.key("tube_tilt_deg").value(f.tube_tilt * kDegreesPerRadian);
    json.key("tube_lean_deg").begin_array();
    json.value(std::atan(f.tube_lean.x()) * kDegreesPerRadian);
    json.value(std::atan(f.tube_lean.y()) * kDegreesPerRadian);
    json.end_array();
    json.key("search_start_error_m");
    if (f.search_started) {
      json.begin_array().value(f.search_start_error.x()).value(f.search_start_error.y());
      json.end_array();
    } else {
      json.null();
    }
    json.key("points_tried").value(f.record.points_tried);
    json.key("plans").value(f.record.plans);
    json.key("approach_time_s").value(f.record.approach_time);
    json.key("intercept_time_s").value(f.record.intercept_time);
    if (f.record.state == mission::FiducialState::kMissed && !events.empty()) {
      json.key("why").value(miss_reason(i, f.record, events));
    }
    json.end_object();
  }
  json.end_array();
  if (!events.empty()) {
    json.key("events").begin_array();
    for (const mission::MissionEvent& e : events) {
      json.begin_object();
      json.key("t").value(e.time);
      json.key("kind").value(mission::to_string(e.kind));
      json.key("fiducial").value(e.fiducial + 1);
      if (e.point >= 0) {
        json.key("point").value(e.point);
      }
      if (e.kind == mission::EventKind::kPlanFailed) {
        json.key("status").value(search::to_string(static_cast<search::SearchStatus>(e.code)));
      }
      if (e.kind == mission::EventKind::kIntercepted ||
          e.kind == mission::EventKind::kPointReached) {
        json.key("x").value(e.position.x());
        json.key("y").value(e.position.y());
      }
      json.end_object();
    }
    json.end_array();
  }
  json.end_object();
}

}  // namespace fidseek::sim
