// The report's statistics (simulation/experiment/confidence.hpp) against Student's t table and
// hand-computed intervals, and the 6DOF study's markdown (tilt_study.hpp) built from runs whose
// figures are known, so every number the reports print is checked against one worked out here.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "simulation/experiment/confidence.hpp"
#include "simulation/experiment/tilt_study.hpp"

using namespace fidseek::sim;
using fidseek::Vec2;
using fidseek::mission::FiducialState;
using fidseek::mission::SearchMethod;

namespace {

// A run of `method` at `speed` (m/s), repetition `rep`, with `n_f` fiducials intercepted, each
// after `search_time` s.
RunResult run(SearchMethod method, double speed, int rep, int n_f, double search_time) {
  RunResult r;
  r.spec.method = method;
  r.spec.speed = speed;
  r.spec.repetition = rep;
  r.intercepted = n_f;
  for (int k = 0; k < n_f; ++k) {
    FiducialOutcome f;
    f.record.state = FiducialState::kIntercepted;
    f.record.search_time = search_time;
    r.fiducials.push_back(f);
  }
  FiducialOutcome missed;
  missed.record.state = FiducialState::kMissed;
  r.fiducials.push_back(missed);
  return r;
}

}  // namespace

SCENARIO("t_0.975 matches Student's t table") {
  // Student's t, two-sided 95 %: the exact quantiles (any statistics table, 6 decimals).
  CHECK(student_t_975(1) == Approx(12.706205).margin(1e-6));
  CHECK(student_t_975(2) == Approx(4.302653).margin(1e-6));
  CHECK(student_t_975(3) == Approx(3.182446).margin(1e-6));
  CHECK(student_t_975(10) == Approx(2.228139).margin(1e-6));
  CHECK(student_t_975(30) == Approx(2.042272).margin(1e-6));
  // Beyond the table, the expansion (its error falls as 1 / dof^4).
  CHECK(student_t_975(31) == Approx(2.039513).margin(2e-6));
  CHECK(student_t_975(89) == Approx(1.986979).margin(2e-6));
  CHECK(student_t_975(1000) == Approx(1.962339).margin(2e-6));
  CHECK(std::isinf(student_t_975(0)));
}

SCENARIO("a mean's interval is t s / sqrt(n)") {
  // 1..5: mean 3, sample variance 10 / 4 = 2.5, so s / sqrt(n) = sqrt(0.5).
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(m.count == 5);
  CHECK(m.mean == Approx(3.0));
  CHECK(m.half_width == Approx(student_t_975(4) * std::sqrt(0.5)));
  CHECK(m.half_width == Approx(2.776445 * std::sqrt(0.5)).margin(2e-3));
  CHECK(mean_interval({4.0}).half_width == 0.0);
  CHECK(mean_interval({}).count == 0);
}

SCENARIO("paired differences pair runs by speed and repetition, not by order") {
  std::vector<RunResult> runs;
  // b first, in another order: pairing must not rely on the order of the results.
  runs.push_back(run(SearchMethod::kBayesian, 0.02, 1, 3, 4.0));
  runs.push_back(run(SearchMethod::kBayesian, 0.01, 0, 5, 2.0));
  runs.push_back(run(SearchMethod::kBayesian, 0.02, 0, 2, 3.0));
  runs.push_back(run(SearchMethod::kBayesian6dof, 0.01, 0, 6, 1.0));
  runs.push_back(run(SearchMethod::kBayesian6dof, 0.02, 0, 4, 2.0));
  runs.push_back(run(SearchMethod::kBayesian6dof, 0.02, 1, 0, 0.0));  // no hit: no search time
  WHEN("the metric is n_f") {
    // Differences 6-5 = 1, 4-2 = 2, 0-3 = -3: mean 0, sample variance (1 + 4 + 9) / 2 = 7.
    const MeanInterval d = paired_difference(runs, SearchMethod::kBayesian6dof,
                                             SearchMethod::kBayesian, RunMetric::kIntercepted);
    CHECK(d.count == 3);
    CHECK(d.mean == Approx(0.0).margin(1e-12));
    CHECK(d.half_width == Approx(student_t_975(2) * std::sqrt(7.0 / 3.0)));
  }
  WHEN("the metric is the search time") {
    // The run without a hit drops out: 1-2 = -1 and 2-3 = -1, no spread.
    const MeanInterval d = paired_difference(runs, SearchMethod::kBayesian6dof,
                                             SearchMethod::kBayesian, RunMetric::kMeanSearchTime);
    CHECK(d.count == 2);
    CHECK(d.mean == Approx(-1.0));
    CHECK(d.half_width == Approx(0.0).margin(1e-12));
  }
  THEN("a method's values come in (speed, repetition) order") {
    CHECK(run_values(runs, SearchMethod::kBayesian, RunMetric::kIntercepted) ==
          std::vector<double>{5.0, 2.0, 3.0});
  }
}

