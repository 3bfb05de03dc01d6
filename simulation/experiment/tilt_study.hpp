#pragma once
// The 6DOF study (issue 12): every method in the tilted world, and a ladder of tube tilt from
// upright to 8 deg per axis, on paired seeds, with a report, CSVs and gnuplot figures.
//
// A rung of the ladder is the tilted scenario with the tubes' lean sigma set to the rung's and
// the artifact's roll and pitch scaled in proportion (sigma 0: every tube upright, the plate
// level, the hard world exactly). What the robot knows ([robot]) is the same on every rung.
//
// With a surveyed twin of the tilted world (surveyed.toml: the same worlds seed for seed, each
// tube's lean measured once), the methods that use a survey run there too, and the report
// pairs each run with its tilted twin.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "simulation/experiment/mission_run.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim {

struct TiltStudyOptions {
  int repetitions = 30;         // per method and speed in the tilted world
  int ladder_repetitions = 10;  // per method, speed and rung
  std::vector<double> sigmas_deg{0.0, 2.0, 4.0, 6.0, 8.0};
  // The tilted world's surveyed twin, loaded by the command and run when not "".
  std::string surveyed_scenario = "simulation/scenarios/surveyed.toml";
  unsigned threads = 0;
  bool plots = true;
};

struct TiltRung {
  double sigma_deg = 0.0;
  std::vector<RunResult> results;
};

struct TiltStudy {
  std::vector<RunResult> tilted;  // the tilted world, every method
  std::vector<TiltRung> ladder;
  std::string surveyed_source;      // the surveyed twin's file, "" when not run
  std::vector<RunResult> surveyed;  // kSurveyedMethods there
};

// The methods a survey of the tubes' leans changes (mission_config.hpp TiltConfig::tube_leans).
inline constexpr mission::SearchMethod kSurveyedMethods[] = {mission::SearchMethod::kBayesian6dof,
                                                             mission::SearchMethod::kSpiral6dof};

// The tilted scenario with the tubes' lean sigma `sigma_rad` and the artifact's tilt scaled by
// sigma_rad / (the scenario's own sigma). Throws ScenarioError when the scenario's own sigma is
// 0 and the artifact is tilted (no proportion to scale by).
[[nodiscard]] Scenario tilt_rung(const Scenario& tilted, double sigma_rad);

// Throws ScenarioError, naming what differs, unless `surveyed` can be the twin of `tilted`: the
// same base seed, speeds (a run's seed follows the speed's place in the list), heading, layout,
// tube tilt and plate tilt, so the same (speed, repetition) meets the same world. What else a
// twin shares (every error of the world) tests/integration/survey_test.cpp checks run by run.
void check_surveyed_twin(const Scenario& tilted, const Scenario& surveyed);

// Runs the study (progress lines on stderr); the surveyed twin too when given
// (check_surveyed_twin first, before any run).
[[nodiscard]] TiltStudy run_tilt_study(const Scenario& tilted, const TiltStudyOptions& options,
                                       const Scenario* surveyed = nullptr);

// The study's findings as markdown: the tilted world's method comparison, the ladder's n_f and
// t_i tables, the bayesian-6dof - bayesian paired differences and the surveyed twin's paired
// gains (when run), under `heading`-level titles
// ("##", "###"), the figures named under the folder `figures` ("" or "tilt/"). report.md holds
// them; so does fidseek-sim paper's comparison.md.
void write_tilt_sections(std::ostream& md, const Scenario& tilted, const TiltStudy& study,
                         const TiltStudyOptions& options, const std::string& heading,
                         const std::string& figures);

// report.md, runs.csv, ladder.csv, ladder.dat, tilt.gp in `folder` (created), the figures drawn
// when options.plots. Throws std::runtime_error on a file or gnuplot that fails.
void write_tilt_study(const std::string& folder, const Scenario& tilted, const TiltStudy& study,
                      const TiltStudyOptions& options, const std::string& command);

}  // namespace fidseek::sim
