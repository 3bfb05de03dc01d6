#pragma once
// fidseek-sim's subcommands. Each registers its options on the app and runs when chosen.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace fidseek::sim {
struct Scenario;          // simulation/world/scenario.hpp
struct TiltStudyOptions;  // simulation/experiment/tilt_study.hpp
}  // namespace fidseek::sim

namespace fidseek::sim::cli {

// Options every experiment command shares.
struct CommonOptions {
  std::string scenario;  // TOML file; empty: the paper's built-in scenario
};

void add_run_command(CLI::App& app, const CommonOptions& common);
void add_sweep_command(CLI::App& app, const CommonOptions& common);
// fidseek-sim merge SHARD.runs... : the shards of `sweep --shard K/N` as one sweep (no scenario).
void add_merge_command(CLI::App& app);  // command_sweep.cpp
void add_paper_command(CLI::App& app, const CommonOptions& common);
void add_ladder_command(CLI::App& app, const CommonOptions& common);
// fidseek-sim tilt: the 6DOF study (its own scenario option).
void add_tilt_command(CLI::App& app);
// The 6DOF study's sizes on `command`: --<prefix>repetitions, --<prefix>ladder-repetitions and
// --<prefix>sigmas (tilt: no prefix; paper: "tilt-"), with their ranges. command_tilt.cpp.
void add_tilt_study_options(CLI::App& command, TiltStudyOptions& study, const std::string& prefix);
// The study's surveyed twin (TiltStudyOptions::surveyed_scenario), none when "". Throws as
// load_scenario does. command_tilt.cpp.
[[nodiscard]] std::optional<Scenario> load_surveyed(const TiltStudyOptions& study);
void add_samples_command(CLI::App& app, const CommonOptions& common);
void add_serve_command(CLI::App& app, const CommonOptions& common);
// fidseek-sim report RUN_DIR... : calibration reports of firmware run logs (no scenario).
void add_report_command(CLI::App& app);
void add_replay_command(CLI::App& app);  // command_replay.cpp

}  // namespace fidseek::sim::cli