SCENARIO("the 6DOF study's sections print each rung's figures and paired difference") {
  Scenario tilted;
  tilted.source = "tilted.toml";
  tilted.world.tube_tilt_sigma = 4.0 * 3.14159265358979323846 / 180.0;
  TiltStudyOptions options;
  options.repetitions = 2;
  options.ladder_repetitions = 2;
  TiltStudy study;
  // Every method, two repetitions at one speed; bayesian-6dof finds one more than bayesian.
  for (const SearchMethod m : fidseek::mission::kAllSearchMethods) {
    const int extra = m == SearchMethod::kBayesian6dof ? 1 : 0;
    study.tilted.push_back(run(m, 0.02, 0, 3 + extra, 2.0));
    study.tilted.push_back(run(m, 0.02, 1, 5 + extra, 4.0));
  }
  study.ladder.push_back(TiltRung{0.0, study.tilted});
  std::ostringstream md;
  write_tilt_sections(md, tilted, study, options, "###", "tilt/");
  const std::string text = md.str();
  // Mean n_f of bayesian over its two runs: (3 + 5) / 2 = 4, s = sqrt(2), so the interval is
  // t_1 s / sqrt(2) = 12.706205; bayesian-6dof's 5.00 with the same width.
  CHECK(text.find("### The tilted world") != std::string::npos);
  CHECK(text.find("### Against tube tilt") != std::string::npos);
  CHECK(text.find("tilt/tilt-intercepted.png") != std::string::npos);
  CHECK(text.find("| 0.0 | 4.00 +- 12.71 | 4.00 +- 12.71 | 4.00 +- 12.71 | 4.00 +- 12.71 | "
                  "5.00 +- 12.71 | 4.00 +- 12.71 |") != std::string::npos);
  // The rung's paired difference: +1 in both runs, no spread; search time the same.
  CHECK(text.find("| 0.0 | 1.00 +- 0.00 | 0.00 +- 0.00 |") != std::string::npos);
}

SCENARIO("paired differences pair two sweeps of the same worlds by speed and repetition") {
  // A world and its surveyed twin: the same (speed, repetition) is the same world.
  const std::vector<RunResult> tilted = {run(SearchMethod::kBayesian6dof, 0.01, 0, 4, 3.0),
                                         run(SearchMethod::kBayesian6dof, 0.02, 0, 5, 2.0),
                                         run(SearchMethod::kSpiral6dof, 0.01, 0, 1, 9.0)};
  const std::vector<RunResult> surveyed = {run(SearchMethod::kBayesian6dof, 0.02, 0, 6, 1.0),
                                           run(SearchMethod::kBayesian6dof, 0.01, 0, 6, 1.5)};
  // n_f: 6 - 4 = 2 at 1 cm/s and 6 - 5 = 1 at 2 cm/s: mean 1.5, s^2 = 0.5, s / sqrt(2) = 0.5.
  const MeanInterval d = paired_difference(surveyed, SearchMethod::kBayesian6dof, tilted,
                                           SearchMethod::kBayesian6dof, RunMetric::kIntercepted);
  CHECK(d.count == 2);
  CHECK(d.mean == Approx(1.5));
  CHECK(d.half_width == Approx(student_t_975(1) * 0.5));
  // t_i: 1.5 - 3 and 1 - 2, mean -1.25. spiral-6dof has no surveyed runs: nothing pairs.
  CHECK(paired_difference(surveyed, SearchMethod::kBayesian6dof, tilted,
                          SearchMethod::kBayesian6dof, RunMetric::kMeanSearchTime)
            .mean == Approx(-1.25));
  CHECK(paired_difference(surveyed, SearchMethod::kSpiral6dof, tilted, SearchMethod::kSpiral6dof,
                          RunMetric::kIntercepted)
            .count == 0);
}

