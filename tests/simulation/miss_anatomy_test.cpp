// Where a method loses fiducials (simulation/experiment/miss_anatomy.hpp), from runs whose
// tubes and outcomes are set by hand, so every count and share is worked out here.
#include "simulation/experiment/miss_anatomy.hpp"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace fidseek::sim;
using fidseek::mission::FiducialState;
using fidseek::mission::SearchMethod;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// A run of `method` whose tubes lean `tilts_deg` and were found where `found` says.
RunResult run(SearchMethod method, const std::vector<double>& tilts_deg,
              const std::vector<bool>& found) {
  RunResult r;
  r.spec.method = method;
  for (std::size_t k = 0; k < tilts_deg.size(); ++k) {
    FiducialOutcome f;
    f.tube_tilt = tilts_deg[k] * kDegree;
    f.record.state = found[k] ? FiducialState::kIntercepted : FiducialState::kMissed;
    r.intercepted += found[k] ? 1 : 0;
    r.fiducials.push_back(f);
  }
  return r;
}

// The same, the run cut off (a fault, its time limit) with tube `cut` still being searched and
// the rest pending.
RunResult cut_run(SearchMethod method, const std::vector<double>& tilts_deg,
                  const std::vector<bool>& found, std::size_t cut) {
  RunResult r = run(method, tilts_deg, found);
  r.fiducials[cut].record.state = FiducialState::kSearching;
  for (std::size_t k = cut + 1; k < r.fiducials.size(); ++k) {
    r.fiducials[k].record.state = FiducialState::kPending;
  }
  return r;
}

}  // namespace

SCENARIO("a method's lost fiducials by what came before each tube and by its tilt") {
  const double acceptance = 9.1 * kDegree;
  // Run A: 2 (found), 12 (missed), 3 (found after the miss, a hit before it), 10 (found after a
  // hit). Run B: 11 (missed), 4 (missed after a miss, no hit yet), 1 (found after a miss, no hit
  // yet), 5 (found after a hit).
  // A spiral-6dof run that must not count: every tube missed.
  const std::vector<RunResult> results = {
      run(SearchMethod::kBayesian6dof, {2, 12, 3, 10}, {true, false, true, true}),
      run(SearchMethod::kBayesian6dof, {11, 4, 1, 5}, {false, false, true, true}),
      run(SearchMethod::kSpiral6dof, {2, 2, 2, 2}, {false, false, false, false})};
  const MissAnatomy a = tally_misses(results, SearchMethod::kBayesian6dof, acceptance);
  const auto cell = [&](TubeContext c, int past) {
    return a.cells[static_cast<std::size_t>(c)][static_cast<std::size_t>(past)];
  };
  THEN("each tube falls in its cell, the other method's runs in none") {
    CHECK(a.runs == 2);
    CHECK(cell(TubeContext::kFirst, 0).tubes == 1);  // A's 2 deg
    CHECK(cell(TubeContext::kFirst, 0).found == 1);
    CHECK(cell(TubeContext::kFirst, 1).tubes == 1);  // B's 11 deg
    CHECK(cell(TubeContext::kFirst, 1).found == 0);
    CHECK(cell(TubeContext::kAfterHit, 0).tubes == 1);  // B's 5 deg
    CHECK(cell(TubeContext::kAfterHit, 0).found == 1);
    CHECK(cell(TubeContext::kAfterHit, 1).tubes == 2);  // A's 12 (missed) and 10 (found)
    CHECK(cell(TubeContext::kAfterHit, 1).found == 1);
    CHECK(cell(TubeContext::kAfterMissBeforeAnyHit, 0).tubes == 2);  // B's 4 and 1
    CHECK(cell(TubeContext::kAfterMissBeforeAnyHit, 0).found == 1);
    CHECK(cell(TubeContext::kAfterMissBeforeAnyHit, 1).tubes == 0);
    CHECK(cell(TubeContext::kAfterMissSinceHit, 0).tubes == 1);  // A's 3: A's 2 was a hit
    CHECK(cell(TubeContext::kAfterMissSinceHit, 0).found == 1);
    CHECK(cell(TubeContext::kAfterMissSinceHit, 1).tubes == 0);
  }
  THEN("a run cut off counts only the tubes it decided, and counts as a run") {
    std::vector<RunResult> with_cut = results;
    // Found (2 deg), missed (3 deg), then cut while searching the third: two tubes tallied.
    with_cut.push_back(
        cut_run(SearchMethod::kBayesian6dof, {2, 3, 4, 5}, {true, false, false, false}, 2));
    const MissAnatomy b = tally_misses(with_cut, SearchMethod::kBayesian6dof, acceptance);
    CHECK(b.runs == 3);
    CHECK(b.cells[0][0].tubes == 2);  // A's and the cut run's first tube
    CHECK(b.cells[1][0].tubes == 2);  // B's 5 deg and the cut run's 3 deg, missed
    CHECK(b.cells[1][0].found == 1);
    CHECK(b.cells[2][0].tubes == 2);  // unchanged: the cut tube is not "after a miss"
    CHECK(b.cells[3][0].tubes == 1);
  }
  THEN("the table prints found / tubes, the share, and the misses per run (3 over 2 runs)") {
    std::ostringstream md;
    write_miss_anatomy(md, a);
    const std::string text = md.str();
    CHECK(text.find("| the run's first tube | > 9.1 | 0 / 1 | 0 % | 0.50 |") != std::string::npos);
    CHECK(text.find("| after a hit | > 9.1 | 1 / 2 | 50 % | 0.50 |") != std::string::npos);
    CHECK(text.find("| after a miss, no hit yet | <= 9.1 | 1 / 2 | 50 % | 0.50 |") !=
          std::string::npos);
    CHECK(text.find("| after a miss, a hit before | <= 9.1 | 1 / 1 | 100 % | 0.00 |") !=
          std::string::npos);
    CHECK(text.find("| after a miss, no hit yet | > 9.1 | 0 / 0 | - | 0.00 |") !=
          std::string::npos);
  }
  THEN("before the run's first hit (first tubes, misses with no hit yet) and after it") {
    std::ostringstream md;
    write_miss_anatomy(md, a);
    const std::string text = md.str();
    // Before: A's 2 (found), B's 11, 4 (missed) and 1 (found): 2 of 4, 2 lost over 2 runs.
    CHECK(text.find("- before the run's first hit: 2 / 4 found, 1.00 fiducials lost per run\n") !=
          std::string::npos);
    // After: A's 12 (missed), 3 and 10, B's 5 (found): 3 of 4, 1 lost over 2 runs.
    CHECK(text.find("- after it: 3 / 4 found, 0.50 fiducials lost per run\n") != std::string::npos);
  }
}