SCENARIO("the 6DOF study's surveyed section pairs each run with its tilted twin") {
  Scenario tilted;
  tilted.source = "tilted.toml";
  TiltStudyOptions options;
  options.repetitions = 2;
  TiltStudy study;
  // bayesian-6dof: 3 and 5 found tilted, 5 and 6 surveyed (+2, +1); search times 4 and 2 s
  // tilted, 1 s surveyed (-3, -1). spiral-6dof: 2 and 2, then 4 and 4 (+2, +2), 6 s -> 3 s.
  study.tilted.push_back(run(SearchMethod::kBayesian6dof, 0.02, 0, 3, 4.0));
  study.tilted.push_back(run(SearchMethod::kBayesian6dof, 0.02, 1, 5, 2.0));
  study.tilted.push_back(run(SearchMethod::kSpiral6dof, 0.02, 0, 2, 6.0));
  study.tilted.push_back(run(SearchMethod::kSpiral6dof, 0.02, 1, 2, 6.0));
  study.surveyed.push_back(run(SearchMethod::kBayesian6dof, 0.02, 0, 5, 1.0));
  study.surveyed.push_back(run(SearchMethod::kBayesian6dof, 0.02, 1, 6, 1.0));
  study.surveyed.push_back(run(SearchMethod::kSpiral6dof, 0.02, 0, 4, 3.0));
  study.surveyed.push_back(run(SearchMethod::kSpiral6dof, 0.02, 1, 4, 3.0));
  study.surveyed_source = "surveyed.toml";
  std::ostringstream md;
  write_tilt_sections(md, tilted, study, options, "###", "tilt/");
  const std::string text = md.str();
  CHECK(text.find("### A surveyed artifact") != std::string::npos);
  CHECK(text.find("`surveyed.toml`") != std::string::npos);
  // bayesian-6dof: n_f 4 +- t_1 sqrt(2) / sqrt(2) = 12.71 tilted, 5.5 +- t_1 0.5 = 6.35
  // surveyed, change 1.5 +- 6.35; t_i 3 +- 12.71 tilted, 1 +- 0 surveyed, change -2 +- 12.71.
  CHECK(text.find("| bayesian-6dof | 4.00 +- 12.71 | 5.50 +- 6.35 | 1.50 +- 6.35 (2 pairs) | "
                  "3.00 +- 12.71 | 1.00 +- 0.00 | -2.00 +- 12.71 (2 pairs) |") !=
        std::string::npos);
  CHECK(text.find("| spiral-6dof | 2.00 +- 0.00 | 4.00 +- 0.00 | 2.00 +- 0.00 (2 pairs) | "
                  "6.00 +- 0.00 | 3.00 +- 0.00 | -3.00 +- 0.00 (2 pairs) |") != std::string::npos);
  WHEN("the study ran without a surveyed twin") {
    study.surveyed.clear();
    std::ostringstream without;
    write_tilt_sections(without, tilted, study, options, "###", "tilt/");
    THEN("there is no such section") {
      CHECK(without.str().find("surveyed artifact") == std::string::npos);
    }
  }
}

SCENARIO("a surveyed twin of other worlds is refused before any run") {
  Scenario tilted;
  tilted.source = "tilted.toml";
  tilted.experiment.speeds = {0.01, 0.02};
  tilted.world.tube_tilt_sigma = 0.07;
  Scenario surveyed = tilted;
  surveyed.source = "surveyed.toml";
  // Its runs would meet other worlds than their tilted twins: no pairing to report.
  WHEN("its base seed differs") {
    surveyed.experiment.seed = tilted.experiment.seed + 1;
    REQUIRE_THROWS_WITH(
        run_tilt_study(tilted, TiltStudyOptions(), &surveyed),
        Catch::Contains("surveyed.toml: its [experiment] seed is not tilted.toml's"));
  }
  WHEN("its speeds come in another order (a run's seed follows the speed's place)") {
    surveyed.experiment.speeds = {0.02, 0.01};
    REQUIRE_THROWS_WITH(check_surveyed_twin(tilted, surveyed),
                        Catch::Contains("[experiment] speeds or heading"));
  }
  WHEN("its tubes stand upright (another world, e.g. hard.toml, on the same seed)") {
    surveyed.world.tube_tilt_sigma = 0.0;
    REQUIRE_THROWS_WITH(check_surveyed_twin(tilted, surveyed), Catch::Contains("[artifact] tilt"));
  }
  WHEN("its layout differs") {
    static_cast<void>(surveyed.world.fiducials.push_back(Vec2(0.9, 0.3)));
    REQUIRE_THROWS_WITH(check_surveyed_twin(tilted, surveyed),
                        Catch::Contains("[fiducials] layout"));
  }
  WHEN("it is the same worlds") { CHECK_NOTHROW(check_surveyed_twin(tilted, surveyed)); }
}
